//! The standard charts of a run: the time histories, the bounce and driver
//! acceleration PSDs, and the paper's Fig. 7-8 chart (driver spectrum over the ISO 2631 FDP
//! curves), each as PNG and SVG.

use anyhow::{Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_plot::{FdpSpectrum, Series};

/// The channels the charts need, sampled at the output rate (the paper figures' traces).
pub use trackride_study::paper::Traces as ChartChannels;

/// Read the chart channels from a `timeseries.csv` written by `trackride simulate`.
pub fn read_csv(path: &Path) -> Result<ChartChannels> {
    let f = trackride_study::input_file::open(path, trackride_study::input_file::MAX_CSV_BYTES)
        .map_err(|e| anyhow!("cannot read {}: {e}", path.display()))?;
    let mut r = csv::Reader::from_reader(f);
    let header = r
        .headers()
        .map_err(|e| anyhow!("{}: {e}", path.display()))?
        .clone();
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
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
    let mut c = ChartChannels::default();
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| anyhow!("{}: {e}", path.display()))?;
        if i == 0 && rec.get(idx[0]).map(str::trim) == Some("s") {
            continue; // the units row of `simulate --units-row`
        }
        let mut v = [0.0; 5];
        for (j, &k) in idx.iter().enumerate() {
            let cell = rec.get(k).unwrap_or("");
            v[j] = cell.trim().parse().map_err(|_| {
                anyhow!(
                    "{}:{}: column `{}`: `{cell}` is not a number",
                    path.display(),
                    i + 2,
                    &header[k]
                )
            })?;
        }
        c.t_s.push(v[0]);
        c.bounce_m.push(v[1]);
        c.driver_disp_m.push(v[2]);
        c.bounce_acc_m_s2.push(v[3]);
        c.driver_acc_m_s2.push(v[4]);
    }
    if c.t_s.len() < 16 {
        return Err(anyhow!("{}: only {} rows", path.display(), c.t_s.len()));
    }
    Ok(c)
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

/// Read the speed and pitch histories from a `timeseries.csv` that has a `speed` column (a
/// run whose speed varies); None without one.
pub fn read_speed_pitch(path: &Path) -> Result<Option<SpeedPitch>> {
    let f = trackride_study::input_file::open(path, trackride_study::input_file::MAX_CSV_BYTES)
        .map_err(|e| anyhow!("cannot read {}: {e}", path.display()))?;
    let mut r = csv::Reader::from_reader(f);
    let header = r
        .headers()
        .map_err(|e| anyhow!("{}: {e}", path.display()))?
        .clone();
    let col = |name: &str| header.iter().position(|h| h == name);
    let (Some(t), Some(v), Some(p)) = (col("t"), col("speed"), col("pitch")) else {
        return Ok(None);
    };
    let mut c = SpeedPitch::default();
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| anyhow!("{}: {e}", path.display()))?;
        if i == 0 && rec.get(t).map(str::trim) == Some("s") {
            continue; // the units row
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
        c.t_s.push(num(t)?);
        c.speed_m_s.push(num(v)?);
        c.pitch_rad.push(num(p)?);
    }
    Ok(Some(c))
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
