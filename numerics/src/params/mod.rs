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

mod choice;
mod declare;
mod report;

pub use choice::{Choice, ChoiceType, Item};
pub use declare::RealArray;
pub use report::Output;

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

/// Where a value lives in a parameter struct: the field indices from the
/// struct down through its groups, and for an array the element.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct FieldId {
    path: [u8; FieldId::MAX_DEPTH],
    depth: u8,
    /// `u16::MAX`: the whole field.
    element: u16,
}

impl FieldId {
    /// Groups nest at most this deep.
    pub const MAX_DEPTH: usize = 4;
    const WHOLE: u16 = u16::MAX;

    /// The `i`-th field of a struct.
    pub const fn field(i: usize) -> Self {
        assert!(i < 256, "at most 256 fields per struct");
        let mut path = [0; Self::MAX_DEPTH];
        path[0] = i as u8;
        FieldId {
            path,
            depth: 1,
            element: Self::WHOLE,
        }
    }

    /// `inner`, a field of the group `self`, seen from `self`'s struct.
    pub const fn then(self, inner: FieldId) -> Self {
        assert!(
            self.element == Self::WHOLE,
            "an array element has no fields"
        );
        let depth = self.depth as usize + inner.depth as usize;
        assert!(depth <= Self::MAX_DEPTH, "groups nested too deep");
        let mut path = self.path;
        let mut i = 0;
        while i < inner.depth as usize {
            path[self.depth as usize + i] = inner.path[i];
            i += 1;
        }
        FieldId {
            path,
            depth: depth as u8,
            element: inner.element,
        }
    }

    /// Element `e` (0-based) of an array field.
    pub const fn at(self, e: usize) -> Self {
        assert!(e < Self::WHOLE as usize, "array too long");
        FieldId {
            element: e as u16,
            ..self
        }
    }

    /// The field without its element.
    pub const fn whole(self) -> Self {
        FieldId {
            element: Self::WHOLE,
            ..self
        }
    }

    /// Field indices from the root struct down.
    pub fn path(&self) -> &[u8] {
        &self.path[..self.depth as usize]
    }

    /// The element of an array field, if one.
    pub fn element(&self) -> Option<usize> {
        (self.element != Self::WHOLE).then_some(self.element as usize)
    }
}

impl std::fmt::Debug for FieldId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FieldId{:?}", self.path())?;
        match self.element() {
            Some(e) => write!(f, "[{e}]"),
            None => Ok(()),
        }
    }
}

