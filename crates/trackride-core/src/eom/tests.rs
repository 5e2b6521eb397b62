//! The fast evaluation against the generic one, the full equations, every build and the
//! exact fallbacks, for every kind of vehicle.

use super::*;
use crate::eom::sizes::for_station_count;
use crate::statics;
use crate::suspension::{DamperLaw, RideLaw};
use crate::vehicle::VehicleSpec;

/// The paper tank; the M113-class carrier (torsion bars, rotary dampers, staggered
/// sides); the hypothetical 6-station vehicle (torsion bars, asymmetric piston dampers at
/// some stations only); and a mixed vehicle (hydro-gas units at the end stations,
/// torsion bars between, asymmetric dampers).
pub(crate) fn vehicles() -> Vec<(&'static str, Vehicle)> {
    let file = |text: &str| -> Vehicle {
        toml::from_str::<VehicleSpec>(text)
            .unwrap()
            .validate()
            .unwrap()
    };
    let mut mixed = VehicleSpec::default();
    use crate::vehicle::{DamperKind, PerStation, SpringKind};
    let g = SpringKind::HydroGas;
    let t = SpringKind::TorsionBar;
    mixed.suspension.kind = PerStation::both_sides([g, t, t, t, t, t, g]);
    mixed.suspension.bar_rate_n_m_per_rad = Some(PerStation::uniform(3.0e5));
    mixed.suspension.bar_free_angle_deg = Some(PerStation::uniform(20.0));
    mixed.damper.kind = PerStation::Sides {
        left: vec![DamperKind::Piston; 7],
        right: vec![DamperKind::Rotary; 7],
    };
    mixed.damper.coefficient_n_s_per_m = None;
    mixed.damper.bump_coefficient_n_s_per_m = Some(PerStation::uniform(2.0e5));
    mixed.damper.rebound_coefficient_n_s_per_m = Some(PerStation::uniform(5.0e5));
    mixed.damper.coefficient_n_m_s_per_rad = Some(PerStation::uniform(2.5e4));
    vec![
        ("paper", VehicleSpec::default().validate().unwrap()),
        (
            "m113",
            file(include_str!("../../../../examples/m113-vehicle.toml")),
        ),
        (
            "ifv",
            file(include_str!(
                "../../../../examples/hypothetical-ifv-vehicle.toml"
            )),
        ),
        ("mixed", mixed.validate().unwrap()),
    ]
}

fn model_of(v: &Vehicle) -> Model {
    let st = statics::solve(v).unwrap();
    Model::new(v, &st)
}

fn model() -> Model {
    model_of(&VehicleSpec::default().validate().unwrap())
}

/// An evaluation into fresh buffers.
fn eval(m: &Model, y: &[f64], road: &[f64]) -> (Vec<f64>, StationRecords) {
    let n = m.layout().count();
    let mut qdd = vec![0.0; 3 + n];
    let mut out = StationRecords::new(n);
    m.accelerations(y, &Excitation::road(road), &mut qdd, &mut out)
        .unwrap();
    (qdd, out)
}

fn state(m: &Model, f: impl Fn(usize) -> f64) -> Vec<f64> {
    (0..2 * m.layout().dof()).map(f).collect()
}

/// The paper's equations, term by term, for given accelerations (MODEL.md §4), with the
/// forces from the law objects: the residuals are zero at the accelerations the arrow solve
/// returns, for every vehicle and unit kind.
#[test]
fn arrow_solve_satisfies_the_full_equations() {
    for (name, v) in vehicles() {
        let m = model_of(&v);
        let y = state(&m, |i| 0.01 * ((i as f64) * 1.7).sin());
        let n = m.layout().count();
        let road: Vec<f64> = (0..n).map(|k| 0.02 * (k as f64).cos()).collect();
        let (qdd, _) = eval(&m, &y, &road);
        let res = residuals(&m, &y, &road, &qdd);
        for (i, r) in res.iter().enumerate() {
            assert!(r.abs() < 1e-6, "{name}: equation {i}: residual {r}");
        }
    }
}

