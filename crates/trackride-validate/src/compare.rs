//! The comparison behind `trackride validate`: both formulations over the same terrain with
//! the same integrator and sampling, the CG bounce-acceleration PSDs (the paper's Fig. 2
//! analogue), the Table-2 metrics side by side, the linear modes side by side (paired by
//! shape), and the known sources of their differences evaluated for this vehicle.

use crate::error::ValidateError;
use serde::Serialize;
use std::f64::consts::PI;
use trackride_comfort::spectrum::{Psd, welch};
use trackride_core::vehicle::Vehicle;
use trackride_core::{
    Formulation, Observer, Prepared, RunParameters, Sample, Summary, SummaryBuilder,
};
use trackride_linear::modes::pair_modes;
use trackride_linear::{
    LinearisationParameters, ModalAnalysis, ModalInertia, Mode, linearise, modal_analysis,
};
use trackride_multibody::{MultibodyModel, MultibodyOptions};
use trackride_terrain::Profile;

/// Numerical settings of the comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComparisonParameters {
    /// Welch segment length of the bounce-acceleration PSDs, s (rounded to samples). 8 s gives
    /// 0.125 Hz resolution, enough to resolve the 1 Hz bounce peak, and ~7 segments in 30 s.
    pub psd_segment_s: f64,
}

impl Default for ComparisonParameters {
    fn default() -> Self {
        ComparisonParameters { psd_segment_s: 8.0 }
    }
}

/// One metric of both formulations.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MetricRow {
    pub name: &'static str,
    pub paper: f64,
    pub multibody: f64,
    /// 100 (multibody - paper) / paper.
    pub difference_percent: f64,
}

/// One mode of the paper formulation and its counterpart in the multibody one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModePair {
    pub paper_label: String,
    pub paper_hz: f64,
    pub paper_damping_ratio: f64,
    pub multibody_label: String,
    pub multibody_hz: f64,
    pub multibody_damping_ratio: f64,
    pub difference_percent: f64,
    /// Modal assurance criterion of the two shapes (1: the same shape).
    pub mac: f64,
}

/// A physical source of difference, evaluated for this vehicle.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Explanation {
    pub topic: &'static str,
    pub text: String,
    /// The multibody mode frequency this source of difference predicts, Hz (where it
    /// predicts one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub predicted_multibody_hz: Option<f64>,
}

/// What one formulation did on the road.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FormulationRun {
    pub summary: Summary,
    /// Welch PSD of the CG bounce acceleration Ẍ over the statistics window, (m/s²)²/Hz.
    pub bounce_acc_psd: Psd,
    /// Largest |pitch| and |roll| deviation from static over the statistics window, rad: above
    /// π/2 the hull has turned over (possible only with exact rotation).
    pub max_abs_pitch_rad: f64,
    pub max_abs_roll_rad: f64,
    pub rhs_evaluations: u64,
}

/// The linear part of the comparison (no run needed).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LinearComparison {
    pub paper: ModalAnalysis,
    pub multibody: ModalAnalysis,
    pub undamped: Vec<ModePair>,
    pub damped: Vec<ModePair>,
    /// Static attitude [heave m, pitch rad, roll rad] of each formulation.
    pub paper_static_pose: [f64; 3],
    pub multibody_static_pose: [f64; 3],
    pub explanations: Vec<Explanation>,
}

/// Everything `trackride validate` reports.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ValidationReport {
    pub linear: LinearComparison,
    pub paper: FormulationRun,
    pub multibody: FormulationRun,
    pub metrics: Vec<MetricRow>,
}

fn percent(paper: f64, multibody: f64) -> f64 {
    100.0 * (multibody - paper) / paper
}

