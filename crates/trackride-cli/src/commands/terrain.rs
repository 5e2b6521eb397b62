//! `trackride terrain SCENARIO --out DIR`: the scenario's raw and enveloped profiles, their
//! variance, and the ISO 8608 level and slope fitted to their PSD where the ISO law applies.
//! Everything is computed before `terrain.csv` is written, and the file reaches DIR only with
//! the whole run (`run_dir`): a failure leaves no file behind.

use crate::run_dir::RunDir;
use anyhow::{Result, anyhow};
use std::path::PathBuf;
use trackride_frontend::loading;
use trackride_terrain::iso8608::{self, Iso8608Class};
use trackride_terrain::{Profile, Roughness, Track};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML).
    scenario: PathBuf,
    /// Output directory (writes terrain.csv).
    #[arg(long)]
    out: PathBuf,
    /// Profile length, m [default: what the scenario's run needs].
    #[arg(long)]
    length_m: Option<f64>,
}

/// Band over which the ISO power law is fitted, cycles/m: above the shaping filter's cut-on
/// (where its PSD is within 4 % of the law) and below a fifth of the grid's Nyquist rate.
fn fit_band(roughness: &Roughness, spacing_m: f64) -> (f64, f64) {
    let hi = (0.2 / spacing_m).min(2.83);
    let lo = match roughness {
        Roughness::ShapingFilter { a_per_m, .. } => 5.0 * a_per_m / (2.0 * std::f64::consts::PI),
        Roughness::Harmonic {
            n_min_cycles_per_m, ..
        } => 2.0 * n_min_cycles_per_m,
        _ => 0.011,
    };
    (lo.min(hi / 4.0), hi)
}

struct TrackStats {
    variance_m2: f64,
    fit: Option<iso8608::PsdFit>,
}

fn stats(p: &Profile, t: Track, skip_m: f64, band: (f64, f64)) -> Result<TrackStats> {
    let start = ((skip_m / p.spacing_m()).ceil() as usize).min(p.len());
    let z = &p.track(t)[start..];
    if z.len() < 64 {
        return Err(anyhow!(
            "the profile past the fade-in ramp has only {} samples: make it longer",
            z.len()
        ));
    }
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let variance_m2 = z.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / z.len() as f64;
    let fs = 1.0 / p.spacing_m();
    // segments resolving a quarter of the band's lower edge, at most a quarter of the record
    let want = (4.0 * fs / band.0).ceil() as usize;
    let seg = want.next_power_of_two().min(z.len() / 4).max(16);
    let psd = trackride_comfort::spectrum::welch(z, fs, seg).map_err(|e| anyhow!("PSD: {e}"))?;
    Ok(TrackStats {
        variance_m2,
        fit: iso8608::fit_psd(&psd.freq_hz, &psd.density, band.0, band.1),
    })
}

/// ISO 8608 classes are levels of spectra of slope −2 (waviness 2) at n0 = 0.1 cycles/m; a
/// slope further from −2 than this makes the class a comparison of unlike spectra.
const SLOPE_TOLERANCE: f64 = 0.25;

/// Why a fitted class does not mean what ISO 8608 means by it, if it does not: the level read
/// at n0 lies outside the band the fit covers (an extrapolation), or the slope is not ISO's.
fn class_caveats(band: (f64, f64), slope: f64) -> Vec<String> {
    let n0 = iso8608::N0_CYCLES_PER_M;
    let mut out = Vec::new();
    if n0 < band.0 || n0 > band.1 {
        out.push(format!(
            "the level at n0 = {n0} cycles/m is extrapolated from a fit over {:.3}-{:.3} cycles/m",
            band.0, band.1
        ));
    }
    if (slope + 2.0).abs() > SLOPE_TOLERANCE {
        out.push(format!(
            "the slope {slope:.2} is not ISO 8608's -2 (±{SLOPE_TOLERANCE}): the class compares levels of unlike spectra"
        ));
    }
    out
}