fn residuals(m: &Model, y: &[f64], road: &[f64], qdd: &[f64]) -> Vec<f64> {
    let dof = m.layout().dof();
    let (x, th, ph) = (y[0], y[1], y[2]);
    let thd = y[dof + 1];
    let mut res = vec![0.0; dof];
    res[0] = m.hull_mass_kg * qdd[0];
    res[1] = m.pitch_inertia * qdd[1];
    res[2] = m.roll_inertia * qdd[2];
    for (k, (c, law)) in m.stations.iter().zip(&m.laws).enumerate() {
        let (psi, psid, psidd) = (y[3 + k], y[dof + 3 + k], qdd[3 + k]);
        let gamma = c.rho + psi;
        let (s, cc) = (c.arm_m * gamma.sin(), c.arm_m * gamma.cos());
        let d = c.ahead_m - s;
        let b = c.lateral_m;
        let xw_dd = qdd[0] - d * qdd[1] + b * qdd[2] + cc * th * psidd + 2.0 * cc * psid * thd
            - s * psid * psid * th;
        let xpsi_dd = s * psidd + cc * psid * psid;
        let ypsi_dd = cc * psidd - s * psid * psid;
        let a_k = xw_dd + xpsi_dd;
        let f = c.pad_n_per_m * (x - d * th + b * ph + c.arm_cos_rho_m - cc - road[k]);
        let f = if m.lift_off {
            f.min(c.static_load_n)
        } else {
            f
        };
        let t = law.spring.torque_n_m(gamma).unwrap();
        let t_st = c.static_net_load_n * s;
        res[0] += c.mass_kg * a_k + f;
        res[1] += -c.mass_kg * a_k * d + c.mass_kg * ypsi_dd * (cc + c.below_m) - f * d;
        res[2] += c.mass_kg * a_k * b + f * b;
        res[3 + k] = c.mass_kg * c.arm_m * c.arm_m * psidd
            + c.mass_kg * xw_dd * s
            + (t - t_st)
            + law.damper.torque_n_m(gamma, psid)
            + f * s
            - law.stops.torque_n_m(gamma);
    }
    res
}

/// The fast evaluation and the generic one (`naive`: the law objects, a dense LU and the
/// standard library's functions) agree to 1e-12 of the largest acceleration, station
/// records included, for every vehicle and unit kind.
#[test]
fn fast_and_generic_evaluations_agree() {
    for (name, v) in vehicles() {
        let m = model_of(&v);
        let n = m.layout().count();
        for case in 0..40 {
            let scale = [0.005, 0.02, 0.06, 0.15][case % 4];
            let y = state(&m, |i| {
                let rate = if i >= m.layout().dof() { 10.0 } else { 1.0 };
                rate * scale * ((i * 7 + case * 13) as f64 * 0.37).sin()
            });
            let road: Vec<f64> = (0..n)
                .map(|k| 0.3 * scale * ((k + case) as f64 * 1.3).cos())
                .collect();
            let (q1, o1) = eval(&m, &y, &road);
            let mut q2 = vec![0.0; 3 + n];
            let mut o2 = StationRecords::new(n);
            naive::accelerations(&m, &y, &Excitation::road(&road), &mut q2, &mut o2).unwrap();
            let big = q2.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for i in 0..q1.len() {
                assert!(
                    (q1[i] - q2[i]).abs() <= 1e-12 * big,
                    "{name} case {case} q̈[{i}]: {} vs {}",
                    q1[i],
                    q2[i]
                );
            }
            for (a, b) in o1.iter().zip(o2.iter()) {
                let close = |x: f64, y: f64, s: f64| (x - y).abs() <= 1e-12 * (s + y.abs());
                assert_eq!(a.arm_angle_rad, b.arm_angle_rad);
                // (the contact force is the small difference of the static load and the
                // pad force: 1e-12 of the static load)
                let load = 1e5;
                assert!(
                    close(a.contact_force_n, b.contact_force_n, load),
                    "{a:?} {b:?}"
                );
                assert!(close(a.gas_gauge_pressure_pa, b.gas_gauge_pressure_pa, 1.0));
                assert!(
                    close(a.spring_torque_n_m, b.spring_torque_n_m, 1.0),
                    "{a:?} {b:?}"
                );
                assert!(
                    close(a.damper_power_w, b.damper_power_w, 1e-9),
                    "{a:?} {b:?}"
                );
                assert_eq!(
                    (a.on_rebound_stop, a.on_bump_stop, a.lifted_off),
                    (b.on_rebound_stop, b.on_bump_stop, b.lifted_off)
                );
            }
        }
    }
}

/// Everything an evaluation produces, as bits (NaN payloads included), with sentinel
/// outputs so that "left untouched" is visible too.
type Outcome = (
    Result<(), GasExhausted>,
    Vec<u64>,
    Vec<([u64; 5], bool, bool, bool)>,
);