fn pairs(a: &[Mode], b: &[Mode]) -> Vec<ModePair> {
    pair_modes(a, b)
        .into_iter()
        .map(|(i, j, mac)| ModePair {
            paper_label: a[i].label.clone(),
            paper_hz: a[i].frequency_hz,
            paper_damping_ratio: a[i].damping_ratio,
            multibody_label: b[j].label.clone(),
            multibody_hz: b[j].frequency_hz,
            multibody_damping_ratio: b[j].damping_ratio,
            difference_percent: percent(a[i].frequency_hz, b[j].frequency_hz),
            mac,
        })
        .collect()
}

/// The first undamped mode whose label starts with `prefix`.
fn find<'a>(modes: &'a [Mode], prefix: &str) -> Option<&'a Mode> {
    modes.iter().find(|m| m.label.starts_with(prefix))
}

/// The rotational preload stiffness the paper omits: with exact rotation the wheel centres,
/// a depth h_k = d_k + L cos γ_k below the CG, move sideways as the hull rolls (or fore-aft as
/// it pitches) while their net loads (N_k - m g) stay vertical, which softens roll and pitch
/// by Σ (N_k - m g) h_k (docs/MULTIBODY.md §7).
pub fn preload_softening_n_m_per_rad(v: &Vehicle, mb: &MultibodyModel) -> f64 {
    let st = mb.statics();
    (0..v.stations.len())
        .map(|k| {
            let s = &v.stations[k];
            let h = s.pivot_below_cg_m + s.arm_length_m * st.arm_angle_rad[k].cos();
            (st.wheel_load_n[k] - s.unsprung_mass_kg * v.gravity_m_s2) * h
        })
        .sum()
}

/// Modes of both formulations side by side, and the evaluated sources of difference.
pub fn linear_comparison(v: &Vehicle) -> Result<LinearComparison, ValidateError> {
    let paper = Prepared::new(v.clone())?;
    let mb = MultibodyModel::new(v, MultibodyOptions::for_vehicle(v))?;
    let lp = LinearisationParameters::default();
    let w = ModalInertia::of_vehicle(v, &paper.model.static_arm_angles());
    let pm = modal_analysis(&linearise(&paper.model, &lp)?, &w)?;
    let mm = modal_analysis(&linearise(&mb, &lp)?, &w)?;
    let undamped = pairs(&pm.undamped, &mm.undamped);
    let damped = pairs(&pm.damped, &mm.damped);
    let mut explanations = Vec::new();
    let soft = preload_softening_n_m_per_rad(v, &mb);
    let unsprung = v.stations.iter().map(|s| s.unsprung_mass_kg).sum::<f64>();
    let depth = soft / (v.weight_n() - unsprung * v.gravity_m_s2);
    // each rotation's inertia with the wheels moving with the hull (the modal weights)
    let inertia = ModalInertia::of_vehicle(v, &paper.model.static_arm_angles());
    for (topic, label, inertia) in [
        ("roll", "hull roll", inertia.weights[2]),
        ("pitch", "hull pitch", inertia.weights[1]),
    ] {
        if let (Some(p), Some(m)) = (find(&pm.undamped, label), find(&mm.undamped, label)) {
            let k = (2.0 * PI * p.frequency_hz).powi(2) * inertia;
            let predicted = p.frequency_hz * (1.0 - soft / k).max(0.0).sqrt();
            explanations.push(Explanation {
                topic,
                text: format!(
                    "exact rotation adds the preload term -Σ(N_k - m g) h_k = -{soft:.3e} N m/rad to the {topic} stiffness \
                     (wheel centres {depth:.2} m below the CG on average); against the paper's {topic} stiffness {k:.3e} N m/rad \
                     it predicts {predicted:.3} Hz for the multibody {topic} mode, which has {:.3} Hz (paper {:.3} Hz)",
                    m.frequency_hz,
                    p.frequency_hz
                ),
                predicted_multibody_hz: Some(predicted),
            });
        }
    }
    let mst = mb.statics();
    let n = v.stations.len();
    let ratio: f64 = (0..n)
        .map(|k| {
            (mst.arm_angle_rad[k] + mst.pitch_rad).sin()
                / paper.statics.stations[k].arm_angle_rad.sin()
        })
        .sum::<f64>()
        / n as f64;
    explanations.push(Explanation {
        topic: "wheel hop",
        text: format!(
            "the pad acts on the wheel through the arm's angle to the world vertical, γ + θ: the multibody \
             formulation includes the static pitch ({:.2}°) that the paper's S_k = L sin γ_k leaves out; the \
             mean ratio sin(γ+θ)_multibody / sin γ_paper = {:.4} predicts wheel-hop frequencies higher by {:.2} %",
            mst.pitch_rad.to_degrees(),
            ratio,
            100.0 * (ratio - 1.0)
        ),
        predicted_multibody_hz: None,
    });
    explanations.push(Explanation {
        topic: "statics",
        text: format!(
            "static pose (heave, pitch, roll): paper ({:.4} m, {:.3}°, {:.3}°), multibody ({:.4} m, {:.3}°, {:.3}°); \
             the multibody arm moments use the world arm angle and exact pad heights",
            paper.statics.heave_m,
            paper.statics.pitch_rad.to_degrees(),
            paper.statics.roll_rad.to_degrees(),
            mst.heave_m,
            mst.pitch_rad.to_degrees(),
            mst.roll_rad.to_degrees()
        ),
        predicted_multibody_hz: None,
    });
    explanations.push(Explanation {
        topic: "arm inertia",
        text: "both formulations carry each wheel as a point mass m at L from its pivot; the multibody mass matrix \
               is the symmetric Lagrangian one (docs/MULTIBODY.md eq. 6), the paper's is not symmetric, but at \
               equilibrium both give the same linear inertia coupling, so inertia is not a source of the linear differences"
            .into(),
        predicted_multibody_hz: None,
    });
    Ok(LinearComparison {
        paper_static_pose: [
            paper.statics.heave_m,
            paper.statics.pitch_rad,
            paper.statics.roll_rad,
        ],
        multibody_static_pose: [mst.heave_m, mst.pitch_rad, mst.roll_rad],
        paper: pm,
        multibody: mm,
        undamped,
        damped,
        explanations,
    })
}

