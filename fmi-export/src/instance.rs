//! One FMU instance: the model, its store, logger, state machine and FMU
//! states. Everything here is ordinary safe Rust on slices; the pointer
//! handling lives in [`abi`](crate::abi).

use std::collections::{HashMap, HashSet};
use std::ffi::CString;

use short_float::{short, Short};

use crate::fmu_state::{self, StateReader, StateWriter};
use crate::logger::{Logger, CAT_DISCARD, CAT_ERROR, CAT_FATAL, CAT_WARNING};
use crate::model::{time_tolerance, CoSimModel, InstanceContext, ModelError, Restored, Status};
use crate::model_info::EnumType;
use crate::state_machine::State;
use crate::store::{Experiment, Store};
use crate::variables::{index_by_vr, Causality, Initial, Kind, VarType, Variability, Variable};
use crate::xml::causality_str;

/// Tag at the start of every instance, checked on each call.
pub(crate) const INSTANCE_MAGIC: u64 = 0x5453_4e49_3249_4d46;
/// Tag of every boxed in-memory FMU state.
pub(crate) const SAVED_STATE_MAGIC: u64 = 0x5453_4154_5332_4946;

/// A failed call: what to return and what to log.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Failure {
    pub status: Status,
    pub message: String,
}

impl Failure {
    pub fn error(message: impl Into<String>) -> Self {
        Failure {
            status: Status::Error,
            message: message.into(),
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Failure {
            status: Status::Discard,
            message: message.into(),
        }
    }
}

impl From<ModelError> for Failure {
    fn from(e: ModelError) -> Self {
        Failure {
            status: e.status,
            message: e.message,
        }
    }
}

pub(crate) type Outcome = Result<Status, Failure>;

/// Category for a message of a given status.
pub(crate) fn category_for(status: Status) -> &'static str {
    match status {
        Status::Ok | Status::Warning => CAT_WARNING,
        Status::Discard => CAT_DISCARD,
        Status::Error => CAT_ERROR,
        Status::Fatal => CAT_FATAL,
    }
}

/// A boxed in-memory FMU state (what `fmi2FMUstate` points to).
pub(crate) struct SavedState {
    pub magic: u64,
    pub bytes: Vec<u8>,
}

/// Layer-side content of a state, parsed before anything is applied.
struct Snapshot<'a> {
    time: f64,
    state: State,
    dirty: bool,
    store: Store,
    model_bytes: &'a [u8],
}

/// What the layer saves of itself.
#[derive(serde::Serialize, serde::Deserialize)]
struct LayerState {
    time: f64,
    state: u8,
    dirty: bool,
}

pub(crate) struct Instance<M: CoSimModel> {
    pub magic: u64,
    pub model: M,
    pub store: Store,
    start_store: Store,
    pub(crate) vars: Vec<Variable>,
    handles: M::Vars,
    index: HashMap<(Kind, u32), usize>,
    pub model_identifier: String,
    pub guid: String,
    /// `<version>/<STATE_LAYOUT>` of the model, sealed into every state.
    state_layout: String,
    /// What decoding a state's store may take (bytes): this FMU's values.
    store_budget: usize,
    enum_types: Vec<EnumType>,
    pub log: Logger,
    pub state: State,
    pub time: f64,
    ctx: InstanceContext,
    /// A panic left the model in an unknown state: rebuild it on reset.
    pub poisoned: bool,
    /// A value was set since the model last computed its outputs.
    dirty: bool,
    /// In-memory FMU states created by this instance (addresses).
    pub fmu_states: HashSet<usize>,
    /// Keeps the strings returned by `fmi2GetString` alive until the next call.
    pub string_buf: Vec<CString>,
    /// `fmi2` or `fmi3`: the functions' prefix in messages.
    pub prefix: &'static str,
}