const SENTINEL: StationState = StationState {
    arm_angle_rad: 7.0,
    contact_force_n: -3.0,
    gas_gauge_pressure_pa: 11.0,
    spring_torque_n_m: 13.0,
    damper_power_w: -17.0,
    applied_damping_n_s_per_m: 19.0,
    actuator_force_n: 23.0,
    actuator_power_w: 29.0,
    on_rebound_stop: true,
    on_bump_stop: false,
    lifted_off: true,
};

fn evaluation(
    m: &Model,
    f: impl FnOnce(&mut [f64], &mut StationRecords) -> Result<(), GasExhausted>,
) -> Outcome {
    let n = m.layout().count();
    let mut out = StationRecords::new(n);
    for k in 0..n {
        out.set(k, SENTINEL);
    }
    let mut qdd = vec![-5.0; 3 + n];
    let r = f(&mut qdd, &mut out);
    let station = |s: StationState| {
        let v = [
            s.arm_angle_rad,
            s.contact_force_n,
            s.gas_gauge_pressure_pa,
            s.spring_torque_n_m,
            s.damper_power_w,
        ];
        (
            v.map(f64::to_bits),
            s.on_rebound_stop,
            s.on_bump_stop,
            s.lifted_off,
        )
    };
    (
        r,
        qdd.iter().map(|v| v.to_bits()).collect(),
        out.iter().map(station).collect(),
    )
}

/// States from small motions to absurd ones: suspension travel, lift-off, both stops,
/// exhausted gas, angles beyond the sine kernel's range and non-finite values.
fn varied_states(m: &Model) -> Vec<(Vec<f64>, Vec<f64>)> {
    let dof = m.layout().dof();
    let n = m.layout().count();
    let mut v = Vec::new();
    for case in 0..400 {
        let scale = [0.01, 0.08, 0.4, 1.2][case % 4];
        let mut y = state(m, |i| {
            let rate = if i >= dof { 10.0 } else { 1.0 };
            rate * scale * ((i * 7 + case * 13) as f64 * 0.37).sin()
        });
        let road: Vec<f64> = (0..n)
            .map(|k| 0.3 * scale * ((k + case) as f64 * 1.3).cos())
            .collect();
        if case % 40 == 39 {
            y[3 + case % n] = [2.0e5, -3.0e7, f64::NAN, f64::INFINITY, 1e300][case / 40 % 5];
        }
        v.push((y, road));
    }
    v
}

/// The builds this CPU can run.
fn builds() -> Vec<Simd> {
    let all = [
        Simd::Portable,
        #[cfg(target_arch = "x86_64")]
        Simd::Avx2,
        #[cfg(target_arch = "x86_64")]
        Simd::Avx512,
    ];
    // detect() names the fastest build; the ones before it in `all` run too
    let best = all.iter().position(|&s| s == Simd::detect()).unwrap();
    all[..=best].to_vec()
}

fn with_build(m: &Model, simd: Simd) -> Model {
    m.with_build(simd)
}

/// Every vector build the CPU has gives the portable build's bits (the same operations,
/// fused multiply-adds included, in the same order; the portable build runs the stations
/// only, the vector builds whole vectors of lanes), including through lift-off, the
/// stops, exhausted gas and the standard-library fallbacks, for every vehicle.
#[test]
fn vector_and_portable_builds_agree_bit_for_bit() {
    for (name, v) in vehicles() {
        let m = model_of(&v);
        let (mut lifted, mut stops, mut errors, mut fallbacks) = (0, 0, 0, 0);
        let portable_model = with_build(&m, Simd::Portable);
        for (case, (y, road)) in varied_states(&m).iter().enumerate() {
            let excitation = Excitation::road(road);
            let portable = evaluation(&m, |q, o| {
                portable_model.accelerations(y, &excitation, q, o)
            });
            match &portable {
                (Err(_), ..) => errors += 1,
                (Ok(()), _, out) => {
                    lifted += out.iter().filter(|s| s.3).count();
                    stops += out.iter().filter(|s| s.1 || s.2).count();
                }
            }
            let n = m.layout().count();
            let in_range = (0..n).all(|k| (m.table.rho[k] + y[3 + k]).abs() <= 1e5);
            fallbacks += usize::from(!in_range);
            for simd in builds() {
                let built = with_build(&m, simd);
                let vector = evaluation(&m, |q, o| built.accelerations(y, &excitation, q, o));
                assert_eq!(portable, vector, "{name} case {case}, {simd:?}");
            }
        }
        let gas = m.kinds.gas;
        assert!(
            lifted > 100 && stops > 100 && (errors > 10 || !gas) && fallbacks > 5,
            "{name}: {lifted} {stops} {errors} {fallbacks}"
        );
    }
}

