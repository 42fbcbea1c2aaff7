//! The per-instance value store: one vector per FMI type, indexed by value
//! reference, initialised from the start values of the variable table.
//!
//! Accessors panic on an unknown value reference: that is a bug in the
//! model, and the layer turns the panic into `fmi2Error`.

use crate::variables::{VarType, Variable};

/// The experiment set up by the host (`fmi2SetupExperiment`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// Values of all variables of one instance.
#[derive(Clone, Debug, PartialEq)]
pub struct Store {
    pub(crate) reals: Vec<f64>,
    pub(crate) integers: Vec<i32>,
    pub(crate) booleans: Vec<bool>,
    pub(crate) strings: Vec<String>,
    pub(crate) experiment: Experiment,
}

impl Store {
    /// A store holding the start values (0 / false / "" where none).
    /// Expects a validated table (contiguous value references).
    pub fn from_table(vars: &[Variable]) -> Store {
        let mut s = Store {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            strings: Vec::new(),
            experiment: Experiment {
                start_time: 0.0,
                stop_time: None,
                tolerance: None,
            },
        };
        fn put<T: Clone>(v: &mut Vec<T>, vr: u32, x: T, fill: T) {
            let i = vr as usize;
            if v.len() <= i {
                v.resize(i + 1, fill);
            }
            v[i] = x;
        }
        for var in vars {
            match &var.ty {
                VarType::Real { start, .. } => put(&mut s.reals, var.vr, start.unwrap_or(0.0), 0.0),
                VarType::Integer { start, .. } => {
                    put(&mut s.integers, var.vr, start.unwrap_or(0), 0)
                }
                VarType::Boolean { start } => {
                    put(&mut s.booleans, var.vr, start.unwrap_or(false), false)
                }
                VarType::String { start } => put(
                    &mut s.strings,
                    var.vr,
                    start.clone().unwrap_or_default(),
                    String::new(),
                ),
            }
        }
        s
    }

    pub fn real(&self, vr: u32) -> f64 {
        self.reals[vr as usize]
    }
    pub fn set_real(&mut self, vr: u32, v: f64) {
        self.reals[vr as usize] = v;
    }
    pub fn integer(&self, vr: u32) -> i32 {
        self.integers[vr as usize]
    }
    pub fn set_integer(&mut self, vr: u32, v: i32) {
        self.integers[vr as usize] = v;
    }
    pub fn boolean(&self, vr: u32) -> bool {
        self.booleans[vr as usize]
    }
    pub fn set_boolean(&mut self, vr: u32, v: bool) {
        self.booleans[vr as usize] = v;
    }
    pub fn string(&self, vr: u32) -> &str {
        &self.strings[vr as usize]
    }
    pub fn set_string(&mut self, vr: u32, v: impl Into<String>) {
        self.strings[vr as usize] = v.into();
    }
    /// All Reals, indexed by value reference.
    pub fn reals(&self) -> &[f64] {
        &self.reals
    }
    /// All Reals, mutable (e.g. to write a block of outputs at once).
    pub fn reals_mut(&mut self) -> &mut [f64] {
        &mut self.reals
    }
    pub fn integers(&self) -> &[i32] {
        &self.integers
    }
    pub fn booleans(&self) -> &[bool] {
        &self.booleans
    }
    pub fn strings(&self) -> &[String] {
        &self.strings
    }
    /// Start time, stop time and tolerance from `fmi2SetupExperiment`.
    pub fn experiment(&self) -> Experiment {
        self.experiment
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::*;

    #[test]
    fn start_values_and_accessors() {
        let vars = vec![
            real("a", 1).parameter().start(2.5),
            real("b", 0).output(),
            integer("i", 0).parameter().start(-3),
            boolean("f", 0).input().start(true),
            string("s", 0).parameter().start("hi"),
        ];
        let mut s = Store::from_table(&vars);
        assert_eq!(s.reals(), &[0.0, 2.5]);
        assert_eq!(s.integer(0), -3);
        assert!(s.boolean(0));
        assert_eq!(s.string(0), "hi");
        s.set_real(0, 7.0);
        s.set_integer(0, 4);
        s.set_boolean(0, false);
        s.set_string(0, "ho");
        assert_eq!(
            (s.real(0), s.integer(0), s.boolean(0), s.string(0)),
            (7.0, 4, false, "ho")
        );
    }
}
