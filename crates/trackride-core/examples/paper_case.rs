//! The paper's tank (case A charging pressures) over a drivable random road, from the library
//! alone: validate the vehicle, solve statics, build the road, run, summarise.
//!
//! `cargo run --release -p trackride-core --example paper_case`

use trackride_core::IntegratorChoice;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Prepared, RunParameters};
use trackride_terrain::TerrainSpec;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let tank = Prepared::new(VehicleSpec::default().validate()?)?;
    println!(
        "static pitch {:+.3}°, roll {:+.3}°",
        tank.statics.pitch_rad.to_degrees(),
        tank.statics.roll_rad.to_degrees()
    );

    // ISO 8608 class-E level, cut-on 0.01 cycles/m, independent tracks, disc enveloping
    let terrain: TerrainSpec = toml::from_str("gd_n0_m3 = 4096e-6\nn00_cycles_per_m = 0.01\n")?;
    let terrain = terrain.validate()?;
    let speed_m_s = 35.0 / 3.6;
    let road = terrain
        .build(tank.terrain_length_m(speed_m_s, 40.0), None)?
        .enveloped;

    let params = RunParameters {
        speed_m_s,
        duration_s: 40.0,
        output_rate_hz: 500.0,
        integrator: IntegratorChoice::Rk4 { step_s: 0.002 },
    };
    let from = tank.statistics_start_s(terrain.ramp_m, speed_m_s);
    struct Nothing;
    impl trackride_core::Observer for Nothing {
        fn observe(&mut self, _: &trackride_core::Sample<'_>) {}
    }
    let (s, driver_acc, stats) = tank.run_summary(&road, &params, from, &mut Nothing)?;
    println!(
        "driver {:.3} g peak, {:.3} g RMS; pitch {:.3} / {:.3} rad/s²; roll {:.3} / {:.3} rad/s²",
        s.driver_acc_peak_g,
        s.driver_acc_rms_g,
        s.pitch_acc_peak,
        s.pitch_acc_rms,
        s.roll_acc_peak,
        s.roll_acc_rms
    );
    let comfort = trackride_comfort::report::vertical_comfort(&driver_acc, params.output_rate_hz)?;
    println!("{}", comfort.to_text());
    println!(
        "{} steps, {} evaluations",
        stats.integrator.steps, stats.integrator.rhs_evaluations
    );
    Ok(())
}
