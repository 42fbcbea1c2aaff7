//! The variable table of a model, declared once: each variable is added
//! with its builder chain ([`crate::variables`]), the table assigns the
//! next value reference of its base type and hands back a typed handle that
//! the model uses to read and write the value in the [`Store`](crate::Store).
//!
//! ```
//! use fmi_export::table::Table;
//! use fmi_export::variables::*;
//! let mut t = Table::new();
//! let u = t.real(real("u").input().start(0.0));
//! let y = t.reals((0..3).map(|i| real(format!("y[{}]", i + 1)).output()));
//! let on = t.boolean(boolean("on").parameter().start(true));
//! assert_eq!((u.vr(), y.at(0).vr(), y.len(), on.vr()), (0, 1, 3, 0));
//! assert_eq!(t.variables().len(), 5);
//! ```
//!
//! A model declares its handles in one struct, built by one function that
//! is the single source of truth for the XML, the store layout and the
//! model code (see [`crate::CoSimModel::declare`]).

use crate::variables::{Kind, Variable};

/// A Real variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Real(u32);

/// An Integer (or Enumeration) variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Integer(u32);

/// A Boolean variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Boolean(u32);

/// A String variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Str(u32);

/// Consecutive Real variables (a vector such as `Q_LQR[1..12]`, or a block
/// of outputs written at once).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Reals {
    first: u32,
    len: u32,
}

macro_rules! value_reference {
    ($($t:ty),*) => {$(
        impl $t {
            /// The value reference.
            pub fn vr(self) -> u32 {
                self.0
            }
        }
    )*};
}
value_reference!(Real, Integer, Boolean, Str);

impl Reals {
    /// Number of variables.
    pub fn len(self) -> usize {
        self.len as usize
    }
    /// Whether the block is empty.
    pub fn is_empty(self) -> bool {
        self.len == 0
    }
    /// The `i`-th variable (0-based); panics outside the block.
    pub fn at(self, i: usize) -> Real {
        assert!(
            i < self.len as usize,
            "index {i} outside a block of {}",
            self.len
        );
        Real(self.first + i as u32)
    }
    /// The value references `first .. first + len`.
    pub(crate) fn range(self) -> std::ops::Range<usize> {
        self.first as usize..(self.first + self.len) as usize
    }
}

/// The variables of a model in declaration order, with value references
/// assigned per base type.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    vars: Vec<Variable>,
    next: [u32; 4],
}

fn slot(kind: Kind) -> usize {
    match kind {
        Kind::Real => 0,
        Kind::Integer => 1,
        Kind::Boolean => 2,
        Kind::String => 3,
    }
}

impl Table {
    pub fn new() -> Self {
        Self::default()
    }

    fn add(&mut self, mut v: Variable, kind: Kind) -> u32 {
        assert_eq!(
            v.kind(),
            kind,
            "variable '{}' is declared as {:?} but added as {kind:?}",
            v.name,
            v.kind()
        );
        let vr = self.next[slot(kind)];
        self.next[slot(kind)] += 1;
        v.vr = vr;
        self.vars.push(v);
        vr
    }

    /// Adds a Real variable.
    pub fn real(&mut self, v: Variable) -> Real {
        Real(self.add(v, Kind::Real))
    }
    /// Adds an Integer or Enumeration variable.
    pub fn integer(&mut self, v: Variable) -> Integer {
        Integer(self.add(v, Kind::Integer))
    }
    /// Adds a Boolean variable.
    pub fn boolean(&mut self, v: Variable) -> Boolean {
        Boolean(self.add(v, Kind::Boolean))
    }
    /// Adds a String variable.
    pub fn string(&mut self, v: Variable) -> Str {
        Str(self.add(v, Kind::String))
    }
    /// Adds Real variables with consecutive value references.
    pub fn reals(&mut self, vs: impl IntoIterator<Item = Variable>) -> Reals {
        let first = self.next[slot(Kind::Real)];
        let mut len = 0;
        for v in vs {
            self.add(v, Kind::Real);
            len += 1;
        }
        Reals { first, len }
    }

    /// The variables in declaration order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variables, consuming the table.
    pub fn into_variables(self) -> Vec<Variable> {
        self.vars
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::*;

    #[test]
    fn value_references_are_per_type_and_contiguous() {
        let mut t = Table::new();
        let a = t.real(real("a").output());
        let i = t.integer(integer("i").parameter().start(1));
        let e = t.integer(enumeration("e", "E").parameter().start(0));
        let b = t.reals([real("b1").output(), real("b2").output()]);
        let f = t.boolean(boolean("f").output());
        let s = t.string(string("s").parameter().start(""));
        assert_eq!((a.vr(), i.vr(), e.vr(), f.vr(), s.vr()), (0, 0, 1, 0, 0));
        assert_eq!((b.at(0).vr(), b.at(1).vr(), b.len()), (1, 2, 2));
        assert_eq!(validate_table(t.variables()), Ok(()));
        assert_eq!(t.variables()[3].name, "b1");
    }

    #[test]
    #[should_panic(expected = "variable 'x' is declared as Boolean but added as Real")]
    fn kind_mismatch_panics() {
        Table::new().real(boolean("x").output());
    }

    #[test]
    #[should_panic(expected = "index 2 outside a block of 2")]
    fn block_bounds_checked() {
        let mut t = Table::new();
        t.reals([real("a").output(), real("b").output()]).at(2);
    }
}
