//! The trait an FMU crate implements, and the types it uses to talk back.

use std::path::PathBuf;

use crate::fmu_state::{StateReader, StateWriter};
use crate::logger::Logger;
use crate::model_info::ModelInfo;
use crate::store::Store;
use crate::table::Table;
use crate::types::fmi2Status;
use crate::variables::Variable;

/// Outcome severity, mapped to `fmi2Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Status {
    pub fn to_fmi2(self) -> fmi2Status {
        match self {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Discard => fmi2Status::fmi2Discard,
            Status::Error => fmi2Status::fmi2Error,
            Status::Fatal => fmi2Status::fmi2Fatal,
        }
    }

    pub fn to_fmi3(self) -> crate::fmi3::types::fmi3Status {
        use crate::fmi3::types::fmi3Status as S;
        match self {
            Status::Ok => S::fmi3OK,
            Status::Warning => S::fmi3Warning,
            Status::Discard => S::fmi3Discard,
            Status::Error => S::fmi3Error,
            Status::Fatal => S::fmi3Fatal,
        }
    }
}

/// An error reported by a model: a message (logged by the layer) and the
/// status to return (`Error` unless told otherwise).
///
/// * `Warning`: the call succeeded, the message is logged as a warning.
/// * `Discard` from `do_step`: the step is refused (instance in StepFailed,
///   time not advanced); the host may roll back or retry a shorter step.
/// * `Error`: the instance goes to the Error state.
/// * `Fatal`: the instance goes to the Fatal state.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub status: Status,
    pub message: String,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Error,
            message: message.into(),
        }
    }
    pub fn with_status(status: Status, message: impl Into<String>) -> Self {
        ModelError {
            status,
            message: message.into(),
        }
    }
    pub fn warning(message: impl Into<String>) -> Self {
        Self::with_status(Status::Warning, message)
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self::with_status(Status::Discard, message)
    }
    pub fn fatal(message: impl Into<String>) -> Self {
        Self::with_status(Status::Fatal, message)
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}: {}", self.status, self.message)
    }
}

impl std::error::Error for ModelError {}

impl From<String> for ModelError {
    fn from(m: String) -> Self {
        ModelError::new(m)
    }
}

impl From<&str> for ModelError {
    fn from(m: &str) -> Self {
        ModelError::new(m)
    }
}

/// What a restored FMU state holds besides the model's own part, already
/// checked by the layer: every value within its variable's range and
/// finite, the experiment and the time as `fmi2SetupExperiment` and
/// `fmi2DoStep` would accept them.
#[derive(Clone, Copy, Debug)]
pub struct Restored<'a> {
    /// The values of the state, the parameters among them.
    pub store: &'a Store,
    /// The instance's time in the state.
    pub time: f64,
}

/// What [`CoSimModel::state_budget`] allows by default (bytes).
pub const DEFAULT_STATE_BUDGET: usize = 1 << 20;

/// What the host told `fmi2Instantiate`.
#[derive(Clone, Debug, PartialEq)]
pub struct InstanceContext {
    pub instance_name: String,
    /// `fmuResourceLocation` as given (a URI), if any.
    pub resource_location: Option<String>,
    pub visible: bool,
}

impl InstanceContext {
    /// The resources folder as a local path, for `file:` URIs
    /// (`file:///a/b`, `file:/a/b`, `file://localhost/a/b`, percent-decoded).
    pub fn resource_dir(&self) -> Option<PathBuf> {
        let loc = self.resource_location.as_deref()?;
        let rest = loc.strip_prefix("file:")?;
        let path = if let Some(r) = rest.strip_prefix("//") {
            // authority: empty or localhost
            let slash = r.find('/')?;
            let (auth, p) = r.split_at(slash);
            if !(auth.is_empty() || auth.eq_ignore_ascii_case("localhost")) {
                return None;
            }
            p
        } else {
            rest
        };
        Some(PathBuf::from(percent_decode(path)?))
    }
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// A co-simulation model. The layer owns the [`Store`] (all variable
/// values) and does everything FMI; the model only computes.
pub trait CoSimModel: Send + Sized + 'static {
    /// The typed handles of the model's variables, returned by
    /// [`CoSimModel::declare`].
    type Vars: Clone + Send + 'static;

    /// Version of the layout of what [`CoSimModel::save_state`] writes:
    /// increase it when the saved structs change, so that states saved by
    /// an older build are refused with a message instead of being misread.
    const STATE_LAYOUT: u32 = 1;

    /// Names, units, enumeration types, log categories, default experiment.
    fn info() -> ModelInfo;

