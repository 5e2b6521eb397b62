//! The standard charts of a run: the time histories, the bounce and driver
//! acceleration PSDs, and the paper's Fig. 7-8 chart (driver spectrum over the ISO 2631 FDP
//! curves), each as PNG and SVG.

use anyhow::{Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_plot::{FdpSpectrum, Series};

/// The channels the charts need, sampled at the output rate (the paper figures' traces).
pub use trackride_study::paper::Traces as ChartChannels;

/// Read what the charts draw from a `timeseries.csv` written by `trackride simulate`, in one
/// pass: the chart channels, and the speed and pitch histories when it has a `speed` column
/// (a run whose speed varies).
pub fn read_csv(path: &Path) -> Result<(ChartChannels, Option<SpeedPitch>)> {
    let f = trackride_study::input_file::open(path, trackride_study::input_file::MAX_CSV_BYTES)
        .map_err(|e| anyhow!("cannot read {}: {e}", path.display()))?;
    let mut r = csv::Reader::from_reader(f);
    let header = r
        .headers()
        .map_err(|e| anyhow!("{}: {e}", path.display()))?
        .clone();
    let find = |name: &str| header.iter().position(|h| h == name);
    let col = |name: &str| {
        find(name).ok_or_else(|| {
            anyhow!(
                "{}: no column `{name}` (is this a trackride timeseries.csv?)",
                path.display()
            )
        })
    };
    let idx = [
        col("t")?,
        col("bounce")?,
        col("driver_disp")?,
        col("bounce_acc")?,
        col("driver_acc")?,
    ];
    let speed_pitch_idx = find("speed").zip(find("pitch"));
    let mut c = ChartChannels::default();
    let mut speed_pitch = speed_pitch_idx.map(|_| SpeedPitch::default());
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| anyhow!("{}: {e}", path.display()))?;
        if i == 0 && rec.get(idx[0]).map(str::trim) == Some("s") {
            continue; // the units row of `simulate --units-row`
        }
        let num = |k: usize| -> Result<f64> {
            let cell = rec.get(k).unwrap_or("").trim();
            cell.parse().map_err(|_| {
                anyhow!(
                    "{}:{}: column `{}`: `{cell}` is not a number",
                    path.display(),
                    i + 2,
                    &header[k]
                )
            })
        };
        let t_s = num(idx[0])?;
        c.t_s.push(t_s);
        c.bounce_m.push(num(idx[1])?);
        c.driver_disp_m.push(num(idx[2])?);
        c.bounce_acc_m_s2.push(num(idx[3])?);
        c.driver_acc_m_s2.push(num(idx[4])?);
        if let (Some(sp), Some((v, p))) = (&mut speed_pitch, speed_pitch_idx) {
            sp.t_s.push(t_s);
            sp.speed_m_s.push(num(v)?);
            sp.pitch_rad.push(num(p)?);
        }
    }
    if c.t_s.len() < 16 {
        return Err(anyhow!("{}: only {} rows", path.display(), c.t_s.len()));
    }
    Ok((c, speed_pitch))
}

/// The speed and pitch histories of a run whose speed varies (MODEL.md §11), sampled at the
/// output rate.
#[derive(Default)]
pub struct SpeedPitch {
    pub t_s: Vec<f64>,
    pub speed_m_s: Vec<f64>,
    pub pitch_rad: Vec<f64>,
}

impl trackride_core::Observer for SpeedPitch {
    fn observe(&mut self, s: &trackride_core::Sample<'_>) {
        self.t_s.push(s.t_s);
        self.speed_m_s.push(s.speed_m_s);
        self.pitch_rad.push(s.state[1]);
    }
}

/// The speed and the pitch response to it (`speed.png`, `pitch.png` and their SVGs).
pub fn write_speed_pitch(dir: &Path, label: &str, c: &SpeedPitch) -> Result<Vec<PathBuf>> {
    let kmh: Vec<f64> = c.speed_m_s.iter().map(|v| v * 3.6).collect();
    let deg: Vec<f64> = c.pitch_rad.iter().map(|v| v.to_degrees()).collect();
    let mut files = Vec::new();
    for ext in ["png", "svg"] {
        let p = dir.join(format!("speed.{ext}"));
        trackride_plot::time_history(
            &p,
            &format!("{label}: forward speed"),
            "speed (km/h)",
            &[Series {
                label: "speed",
                x: &c.t_s,
                y: &kmh,
            }],
        )?;
        files.push(p);
        let p = dir.join(format!("pitch.{ext}"));
        trackride_plot::time_history(
            &p,
            &format!("{label}: pitch response (nose down positive)"),
            "pitch from static (°)",
            &[Series {
                label: "hull",
                x: &c.t_s,
                y: &deg,
            }],
        )?;
        files.push(p);
    }
    Ok(files)
}

