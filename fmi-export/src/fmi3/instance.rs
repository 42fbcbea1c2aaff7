//! One FMI 3.0 instance: the FMI 2.0 [`Instance`] (model, store, logger,
//! FMU states) driven through the FMI 3.0 state machine and the FMI 3.0
//! view of the table. The shared instance keeps its own state in step
//! (Step Mode is its StepComplete), so the per-variable set rules, the
//! refresh of outputs and the saved states are the same code for both
//! standards.

use std::ffi::CString;

use super::abi::Incoming;
use super::access::{self, Slot};
use super::model_variables::ModelVariables;
use super::state_machine::{after_failure, State};
use crate::instance::{Failure, Instance, Outcome};
use crate::model::{CoSimModel, Status};
use crate::state_machine::State as State2;
use crate::variables::Kind;

/// Tag at the start of every FMI 3.0 instance (distinct from FMI 2.0's,
/// so an instance of one standard passed to the other's functions is
/// refused).
pub(crate) const INSTANCE3_MAGIC: u64 = 0x5453_4e49_3349_4d46;

pub(crate) struct Instance3<M: CoSimModel> {
    pub magic: u64,
    pub inner: Instance<M>,
    pub state: State,
    pub view: ModelVariables,
    /// Keeps the strings returned by `fmi3GetString` alive until the next call.
    pub string_buf: Vec<CString>,
}

/// The FMI 3.0 state of a restored FMI 2.0 state-machine state.
fn of_inner(s: State2) -> State {
    match s {
        State2::Instantiated => State::Instantiated,
        State2::InitializationMode => State::InitializationMode,
        State2::StepComplete | State2::StepFailed | State2::StepCanceled => State::StepMode,
        State2::Terminated | State2::Error => State::Terminated,
        State2::Fatal => State::Fatal,
    }
}

impl<M: CoSimModel> Instance3<M> {
    pub fn new(mut inner: Instance<M>, view: ModelVariables) -> Self {
        inner.prefix = "fmi3";
        Instance3 {
            magic: INSTANCE3_MAGIC,
            inner,
            state: State::Instantiated,
            view,
            string_buf: Vec::new(),
        }
    }

    /// After a failed call with `status` (Error or Fatal).
    pub fn fail(&mut self, fatal: bool) {
        self.state = after_failure(self.state, fatal);
        self.inner.state = if self.state == State::Fatal {
            State2::Fatal
        } else {
            State2::Error
        };
    }

    pub fn enter_initialization(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        self.inner.setup_experiment(tolerance, start, stop)?;
        let s = self.inner.enter_initialization()?;
        self.state = State::InitializationMode;
        Ok(s)
    }

    pub fn exit_initialization(&mut self) -> Outcome {
        let s = self.inner.exit_initialization()?;
        self.state = State::StepMode;
        Ok(s)
    }

    pub fn terminate(&mut self) -> Outcome {
        let s = self.inner.terminate()?;
        self.state = State::Terminated;
        Ok(s)
    }

    pub fn reset(&mut self) -> Outcome {
        let s = self.inner.reset()?;
        self.state = State::Instantiated;
        Ok(s)
    }

    /// A step; a discarded step leaves the instance in Step Mode at the
    /// time it had (FMI 3.0 has no StepFailed).
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        let r = self.inner.do_step(t, h);
        if self.inner.state == State2::StepFailed {
            self.inner.state = State2::StepComplete;
        }
        r
    }

    pub fn restore(&mut self, bytes: &[u8]) -> Outcome {
        let s = self.inner.restore(bytes)?;
        self.state = of_inner(self.inner.state);
        Ok(s)
    }

    /// Checks a get/set of `function` (`access`: its type family) on `vrs`
    /// with `n_values` values.
    pub fn check(
        &self,
        function: &str,
        access: &str,
        vrs: &[u32],
        n_values: usize,
    ) -> Result<(), Failure> {
        access::check(
            &self.view,
            &self.inner.model_identifier,
            function,
            access,
            vrs,
            n_values,
        )
        .map_err(Failure::error)
    }

    /// Reads the values of `vrs` (checked) through `put`, in call order.
    pub fn get(&mut self, vrs: &[u32], mut put: impl FnMut(usize, Slot, &Instance<M>)) -> Outcome {
        self.inner.refresh()?;
        let vars = self.inner.vars();
        for (k, slot) in access::slots(&self.view, vars, vrs).enumerate() {
            put(k, slot, &self.inner);
        }
        Ok(Status::Ok)
    }

    /// Writes `value(k)` for the `k`-th value of `vrs` (checked): every
    /// value is checked first, nothing is written unless all are fine.
    pub fn set(&mut self, vrs: &[u32], value: impl Fn(usize) -> Incoming) -> Outcome {
        for (k, slot) in access::slots(&self.view, &self.inner.vars, vrs).enumerate() {
            let Slot::Store { kind, index, table } = slot else {
                return Err(Failure::error(
                    "'time' is the independent variable and cannot be set",
                ));
            };
            let vr = index as u32;
            let r = match value(k) {
                Incoming::Real(x) => self.inner.check_real(vr, x),
                Incoming::Integer(x) => self.inner.check_integer(vr, x),
                Incoming::Seed(x) => match u32::try_from(x) {
                    Ok(bits) => self.inner.check_integer(vr, i64::from(bits as i32)),
                    Err(_) => Err(Failure::error(format!(
                        "'{}' = {x} is outside its range [0, {}]: the seed has 32 bits",
                        self.inner.vars[table].name,
                        u32::MAX
                    ))),
                },
                Incoming::Boolean(_) => self.inner.check_other(kind, vr),
            };
            // Name the array element, as FMI 3.0 has no name for it.
            r.map_err(|mut f| {
                if let Some(v) = self.view.containing(table).filter(|v| v.array) {
                    let first = v.elements.as_ref().map_or(0, |r| r.start);
                    f.message = format!(
                        "{} (element {} of the array '{}')",
                        f.message,
                        table - first + 1,
                        v.name
                    );
                }
                f
            })?;
        }
        for (k, slot) in access::slots(&self.view, &self.inner.vars, vrs).enumerate() {
            let Slot::Store { kind, index, .. } = slot else {
                continue;
            };
            let store = &mut self.inner.store;
            match (kind, value(k)) {
                (Kind::Real, Incoming::Real(x)) => store.reals[index] = x,
                // In range: checked above.
                (Kind::Integer, Incoming::Integer(x)) => store.integers[index] = x as i32,
                // The same bits (checked above to fit in 32).
                (Kind::Integer, Incoming::Seed(x)) => store.integers[index] = x as u32 as i32,
                (Kind::Boolean, Incoming::Boolean(b)) => store.booleans[index] = b,
                _ => {}
            }
        }
        self.inner.mark_set();
        Ok(Status::Ok)
    }
}
