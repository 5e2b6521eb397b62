//! trackride-fmu: the shared library inside trackride's FMI 3.0 co-simulation FMU
//! (`trackride fmu SCENARIO --out FILE.fmu` packs it with the scenario's files). The model
//! reads its scenario from the FMU's resources, builds the step API's `Simulator` and
//! advances it by each communication step with the importer's inputs (MODEL.md §11). Every
//! failure (a missing or broken resource, a NaN input, a step ≤ 0, a failed integration, a
//! panic) is an FMI error status and a message through the log callback, never a crash of
//! the importer. The FMI side is `fmi-export`'s.

use fmi::fmi3::{Fmi3Error, Fmi3Res};
use fmi_export::FmuModel;
use fmi_export::fmi3::{
    CSDoStepResult, Context, DefaultLoggingCategory, ModelLoggingCategory, UserModel,
};
use trackride_core::{Simulator, StepInputs, StepOutputs};
use trackride_cosim::interface::{self, MAX_PER_SIDE};

/// The start of `speed_m_s` in the binary: a NaN with its own payload, meaning "not set by the
/// importer", replaced by the scenario's initial speed when the scenario is read (an importer
/// that sets a NaN sets another NaN, refused at the next step).
const SPEED_UNSET: f64 = f64::from_bits(0x7ff8_0000_7472_6b72);

fn speed_unset(v: f64) -> bool {
    v.to_bits() == SPEED_UNSET.to_bits()
}

/// The FMU's variables, in value-reference order after `time` (`trackride_cosim::interface`,
/// kept equal by a test), and its simulator.
#[derive(FmuModel, Default, Debug)]
#[model(model_exchange = false, co_simulation = true, user_model = false)]
pub struct TrackrideFmu {
    #[variable(causality = Input, variability = Continuous, start = SPEED_UNSET)]
    speed_m_s: f64,
    #[variable(causality = Parameter, variability = Fixed, start = false)]
    ground_input: bool,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    driver_acc_m_s2: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    bounce_m: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    pitch_rad: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    roll_rad: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    bounce_acc_m_s2: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    pitch_acc_rad_s2: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    roll_acc_rad_s2: f64,
    #[variable(causality = Output, variability = Continuous, start = 0.0)]
    distance_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L1_m")]
    ground_l1_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L2_m")]
    ground_l2_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L3_m")]
    ground_l3_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L4_m")]
    ground_l4_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L5_m")]
    ground_l5_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L6_m")]
    ground_l6_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L7_m")]
    ground_l7_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L8_m")]
    ground_l8_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L9_m")]
    ground_l9_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L10_m")]
    ground_l10_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L11_m")]
    ground_l11_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_L12_m")]
    ground_l12_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R1_m")]
    ground_r1_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R2_m")]
    ground_r2_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R3_m")]
    ground_r3_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R4_m")]
    ground_r4_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R5_m")]
    ground_r5_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R6_m")]
    ground_r6_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R7_m")]
    ground_r7_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R8_m")]
    ground_r8_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R9_m")]
    ground_r9_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R10_m")]
    ground_r10_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R11_m")]
    ground_r11_m: f64,
    #[variable(causality = Input, variability = Continuous, start = 0.0, name = "ground_R12_m")]
    ground_r12_m: f64,
    #[variable(skip)]
    cosim: Cosim,
}

/// The scenario's simulator once read, or why it could not be.
#[derive(Debug, Default)]
enum Cosim {
    #[default]
    Unread,
    Ready {
        simulator: Box<Simulator>,
        /// The speed the simulator started at, m/s.
        initial_speed_m_s: f64,
        /// Rebuilds the simulator at another initial speed (before the first step).
        run: Box<trackride_scenario::ScenarioRun>,
        stepped: bool,
    },
    Failed(String),
}

