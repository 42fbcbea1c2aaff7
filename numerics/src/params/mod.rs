//! Named parameters of a model, declared once with their kind, unit,
//! default, rule and description: the struct, its `Default`, its checks and
//! a table of its fields that tools (an FMU's variable table, a report)
//! iterate over, so that no parameter list is ever written out twice.
//!
//! A field is a real number, a fixed-length array of reals (one parameter
//! with its elements), an integer, a Boolean, one of the items of a
//! [`Choice`] (an enumeration whose items come from the Rust enum itself)
//! or a nested group of fields. Code refers to a field by its
//! [`FieldId`] (`Pendulum::l`, `Config::weights.at(2)`,
//! `Config::body.then(Pendulum::l)`), never by its name: the name is
//! written once, in the declaration, and errors that name fields
//! ([`Explain`]) are worded by whoever knows how its users spell them
//! ([`Names`]).
//!
//! ```
//! use mbs_numerics::parameters;
//! use mbs_numerics::params::{Fields, Rule, Value};
//! parameters! {
//!     /// A pendulum.
//!     pub struct Pendulum {
//!         /// Length (m).
//!         l: "l", "m", Positive, 1.0, "Length of the rod";
//!         /// Damping (N.s/m).
//!         d: "d", "N.s/m", NonNegative, 0.0, "Viscous damping";
//!         /// Weights of the two coordinates.
//!         w: [f64; 2] = reals("w", "", NonNegative, [1.0, 2.0], "Weights");
//!         /// Integration steps per sample.
//!         steps: usize = integer("steps", 1, "Steps per sample", range(1, 10));
//!     }
//! }
//! let mut p = Pendulum::default();
//! assert_eq!(Pendulum::FIELDS[0].name, "l");
//! p.l = -1.0;
//! let e = p.validate().unwrap_err();
//! assert_eq!(e.field, Pendulum::l);
//! assert_eq!(e.to_string(), "parameter 'l': must be a positive finite number, got -1");
//! p.l = 1.0;
//! p.w[1] = -2.0;
//! assert_eq!(p.validate().unwrap_err().field, Pendulum::w.at(1));
//! match p.get(Pendulum::w) {
//!     Some(Value::Reals(w)) => assert_eq!(w, [1.0, -2.0]),
//!     _ => unreachable!("w is an array"),
//! }
//! ```

mod check;
mod choice;
mod declare;
mod id;
mod names;
mod report;
mod table;
#[cfg(test)]
mod tests;
mod value;

pub use check::{element_name, FieldError, FieldProblem};
pub use choice::{Choice, ChoiceType, Item};
pub use declare::RealArray;
pub use id::FieldId;
pub use names::{Explain, Names, TableNames};
pub use report::Output;
pub use table::{leaf, leaves, Leaf};
pub use value::{ChoiceSlot, IntegerSlot, Slot, Value};

/// What values a Real parameter may take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// A positive finite number.
    Positive,
    /// A finite number >= 0.
    NonNegative,
    /// Any finite number.
    Finite,
}

impl Rule {
    /// Whether `v` is admissible.
    pub fn admits(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Rule::Positive => v > 0.0,
                Rule::NonNegative => v >= 0.0,
                Rule::Finite => true,
            }
    }

    /// What the rule asks for, for messages.
    pub fn wording(self) -> &'static str {
        match self {
            Rule::Positive => "a positive finite number",
            Rule::NonNegative => "a finite number >= 0",
            Rule::Finite => "a finite number",
        }
    }
}

/// An admissible range `[min, max]` beside a field's rule, where the range
/// is known without the other fields (tools can show it, an FMU declares it
/// as `min`/`max`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range<T> {
    pub min: T,
    pub max: T,
}

impl<T: PartialOrd + Copy> Range<T> {
    /// Whether `v` lies in the range.
    pub fn admits(&self, v: T) -> bool {
        v >= self.min && v <= self.max
    }
}