/// Draw all charts into `dir`, using samples at t ≥ `from_s` for the spectra. Returns the files.
pub fn write(
    dir: &Path,
    label: &str,
    c: &ChartChannels,
    fs_hz: f64,
    from_s: f64,
) -> Result<Vec<PathBuf>> {
    let start = c.t_s.iter().position(|&t| t >= from_s - 1e-9).unwrap_or(0);
    let mut files = Vec::new();
    let disp_mm: Vec<f64> = c.bounce_m.iter().map(|x| x * 1e3).collect();
    let driver_mm: Vec<f64> = c.driver_disp_m.iter().map(|x| x * 1e3).collect();
    let driver_g: Vec<f64> = c.driver_acc_m_s2.iter().map(|x| x / 9.81).collect();
    let seg = 4096.min((c.t_s.len() - start) / 4).max(64);
    let psd_bounce = trackride_comfort::spectrum::welch(&c.bounce_acc_m_s2[start..], fs_hz, seg)?;
    let psd_driver = trackride_comfort::spectrum::welch(&c.driver_acc_m_s2[start..], fs_hz, seg)?;
    // the FDP chart needs a record long enough to resolve the 1 Hz band (about 4.4 s)
    let bands = trackride_comfort::spectrum::third_octave_bands(
        &c.driver_acc_m_s2[start..],
        fs_hz,
        1.0,
        80.0f64.min(fs_hz / 2.5),
    )
    .ok();
    for ext in ["png", "svg"] {
        let p = dir.join(format!("displacement.{ext}"));
        trackride_plot::time_history(
            &p,
            &format!("{label}: bounce displacement"),
            "displacement from static (mm)",
            &[
                Series {
                    label: "hull CG",
                    x: &c.t_s,
                    y: &disp_mm,
                },
                Series {
                    label: "driver",
                    x: &c.t_s,
                    y: &driver_mm,
                },
            ],
        )?;
        files.push(p);
        let p = dir.join(format!("driver_acc.{ext}"));
        trackride_plot::time_history(
            &p,
            &format!("{label}: driver vertical acceleration"),
            "acceleration (g)",
            &[Series {
                label: "driver",
                x: &c.t_s,
                y: &driver_g,
            }],
        )?;
        files.push(p);
        let p = dir.join(format!("psd.{ext}"));
        trackride_plot::psd(
            &p,
            &format!("{label}: vertical acceleration PSD (Welch, Hann, {seg} samples)"),
            "PSD ((m/s²)²/Hz)",
            (0.1, fs_hz / 2.0),
            &[
                Series {
                    label: "bounce at CG",
                    x: &psd_bounce.freq_hz,
                    y: &psd_bounce.density,
                },
                Series {
                    label: "driver",
                    x: &psd_driver.freq_hz,
                    y: &psd_driver.density,
                },
            ],
        )?;
        files.push(p);
        let Some(bands) = &bands else { continue };
        let verdict = trackride_comfort::fdp::exposure(bands);
        let fc: Vec<f64> = bands.iter().map(|b| b.fc_hz).collect();
        let rms: Vec<f64> = bands.iter().map(|b| b.rms).collect();
        let p = dir.join(format!("fdp.{ext}"));
        trackride_plot::fdp_chart(
            &p,
            &format!("{label}: driver spectrum, ISO 2631 FDP boundaries"),
            &[FdpSpectrum {
                label: "driver",
                fc_hz: &fc,
                rms_m_s2: &rms,
                exposure_hours: verdict.exposure_hours,
                limiting_band_hz: verdict.limiting_band_hz,
            }],
        )?;
        files.push(p);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `timeseries.csv` of 20 rows with a units row; `speed` adds a speed column.
    fn timeseries(dir: &Path, speed: bool) -> PathBuf {
        let mut text = String::from("t,bounce,pitch,driver_disp,bounce_acc,driver_acc");
        text += if speed { ",speed\n" } else { "\n" };
        text += "s,m,rad,m,m/s^2,m/s^2";
        text += if speed { ",m/s\n" } else { "\n" };
        for k in 0..20 {
            let x = k as f64;
            text += &format!(
                "{},{},{},{},{},{}",
                0.01 * x,
                x,
                -x,
                2.0 * x,
                3.0 * x,
                4.0 * x
            );
            text += &if speed {
                format!(",{}\n", 10.0 - 0.5 * x)
            } else {
                "\n".into()
            };
        }
        let path = dir.join(if speed { "varies.csv" } else { "constant.csv" });
        std::fs::write(&path, text).unwrap();
        path
    }

    #[test]
    fn one_pass_reads_the_chart_channels_and_the_speed_and_pitch() {
        let dir = tempfile::tempdir().unwrap();
        let (c, sp) = read_csv(&timeseries(dir.path(), true)).unwrap();
        let sp = sp.expect("a speed column gives the speed and pitch histories");
        assert_eq!(c.t_s.len(), 20);
        assert_eq!(sp.t_s, c.t_s);
        assert_eq!(c.driver_acc_m_s2[19], 76.0);
        assert_eq!(c.driver_disp_m[3], 6.0);
        assert_eq!(sp.speed_m_s[19], 0.5);
        assert_eq!(sp.pitch_rad[7], -7.0);

        let (c, sp) = read_csv(&timeseries(dir.path(), false)).unwrap();
        assert!(sp.is_none(), "no speed column, no speed chart");
        assert_eq!(c.bounce_m[5], 5.0);
    }

    #[test]
    fn a_bad_speed_cell_names_the_file_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let path = timeseries(dir.path(), true);
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::write(&path, text.replacen(",9.5\n", ",fast\n", 1)).unwrap();
        let e = read_csv(&path).err().unwrap().to_string();
        assert!(e.contains("varies.csv:4: column `speed`: `fast`"), "{e}");
    }
}
