//! The scenario's files as the FMU's resources: the scenario (its file names rewritten to
//! the resources' own), its vehicle, its measured terrain and its speed profile. The FMU
//! reads them back as `trackride simulate` reads a scenario (`trackride_frontend::loading`),
//! the file names relative to the scenario.

/// The scenario inside `resources/`.
pub const SCENARIO_FILE: &str = "scenario.toml";
/// Its vehicle.
pub const VEHICLE_FILE: &str = "vehicle.toml";
/// Its measured terrain (`terrain.file`), if it has one.
pub const TERRAIN_FILE: &str = "terrain.csv";
/// Its speed profile (`speed.file`), if it is in a file.
pub const SPEED_FILE: &str = "speed.csv";

/// The files of a scenario, as the FMU carries them (name, contents).
#[derive(Clone, Debug, PartialEq)]
pub struct Resources {
    pub files: Vec<(&'static str, Vec<u8>)>,
}

impl Resources {
    /// From the scenario file's text and the contents of the files it names: the vehicle,
    /// the measured terrain and the speed profile (when it names them). The scenario's names
    /// of them become the resources' own.
    pub fn new(
        scenario_text: &str,
        vehicle: Vec<u8>,
        terrain_csv: Option<Vec<u8>>,
        speed_csv: Option<Vec<u8>>,
    ) -> Result<Resources, String> {
        let mut table: toml::Table = toml::from_str(scenario_text).map_err(|e| e.to_string())?;
        table.insert("vehicle".into(), VEHICLE_FILE.into());
        let mut files = vec![(VEHICLE_FILE, vehicle)];
        for (section, name, contents) in [
            ("terrain", TERRAIN_FILE, terrain_csv),
            ("speed", SPEED_FILE, speed_csv),
        ] {
            let Some(contents) = contents else { continue };
            let t = table
                .get_mut(section)
                .and_then(|t| t.as_table_mut())
                .filter(|t| t.contains_key("file"))
                .ok_or_else(|| format!("the scenario names no `{section}.file`"))?;
            t.insert("file".into(), name.into());
            files.push((name, contents));
        }
        let scenario = toml::to_string(&table).map_err(|e| e.to_string())?;
        files.insert(0, (SCENARIO_FILE, scenario.into_bytes()));
        Ok(Resources { files })
    }
}
