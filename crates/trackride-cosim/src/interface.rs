//! The FMU's variables: names (fixed), value references (the order of the FMU model's fields,
//! after `time` = 0), causality, unit and meaning. The per-wheel ground inputs exist for up to
//! `MAX_PER_SIDE` stations a side in the binary; a scenario's model description lists those of
//! its vehicle only.

use trackride_core::vehicle::Layout;

/// Stations a side the binary has ground inputs for (the vehicle's largest layout).
pub const MAX_PER_SIDE: usize = 12;

/// The FMU's model identifier: the name of its shared library in `binaries/<platform>/`.
pub const MODEL_IDENTIFIER: &str = "trackride_fmu";

/// The instantiation token of the binary: fmi-export derives it from the model's name
/// (checked against the binary by the FMU crate's tests).
pub const INSTANTIATION_TOKEN: &str = "7c406197-c61a-5f2c-9858-5338a809e46e";

/// What a variable is to the importer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
    /// A fixed parameter, set before initialisation.
    Parameter,
}

/// The FMI type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Float64,
    Boolean,
}

/// One variable of the FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub kind: Kind,
    /// SI unit, as written in the description ("" for none).
    pub unit: &'static str,
    pub description: String,
}

/// The fixed variables before the ground inputs: (name, causality, kind, unit, description).
const FIXED: [(&str, Causality, Kind, &str, &str); 10] = [
    (
        "speed_m_s",
        Causality::Input,
        Kind::Float64,
        "m/s",
        "forward speed to reach at the end of the communication step (linear over the step); start: the scenario's speed at t = 0",
    ),
    (
        "ground_input",
        Causality::Parameter,
        Kind::Boolean,
        "",
        "true: the ground under each wheel comes from the ground_<station>_m inputs, held over each step; false: from the scenario's terrain",
    ),
    (
        "driver_acc_m_s2",
        Causality::Output,
        Kind::Float64,
        "m/s2",
        "driver's vertical acceleration",
    ),
    (
        "bounce_m",
        Causality::Output,
        Kind::Float64,
        "m",
        "bounce of the hull's CG from static equilibrium, up",
    ),
    (
        "pitch_rad",
        Causality::Output,
        Kind::Float64,
        "rad",
        "pitch of the hull from static equilibrium, nose down",
    ),
    (
        "roll_rad",
        Causality::Output,
        Kind::Float64,
        "rad",
        "roll of the hull from static equilibrium, left side up",
    ),
    (
        "bounce_acc_m_s2",
        Causality::Output,
        Kind::Float64,
        "m/s2",
        "bounce acceleration",
    ),
    (
        "pitch_acc_rad_s2",
        Causality::Output,
        Kind::Float64,
        "rad/s2",
        "pitch acceleration",
    ),
    (
        "roll_acc_rad_s2",
        Causality::Output,
        Kind::Float64,
        "rad/s2",
        "roll acceleration",
    ),
    (
        "distance_m",
        Causality::Output,
        Kind::Float64,
        "m",
        "distance the leading wheel has travelled",
    ),
];

/// Value reference of the first ground input (`ground_L1_m`); the left side's follow, then
/// the right side's from `FIRST_GROUND + MAX_PER_SIDE`.
pub const FIRST_GROUND: u32 = FIXED.len() as u32 + 1;

/// The name of the ground input under station `id` ("L1", "R7").
pub fn ground_name(id: &str) -> String {
    format!("ground_{id}_m")
}

/// Every variable of the binary (all `MAX_PER_SIDE` ground inputs a side), in value-reference
/// order, without `time`.
pub fn all_variables() -> Vec<Variable> {
    let mut v: Vec<Variable> = FIXED
        .iter()
        .enumerate()
        .map(
            |(i, &(name, causality, kind, unit, description))| Variable {
                name: name.to_string(),
                value_reference: i as u32 + 1,
                causality,
                kind,
                unit,
                description: description.to_string(),
            },
        )
        .collect();
    for (s, side) in ["L", "R"].iter().enumerate() {
        for i in 1..=MAX_PER_SIDE {
            v.push(Variable {
                name: ground_name(&format!("{side}{i}")),
                value_reference: FIRST_GROUND + (s * MAX_PER_SIDE + i - 1) as u32,
                causality: Causality::Input,
                kind: Kind::Float64,
                unit: "m",
                description: format!(
                    "ground height under wheel {side}{i} relative to the start level, already enveloped (used when ground_input is true)"
                ),
            });
        }
    }
    v
}

/// The variables of a vehicle with `layout`: the fixed ones and one ground input a wheel.
pub fn variables(layout: Layout) -> Vec<Variable> {
    let ids: Vec<String> = layout
        .ids()
        .map(|id| ground_name(&id.to_string()))
        .collect();
    all_variables()
        .into_iter()
        .filter(|v| v.value_reference < FIRST_GROUND || ids.contains(&v.name))
        .collect()
}

/// Where the ground input of station `k` (left 1..n, then right 1..n) sits among the binary's
/// `2 MAX_PER_SIDE` ground inputs.
pub fn ground_slot(layout: Layout, k: usize) -> usize {
    let per_side = layout.count() / 2;
    if k < per_side {
        k
    } else {
        MAX_PER_SIDE + k - per_side
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fixed_names_come_first_and_every_wheel_has_its_ground_input() {
        let all = all_variables();
        assert_eq!(all.len(), FIXED.len() + 2 * MAX_PER_SIDE);
        assert_eq!(all[0].name, "speed_m_s");
        assert_eq!(all[0].value_reference, 1);
        assert!(
            all.iter()
                .enumerate()
                .all(|(i, v)| v.value_reference == i as u32 + 1)
        );
        let paper = variables(Layout::PAPER);
        assert_eq!(paper.len(), FIXED.len() + 14);
        assert!(paper.iter().any(|v| v.name == "ground_R7_m"));
        assert!(!paper.iter().any(|v| v.name == "ground_R8_m"));
        let r1 = paper.iter().find(|v| v.name == "ground_R1_m").unwrap();
        assert_eq!(
            r1.value_reference,
            FIRST_GROUND + ground_slot(Layout::PAPER, 7) as u32
        );
    }
}