impl TrackrideFmu {
    /// The ground inputs, in the binary's order (left 1..12, right 1..12).
    fn ground_inputs(&self) -> [f64; 2 * MAX_PER_SIDE] {
        [
            self.ground_l1_m,
            self.ground_l2_m,
            self.ground_l3_m,
            self.ground_l4_m,
            self.ground_l5_m,
            self.ground_l6_m,
            self.ground_l7_m,
            self.ground_l8_m,
            self.ground_l9_m,
            self.ground_l10_m,
            self.ground_l11_m,
            self.ground_l12_m,
            self.ground_r1_m,
            self.ground_r2_m,
            self.ground_r3_m,
            self.ground_r4_m,
            self.ground_r5_m,
            self.ground_r6_m,
            self.ground_r7_m,
            self.ground_r8_m,
            self.ground_r9_m,
            self.ground_r10_m,
            self.ground_r11_m,
            self.ground_r12_m,
        ]
    }

    fn show(&mut self, o: &StepOutputs) {
        self.driver_acc_m_s2 = o.driver_acc_m_s2;
        self.bounce_m = o.bounce_m;
        self.pitch_rad = o.pitch_rad;
        self.roll_rad = o.roll_rad;
        self.bounce_acc_m_s2 = o.bounce_acc_m_s2;
        self.pitch_acc_rad_s2 = o.pitch_acc_rad_s2;
        self.roll_acc_rad_s2 = o.roll_acc_rad_s2;
        self.distance_m = o.distance_m;
    }

    /// Read the scenario from the resources (once) and show the outputs at rest.
    fn ready(&mut self, resources: &std::path::Path) -> Result<(), String> {
        if let Cosim::Unread = self.cosim {
            self.cosim = match load(resources) {
                Ok((run, simulator)) => {
                    let initial_speed_m_s = run.speed.initial_speed_m_s();
                    Cosim::Ready {
                        simulator: Box::new(simulator),
                        initial_speed_m_s,
                        run: Box::new(run),
                        stepped: false,
                    }
                }
                Err(why) => Cosim::Failed(why),
            };
        }
        match &mut self.cosim {
            Cosim::Ready {
                initial_speed_m_s,
                simulator,
                ..
            } => {
                if speed_unset(self.speed_m_s) {
                    self.speed_m_s = *initial_speed_m_s;
                }
                let outputs = simulator.outputs().clone();
                self.show(&outputs);
                Ok(())
            }
            Cosim::Failed(why) => Err(why.clone()),
            Cosim::Unread => unreachable!("read above"),
        }
    }

    /// Start the simulator at the importer's speed if it set one before initialisation.
    fn start_at_input_speed(&mut self) -> Result<(), String> {
        let speed = self.speed_m_s;
        if let Cosim::Ready {
            simulator,
            initial_speed_m_s,
            run,
            stepped: false,
        } = &mut self.cosim
            && speed != *initial_speed_m_s
        {
            if !(speed.is_finite() && speed >= 0.0) {
                return Err(format!(
                    "speed_m_s must be a finite number of m/s, 0 or more, got {speed}"
                ));
            }
            **simulator = rebuilt_at(run, speed)?;
            *initial_speed_m_s = speed;
        }
        Ok(())
    }

    fn step(&mut self, h: f64) -> Result<f64, String> {
        let ground_all = self.ground_inputs();
        let (speed, held) = (self.speed_m_s, self.ground_input);
        let Cosim::Ready {
            simulator, stepped, ..
        } = &mut self.cosim
        else {
            return Err(match &self.cosim {
                Cosim::Failed(why) => why.clone(),
                _ => "the FMU was not initialised".to_string(),
            });
        };
        let layout = simulator.layout();
        let mut ground = [0.0; 2 * MAX_PER_SIDE];
        for (k, g) in ground.iter_mut().take(layout.count()).enumerate() {
            *g = ground_all[interface::ground_slot(layout, k)];
        }
        let inputs = StepInputs {
            speed_m_s: speed,
            ground_m: held.then_some(&ground[..layout.count()]),
        };
        *stepped = true;
        let outputs = simulator
            .step(h, &inputs)
            .map_err(|e| e.to_string())?
            .clone();
        self.show(&outputs);
        Ok(outputs.t_s)
    }
}