/// A field's value, read.
#[derive(Clone, Copy)]
pub enum Value<'a> {
    Real(f64),
    Reals(&'a [f64]),
    Integer(i64),
    Boolean(bool),
    /// The item's index in its [`ChoiceType`].
    Choice(usize),
    Group(&'a dyn AnyFields),
}

/// A field's value, to be written.
pub enum Slot<'a> {
    Real(&'a mut f64),
    Reals(&'a mut [f64]),
    Integer(&'a mut dyn IntegerSlot),
    Boolean(&'a mut bool),
    Choice(&'a mut dyn ChoiceSlot),
    Group(&'a mut dyn AnyFields),
}

/// An integer field of any integer type.
pub trait IntegerSlot {
    fn get(&self) -> i64;
    /// `false` (and unchanged) when `v` does not fit the type.
    fn set(&mut self, v: i64) -> bool;
}

macro_rules! integer_slot {
    ($($t:ty),*) => {$(
        impl IntegerSlot for $t {
            fn get(&self) -> i64 {
                i64::try_from(*self).unwrap_or(i64::MAX)
            }
            fn set(&mut self, v: i64) -> bool {
                <$t>::try_from(v).map(|x| *self = x).is_ok()
            }
        }
    )*};
}
integer_slot!(i32, i64, u32, u64, usize);

/// A choice field of any [`Choice`] type.
pub trait ChoiceSlot {
    /// The index of the item.
    fn item(&self) -> usize;
    /// `false` (and unchanged) when `i` is not an item's index.
    fn set_item(&mut self, i: usize) -> bool;
}

impl<T: Choice> ChoiceSlot for T {
    fn item(&self) -> usize {
        Choice::index(*self)
    }
    fn set_item(&mut self, i: usize) -> bool {
        T::from_index(i).map(|c| *self = c).is_some()
    }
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
        validate(self)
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

/// A field that holds a value, found in a table with its groups
/// flattened.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leaf {
    pub id: FieldId,
    pub meta: &'static Meta,
    /// The note of the innermost enclosing group that has one (`""`: none).
    pub note: &'static str,
}

/// The fields of `fields` that hold values, depth first.
pub fn leaves(fields: &'static [Meta]) -> Vec<Leaf> {
    fn walk(fields: &'static [Meta], at: Option<FieldId>, note: &'static str, out: &mut Vec<Leaf>) {
        for (i, meta) in fields.iter().enumerate() {
            let id = match at {
                Some(g) => g.then(FieldId::field(i)),
                None => FieldId::field(i),
            };
            match meta.spec {
                Spec::Group { note: n, fields } => {
                    walk(fields, Some(id), if n.is_empty() { note } else { n }, out)
                }
                _ => out.push(Leaf { id, meta, note }),
            }
        }
    }
    let mut out = Vec::new();
    walk(fields, None, "", &mut out);
    out
}

/// The field `id` of the table `fields` (`None`: no such field, or a group).
pub fn leaf(fields: &'static [Meta], id: FieldId) -> Option<Leaf> {
    leaves(fields).into_iter().find(|l| l.id == id.whole())
}

/// Why a value is refused by its field's declaration.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FieldProblem {
    #[error("must be {}, got {value}", .rule.wording())]
    Rule { rule: Rule, value: f64 },
    #[error("must be within [{min}, {max}], got {value}")]
    Range { min: f64, max: f64, value: f64 },
}

/// A field whose value its declaration refuses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldError {
    pub field: FieldId,
    /// The field's name in its table.
    pub name: &'static str,
    pub problem: FieldProblem,
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = element_name(self.name, self.field.element());
        write!(f, "parameter '{name}': {}", self.problem)
    }
}

impl std::error::Error for FieldError {}

/// `name[e + 1]` for element `e`: arrays are shown 1-based, as FMI and
/// Modelica number them.
pub fn element_name(name: &str, element: Option<usize>) -> String {
    match element {
        Some(e) => format!("{name}[{}]", e + 1),
        None => name.to_owned(),
    }
}

fn check(meta: &Meta, id: FieldId, value: Value<'_>) -> Result<(), FieldError> {
    let refuse = |id, problem| {
        Err(FieldError {
            field: id,
            name: meta.name,
            problem,
        })
    };
    let real = |id, rule: Rule, range: Option<Range<f64>>, v: f64| {
        if !rule.admits(v) {
            return refuse(id, FieldProblem::Rule { rule, value: v });
        }
        match range {
            Some(r) if !r.admits(v) => refuse(
                id,
                FieldProblem::Range {
                    min: r.min,
                    max: r.max,
                    value: v,
                },
            ),
            _ => Ok(()),
        }
    };
    match (meta.spec, value) {
        (Spec::Real { rule, range, .. }, Value::Real(v)) => real(id, rule, range, v),
        (Spec::Reals { rule, range, .. }, Value::Reals(vs)) => vs
            .iter()
            .enumerate()
            .try_for_each(|(e, &v)| real(id.at(e), rule, range, v)),
        (Spec::Integer { range: Some(r) }, Value::Integer(v))
            if !(v >= i64::from(r.min) && v <= i64::from(r.max)) =>
        {
            refuse(
                id,
                FieldProblem::Range {
                    min: r.min.into(),
                    max: r.max.into(),
                    value: v as f64,
                },
            )
        }
        _ => Ok(()),
    }
}

fn validate<S: Fields>(s: &S) -> Result<(), FieldError> {
    for leaf in S::leaves() {
        let v = s.get(leaf.id).expect("a leaf of the table has a value");
        check(leaf.meta, leaf.id, v)?;
    }
    Ok(())
}

/// How messages spell fields and choices: an FMU layer spells them as its
/// variables are named, [`TableNames`] as the table declares them.
pub trait Names {
    /// The name of a field (an array element included).
    fn field(&self, id: FieldId) -> String;
    /// An item of the choice field `id`, as users set it.
    fn choice(&self, id: FieldId, index: usize) -> String;
}

/// Names as the table declares them; choices by their item names.
#[derive(Clone, Copy, Debug)]
pub struct TableNames(pub &'static [Meta]);

impl Names for TableNames {
    fn field(&self, id: FieldId) -> String {
        match leaf(self.0, id) {
            Some(l) => element_name(l.meta.name, id.element()),
            None => format!("{id:?}"),
        }
    }
    fn choice(&self, id: FieldId, index: usize) -> String {
        match leaf(self.0, id).map(|l| l.meta.spec) {
            Some(Spec::Choice(t)) => t.items.get(index).map_or("?", |i| i.name).to_owned(),
            _ => index.to_string(),
        }
    }
}

/// An error about fields, worded with the names of a [`Names`].
pub trait Explain {
    /// The fields at fault, the most to blame first (empty: none in
    /// particular).
    fn fields(&self) -> Vec<FieldId>;

    /// Why, naming other fields through `names`.
    fn explain(&self, names: &dyn Names) -> String;

    /// `parameter 'a, b': why`.
    fn message(&self, names: &dyn Names) -> String {
        let why = self.explain(names);
        let fields: Vec<String> = self.fields().into_iter().map(|f| names.field(f)).collect();
        if fields.is_empty() {
            why
        } else {
            format!("parameter '{}': {why}", fields.join(", "))
        }
    }
}

impl Explain for FieldError {
    fn fields(&self) -> Vec<FieldId> {
        vec![self.field]
    }
    fn explain(&self, _: &dyn Names) -> String {
        self.problem.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::choice! {
        /// A test choice.
        pub enum Colour as "Colour", "A colour" {
            Red = "red", "The first";
            Green = "green", "The second";
        }
    }

    crate::parameters! {
        /// Nested test parameters.
        #[derive(Copy)]
        pub struct Inner {
            x: "x", "m", Finite, 3.0, "inner";
        }
    }

    crate::parameters! {
        /// Test parameters.
        #[derive(Copy)]
        pub struct Sample {
            a: "a", "m", Positive, 2.0, "first";
            b: "b_name", "", NonNegative, 0.0, "second";
            c: "c", "rad", Finite, -1.0, "third";
            w: [f64; 3] = reals("w", "", NonNegative, [1.0, 2.0, 3.0], "weights");
            n: usize = integer("n", 2, "count", range(1, 5));
            on: bool = boolean("on", true, "switch");
            colour: Colour = choice("colour", Colour::Green, "which");
            inner: Inner = group("nested");
            r: f64 = real("r", "s", Positive, 0.5, "ranged", range(0.1, 1.0));
            t0: f64 = internal(7.0);
        }
    }

    #[test]
    fn defaults_fields_and_checks() {
        let s = Sample::default();
        assert_eq!(
            (s.a, s.b, s.c, s.w, s.n, s.on),
            (2.0, 0.0, -1.0, [1.0, 2.0, 3.0], 2, true)
        );
        assert_eq!(
            (s.colour, s.inner.x, s.r, s.t0),
            (Colour::Green, 3.0, 0.5, 7.0)
        );
        let names: Vec<_> = Sample::leaves().iter().map(|l| l.meta.name).collect();
        assert_eq!(
            names,
            ["a", "b_name", "c", "w", "n", "on", "colour", "x", "r"]
        );
        assert_eq!(
            Sample::FIELDS.len(),
            9,
            "internal fields are not in the table"
        );
        assert_eq!(s.validate(), Ok(()));
        for (i, bad) in [(0, 0.0), (1, -1e-9), (2, f64::NAN), (0, f64::INFINITY)] {
            let mut t = s;
            match t.slot(FieldId::field(i)) {
                Some(Slot::Real(v)) => *v = bad,
                _ => panic!("a real field"),
            }
            let e = t.validate().unwrap_err();
            assert_eq!(e.field, FieldId::field(i));
            assert_eq!(e.name, Sample::FIELDS[i].name);
            assert!(e.to_string().contains(match Sample::FIELDS[i].spec {
                Spec::Real { rule, .. } => rule.wording(),
                _ => unreachable!(),
            }));
        }
    }

    #[test]
    fn arrays_integers_groups_and_ranges() {
        let mut s = Sample::default();
        s.w[2] = -1.0;
        let e = s.validate().unwrap_err();
        assert_eq!(e.field, Sample::w.at(2));
        assert_eq!(
            e.to_string(),
            "parameter 'w[3]': must be a finite number >= 0, got -1"
        );
        s.w[2] = 1.0;
        s.n = 6;
        assert_eq!(
            s.validate().unwrap_err().to_string(),
            "parameter 'n': must be within [1, 5], got 6"
        );
        s.n = 1;
        s.inner.x = f64::NAN;
        assert_eq!(
            s.validate().unwrap_err().field,
            Sample::inner.then(Inner::x)
        );
        s.inner.x = 0.0;
        s.r = 2.0;
        assert_eq!(s.validate().unwrap_err().field, Sample::r);
        s.r = 0.5;
        // Written through the slots, read back through the values.
        match s.slot(Sample::inner.then(Inner::x)) {
            Some(Slot::Real(v)) => *v = 4.0,
            _ => panic!("inner x"),
        }
        match s.slot(Sample::colour) {
            Some(Slot::Choice(c)) => assert!(c.set_item(0) && !c.set_item(2)),
            _ => panic!("colour"),
        }
        match s.slot(Sample::n) {
            Some(Slot::Integer(n)) => assert!(n.set(3) && !n.set(-1)),
            _ => panic!("n"),
        }
        assert_eq!((s.inner.x, s.colour, s.n), (4.0, Colour::Red, 3));
        assert!(matches!(s.get(Sample::colour), Some(Value::Choice(0))));
        assert!(s.get(FieldId::field(9)).is_none());
        let leaf = leaf(Sample::FIELDS, Sample::inner.then(Inner::x)).unwrap();
        assert_eq!((leaf.meta.name, leaf.note), ("x", "nested"));
    }

    #[test]
    fn names_and_choices() {
        assert_eq!(Colour::TYPE.items[1].name, "green");
        assert_eq!(
            (Colour::Green.index(), Colour::from_index(0)),
            (1, Some(Colour::Red))
        );
        assert_eq!(Colour::from_index(2), None);
        let n = TableNames(Sample::FIELDS);
        assert_eq!(n.field(Sample::w.at(0)), "w[1]");
        assert_eq!(n.field(Sample::inner.then(Inner::x)), "x");
        assert_eq!(n.choice(Sample::colour, 1), "green");
        struct Both;
        impl Explain for Both {
            fn fields(&self) -> Vec<FieldId> {
                vec![Sample::a, Sample::colour]
            }
            fn explain(&self, names: &dyn Names) -> String {
                format!(
                    "needs {} = {}",
                    names.field(Sample::colour),
                    names.choice(Sample::colour, 0)
                )
            }
        }
        assert_eq!(
            Both.message(&n),
            "parameter 'a, colour': needs colour = red"
        );
    }
}