    /// Declares every variable once: the single source of truth for the
    /// XML, the store layout, the Set/Get rules and the model's handles.
    fn declare(t: &mut Table) -> Self::Vars;

    /// A fresh model (at `fmi2Instantiate`) with the handles of
    /// [`CoSimModel::declare`].
    fn instantiate(ctx: &InstanceContext, vars: &Self::Vars) -> Self;

    /// At `fmi2ExitInitializationMode`: read parameters and start values,
    /// validate them (an `Err` naming the variable refuses the call with its
    /// status), compute the initial outputs.
    fn exit_initialization(&mut self, store: &mut Store, log: &Logger) -> Result<(), ModelError>;

    /// In initialization mode, before values are read after a set: update
    /// calculated outputs so `fmi2GetXXX` returns consistent values.
    fn update_in_initialization(
        &mut self,
        _store: &mut Store,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// After initialisation, before values are read when inputs or tunable
    /// parameters were set since the last step: recompute the outputs that
    /// depend on them directly (those declared with `depends_on`), so that
    /// `fmi2GetXXX` at a communication point returns outputs consistent
    /// with the inputs just set. Must not advance the model's state.
    fn update_outputs(&mut self, _store: &mut Store, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// One communication step from `t` to `t + h`; the inputs are in the
    /// store; must write the outputs.
    fn do_step(
        &mut self,
        store: &mut Store,
        t: f64,
        h: f64,
        log: &Logger,
    ) -> Result<(), ModelError>;

    /// At `fmi2Terminate`: report what is still pending (e.g. a condition
    /// that is still going on).
    fn terminate(&mut self, _store: &mut Store, _log: &Logger) {}

    /// Back to the just-instantiated state (the layer resets the store).
    fn reset(&mut self);

    /// Model-private state for `fmi2GetFMUstate` (the store is saved by the
    /// layer), written with [`StateWriter::put`].
    fn save_state(&self, w: &mut StateWriter) -> Result<(), ModelError>;

    /// Restores what `save_state` wrote (`fmi2SetFMUstate`). The bytes may
    /// be forged: check what was read as `exit_initialization` checks a
    /// configuration (the parameters in `restored.store` with the same
    /// checks, the configuration the model keeps equal to what they give)
    /// and as a step leaves the numbers (finite, consistent, at
    /// `restored.time`), and refuse with an error naming what is wrong.
    /// [`inspect`](crate::inspect) finds non-finite numbers and differences
    /// in any serde value. Decode everything (and [`StateReader::finish`])
    /// before changing `self`; should it be changed and then refused, the
    /// layer puts the model's previous state back (with this same
    /// function).
    fn load_state(&mut self, r: &mut StateReader, restored: &Restored) -> Result<(), ModelError>;

    /// The most heap memory (bytes) the model's part of a saved state may
    /// take when decoded, for the configuration `restored` holds: its
    /// sequences' elements and strings (see [`StateReader::get`]). A state
    /// needing more is refused before it is decoded further.
    fn state_budget(&self, _restored: &Restored) -> usize {
        DEFAULT_STATE_BUDGET
    }
}

/// The variable table of a model type and its handles.
pub fn declared<M: CoSimModel>() -> (Vec<Variable>, M::Vars) {
    let mut t = Table::new();
    let vars = M::declare(&mut t);
    (t.into_variables(), vars)
}

/// How far a communication point may lie from the instance's time (and a
/// step's end from `stopTime`, or a sample from a step's start) and still
/// count as the same instant: relative to the time's magnitude (from 1 s
/// up), so that a master's `t += h` over a long run stays within it. Every
/// FMU of this layer uses this one tolerance.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx(loc: Option<&str>) -> InstanceContext {
        InstanceContext {
            instance_name: "i".into(),
            resource_location: loc.map(Into::into),
            visible: false,
        }
    }

    #[test]
    fn resource_uri_to_path() {
        assert_eq!(
            ctx(Some("file:///a/b%20c/")).resource_dir(),
            Some(PathBuf::from("/a/b c/"))
        );
        assert_eq!(
            ctx(Some("file:/a/b")).resource_dir(),
            Some(PathBuf::from("/a/b"))
        );
        assert_eq!(
            ctx(Some("file://localhost/a")).resource_dir(),
            Some(PathBuf::from("/a"))
        );
        assert_eq!(ctx(Some("file://host/a")).resource_dir(), None);
        assert_eq!(ctx(Some("http://x/a")).resource_dir(), None);
        assert_eq!(ctx(None).resource_dir(), None);
    }
}