impl<M: CoSimModel> Instance<M> {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model: M,
        vars: Vec<Variable>,
        handles: M::Vars,
        info: &crate::model_info::ModelInfo,
        guid: String,
        log: Logger,
        ctx: InstanceContext,
        default_start: f64,
    ) -> Self {
        let mut store = Store::from_table(&vars);
        store.experiment = Experiment {
            start_time: default_start,
            stop_time: None,
            tolerance: None,
        };
        let store_budget = store_budget(&store);
        Instance {
            magic: INSTANCE_MAGIC,
            model,
            store_budget,
            start_store: store.clone(),
            store,
            index: index_by_vr(&vars),
            vars,
            handles,
            model_identifier: info.model_identifier.clone(),
            guid,
            state_layout: format!(
                "{} {}/{}",
                info.model_identifier,
                info.version.as_deref().unwrap_or("-"),
                M::STATE_LAYOUT
            ),
            enum_types: info.type_definitions.clone(),
            log,
            state: State::Instantiated,
            time: default_start,
            ctx,
            poisoned: false,
            dirty: false,
            fmu_states: HashSet::new(),
            string_buf: Vec::new(),
            prefix: "fmi2",
        }
    }

    /// The variable table (FMI 2.0 value references per base type).
    pub fn vars(&self) -> &[Variable] {
        &self.vars
    }

    fn lookup(&self, kind: Kind, vr: u32) -> Result<&Variable, Failure> {
        self.index
            .get(&(kind, vr))
            .map(|&i| &self.vars[i])
            .ok_or_else(|| {
                Failure::error(format!(
                    "value reference {vr} is not a {kind:?} variable of {}",
                    self.model_identifier
                ))
            })
    }

    // ---- life cycle -------------------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        let experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        check_experiment(&experiment)?;
        self.store.experiment = experiment;
        self.time = start;
        Ok(Status::Ok)
    }

    pub fn enter_initialization(&mut self) -> Outcome {
        self.time = self.store.experiment.start_time;
        self.state = State::InitializationMode;
        self.dirty = true;
        Ok(Status::Ok)
    }

    pub fn exit_initialization(&mut self) -> Outcome {
        let status = match self.model.exit_initialization(&mut self.store, &self.log) {
            Ok(()) => Status::Ok,
            Err(e) if e.status <= Status::Warning => {
                self.log.warning(
                    CAT_WARNING,
                    format!("{}ExitInitializationMode: {}", self.prefix, e.message),
                );
                Status::Warning
            }
            Err(e) => return Err(e.into()),
        };
        self.check_finite(|| "after initialisation".into())?;
        self.dirty = false;
        self.state = State::StepComplete;
        Ok(status)
    }

    pub fn terminate(&mut self) -> Outcome {
        if self.state == State::StepComplete {
            self.model.terminate(&mut self.store, &self.log);
        }
        self.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        if self.poisoned {
            self.model = M::instantiate(&self.ctx, &self.handles);
            self.poisoned = false;
        } else {
            self.model.reset();
        }
        self.store = self.start_store.clone();
        self.time = self.store.experiment.start_time;
        self.dirty = false;
        self.state = State::Instantiated;
        Ok(Status::Ok)
    }

    /// Lets the model update calculated values (initialization mode) or
    /// direct-feedthrough outputs (at a communication point) before values
    /// are read after a set.
    pub fn refresh(&mut self) -> Result<(), Failure> {
        if !self.dirty {
            return Ok(());
        }
        match self.state {
            State::InitializationMode => self
                .model
                .update_in_initialization(&mut self.store, &self.log)?,
            State::StepComplete => self.model.update_outputs(&mut self.store, &self.log)?,
            _ => return Ok(()),
        }
        self.dirty = false;
        self.check_finite(|| "while updating outputs after a set".into())
    }

    /// Refuses a non-finite real the model left; `when` says when (built
    /// only then, so a step allocates nothing).
    fn check_finite(&self, when: impl FnOnce() -> String) -> Result<(), Failure> {
        if let Some((vr, x)) = self.store.first_non_finite_real() {
            let name = self
                .lookup(Kind::Real, vr)
                .map(|v| v.name.clone())
                .unwrap_or_default();
            return Err(Failure::error(format!(
                "the model left a non-finite value {}: '{name}' = {x} (t = {})",
                when(),
                self.time
            )));
        }
        Ok(())
    }

    // ---- get / set --------------------------------------------------------

    /// Looks every value reference up first, so a bad one fails the whole
    /// call; then the store indices (a value reference is its index), with
    /// nothing allocated.
    fn lookup_all<'v>(
        &self,
        kind: Kind,
        vrs: &'v [u32],
    ) -> Result<impl Iterator<Item = usize> + 'v, Failure> {
        for &vr in vrs {
            self.lookup(kind, vr)?;
        }
        Ok(vrs.iter().map(|&vr| vr as usize))
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.refresh()?;
        for (o, i) in out.iter_mut().zip(self.lookup_all(Kind::Real, vrs)?) {
            *o = self.store.reals[i];
        }
        Ok(Status::Ok)
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.refresh()?;
        for (o, i) in out.iter_mut().zip(self.lookup_all(Kind::Integer, vrs)?) {
            *o = self.store.integers[i];
        }
        Ok(Status::Ok)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.refresh()?;
        for (o, i) in out.iter_mut().zip(self.lookup_all(Kind::Boolean, vrs)?) {
            *o = i32::from(self.store.booleans[i]);
        }
        Ok(Status::Ok)
    }

    /// Fills `string_buf` with copies of the requested strings.
    pub fn get_string(&mut self, vrs: &[u32]) -> Outcome {
        self.refresh()?;
        let idx = self.lookup_all(Kind::String, vrs)?;
        self.string_buf = idx
            .into_iter()
            .map(|i| {
                CString::new(self.store.strings[i].replace('\0', "\u{fffd}"))
                    .expect("NULs replaced")
            })
            .collect();
        Ok(Status::Ok)
    }

    /// Whether variable `v` may be set in the current state (FMI 2.0 CS
    /// table, section 4.2.4). Inputs count as settable before
    /// initialisation too: they have a start value like initial=exact.
    fn check_settable(&self, v: &Variable) -> Result<(), Failure> {
        let n = &v.name;
        if v.variability == Variability::Constant {
            return Err(Failure::error(format!(
                "'{n}' is a constant and cannot be set"
            )));
        }
        let is_input = v.causality == Causality::Input;
        let ok = match self.state {
            State::Instantiated | State::InitializationMode => {
                is_input || matches!(v.effective_initial(), Initial::Exact | Initial::Approx)
            }
            State::StepComplete => {
                is_input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let after = !matches!(self.state, State::Instantiated | State::InitializationMode);
        Err(Failure::error(match v.causality {
            Causality::Output => format!("'{n}' is an output and cannot be set"),
            Causality::Parameter if after => {
                format!("'{n}' is a fixed parameter and cannot be set after initialisation")
            }
            c if after => format!(
                "'{n}' ({} variable) cannot be set after initialisation",
                causality_str(c)
            ),
            c => format!(
                "'{n}' ({} variable, initial calculated) cannot be set",
                causality_str(c)
            ),
        }))
    }

    /// Whether `x` may be written to the Real `vr` now (settable, finite,
    /// within its bounds); the error names the variable and the reason.
    pub fn check_real(&self, vr: u32, x: f64) -> Result<(), Failure> {
        let v = self.lookup(Kind::Real, vr)?;
        self.check_settable(v)?;
        check_real(v, x)
    }

    /// As [`Instance::check_real`] for an Integer or Enumeration (range,
    /// enumeration items).
    pub fn check_integer(&self, vr: u32, x: i64) -> Result<(), Failure> {
        let v = self.lookup(Kind::Integer, vr)?;
        self.check_settable(v)?;
        let Ok(x) = i32::try_from(x) else {
            return Err(Failure::error(format!(
                "'{}' = {x} is outside the 32-bit range of its values",
                v.name
            )));
        };
        self.check_integer_value(v, x)
    }

    /// Whether the Boolean (or String, by `kind`) `vr` may be set now.
    pub fn check_other(&self, kind: Kind, vr: u32) -> Result<(), Failure> {
        self.check_settable(self.lookup(kind, vr)?)
    }

    /// Checks every value first and writes only if all are acceptable.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.check_real(vr, x)?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            self.store.reals[vr as usize] = x;
        }
        self.mark_set();
        Ok(Status::Ok)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        for (&vr, &x) in vrs.iter().zip(values) {
            self.check_integer(vr, i64::from(x))?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            self.store.integers[vr as usize] = x;
        }
        self.mark_set();
        Ok(Status::Ok)
    }

    /// An Integer or Enumeration value within its variable's range or
    /// among its items.
    fn check_integer_value(&self, v: &Variable, x: i32) -> Result<(), Failure> {
        match &v.ty {
            VarType::Integer { min, max, .. }
                if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) =>
            {
                let range = |b: Option<i32>| b.map_or("-".to_owned(), |b| b.to_string());
                Err(Failure::error(format!(
                    "'{}' = {x} is outside its range [{}, {}]",
                    v.name,
                    range(*min),
                    range(*max)
                )))
            }
            VarType::Enumeration { declared_type, .. } => {
                match self.enum_types.iter().find(|t| &t.name == declared_type) {
                    Some(t) if t.item_name(x).is_none() => Err(Failure::error(format!(
                        "'{}' = {x} is not one of its choices ({})",
                        v.name,
                        t.describe_items()
                    ))),
                    _ => Ok(()),
                }
            }
            _ => Ok(()),
        }
    }

    /// Any non-zero value is true.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        for &vr in vrs {
            self.check_other(Kind::Boolean, vr)?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            self.store.booleans[vr as usize] = x != 0;
        }
        self.mark_set();
        Ok(Status::Ok)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: Vec<String>) -> Outcome {
        for &vr in vrs {
            self.check_other(Kind::String, vr)?;
        }
        for (&vr, x) in vrs.iter().zip(values) {
            self.store.strings[vr as usize] = x;
        }
        self.mark_set();
        Ok(Status::Ok)
    }

    pub fn mark_set(&mut self) {
        if matches!(self.state, State::InitializationMode | State::StepComplete) {
            self.dirty = true;
        }
    }

    // ---- stepping ---------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {} must be positive and finite",
                Short(h)
            )));
        }
        let tol = time_tolerance(self.time.abs().max(t.abs()));
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {} does not match the current time {} of the FMU (tolerance {})",
                Short(t),
                Short(self.time),
                Short(tol)
            )));
        }
        if let Some(stop) = self.store.experiment.stop_time {
            if t + h > stop + time_tolerance(stop) {
                return Err(Failure::error(format!(
                    "a step to t = {} would pass stopTime = {}",
                    Short(t + h),
                    Short(stop)
                )));
            }
        }
        let status = match self.model.do_step(&mut self.store, t, h, &self.log) {
            Ok(()) => Status::Ok,
            Err(e) if e.status <= Status::Warning => {
                self.log
                    .warning(CAT_WARNING, format!("{}DoStep: {}", self.prefix, e.message));
                Status::Warning
            }
            Err(e) if e.status == Status::Discard => {
                self.state = State::StepFailed;
                return Err(e.into());
            }
            Err(e) => return Err(e.into()),
        };
        self.check_finite(|| format!("in the step from t = {t}"))?;
        self.dirty = false;
        self.time = t + h;
        Ok(status)
    }

    // ---- FMU state ----------------------------------------------------------

    /// The whole instance state, sealed in the checked envelope.
    pub fn snapshot(&self) -> Result<Vec<u8>, Failure> {
        let mut w = StateWriter::new();
        w.put(&LayerState {
            time: self.time,
            state: self.state as u8,
            dirty: self.dirty,
        })?;
        w.put(&self.store)?;
        let mut m = StateWriter::new();
        self.model.save_state(&mut m)?;
        w.put_bytes(&m.into_bytes());
        Ok(fmu_state::seal(
            &self.guid,
            &self.state_layout,
            &w.into_bytes(),
        ))
    }

    /// Parses and checks a sealed state without applying it: the envelope,
    /// the layer's data (decoded within this FMU's store sizes) and every
    /// value as `fmi2SetupExperiment` and `fmi2SetXXX` would check it.
    fn parse<'a>(&self, bytes: &'a [u8]) -> Result<Snapshot<'a>, Failure> {
        let payload =
            fmu_state::open(&self.guid, &self.state_layout, bytes).map_err(Failure::error)?;
        let malformed =
            |e: ModelError| Failure::error(format!("serialized state is malformed: {}", e.message));
        let mut r = StateReader::with_budget(payload, self.store_budget);
        let layer: LayerState = r.get().map_err(malformed)?;
        let state = State::from_u8(layer.state)
            .filter(|&s| s != State::Fatal)
            .ok_or_else(|| {
                Failure::error(format!(
                    "serialized state is malformed: state-machine state {} is not one a state can be saved in",
                    layer.state
                ))
            })?;
        let store: Store = r.get().map_err(malformed)?;
        let own = &self.start_store;
        for (what, got, expected) in [
            ("Real", store.reals.len(), own.reals.len()),
            ("Integer", store.integers.len(), own.integers.len()),
            ("Boolean", store.booleans.len(), own.booleans.len()),
            ("String", store.strings.len(), own.strings.len()),
        ] {
            if got != expected {
                return Err(Failure::error(format!(
                    "serialized state is malformed: {got} {what} values, this FMU has {expected}"
                )));
            }
        }
        let model_bytes = r.get_bytes().map_err(malformed)?;
        r.finish().map_err(malformed)?;
        let refused =
            |f: Failure| Failure::error(format!("serialized state refused: {}", f.message));
        check_experiment(&store.experiment).map_err(refused)?;
        self.check_time(layer.time, &store.experiment)
            .map_err(refused)?;
        self.check_values(&store).map_err(refused)?;
        Ok(Snapshot {
            time: layer.time,
            state,
            dirty: layer.dirty,
            store,
            model_bytes,
        })
    }

    /// The time of a state within its experiment.
    fn check_time(&self, t: f64, e: &Experiment) -> Result<(), Failure> {
        let tol = |x: f64| 1e-9 * x.abs().max(t.abs()).max(1.0);
        if !t.is_finite() || t < e.start_time - tol(e.start_time) {
            return Err(Failure::error(format!(
                "its time {t} is not a time of its experiment (startTime = {})",
                e.start_time
            )));
        }
        if let Some(stop) = e.stop_time.filter(|&stop| t > stop + tol(stop)) {
            return Err(Failure::error(format!(
                "its time {t} is after stopTime = {stop}"
            )));
        }
        Ok(())
    }

    /// Every Real finite; parameters and inputs as `fmi2SetXXX` checks them.
    fn check_values(&self, store: &Store) -> Result<(), Failure> {
        for v in &self.vars {
            let i = v.vr as usize;
            let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
            match v.kind() {
                Kind::Real => {
                    let x = store.reals[i];
                    if settable {
                        check_real(v, x)?;
                    } else if !x.is_finite() {
                        return Err(Failure::error(format!(
                            "'{}' = {x} is not a finite number",
                            v.name
                        )));
                    }
                }
                Kind::Integer if settable => self.check_integer_value(v, store.integers[i])?,
                _ => {}
            }
        }
        Ok(())
    }

    /// Checks a sealed state (for `fmi2DeSerializeFMUstate`).
    pub fn check_snapshot(&self, bytes: &[u8]) -> Result<(), Failure> {
        self.parse(bytes).map(|_| ())
    }

    /// Applies a sealed state (for `fmi2SetFMUstate`); a state the model
    /// refuses leaves the instance as it was.
    pub fn restore(&mut self, bytes: &[u8]) -> Outcome {
        let s = self.parse(bytes)?;
        let restored = Restored {
            store: &s.store,
            time: s.time,
        };
        let mut previous = StateWriter::new();
        self.model.save_state(&mut previous)?;
        let mut r = StateReader::with_budget(s.model_bytes, self.model.state_budget(&restored));
        let loaded = self
            .model
            .load_state(&mut r, &restored)
            .and_then(|()| r.finish());
        if let Err(e) = loaded {
            self.put_back(&previous.into_bytes());
            return Err(Failure {
                status: e.status.max(Status::Error),
                message: format!("the model refused the saved state: {}", e.message),
            });
        }
        self.poisoned = false;
        self.time = s.time;
        self.state = s.state;
        self.dirty = s.dirty;
        self.store = s.store;
        Ok(Status::Ok)
    }

    /// Reloads the model's own state after it refused another one half-way;
    /// should even that fail, the model is rebuilt at the next reset.
    fn put_back(&mut self, previous: &[u8]) {
        let current = Restored {
            store: &self.store,
            time: self.time,
        };
        let mut r = StateReader::new(previous);
        if self.model.load_state(&mut r, &current).is_err() {
            self.poisoned = true;
        }
    }

    // ---- status -------------------------------------------------------------

    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}