/// What a field holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spec {
    /// A real number with its unit (`""`: none, otherwise in the FMI unit
    /// notation, `m/s2`, `N.s/m`).
    Real {
        unit: &'static str,
        rule: Rule,
        range: Option<Range<f64>>,
    },
    /// A fixed-length array of `len` reals: one parameter (every element
    /// with the unit, the rule and the range).
    Reals {
        unit: &'static str,
        rule: Rule,
        len: usize,
        range: Option<Range<f64>>,
    },
    /// An integer.
    Integer {
        range: Option<Range<i32>>,
    },
    /// A seed: any 32-bit pattern (an `i32` whose bits are the seed), so a
    /// standard with unsigned types can show it unsigned.
    Seed,
    Boolean,
    /// One of the items of a choice type.
    Choice(&'static ChoiceType),
    /// A nested struct of fields; a non-empty `note` is appended to the
    /// descriptions of its fields (e.g. "the controller's model").
    Group {
        note: &'static str,
        fields: &'static [Meta],
    },
}

/// A field as the table describes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Meta {
    /// The name users see (empty for a group).
    pub name: &'static str,
    pub description: &'static str,
    pub spec: Spec,
}

/// How to reach one field of `S` (generated by [`parameters!`](crate::parameters)).
pub struct Access<S> {
    pub value: for<'a> fn(&'a S) -> Value<'a>,
    pub slot: for<'a> fn(&'a mut S) -> Slot<'a>,
}

/// A struct of named parameters (see [`parameters!`](crate::parameters)).
pub trait Fields: Sized + 'static {
    /// The fields in declaration order.
    const FIELDS: &'static [Meta];
    /// How to reach them, in the same order.
    const ACCESS: &'static [Access<Self>];

    /// Refuse values outside their rule or range, naming the first such
    /// field (in declaration order).
    fn validate(&self) -> Result<(), FieldError> {
        check::validate(self)
    }

    /// The value of a field (`None`: no such field).
    fn get(&self, id: FieldId) -> Option<Value<'_>> {
        value_at(self, id.path())
    }

    /// The value of a field, to be written.
    fn slot(&mut self, id: FieldId) -> Option<Slot<'_>> {
        slot_at(self, id.path())
    }

    /// The fields that hold values, in declaration order (groups
    /// flattened).
    fn leaves() -> Vec<Leaf> {
        leaves(Self::FIELDS)
    }
}

/// A parameter struct of any type (for nested groups).
pub trait AnyFields {
    /// The fields in declaration order.
    fn table(&self) -> &'static [Meta];
    /// The value of the `i`-th field.
    fn value_of(&self, i: usize) -> Value<'_>;
    /// The `i`-th field, to be written.
    fn slot_of(&mut self, i: usize) -> Slot<'_>;
}

impl<T: Fields> AnyFields for T {
    fn table(&self) -> &'static [Meta] {
        T::FIELDS
    }
    fn value_of(&self, i: usize) -> Value<'_> {
        (T::ACCESS[i].value)(self)
    }
    fn slot_of(&mut self, i: usize) -> Slot<'_> {
        (T::ACCESS[i].slot)(self)
    }
}

fn value_at<'a>(s: &'a dyn AnyFields, path: &[u8]) -> Option<Value<'a>> {
    let (&i, rest) = path.split_first()?;
    if i as usize >= s.table().len() {
        return None;
    }
    match (s.value_of(i as usize), rest.is_empty()) {
        (v, true) => Some(v),
        (Value::Group(g), false) => value_at(g, rest),
        _ => None,
    }
}

fn slot_at<'a>(s: &'a mut dyn AnyFields, path: &[u8]) -> Option<Slot<'a>> {
    let (&i, rest) = path.split_first()?;
    if i as usize >= s.table().len() {
        return None;
    }
    match (s.slot_of(i as usize), rest.is_empty()) {
        (v, true) => Some(v),
        (Slot::Group(g), false) => slot_at(g, rest),
        _ => None,
    }
}