/// The simulator of `run` at rest at `speed_m_s`.
fn rebuilt_at(run: &trackride_scenario::ScenarioRun, speed_m_s: f64) -> Result<Simulator, String> {
    use trackride_core::stepping::SimulatorParts;
    let mut parts: SimulatorParts = run.simulator_parts();
    // the vehicle in static equilibrium, rolling at the importer's speed
    parts.initial_speed_m_s = speed_m_s;
    Simulator::new(parts).map_err(|e| e.to_string())
}

/// The run of the scenario in the resources directory and its simulator, read as `trackride
/// simulate` reads a scenario (its files found relative to it, each within its size limit);
/// an error names the file, the key and the reason.
pub fn load(
    resources: &std::path::Path,
) -> Result<(trackride_scenario::ScenarioRun, Simulator), String> {
    if resources.as_os_str().is_empty() {
        return Err("the importer gave no resource path".into());
    }
    let scenario = resources.join(trackride_cosim::resources::SCENARIO_FILE);
    let run = trackride_frontend::loading::scenario(&scenario)
        .and_then(|l| l.run(&scenario))
        // the whole chain: "in the vehicle named by …: cannot read …/vehicle.toml: …"
        .map_err(|e| format!("{e:#}"))?;
    let simulator = run.simulator().map_err(|e| e.to_string())?;
    Ok((run, simulator))
}

/// `f` with a panic turned into an error message (a panic must never unwind into the
/// importer).
fn guarded<T>(f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".into());
        Err(format!("internal error (a panic: {what})"))
    })
}

/// Report `why` through the log callback, as an error.
fn log_error(context: &dyn Context<TrackrideFmu>, why: &str) {
    context.log(
        Fmi3Error::Error.into(),
        DefaultLoggingCategory::error_category(),
        format_args!("trackride: {why}"),
    );
}

impl UserModel for TrackrideFmu {
    type LoggingCategory = DefaultLoggingCategory;

    fn calculate_values(&mut self, context: &dyn Context<Self>) -> Result<Fmi3Res, Fmi3Error> {
        let resources = context.resource_path().clone();
        match guarded(|| self.ready(&resources)) {
            Ok(()) => Ok(Fmi3Res::OK),
            Err(why) => {
                log_error(context, &why);
                Err(Fmi3Error::Error)
            }
        }
    }

    fn configurate(&mut self, context: &dyn Context<Self>) -> Result<(), Fmi3Error> {
        let resources = context.resource_path().clone();
        match guarded(|| {
            self.ready(&resources)?;
            self.start_at_input_speed()
        }) {
            Ok(()) => Ok(()),
            Err(why) => {
                log_error(context, &why);
                Err(Fmi3Error::Error)
            }
        }
    }

    fn do_step(
        &mut self,
        context: &mut dyn Context<Self>,
        current_communication_point: f64,
        communication_step_size: f64,
        _no_set_fmu_state_prior_to_current_point: bool,
    ) -> Result<CSDoStepResult, Fmi3Error> {
        match guarded(|| self.step(communication_step_size)) {
            Ok(_) => {
                let t = current_communication_point + communication_step_size;
                context.set_time(t);
                Ok(CSDoStepResult::completed(t))
            }
            Err(why) => {
                // an error is reported whatever the importer's logging settings
                context.set_logging(DefaultLoggingCategory::error_category(), true);
                log_error(
                    context,
                    &format!("step at t = {current_communication_point} s: {why}"),
                );
                Err(Fmi3Error::Error)
            }
        }
    }
}

fmi_export::export_fmu!(TrackrideFmu);