/// The rules of `fmi2SetupExperiment`.
fn check_experiment(e: &Experiment) -> Result<(), Failure> {
    let start = e.start_time;
    if !start.is_finite() {
        return Err(Failure::error(format!(
            "startTime = {start} is not a finite number"
        )));
    }
    if let Some(tol) = e.tolerance {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(Failure::error(format!(
                "tolerance = {tol} must be positive and finite"
            )));
        }
    }
    if let Some(stop) = e.stop_time {
        if !(stop.is_finite() && stop >= start) {
            return Err(Failure::error(format!(
                "stopTime = {stop} must be finite and not before startTime = {start}"
            )));
        }
    }
    Ok(())
}

/// A Real value as `fmi2SetReal` accepts it: finite, within its range.
fn check_real(v: &Variable, x: f64) -> Result<(), Failure> {
    let n = &v.name;
    let x_ = Short(x);
    if !x.is_finite() {
        return Err(Failure::error(format!(
            "'{n}' = {x_} is not a finite number"
        )));
    }
    if let VarType::Real { min, max, .. } = v.ty {
        if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
            let bound = |b: Option<f64>| b.map_or("-".to_owned(), short);
            return Err(Failure::error(format!(
                "'{n}' = {x_} is outside its range [{}, {}]",
                bound(min),
                bound(max)
            )));
        }
    }
    Ok(())
}