pub fn run(a: Args) -> Result<()> {
    let l = loading::scenario(&a.scenario)?;
    let sc = &l.scenario;
    let prepared = loading::prepare(&l.vehicle_path, l.vehicle.clone())?;
    let length = match a.length_m {
        Some(x) if x.is_finite() && x > 0.0 => x,
        Some(x) => return Err(anyhow!("--length-m: must be a positive number, got {x}")),
        None => prepared.terrain_length_m(sc.speed_m_s, sc.duration_s),
    };
    let t = &sc.terrain;
    let profiles = t
        .build(length, l.measured.as_ref())
        .map_err(|e| anyhow!("{}: terrain: {e}", a.scenario.display()))?;
    let (raw, env) = (&profiles.raw, &profiles.enveloped);
    let spacing_m = raw.spacing_m();
    let band = fit_band(&t.roughness, spacing_m);
    let mut rows = Vec::new();
    for (name, p) in [("raw", raw), ("enveloped", env)] {
        for track in [Track::Left, Track::Right] {
            let s = stats(p, track, t.ramp_m, band)
                .map_err(|e| anyhow!("{}: {e}", a.scenario.display()))?;
            rows.push((name, track, s));
        }
    }

    let out = RunDir::create(&a.out)?;
    crate::run_files::write_terrain_csv(out.create_file("terrain.csv")?, &profiles)?;
    out.commit()?;
    let path = a.out.join("terrain.csv");

    println!(
        "terrain of {}: {}, {:.1} m at {} m spacing, enveloping {}, seed {}",
        a.scenario.display(),
        t.roughness.kind_name(),
        raw.length_m(),
        spacing_m,
        t.envelope.kind_name(),
        t.seed
    );
    if let Some(how) = l.terrain_description(&profiles)["measured"].as_str() {
        println!("  measured profile: {how}");
    }
    if let Some(v) = t.target_variance_m2() {
        println!("  target variance {v:.5} m² (σ = {:.1} mm)", v.sqrt() * 1e3);
    }
    println!(
        "  statistics past the {} m fade-in; PSD fit over {:.3}-{:.3} cycles/m",
        t.ramp_m, band.0, band.1
    );
    println!("  profile          variance (m²)   σ (mm)   G_d(n0) fitted (1e-6 m³)  class   slope");
    let mut caveats: Vec<String> = Vec::new();
    for (name, track, s) in rows {
        let (level, class, slope) = match s.fit {
            Some(fit) => {
                let why = class_caveats(band, fit.slope);
                let class =
                    Iso8608Class::classify(fit.gd_n0_m3).map_or("-".to_string(), |c| c.to_string());
                let class = if why.is_empty() {
                    class
                } else {
                    for w in why {
                        let line = format!("{name} {track}: {w}");
                        if !caveats.contains(&line) {
                            caveats.push(line);
                        }
                    }
                    format!("{class}*")
                };
                (
                    format!("{:.0}", fit.gd_n0_m3 * 1e6),
                    class,
                    format!("{:.3}", fit.slope),
                )
            }
            None => ("-".into(), "-".into(), "-".into()),
        };
        println!(
            "  {:<9} {:<5}  {:>13.5}  {:>7.1}  {:>24}  {:>5}  {:>6}",
            name,
            track.to_string(),
            s.variance_m2,
            s.variance_m2.sqrt() * 1e3,
            level,
            class,
            slope
        );
    }
    if !caveats.is_empty() {
        println!("  * the fitted class is outside what ISO 8608's classes describe:");
        for c in &caveats {
            println!("    {c}");
        }
    }
    println!("  wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_class_is_qualified_outside_the_band_or_slope_where_it_holds() {
        assert!(class_caveats((0.05, 2.0), -2.1).is_empty());
        let below = class_caveats((0.32, 2.83), -2.0);
        assert_eq!(below.len(), 1);
        assert!(below[0].contains("extrapolated") && below[0].contains("0.320-2.830"));
        let steep = class_caveats((0.05, 2.0), -3.1);
        assert_eq!(steep.len(), 1);
        assert!(steep[0].contains("-3.10"));
        assert_eq!(class_caveats((0.5, 2.0), -1.2).len(), 2);
    }
}