/// Keeps the CG bounce acceleration after the fade-in, and the largest attitude excursions.
struct BounceAcc {
    from_s: f64,
    values: Vec<f64>,
    max_pitch: f64,
    max_roll: f64,
}

impl Observer for BounceAcc {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t_s >= self.from_s - 1e-9 {
            self.values.push(s.accelerations[0]);
            self.max_pitch = self.max_pitch.max(s.state[1].abs());
            self.max_roll = self.max_roll.max(s.state[2].abs());
        }
    }
}

fn drive(
    f: &dyn Formulation,
    prepared: &Prepared,
    profile: &Profile,
    params: &RunParameters,
    stats_from_s: f64,
    segment: usize,
) -> Result<FormulationRun, ValidateError> {
    let mut builder = SummaryBuilder::new(
        stats_from_s,
        prepared.vehicle.gravity_m_s2,
        prepared.vehicle.layout,
    );
    let mut bounce = BounceAcc {
        from_s: stats_from_s,
        values: Vec::new(),
        max_pitch: 0.0,
        max_roll: 0.0,
    };
    let stats = trackride_core::simulate::run_formulation(
        f,
        &prepared.path,
        profile,
        params,
        &mut (&mut builder, &mut bounce),
    )
    .map_err(|source| ValidateError::Simulation {
        formulation: f.name(),
        source,
    })?;
    let psd = welch(
        &bounce.values,
        params.output_rate_hz,
        segment.min(bounce.values.len()),
    )
    .map_err(|e| ValidateError::Spectrum(e.to_string()))?;
    Ok(FormulationRun {
        summary: builder.finish(),
        bounce_acc_psd: psd,
        max_abs_pitch_rad: bounce.max_pitch,
        max_abs_roll_rad: bounce.max_roll,
        rhs_evaluations: stats.integrator.rhs_evaluations,
    })
}