/// The fast path (kernels, one range test) and the exact-fallback path agree bit for bit
/// wherever the kernels are in range, errors included: the fallback path is the
/// definition the fast path shortcuts.
#[test]
fn fast_path_matches_the_fallback_path() {
    for (name, v) in vehicles() {
        let m = model_of(&v);
        for (case, (y, road)) in varied_states(&m).iter().enumerate() {
            let excitation = Excitation::road(road);
            let fast = evaluation(&m, |q, o| m.accelerations(y, &excitation, q, o));
            let exact = evaluation(&m, |q, o| {
                for_station_count!(m.layout().count(), |N, L, D, S, C| {
                    m.evaluate_exact_fallbacks::<N, D, S>(
                        y.as_slice().try_into().unwrap(),
                        road.as_slice().try_into().unwrap(),
                        &excitation,
                        q.try_into().unwrap(),
                        o,
                    )
                })
            });
            assert_eq!(fast, exact, "{name} case {case}");
        }
    }
}

/// An exhausted gas volume names the first such station and leaves q̈ and the station
/// outputs as they were.
#[test]
fn exhausted_gas_names_the_first_station_and_touches_nothing() {
    let m = model();
    let mut y = vec![0.0; 34];
    // far beyond the bump stop at stations 4 and 9: the piston sweeps the whole volume
    for k in [9, 4] {
        y[3 + k] = 1.5;
    }
    let road = [0.0; 14];
    let (r, qdd, out) = evaluation(&m, |q, o| {
        m.accelerations(&y, &Excitation::road(&road), q, o)
    });
    let gamma = m.table.rho[4] + 1.5;
    assert_eq!(
        r,
        Err(GasExhausted {
            station: 4,
            arm_angle_rad: gamma
        })
    );
    assert_eq!(qdd, vec![(-5.0f64).to_bits(); 17]);
    let sentinel = evaluation(&m, |_, _| Ok(())).2;
    assert_eq!(out, sentinel);
}

/// An arm angle beyond the sine kernel's range takes the standard library for every
/// station, as the generic evaluation (which uses it throughout) does.
#[test]
fn angles_out_of_kernel_range_fall_back_to_the_standard_library() {
    let m = model();
    let mut y: Vec<f64> = (0..34).map(|i| 0.01 * (i as f64 * 0.9).sin()).collect();
    y[3 + 6] = 2.0 * std::f64::consts::PI * 40_000.0;
    let road = [0.0; 14];
    let (q1, o1) = eval(&m, &y, &road);
    let mut q2 = vec![0.0; 17];
    let mut o2 = StationRecords::new(14);
    naive::accelerations(&m, &y, &Excitation::road(&road), &mut q2, &mut o2).unwrap();
    let scale = q2.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for i in 0..17 {
        assert!(
            (q1[i] - q2[i]).abs() <= 1e-9 * scale,
            "q̈[{i}]: {} vs {}",
            q1[i],
            q2[i]
        );
    }
    assert!(o1.get(6).on_bump_stop && o1.get(6).arm_angle_rad == o2.get(6).arm_angle_rad);
}

#[test]
fn rests_exactly_at_static_equilibrium() {
    for (name, v) in vehicles() {
        let m = model_of(&v);
        let y = vec![0.0; 2 * m.layout().dof()];
        let (qdd, out) = eval(&m, &y, &vec![0.0; m.layout().count()]);
        assert!(qdd.iter().all(|a| a.abs() < 1e-9), "{name}: {qdd:?}");
        assert!(out.damper_power_w().iter().all(|p| *p == 0.0));
    }
}

/// A forward acceleration loads the pitch balance by M_tot h_cg a_x (MODEL.md §11): at
/// rest, braking pitches the nose down (θ̈ > 0) and the two evaluations agree.
#[test]
fn braking_pitches_the_nose_down() {
    let m = model();
    let y = vec![0.0; 34];
    let road = [0.0; 14];
    let braking = Excitation {
        road_m: &road,
        longitudinal_acc_m_s2: -3.0,
        actuation: None,
    };
    let mut q1 = vec![0.0; 17];
    let mut o = StationRecords::new(14);
    m.accelerations(&y, &braking, &mut q1, &mut o).unwrap();
    let mut q2 = vec![0.0; 17];
    naive::accelerations(&m, &y, &braking, &mut q2, &mut o).unwrap();
    assert!(q1[1] > 0.0, "{q1:?}");
    assert!((q1[1] - q2[1]).abs() < 1e-12 * q1[1].abs());
}
