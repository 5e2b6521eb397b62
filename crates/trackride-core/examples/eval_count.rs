use trackride_core::eom::{Excitation, StationState};
use trackride_core::vehicle::VehicleSpec;
use trackride_core::Prepared;
fn main() {
    let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
    let mut qdd = [0.0; 17];
    let mut out = [StationState::default(); 14];
    let road: Vec<f64> = (0..14).map(|k| 0.03 * (k as f64).cos()).collect();
    let mut acc = 0.0;
    for i in 0..100_000 {
        let y: Vec<f64> = (0..34).map(|j| 0.02 * ((j as f64) * 1.7 + i as f64 * 1e-3).sin()).collect();
        p.model.accelerations(&y, &Excitation::road(&road), &mut qdd, &mut out).unwrap();
        acc += qdd[0];
    }
    println!("{acc}");
}