/// Both formulations over the same enveloped `profile` (the paper's wheel path and delays
/// for both), statistics from `stats_from_s`.
pub fn compare(
    v: &Vehicle,
    profile: &Profile,
    params: &RunParameters,
    stats_from_s: f64,
    cp: &ComparisonParameters,
) -> Result<ValidationReport, ValidateError> {
    crate::error::positive("psd_segment_s", cp.psd_segment_s)?;
    if stats_from_s >= params.duration_s {
        return Err(ValidateError::Parameter {
            field: "stats_from_s",
            reason: format!(
                "the statistics window starts at {stats_from_s} s, after the run ends ({} s)",
                params.duration_s
            ),
        });
    }
    let mut linear = linear_comparison(v)?;
    let prepared = Prepared::new(v.clone())?;
    let mb = MultibodyModel::new(v, MultibodyOptions::for_vehicle(v))?;
    let segment = ((cp.psd_segment_s * params.output_rate_hz).round() as usize)
        .max(trackride_comfort::spectrum::MIN_SEGMENT_LEN);
    let paper = drive(
        &prepared.model,
        &prepared,
        profile,
        params,
        stats_from_s,
        segment,
    )?;
    let multibody = drive(&mb, &prepared, profile, params, stats_from_s, segment)?;
    let (a, b) = (&paper.summary, &multibody.summary);
    let lift = |s: &Summary| {
        s.stations.iter().map(|c| c.lift_off_share).sum::<f64>() / s.stations.len() as f64
    };
    let rows: [(&'static str, f64, f64); 10] = [
        ("driver_acc_rms_g", a.driver_acc_rms_g, b.driver_acc_rms_g),
        (
            "driver_acc_peak_g",
            a.driver_acc_peak_g,
            b.driver_acc_peak_g,
        ),
        (
            "bounce_acc_rms_m_s2",
            a.bounce_acc_rms_m_s2,
            b.bounce_acc_rms_m_s2,
        ),
        ("pitch_acc_rms_rad_s2", a.pitch_acc_rms, b.pitch_acc_rms),
        ("pitch_acc_peak_rad_s2", a.pitch_acc_peak, b.pitch_acc_peak),
        ("roll_acc_rms_rad_s2", a.roll_acc_rms, b.roll_acc_rms),
        ("roll_acc_peak_rad_s2", a.roll_acc_peak, b.roll_acc_peak),
        ("bounce_rms_m", a.bounce_rms_m, b.bounce_rms_m),
        ("pitch_rms_rad", a.pitch_rms_rad, b.pitch_rms_rad),
        ("mean_lift_off_share", lift(a), lift(b)),
    ];
    let metrics = rows
        .iter()
        .map(|&(name, p, m)| MetricRow {
            name,
            paper: p,
            multibody: m,
            difference_percent: percent(p, m),
        })
        .collect();
    let turned = multibody.max_abs_pitch_rad.max(multibody.max_abs_roll_rad);
    if turned > PI / 2.0 {
        linear.explanations.push(Explanation {
            topic: "turn-over",
            text: format!(
                "the multibody hull turned over on this road (largest pitch {:.1}°, roll {:.1}° from static; \
                 the paper formulation reached {:.1}° and {:.1}°): with no hull-ground contact in either model \
                 and small-angle rotation in the paper's, the runs are not comparable; use a milder road",
                multibody.max_abs_pitch_rad.to_degrees(),
                multibody.max_abs_roll_rad.to_degrees(),
                paper.max_abs_pitch_rad.to_degrees(),
                paper.max_abs_roll_rad.to_degrees()
            ),
            predicted_multibody_hz: None,
        });
    }
    Ok(ValidationReport {
        linear,
        paper,
        multibody,
        metrics,
    })
}