/// What decoding a store may take: its values, plus 1 MiB of text (String
/// values the host set may be longer than their start values).
fn store_budget(own: &Store) -> usize {
    use std::mem::size_of;
    own.reals.len() * size_of::<f64>()
        + own.integers.len() * size_of::<i32>()
        + own.booleans.len()
        + own.strings.len() * size_of::<String>()
        + (1 << 20)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_info::ModelInfo;
    use crate::table::{Real, Table};
    use crate::variables::real;

    /// Sums `gain * u` over the steps; its `load_state` writes what it
    /// read before checking it, as a careless model might.
    struct Sum {
        vars: (Real, Real, Real),
        steps: u64,
        acc: f64,
    }

    impl CoSimModel for Sum {
        type Vars = (Real, Real, Real);
        fn info() -> ModelInfo {
            ModelInfo::new("Sum", "Sum")
        }
        fn declare(t: &mut Table) -> Self::Vars {
            (
                t.real(real("gain").parameter().start(1.0).min(0.0)),
                t.real(real("u").input().start(0.0)),
                t.real(real("y").output()),
            )
        }
        fn instantiate(_: &InstanceContext, vars: &Self::Vars) -> Self {
            Sum {
                vars: *vars,
                steps: 0,
                acc: 0.0,
            }
        }
        fn exit_initialization(&mut self, _: &mut Store, _: &Logger) -> Result<(), ModelError> {
            Ok(())
        }
        fn do_step(&mut self, s: &mut Store, _: f64, _: f64, _: &Logger) -> Result<(), ModelError> {
            self.acc += s.real(self.vars.0) * s.real(self.vars.1);
            self.steps += 1;
            s.set_real(self.vars.2, self.acc);
            Ok(())
        }
        fn reset(&mut self) {
            (self.steps, self.acc) = (0, 0.0);
        }
        fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError> {
            w.put(&(self.steps, self.acc))
        }
        fn load_state(&mut self, r: &mut StateReader, at: &Restored) -> Result<(), ModelError> {
            (self.steps, self.acc) = r.get()?;
            if !self.acc.is_finite() || self.steps as f64 * 0.1 - at.time > 1e-9 {
                return Err(ModelError::new("not a state of these steps"));
            }
            Ok(())
        }
    }

    fn instance() -> Instance<Sum> {
        let info = Sum::info();
        let (vars, handles) = crate::model::declared::<Sum>();
        let guid = crate::xml::guid(&info, &vars);
        let log = Logger::new(None, std::ptr::null_mut(), "t", Vec::new(), false);
        let ctx = InstanceContext {
            instance_name: "t".into(),
            resource_location: None,
            visible: false,
        };
        let model = Sum::instantiate(&ctx, &handles);
        let mut inst = Instance::new(model, vars, handles, &info, guid, log, ctx, 0.0);
        inst.enter_initialization().unwrap();
        inst.exit_initialization().unwrap();
        inst
    }

    fn run(inst: &mut Instance<Sum>, steps: usize) {
        for _ in 0..steps {
            let t = inst.time;
            inst.set_real(&[1], &[t.sin()]).unwrap();
            inst.do_step(t, 0.1).unwrap();
        }
    }

    /// A state sealed as `snapshot` does, with the parts given.
    fn forged(inst: &Instance<Sum>, time: f64, state: u8, store: &Store, model: &[u8]) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.put(&LayerState {
            time,
            state,
            dirty: false,
        })
        .unwrap();
        w.put(store).unwrap();
        w.put_bytes(model);
        fmu_state::seal(&inst.guid, &inst.state_layout, &w.into_bytes())
    }

    fn model_bytes(steps: u64, acc: f64) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.put(&(steps, acc)).unwrap();
        w.into_bytes()
    }

    #[test]
    fn a_refused_state_leaves_the_instance_as_it_was() {
        let mut inst = instance();
        run(&mut inst, 5);
        let good = inst.snapshot().unwrap();
        let (store, time) = (inst.store.clone(), inst.time);
        let running = State::StepComplete as u8;
        let store_with = |f: &dyn Fn(&mut Store)| {
            let mut s = store.clone();
            f(&mut s);
            s
        };
        let cases: Vec<(Vec<u8>, &str)> = vec![
            (
                forged(&inst, time, running, &store, &model_bytes(5, f64::NAN)),
                "the model refused the saved state: not a state of these steps",
            ),
            (
                forged(&inst, time, running, &store, &model_bytes(9, 1.0)),
                "not a state of these steps",
            ),
            (
                forged(
                    &inst,
                    time,
                    running,
                    &store_with(&|s| s.reals[0] = -1.0),
                    &model_bytes(5, 1.0),
                ),
                "serialized state refused: 'gain' = -1 is outside its range [0, -]",
            ),
            (
                forged(
                    &inst,
                    time,
                    running,
                    &store_with(&|s| s.reals[2] = f64::INFINITY),
                    &model_bytes(5, 1.0),
                ),
                "'y' = inf is not a finite number",
            ),
            (
                forged(&inst, f64::NAN, running, &store, &model_bytes(5, 1.0)),
                "its time NaN is not a time of its experiment",
            ),
            (
                forged(
                    &inst,
                    time,
                    running,
                    &store_with(&|s| s.experiment.stop_time = Some(0.2)),
                    &model_bytes(5, 1.0),
                ),
                "is after stopTime = 0.2",
            ),
            (
                forged(
                    &inst,
                    time,
                    running,
                    &store_with(&|s| s.experiment.tolerance = Some(-1.0)),
                    &model_bytes(5, 1.0),
                ),
                "tolerance = -1 must be positive",
            ),
            (
                forged(
                    &inst,
                    time,
                    State::Fatal as u8,
                    &store,
                    &model_bytes(5, 1.0),
                ),
                "state-machine state 7",
            ),
        ];
        for (bytes, expected) in cases {
            let e = inst.restore(&bytes).unwrap_err();
            assert!(e.message.contains(expected), "{} / {expected}", e.message);
            // Nothing changed: the model's own state, the store, the time.
            assert_eq!(
                (inst.model.steps, inst.model.acc.to_bits()),
                (5, store.reals[2].to_bits())
            );
            assert_eq!((&inst.store, inst.time), (&store, time));
            assert!(!inst.poisoned);
        }
        // The instance continues as if nothing had been tried.
        let mut other = instance();
        other.restore(&good).unwrap();
        run(&mut inst, 3);
        run(&mut other, 3);
        assert_eq!(
            inst.store.reals[2].to_bits(),
            other.store.reals[2].to_bits()
        );
    }
}
