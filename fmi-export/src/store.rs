//! The per-instance value store: one vector per FMI base type, indexed by
//! value reference, initialised from the start values of the variable
//! table. Models read and write it through the typed handles of their
//! [`Table`](crate::table::Table).

use serde::{Deserialize, Serialize};

use crate::table::{Boolean, Integer, Real, Reals, Str};
use crate::variables::{VarType, Variable};

/// The experiment set up by the host (`fmi2SetupExperiment`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

/// Values of all variables of one instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
                VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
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

    pub fn real(&self, h: Real) -> f64 {
        self.reals[h.vr() as usize]
    }
    pub fn set_real(&mut self, h: Real, v: f64) {
        self.reals[h.vr() as usize] = v;
    }
    /// The values of a block.
    pub fn reals(&self, b: Reals) -> &[f64] {
        &self.reals[b.range()]
    }
    /// Writes a block (`v` must have the block's length).
    pub fn set_reals(&mut self, b: Reals, v: &[f64]) {
        self.reals[b.range()].copy_from_slice(v);
    }
    /// A block of fixed length `N` as an array.
    pub fn reals_array<const N: usize>(&self, b: Reals) -> [f64; N] {
        let mut a = [0.0; N];
        a.copy_from_slice(self.reals(b));
        a
    }
    pub fn integer(&self, h: Integer) -> i32 {
        self.integers[h.vr() as usize]
    }
    pub fn set_integer(&mut self, h: Integer, v: i32) {
        self.integers[h.vr() as usize] = v;
    }
    pub fn boolean(&self, h: Boolean) -> bool {
        self.booleans[h.vr() as usize]
    }
    pub fn set_boolean(&mut self, h: Boolean, v: bool) {
        self.booleans[h.vr() as usize] = v;
    }
    pub fn string(&self, h: Str) -> &str {
        &self.strings[h.vr() as usize]
    }
    pub fn set_string(&mut self, h: Str, v: impl Into<String>) {
        self.strings[h.vr() as usize] = v.into();
    }
    /// Start time, stop time and tolerance from `fmi2SetupExperiment`.
    /// The value reference and value of the first Real that is not finite
    /// (what the layer refuses after initialisation and after a step).
    pub fn first_non_finite_real(&self) -> Option<(u32, f64)> {
        let i = self.reals.iter().position(|x| !x.is_finite())?;
        Some((i as u32, self.reals[i]))
    }
    pub fn experiment(&self) -> Experiment {
        self.experiment
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Table;
    use crate::variables::*;

    #[test]
    fn start_values_and_accessors() {
        let mut t = Table::new();
        let b = t.real(real("b").output());
        let a = t.real(real("a").parameter().start(2.5));
        let i = t.integer(integer("i").parameter().start(-3));
        let e = t.integer(enumeration("e", "E").parameter().start(2));
        let f = t.boolean(boolean("f").input().start(true));
        let s = t.string(string("s").parameter().start("hi"));
        let q = t.reals([
            real("q1").parameter().start(1.0),
            real("q2").parameter().start(2.0),
        ]);
        let mut st = Store::from_table(t.variables());
        assert_eq!((st.real(b), st.real(a)), (0.0, 2.5));
        assert_eq!((st.integer(i), st.integer(e)), (-3, 2));
        assert!(st.boolean(f));
        assert_eq!(st.string(s), "hi");
        assert_eq!(st.reals_array::<2>(q), [1.0, 2.0]);
        st.set_real(b, 7.0);
        st.set_integer(i, 4);
        st.set_boolean(f, false);
        st.set_string(s, "ho");
        st.set_reals(q, &[3.0, 4.0]);
        assert_eq!(
            (st.real(b), st.integer(i), st.boolean(f), st.string(s)),
            (7.0, 4, false, "ho")
        );
        assert_eq!(st.reals(q), &[3.0, 4.0]);
    }
}
