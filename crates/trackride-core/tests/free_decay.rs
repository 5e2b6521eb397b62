//! Free decay from a release in the bounce mode: at small amplitude the non-linear model must
//! ring at the frequency, and with the shape, of the bounce mode of its own linearisation. The
//! mode comes from the eigenvalues of the finite-difference Jacobian of the right-hand side.

mod common;
use common::*;
use nalgebra::{Complex, DMatrix};
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Excitation, IntegratorChoice, Observer, Sample, StationRecords};

/// The paper tank: 14 stations, 17 degrees of freedom, 34 states.
const STATIONS: usize = 14;
const DOF: usize = 17;
const STATE: usize = 34;

fn rhs(p: &trackride_core::Prepared, y: &[f64; STATE]) -> [f64; STATE] {
    let mut qdd = [0.0; DOF];
    let mut out = StationRecords::new(STATIONS);
    p.model
        .accelerations(y, &Excitation::road(&[0.0; STATIONS]), &mut qdd, &mut out)
        .unwrap();
    let mut dy = [0.0; STATE];
    dy[..DOF].copy_from_slice(&y[DOF..]);
    dy[DOF..].copy_from_slice(&qdd);
    dy
}

fn jacobian(p: &trackride_core::Prepared, h: f64) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(STATE, STATE);
    for c in 0..STATE {
        let (mut yp, mut ym) = ([0.0; STATE], [0.0; STATE]);
        yp[c] = h;
        ym[c] = -h;
        let (fp, fm) = (rhs(p, &yp), rhs(p, &ym));
        for r in 0..STATE {
            j[(r, c)] = (fp[r] - fm[r]) / (2.0 * h);
        }
    }
    j
}

/// Records bounce displacement from a custom initial state.
struct Bounce(Vec<(f64, f64)>);
impl Observer for Bounce {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.push((s.t_s, s.state[0]));
    }
}

#[test]
fn bounce_release_rings_at_the_linearised_bounce_mode() {
    let p = prepared(VehicleSpec::default());
    let j = jacobian(&p, 1e-7);
    let j2 = jacobian(&p, 1e-6);
    assert!(
        (&j - &j2).amax() < 1e-4 * j.amax(),
        "finite-difference Jacobian not converged"
    );
    let eig = j.clone().complex_eigenvalues();
    // the bounce mode: the oscillatory eigenvalue below 3 Hz whose eigenvector is most bounce
    let mut best: Option<(Complex<f64>, DMatrix<Complex<f64>>, f64)> = None;
    for lam in eig
        .iter()
        .filter(|l| l.im > 0.0 && l.im / (2.0 * std::f64::consts::PI) < 3.0)
    {
        // eigenvector: the null space of (J - λI), from its smallest singular value
        let a = j.map(|x| Complex::new(x, 0.0)) - DMatrix::identity(STATE, STATE) * *lam;
        let svd = a.svd(false, true);
        let v_t = svd.v_t.unwrap();
        let v = v_t.rows(STATE - 1, 1).map(|z| z.conj()).transpose();
        // bounce share of the hull's displacement at its ends (pitch × 3 m, roll × 1.1 m)
        let (b, th, ph) = (v[0].norm(), 3.0 * v[1].norm(), 1.1 * v[2].norm());
        let share = b / (b + th + ph);
        if best.as_ref().is_none_or(|(_, _, s)| share > *s) {
            best = Some((*lam, v, share));
        }
    }
    let (lam, v, share) = best.expect("an oscillatory bounce mode");
    let f_lin = lam.im / (2.0 * std::f64::consts::PI);
    let zeta = -lam.re / lam.norm();
    assert!(share > 0.5, "no bounce-dominated mode (best share {share})");
    assert!(
        (0.7..1.4).contains(&f_lin),
        "linearised bounce mode at {f_lin} Hz"
    );

    // release in the mode's shape: y0 = Re(v / v_X) · 2 mm, so the linear response is
    // X(t) = 2 mm · e^{σt} cos(ωt) and successive zero crossings are π/ω apart
    let scale = Complex::new(0.002, 0.0) / v[0];
    let y0: [f64; STATE] = std::array::from_fn(|i| (v[i] * scale).re);
    let road = terrain("kind = \"flat\"\n", 200.0);
    let mut rec = Bounce(Vec::new());
    run_from(&p, &road, y0, 3.0, &mut rec);
    let xs: Vec<f64> = rec
        .0
        .windows(2)
        .filter(|w| w[0].1.signum() != w[1].1.signum())
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    assert!(xs.len() >= 2, "bounce must ring: crossings at {xs:?}");
    let f_sim = 1.0 / (2.0 * (xs[1] - xs[0]));
    eprintln!("bounce mode: linearised {f_lin:.4} Hz (ζ = {zeta:.3}), free decay {f_sim:.4} Hz");
    assert!(
        (f_sim / f_lin - 1.0).abs() < 0.02,
        "free decay rings at {f_sim:.4} Hz, linearised bounce mode {f_lin:.4} Hz (ζ = {zeta:.3})"
    );
    // the first crossing of the linear response is at ωt = π/2
    let t_first = std::f64::consts::FRAC_PI_2 / lam.im;
    assert!(
        (xs[0] - t_first).abs() < 0.02 / f_lin,
        "first crossing {:.4} s, linear {t_first:.4} s",
        xs[0]
    );
}

/// Free motion from a given state on flat ground, RK4 at 1 ms, sampled at 500 Hz.
fn run_from(
    p: &trackride_core::Prepared,
    _road: &trackride_terrain::Profile,
    y0: [f64; STATE],
    t_end: f64,
    obs: &mut Bounce,
) {
    let rk4 = IntegratorChoice::Rk4 { step_s: 0.001 };
    trackride_core::simulate::free_motion(&p.model, &y0, t_end, 500.0, rk4, obs).unwrap();
    obs.0.remove(0); // the sample at t = 0
}
