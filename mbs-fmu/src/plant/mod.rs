//! Any multibody model as an FMI 2.0 co-simulation FMU.
//!
//! A plant FMU implements [`Plant`]: its model type, the names of its
//! inputs, coordinates and reaction forces, its own extra variables
//! (sensors, parameters) and how to start and what to write;
//! [`MultibodyPlant<P>`] does the rest and implements
//! [`fmi_export::CoSimModel`]:
//!
//! - variables: the inputs (continuous, start 0), the coordinates `y`, their
//!   velocities `y'` and the reaction forces `lambda` (paper Eq. 19; they
//!   and the model's direct-feedthrough outputs depend on the inputs at
//!   once), the largest constraint residuals on position and velocity
//!   level, the energy and the work of the drives, and the integrator's
//!   parameters `rel_tol`, `abs_tol`, `max_step`, `baumgarte_alpha` (the
//!   table [`Integrator`]; the kit's variables are in [`kit`]);
//! - stepping: Dormand-Prince 5(4) on Maggi's formulation (Eq. 9) with the
//!   inputs held over the communication step, projection onto the
//!   constraints at the end of every step, the FMU's time as the reference;
//! - cables: with [`Plant::CABLES`] the reaction forces are cable tensions,
//!   a `tension_min` parameter and a `cable_slack` output are added, and a
//!   cable going slack is logged when it starts and when it ends (category
//!   `logSlack`, at most one line per cable and second);
//! - the FMU state: the simulator, the model's extra state and the slack
//!   bookkeeping, through serde.

pub mod kit;

use nalgebra::SVector;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use fmi_export::conditions::{Condition, Report};
use fmi_export::inspect::{first_difference, first_non_finite};
use fmi_export::{
    real, CoSimModel, InstanceContext, Logger, ModelError, ModelInfo, Restored, StateReader,
    StateWriter, Store, Table,
};
use mbs_numerics::maggi::MaggiRhs;
use mbs_numerics::model::MultibodyModel;
use mbs_numerics::simulate::Simulator;

use short_float::Short;

use crate::units::quantity;
use kit::{declare_drive_limits, declare_kit, inputs, read_settings};

pub use kit::{Integrator, KitVars, LOG_DRIVES, LOG_SLACK};

pub use mbs_numerics::quantity::{Coordinate, Quantity};

/// The step the plant tries at `fmi2ExitInitializationMode` (s).
const TRIAL_STEP: f64 = 0.01;

/// What a plant starts from at `fmi2ExitInitializationMode`.
pub struct Start<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize> {
    pub model: P::Model,
    /// Consistent coordinates and velocities.
    pub y: SVector<f64, NY>,
    pub yd: SVector<f64, NY>,
    pub extra: P::Extra,
}

/// What the plant's outputs are written from.
pub struct PlantView<'a, P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize> {
    pub model: &'a P::Model,
    pub t: f64,
    pub y: &'a SVector<f64, NY>,
    pub yd: &'a SVector<f64, NY>,
    pub u: &'a SVector<f64, NU>,
    /// Accelerations and reaction forces at `(y, y', u)` (Eqs. 9, 19).
    pub rhs: &'a MaggiRhs<f64, NY, NC>,
    pub extra: &'a P::Extra,
}

/// What a multibody FMU writes itself, for a model with `NY` coordinates,
/// `NC` constraints and `NU` inputs.
pub trait Plant<const NY: usize, const NC: usize, const NU: usize>: Sized + Send + 'static {
    type Model: MultibodyModel<NY, NC, NU> + Clone + Send + Serialize + DeserializeOwned + 'static;
    /// Handles of the plant's own variables.
    type Vars: Clone + Send + 'static;
    /// State the plant keeps beyond the simulator (e.g. a noise generator).
    type Extra: Clone + Send + Serialize + DeserializeOwned + 'static;

    /// The inputs, in the order of the model's input vector `u`.
    const INPUTS: [Quantity; NU];
    /// The coordinates `y` with their velocities, in the model's order.
    const COORDINATES: [Coordinate; NY];
    /// The reaction forces, one per constraint, in the model's order.
    const REACTIONS: [Quantity; NC];
    /// The reaction forces are cable tensions that must stay positive.
    const CABLES: bool;
    /// The default limits of the drives, one per input (`None`: the inputs
    /// are not limited): each becomes a parameter `<input>_drive_max`, a
    /// larger input is saturated to it and the saturation logged
    /// (`logDrives`).
    const DRIVE_LIMITS: Option<[f64; NU]> = None;
    /// See [`CoSimModel::STATE_LAYOUT`]; the kit's own layout is added.
    const STATE_LAYOUT: u32 = 1;

    fn info() -> ModelInfo;

    /// The plant's own variables (declared after the inputs); `inputs` are
    /// the input names, for direct-feedthrough outputs.
    fn declare(t: &mut Table, inputs: &[&'static str]) -> Self::Vars;

    /// The model and its consistent start from the parameters; the error
    /// names the parameter.
    fn start(store: &Store, vars: &Self::Vars) -> Result<Start<Self, NY, NC, NU>, String>;

    /// The parameters the start state is set by, for messages
    /// (`"s_start, x_p_start"`).
    fn start_parameters() -> String;

    /// A start that fails the kit's check of it (`passes` false: a cable
    /// slack at the start) may be the model's fault: when the start with the
    /// model's default parameters passes, the names of the model parameters
    /// to blame (those whose default alone makes it pass, all that differ
    /// when none does alone). `None`: the model is not the cause, or the
    /// plant cannot tell.
    fn blame_model(
        _store: &Store,
        _vars: &Self::Vars,
        _passes: &dyn Fn(Start<Self, NY, NC, NU>) -> bool,
    ) -> Option<Vec<String>> {
        None
    }

    /// Writes the plant's own outputs.
    fn write_outputs(store: &mut Store, vars: &Self::Vars, view: &PlantView<Self, NY, NC, NU>);

    /// The communication point `t` was reached (e.g. the noise of the
    /// sensors' sample at `t`).
    fn next_point(_extra: &mut Self::Extra, _t: f64) {}

    /// A restored `extra` against the one the restored parameters start
    /// with: refuse what the parameters fix but the state changed (e.g. a
    /// noise level), naming it.
    fn check_extra(_restored: &Self::Extra, _start: &Self::Extra) -> Result<(), String> {
        Ok(())
    }
}

/// The handles of a [`MultibodyPlant`]: the kit's and the plant's.
#[derive(Clone, Debug)]
pub struct Handles<V> {
    pub kit: KitVars,
    pub plant: V,
}

/// What exists once the plant is initialised.
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
struct Running<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize> {
    sim: Simulator<P::Model, NY, NC, NU>,
    extra: P::Extra,
    tension_min: f64,
    /// Per cable: slack, reported when it starts and ends.
    slack: Vec<Condition>,
    slack_ever: bool,
    /// A drive's input saturated, reported when it starts and ends.
    saturation: Condition,
}

/// A co-simulation model for the multibody plant `P`.
pub struct MultibodyPlant<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize> {
    vars: Handles<P::Vars>,
    run: Option<Running<P, NY, NC, NU>>,
}

/// A restored state's constraint residuals on position and velocity level
/// may be this much of its coordinates and velocities (the end-of-step
/// projection leaves about 1e-15 of them).
pub const RESTORED_RESIDUAL: f64 = 1e-9;

impl<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize>
    MultibodyPlant<P, NY, NC, NU>
{
    /// Build the running plant from the parameters in the store.
    fn start(&self, store: &Store) -> Result<Running<P, NY, NC, NU>, String> {
        let k = &self.vars.kit;
        let settings = read_settings(store, k)?;
        let tension_min = match k.tension_min {
            Some(h) => {
                let v = store.real(h);
                if !v.is_finite() {
                    return Err(format!(
                        "parameter 'tension_min' must be finite, got {}",
                        Short(v)
                    ));
                }
                v
            }
            None => f64::NEG_INFINITY,
        };
        let t0 = store.experiment().start_time;
        let u0 = inputs(store, k).0;
        // The cables pull at the start state.
        let slack = |sim: &Simulator<P::Model, NY, NC, NU>| -> Result<(), String> {
            if !P::CABLES {
                return Ok(());
            }
            let lambda = sim.evaluate(&u0).lambda;
            match lambda.iter().position(|t| !(*t >= tension_min)) {
                None => Ok(()),
                Some(i) => Err(format!(
                    "the start state ({}) would leave {} slack: its tension {} N is below tension_min = {} N",
                    P::start_parameters(),
                    P::REACTIONS.get(i).map_or("a cable", |q| q.name),
                    Short(lambda[i]),
                    Short(tension_min)
                )),
            }
        };
        let simulate = |s: Start<P, NY, NC, NU>| {
            let sim = Simulator::new(s.model, settings, t0, s.y, s.yd);
            slack(&sim).map(|()| (sim, s.extra))
        };
        let (sim, extra) = simulate(P::start(store, &self.vars.plant)?).map_err(|why| {
            let passes = |s: Start<P, NY, NC, NU>| simulate(s).is_ok();
            match P::blame_model(store, &self.vars.plant, &passes) {
                Some(names) => format!(
                    "parameter '{}': {why}; with these parameters' defaults the start state is fine",
                    names.join(", ")
                ),
                None => why,
            }
        })?;
        Ok(Running {
            sim,
            extra,
            tension_min,
            slack: vec![Condition::new(1.0); P::REACTIONS.len()],
            slack_ever: false,
            saturation: Condition::new(1.0),
        })
    }

    /// Every output, with the accelerations and reaction forces `r` at the
    /// current state and inputs.
    fn write_with(
        &self,
        run: &Running<P, NY, NC, NU>,
        store: &mut Store,
        u: &SVector<f64, NU>,
        r: &MaggiRhs<f64, NY, NC>,
    ) {
        let k = &self.vars.kit;
        let sim = &run.sim;
        store.set_reals(k.y, sim.y.as_slice());
        store.set_reals(k.yd, sim.yd.as_slice());
        store.set_reals(k.reactions, r.lambda.as_slice());
        store.set_real(k.constraint_residual, sim.constraint_residual());
        store.set_real(k.velocity_residual, sim.velocity_residual());
        store.set_real(k.energy, sim.model.energy(&sim.y, &sim.yd));
        store.set_real(k.drive_work, sim.work);
        if let Some(h) = k.cable_slack {
            store.set_boolean(h, run.slack_ever);
        }
        let view = PlantView {
            model: &sim.model,
            t: sim.t,
            y: &sim.y,
            yd: &sim.yd,
            u,
            rhs: r,
            extra: &run.extra,
        };
        P::write_outputs(store, &self.vars.plant, &view);
    }

    fn write_outputs(&self, run: &Running<P, NY, NC, NU>, store: &mut Store) {
        let (u, _) = inputs(store, &self.vars.kit);
        let r = run.sim.evaluate(&u);
        self.write_with(run, store, &u, &r);
    }
}

/// Raise `cable_slack` and log each cable's slack episodes.
fn check_slack<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize>(
    run: &mut Running<P, NY, NC, NU>,
    lambda: &SVector<f64, NC>,
    log: &Logger,
) {
    if !P::CABLES {
        return;
    }
    let t_now = run.sim.t;
    for (i, &t) in lambda.iter().enumerate() {
        let slack = !(t >= run.tension_min);
        run.slack_ever |= slack;
        let name = P::REACTIONS.get(i).map_or("cable", |q| q.name);
        if let Some(rep) = run.slack[i].update(t_now, slack) {
            let detail = match rep {
                Report::Started { .. } => format!(
                    "tension {name} = {} N below tension_min = {} N; the model is no longer valid (cable_slack stays true)",
                    Short(t),
                    run.tension_min
                ),
                _ => String::new(),
            };
            log.warning(
                LOG_SLACK,
                Condition::describe(&rep, &format!("cable {} slack", i + 1), &detail),
            );
        }
    }
}

impl<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize> CoSimModel
    for MultibodyPlant<P, NY, NC, NU>
{
    type Vars = Handles<P::Vars>;
    const STATE_LAYOUT: u32 = 1000 + P::STATE_LAYOUT;

    fn info() -> ModelInfo {
        let mut info = P::info();
        if P::CABLES {
            info = info.log_category(
                LOG_SLACK,
                "A cable tension below tension_min: when it starts and when it ends",
            );
        }
        if P::DRIVE_LIMITS.is_some() {
            info = info.log_category(
                LOG_DRIVES,
                "An input saturated to its drive's limit: when it starts and when it ends",
            );
        }
        info
    }

    fn declare(t: &mut Table) -> Self::Vars {
        let names: Vec<&'static str> = P::INPUTS.iter().map(|q| q.name).collect();
        let inputs = t.reals(P::INPUTS.iter().map(|q| {
            quantity(
                real(q.name).input().start(0.0).describe(q.description),
                q.unit,
            )
        }));
        let plant = P::declare(t, &names);
        let mut kit = declare_kit(t, inputs, P::CABLES, &P::COORDINATES, &P::REACTIONS, &names);
        kit.drive_max = P::DRIVE_LIMITS.map(|l| declare_drive_limits(t, &P::INPUTS, &l));
        Handles { kit, plant }
    }

    fn instantiate(_ctx: &InstanceContext, vars: &Self::Vars) -> Self {
        MultibodyPlant {
            vars: vars.clone(),
            run: None,
        }
    }

    fn exit_initialization(&mut self, store: &mut Store, log: &Logger) -> Result<(), ModelError> {
        let mut run = self.start(store).map_err(ModelError::new)?;
        let (u, _) = inputs(store, &self.vars.kit);
        // A configuration that cannot take its first step is refused here,
        // not at the first fmi2DoStep.
        let mut trial = run.sim.clone();
        if let Err(e) = trial.advance(&u, TRIAL_STEP) {
            return Err(ModelError::new(format!(
                "with these parameters the plant cannot take a first step of {} s ({e}); the model's parameters or the integrator's (rel_tol, abs_tol, max_step, baumgarte_alpha) cannot work",
                Short(TRIAL_STEP)
            )));
        }
        let r = run.sim.evaluate(&u);
        check_slack(&mut run, &r.lambda, log);
        self.write_with(&run, store, &u, &r);
        self.run = Some(run);
        Ok(())
    }

    fn update_in_initialization(
        &mut self,
        store: &mut Store,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        // Show the initial outputs of the parameters set so far; a parameter
        // that cannot work is reported at fmi2ExitInitializationMode.
        if let Ok(run) = self.start(store) {
            self.write_outputs(&run, store);
        }
        Ok(())
    }

    fn update_outputs(&mut self, store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        // Reaction forces and feedthrough outputs respond at once to new inputs.
        if let Some(run) = self.run.take() {
            self.write_outputs(&run, store);
            self.run = Some(run);
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError> {
        let mut run = self
            .run
            .take()
            .ok_or_else(|| ModelError::new("the plant is not initialised"))?;
        let (u, saturated) = inputs(store, &self.vars.kit);
        if let Some(rep) = run.saturation.update(t, saturated) {
            let detail = match rep {
                Report::Started { .. } => {
                    "an input above its drive's limit (*_drive_max) is saturated to it"
                }
                _ => "",
            };
            log.warning(
                LOG_DRIVES,
                Condition::describe(&rep, "drive saturated", detail),
            );
        }
        // `advance` leaves the state untouched when it fails.
        if let Err(e) = run.sim.advance(&u, h) {
            self.run = Some(run);
            return Err(ModelError::new(format!(
                "integration from t = {} s over h = {} s failed: {e}",
                Short(t),
                Short(h)
            )));
        }
        // Exact time bookkeeping: the layer's time is the reference.
        run.sim.t = t + h;
        P::next_point(&mut run.extra, t + h);
        let r = run.sim.evaluate(&u);
        check_slack(&mut run, &r.lambda, log);
        self.write_with(&run, store, &u, &r);
        self.run = Some(run);
        Ok(())
    }

    fn terminate(&mut self, _store: &mut Store, log: &Logger) {
        let Some(run) = self.run.as_mut() else { return };
        let t = run.sim.t;
        for (i, c) in run.slack.iter_mut().enumerate() {
            for rep in c.finish(t) {
                log.warning(
                    LOG_SLACK,
                    Condition::describe(&rep, &format!("cable {} slack", i + 1), ""),
                );
            }
        }
        for rep in run.saturation.finish(t) {
            log.warning(LOG_DRIVES, Condition::describe(&rep, "drive saturated", ""));
        }
    }

    fn reset(&mut self) {
        self.run = None;
    }

    fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError> {
        w.put(&self.run)
    }

    fn load_state(&mut self, r: &mut StateReader, restored: &Restored) -> Result<(), ModelError> {
        // The sizes are fixed by the types; a state of another size does
        // not deserialise.
        let run: Option<Running<P, NY, NC, NU>> = r.get()?;
        r.finish()?;
        if let Some(run) = &run {
            self.check_restored(run, restored)
                .map_err(|e| ModelError::new(format!("FMU state: {e}")))?;
        }
        self.run = run;
        Ok(())
    }

    /// On the heap a running plant holds one slack condition per reaction.
    fn state_budget(&self, _restored: &Restored) -> usize {
        NC * std::mem::size_of::<Condition>()
    }
}

impl<P: Plant<NY, NC, NU>, const NY: usize, const NC: usize, const NU: usize>
    MultibodyPlant<P, NY, NC, NU>
{
    /// A restored plant checked as initialisation checks the parameters and
    /// as a step leaves the state.
    fn check_restored(
        &self,
        run: &Running<P, NY, NC, NU>,
        restored: &Restored,
    ) -> Result<(), String> {
        // The parameters it holds pass the checks of initialisation (the
        // inputs at their start values, 0) and give what the plant keeps.
        let mut params = restored.store.clone();
        params.set_reals(self.vars.kit.inputs, &[0.0; NU]);
        let fresh = self.start(&params)?;
        self.write_outputs(&fresh, &mut params);
        if let Some((vr, x)) = params.first_non_finite_real() {
            return Err(format!(
                "its parameters start the plant with a non-finite output (value reference {vr} = {})",
            Short(x)));
        }
        let (sim, start) = (&run.sim, &fresh.sim);
        for (what, difference) in [
            ("model", first_difference(&start.model, &sim.model)),
            ("settings", first_difference(&start.settings, &sim.settings)),
            (
                "integrator tolerances",
                first_difference(&start.integrator.tol, &sim.integrator.tol),
            ),
            (
                "tension_min",
                first_difference(&fresh.tension_min, &run.tension_min),
            ),
        ] {
            if let Some(d) = difference {
                return Err(format!(
                    "the {what} it holds does not follow from its parameters ({d})"
                ));
            }
        }
        P::check_extra(&run.extra, &fresh.extra)?;
        // The numbers are finite and where a step leaves them.
        let bad = first_non_finite(&run.sim)
            .or_else(|| first_non_finite(&run.extra))
            .or_else(|| first_non_finite(&run.slack));
        if let Some(bad) = bad {
            return Err(format!("a non-finite number in the plant's state: {bad}"));
        }
        let fresh_slack = Condition::new(1.0);
        let slack_ok =
            |c: &Condition| c.is_consistent() && c.min_interval() == fresh_slack.min_interval();
        if run.slack.len() != NC || !run.slack.iter().all(slack_ok) {
            return Err("its slack bookkeeping does not belong to this plant".into());
        }
        let t = restored.time;
        if (sim.t - t).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(format!(
                "the simulator is at t = {} s, the instance at t = {} s",
                Short(sim.t),
                Short(t)
            ));
        }
        let h = sim.integrator.h_next;
        if !(0.0..=sim.settings.tol.h_max).contains(&h) {
            return Err(format!(
                "the integrator's next step {} s is outside [0, max_step = {} s]",
                Short(h),
                Short(sim.settings.tol.h_max)
            ));
        }
        let scale = |v: &SVector<f64, NY>| RESTORED_RESIDUAL * v.amax().max(1.0);
        let (c, cv) = (sim.constraint_residual(), sim.velocity_residual());
        if !(c <= scale(&sim.y) && cv <= scale(&sim.yd)) {
            return Err(format!(
                "the coordinates are off the constraints (residual {} m, {} m/s on velocity level)",
                Short(c),
                Short(cv)
            ));
        }
        Ok(())
    }
}
