//! One [`Variable`] per FMI scalar variable, declared with one builder
//! chain each and added to a [`Table`](crate::table::Table), which assigns
//! its value reference and hands back a typed handle, e.g.
//!
//! ```
//! use fmi_export::table::Table;
//! use fmi_export::variables::*;
//! let mut t = Table::new();
//! let u_s = t.real(real("u_s").input().unit("m/s").start(0.0).describe("Trolley setpoint velocity"));
//! assert_eq!(t.variables()[0].causality, Causality::Input);
//! assert_eq!(u_s.vr(), 0);
//! ```
//!
//! Value references are per base type (Real, Integer and Enumeration,
//! Boolean, String), 0-based and contiguous, because the layer's
//! [`Store`](crate::Store) indexes its vectors with them. [`validate_table`]
//! checks that and the FMI 2.0 rules of section 2.2.7 (legal
//! causality/variability/initial combinations, start values where required).

use std::collections::{HashMap, HashSet};

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`. `None` means the attribute is not allowed for the
/// causality/variability combination (inputs, independent variable).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
    None,
}

/// The four FMI 2.0 base types (an Enumeration is stored and accessed as
/// an Integer).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

/// A typed value, used for start values and bounds in the builder.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Integer(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Boolean(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::String(v.to_owned())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::String(v)
    }
}

/// Type-specific attributes of a variable.
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        start: Option<f64>,
        unit: Option<String>,
        display_unit: Option<String>,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// An Integer whose values are the items of the enumeration type
    /// `declared_type` of the model's type definitions.
    Enumeration {
        declared_type: String,
        start: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<String>,
    },
}

/// One scalar variable of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    /// Value reference, per base type, 0-based and contiguous; assigned by
    /// the [`Table`](crate::table::Table).
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the FMI default for the causality/variability combination.
    pub initial: Option<Initial>,
    pub description: Option<String>,
    /// For outputs: the inputs this output depends on *directly* (within the
    /// same communication point). `None` is no direct feedthrough
    /// (`dependencies=""`).
    pub depends_on: Option<Vec<String>>,
    /// For outputs: the inputs the value at the end of initialisation
    /// depends on, in addition to `depends_on` (the `InitialUnknowns`
    /// dependencies; parameters are added by the XML writer).
    pub initially_depends_on: Vec<String>,
    /// The fixed-length array this variable is an element of, as the
    /// declaring table says (`Q_LQR` for `Q_LQR[3]`): FMI 2.0 lists the
    /// elements, FMI 3.0 declares one array variable of that name.
    pub array: Option<String>,
    /// An Integer that is a 32-bit pattern (a seed): FMI 2.0 shows it as
    /// the Integer, FMI 3.0 as a `UInt64` in [0, 2^32 - 1] of the same bits.
    pub seed: bool,
}

/// A Real variable (local, continuous until told otherwise).
pub fn real(name: impl Into<String>) -> Variable {
    Variable::new(
        name,
        VarType::Real {
            start: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            nominal: None,
        },
        Variability::Continuous,
    )
}

/// An Integer variable (local, discrete until told otherwise).
pub fn integer(name: impl Into<String>) -> Variable {
    Variable::new(
        name,
        VarType::Integer {
            start: None,
            min: None,
            max: None,
        },
        Variability::Discrete,
    )
}

/// A Boolean variable (local, discrete until told otherwise).
pub fn boolean(name: impl Into<String>) -> Variable {
    Variable::new(
        name,
        VarType::Boolean { start: None },
        Variability::Discrete,
    )
}

/// A String variable (local, discrete until told otherwise).
pub fn string(name: impl Into<String>) -> Variable {
    Variable::new(name, VarType::String { start: None }, Variability::Discrete)
}

/// A seed: an Integer of any value, shown by FMI 3.0 as a `UInt64` of the
/// same 32 bits (local, discrete until told otherwise).
pub fn seed(name: impl Into<String>) -> Variable {
    Variable {
        seed: true,
        ..integer(name)
    }
}

/// An Enumeration variable of the type `declared_type` (local, discrete
/// until told otherwise); read and written as an Integer.
pub fn enumeration(name: impl Into<String>, declared_type: impl Into<String>) -> Variable {
    Variable::new(
        name,
        VarType::Enumeration {
            declared_type: declared_type.into(),
            start: None,
        },
        Variability::Discrete,
    )
}

impl Variable {
    fn new(name: impl Into<String>, ty: VarType, variability: Variability) -> Self {
        Variable {
            name: name.into(),
            vr: 0,
            ty,
            causality: Causality::Local,
            variability,
            initial: None,
            description: None,
            depends_on: None,
            initially_depends_on: Vec::new(),
            array: None,
            seed: false,
        }
    }

    pub fn kind(&self) -> Kind {
        match self.ty {
            VarType::Real { .. } => Kind::Real,
            VarType::Integer { .. } | VarType::Enumeration { .. } => Kind::Integer,
            VarType::Boolean { .. } => Kind::Boolean,
            VarType::String { .. } => Kind::String,
        }
    }

    /// `causality="input"`; a Real input stays continuous, others discrete.
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self
    }
    /// `causality="output"`.
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self
    }
    /// A fixed parameter (`causality="parameter" variability="fixed"`).
    pub fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }
    /// A tunable parameter: may be changed between communication steps.
    pub fn tunable_parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self
    }
    /// A parameter computed by the model from other parameters (fixed).
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }
    /// `causality="local"`.
    pub fn local(mut self) -> Self {
        self.causality = Causality::Local;
        self
    }
    /// The independent variable (time); continuous, no start value.
    pub fn independent(mut self) -> Self {
        self.causality = Causality::Independent;
        self.variability = Variability::Continuous;
        self
    }
    pub fn causality(mut self, c: Causality) -> Self {
        self.causality = c;
        self
    }
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }
    pub fn constant(self) -> Self {
        self.variability(Variability::Constant)
    }
    pub fn fixed(self) -> Self {
        self.variability(Variability::Fixed)
    }
    pub fn tunable(self) -> Self {
        self.variability(Variability::Tunable)
    }
    pub fn discrete(self) -> Self {
        self.variability(Variability::Discrete)
    }
    pub fn continuous(self) -> Self {
        self.variability(Variability::Continuous)
    }
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }
    pub fn exact(self) -> Self {
        self.initial(Initial::Exact)
    }
    pub fn approx(self) -> Self {
        self.initial(Initial::Approx)
    }
    pub fn calculated(self) -> Self {
        self.initial(Initial::Calculated)
    }
    /// Declares the variable an element of the array `name` (consecutive
    /// elements of one name form the array, in table order).
    pub fn element_of(mut self, name: impl Into<String>) -> Self {
        self.array = Some(name.into());
        self
    }
    /// Human-readable description (`description=`).
    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = Some(text.into());
        self
    }
    /// The inputs (by name) this output depends on directly.
    pub fn depends_on(mut self, inputs: &[&str]) -> Self {
        self.depends_on = Some(inputs.iter().map(|s| (*s).to_owned()).collect());
        self
    }
    /// The inputs (by name) the output's value at the end of initialisation
    /// depends on beyond [`Variable::depends_on`] (e.g. a command that is
    /// the manual input until the first sample).
    pub fn initially_depends_on(mut self, inputs: &[&str]) -> Self {
        self.initially_depends_on
            .extend(inputs.iter().map(|s| (*s).to_owned()));
        self
    }

    /// Start value. A Real accepts an `i32` too; any other type mismatch is a
    /// programming error and panics with the variable's name.
    pub fn start(mut self, v: impl Into<Value>) -> Self {
        let v = v.into();
        let name = self.name.clone();
        match (&mut self.ty, v) {
            (VarType::Real { start, .. }, Value::Real(x)) => *start = Some(x),
            (VarType::Real { start, .. }, Value::Integer(x)) => *start = Some(f64::from(x)),
            (VarType::Integer { start, .. }, Value::Integer(x)) => *start = Some(x),
            (VarType::Enumeration { start, .. }, Value::Integer(x)) => *start = Some(x),
            (VarType::Boolean { start }, Value::Boolean(x)) => *start = Some(x),
            (VarType::String { start }, Value::String(x)) => *start = Some(x),
            (_, v) => panic!("variable '{name}': start value {v:?} has the wrong type"),
        }
        self
    }
    /// Lower bound (Real or Integer).
    pub fn min(mut self, v: impl Into<Value>) -> Self {
        let v = v.into();
        let name = self.name.clone();
        match (&mut self.ty, v) {
            (VarType::Real { min, .. }, Value::Real(x)) => *min = Some(x),
            (VarType::Real { min, .. }, Value::Integer(x)) => *min = Some(f64::from(x)),
            (VarType::Integer { min, .. }, Value::Integer(x)) => *min = Some(x),
            (_, v) => panic!("variable '{name}': min {v:?} does not fit its type"),
        }
        self
    }
    /// Upper bound (Real or Integer).
    pub fn max(mut self, v: impl Into<Value>) -> Self {
        let v = v.into();
        let name = self.name.clone();
        match (&mut self.ty, v) {
            (VarType::Real { max, .. }, Value::Real(x)) => *max = Some(x),
            (VarType::Real { max, .. }, Value::Integer(x)) => *max = Some(f64::from(x)),
            (VarType::Integer { max, .. }, Value::Integer(x)) => *max = Some(x),
            (_, v) => panic!("variable '{name}': max {v:?} does not fit its type"),
        }
        self
    }
    /// Unit (Real only), one of the model's unit definitions.
    pub fn unit(mut self, u: impl Into<String>) -> Self {
        match &mut self.ty {
            VarType::Real { unit, .. } => *unit = Some(u.into()),
            _ => panic!("variable '{}': only Real variables have a unit", self.name),
        }
        self
    }
    /// Display unit (Real only), a display unit of the variable's unit.
    pub fn display_unit(mut self, u: impl Into<String>) -> Self {
        match &mut self.ty {
            VarType::Real { display_unit, .. } => *display_unit = Some(u.into()),
            _ => panic!(
                "variable '{}': only Real variables have a display unit",
                self.name
            ),
        }
        self
    }
    /// Nominal value (Real only).
    pub fn nominal(mut self, n: f64) -> Self {
        match &mut self.ty {
            VarType::Real { nominal, .. } => *nominal = Some(n),
            _ => panic!(
                "variable '{}': only Real variables have a nominal value",
                self.name
            ),
        }
        self
    }

    /// The FMI default `initial` for this causality/variability combination.
    pub fn default_initial(&self) -> Initial {
        use Causality as C;
        use Variability as V;
        match (self.causality, self.variability) {
            (C::Input | C::Independent, _) => Initial::None,
            (C::Parameter, _) => Initial::Exact,
            (_, V::Constant) => Initial::Exact,
            (C::CalculatedParameter, _) => Initial::Calculated,
            (C::Output | C::Local, _) => Initial::Calculated,
        }
    }

    /// The `initial` in effect (declared or default).
    pub fn effective_initial(&self) -> Initial {
        self.initial.unwrap_or_else(|| self.default_initial())
    }

    /// Whether the start value is declared.
    pub fn has_start(&self) -> bool {
        match &self.ty {
            VarType::Real { start, .. } => start.is_some(),
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => start.is_some(),
            VarType::Boolean { start } => start.is_some(),
            VarType::String { start } => start.is_some(),
        }
    }

    /// Whether FMI 2.0 requires a start value for this variable.
    pub fn requires_start(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Parameter)
            || self.variability == Variability::Constant
            || matches!(self.effective_initial(), Initial::Exact | Initial::Approx)
    }
}

/// Whether `causality` and `variability` may be combined (FMI 2.0, 2.2.7).
pub fn legal_combination(c: Causality, v: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    match c {
        C::Parameter | C::CalculatedParameter => matches!(v, V::Fixed | V::Tunable),
        C::Input => matches!(v, V::Discrete | V::Continuous),
        C::Output => matches!(v, V::Constant | V::Discrete | V::Continuous),
        C::Local => true,
        C::Independent => v == V::Continuous,
    }
}

/// The `initial` values allowed for a combination (FMI 2.0, 2.2.7 table).
pub fn allowed_initials(c: Causality, v: Variability) -> &'static [Initial] {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v) {
        (C::Input | C::Independent, _) => &[I::None],
        (_, V::Constant) => &[I::Exact],
        (C::Parameter, _) => &[I::Exact],
        (C::CalculatedParameter, _) => &[I::Calculated, I::Approx],
        (C::Local, V::Fixed | V::Tunable) => &[I::Calculated, I::Approx],
        (C::Output | C::Local, _) => &[I::Calculated, I::Exact, I::Approx],
    }
}

/// Index from `(kind, value reference)` to the position in the table.
pub(crate) fn index_by_vr(vars: &[Variable]) -> HashMap<(Kind, u32), usize> {
    vars.iter()
        .enumerate()
        .map(|(i, v)| ((v.kind(), v.vr), i))
        .collect()
}

/// Checks a variable table; returns every problem found, one line each.
pub fn validate_table(vars: &[Variable]) -> Result<(), Vec<String>> {
    let mut problems = Vec::new();
    let mut names = HashSet::new();
    let mut vrs: HashMap<Kind, Vec<u32>> = HashMap::new();
    let mut independents = 0;

    for v in vars {
        let n = &v.name;
        if n.is_empty() || n.chars().any(char::is_control) {
            problems.push(format!(
                "variable {n:?}: name must be non-empty without control characters"
            ));
        }
        if !names.insert(n.as_str()) {
            problems.push(format!("variable '{n}': name declared twice"));
        }
        vrs.entry(v.kind()).or_default().push(v.vr);
        if v.causality == Causality::Independent {
            independents += 1;
        }
        if !legal_combination(v.causality, v.variability) {
            problems.push(format!(
                "variable '{n}': causality {:?} cannot have variability {:?}",
                v.causality, v.variability
            ));
        }
        if v.variability == Variability::Continuous && v.kind() != Kind::Real {
            problems.push(format!(
                "variable '{n}': only Real variables can be continuous"
            ));
        }
        let initial = v.effective_initial();
        if !allowed_initials(v.causality, v.variability).contains(&initial) {
            problems.push(format!(
                "variable '{n}': initial {initial:?} is not allowed for causality {:?}, variability {:?}",
                v.causality, v.variability
            ));
        }
        if v.requires_start() && !v.has_start() {
            problems.push(format!("variable '{n}': a start value is required"));
        }
        if (initial == Initial::Calculated || v.causality == Causality::Independent)
            && v.has_start()
        {
            problems.push(format!(
                "variable '{n}': must not have a start value (initial {initial:?})"
            ));
        }
        match &v.ty {
            VarType::Real {
                start,
                min,
                max,
                display_unit,
                unit,
                nominal,
            } => {
                if let Some(s) = start {
                    if !s.is_finite() {
                        problems.push(format!("variable '{n}': start value {s} is not finite"));
                    }
                }
                check_bounds(
                    &mut problems,
                    n,
                    start.map(Into::into),
                    min.map(Into::into),
                    max.map(Into::into),
                );
                if display_unit.is_some() && unit.is_none() {
                    problems.push(format!("variable '{n}': a display unit needs a unit"));
                }
                if let Some(x) = nominal {
                    if !(x.is_finite() && *x > 0.0) {
                        problems.push(format!(
                            "variable '{n}': nominal {x} must be positive and finite"
                        ));
                    }
                }
            }
            VarType::Integer { start, min, max } => {
                check_bounds(
                    &mut problems,
                    n,
                    start.map(f64::from),
                    min.map(f64::from),
                    max.map(f64::from),
                );
            }
            VarType::Enumeration { .. } | VarType::Boolean { .. } | VarType::String { .. } => {}
        }
        if (v.depends_on.is_some() || !v.initially_depends_on.is_empty())
            && v.causality != Causality::Output
        {
            problems.push(format!("variable '{n}': only outputs declare dependencies"));
        }
    }
    if independents > 1 {
        problems.push("more than one independent variable".to_owned());
    }
    // Dependencies must name inputs of the table.
    for v in vars {
        for dep in v.depends_on.iter().flatten().chain(&v.initially_depends_on) {
            match vars.iter().find(|w| &w.name == dep) {
                None => problems.push(format!(
                    "variable '{}': depends on unknown variable '{dep}'",
                    v.name
                )),
                Some(w) if w.causality != Causality::Input => problems.push(format!(
                    "variable '{}': depends on '{dep}', which is not an input",
                    v.name
                )),
                Some(_) => {}
            }
        }
    }
    for kind in [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String] {
        let mut list = vrs.remove(&kind).unwrap_or_default();
        list.sort_unstable();
        for (expected, vr) in list.iter().enumerate() {
            if *vr as usize != expected {
                problems.push(format!(
                    "{kind:?} value references must be unique and contiguous from 0: found {list:?}"
                ));
                break;
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems)
    }
}

fn check_bounds(
    problems: &mut Vec<String>,
    n: &str,
    start: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
) {
    if let (Some(lo), Some(hi)) = (min, max) {
        if lo > hi {
            problems.push(format!("variable '{n}': min {lo} is greater than max {hi}"));
        }
    }
    if let Some(s) = start {
        if min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi) {
            problems.push(format!(
                "variable '{n}': start value {s} is outside [min, max]"
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A variable with an explicit value reference (the table assigns them
    /// in models).
    fn at(mut v: Variable, vr: u32) -> Variable {
        v.vr = vr;
        v
    }

    fn good() -> Vec<Variable> {
        vec![
            at(real("time"), 0).independent(),
            at(real("u"), 1).input().start(0.0),
            at(real("y"), 2).output().depends_on(&["u"]),
            at(real("p"), 3).parameter().start(1.0).min(0).max(2),
            at(integer("mode"), 0).parameter().start(1).min(0).max(3),
            at(boolean("on"), 0).input().start(true),
            at(string("label"), 0).parameter().start("x"),
        ]
    }

    #[test]
    fn good_table_passes() {
        assert_eq!(validate_table(&good()), Ok(()));
    }

    #[test]
    fn builder_sets_fields() {
        let v = at(real("u_s"), 3)
            .input()
            .unit("m/s")
            .start(0.0)
            .describe("Trolley setpoint velocity");
        assert_eq!(v.causality, Causality::Input);
        assert_eq!(v.variability, Variability::Continuous);
        assert_eq!(v.effective_initial(), Initial::None);
        assert_eq!(v.description.as_deref(), Some("Trolley setpoint velocity"));
        match v.ty {
            VarType::Real { start, unit, .. } => {
                assert_eq!(start, Some(0.0));
                assert_eq!(unit.as_deref(), Some("m/s"));
            }
            _ => panic!("not real"),
        }
        assert_eq!(
            at(real("y"), 0).output().effective_initial(),
            Initial::Calculated
        );
        assert_eq!(
            at(real("p"), 0).parameter().effective_initial(),
            Initial::Exact
        );
    }

    fn problems(vars: &[Variable]) -> String {
        validate_table(vars).unwrap_err().join("\n")
    }

    #[test]
    fn duplicate_and_gap_value_references_refused() {
        let mut t = good();
        t.push(at(real("z"), 1).output());
        assert!(problems(&t).contains("Real value references must be unique and contiguous"));
        let mut t = good();
        t.push(at(integer("k"), 5).output());
        assert!(problems(&t).contains("Integer value references"));
        // The same number in two types is fine.
        let mut t = good();
        t.push(at(boolean("b"), 1).output());
        assert_eq!(validate_table(&t), Ok(()));
    }

    #[test]
    fn duplicate_names_refused() {
        let mut t = good();
        t.push(at(real("u"), 4).output());
        assert!(problems(&t).contains("'u': name declared twice"));
    }

    #[test]
    fn illegal_combinations_refused() {
        let mut t = good();
        t.push(at(real("bad"), 4).input().fixed().start(0.0));
        assert!(problems(&t).contains("causality Input cannot have variability Fixed"));
        let t = vec![at(real("o"), 0).output().tunable()];
        assert!(problems(&t).contains("causality Output cannot have variability Tunable"));
        let t = vec![at(integer("i"), 0).output().continuous()];
        assert!(problems(&t).contains("only Real variables can be continuous"));
        let t = vec![at(real("p"), 0).parameter().start(1.0).calculated()];
        assert!(problems(&t).contains("initial Calculated is not allowed"));
        let t = vec![at(real("u"), 0).input().exact().start(0.0)];
        assert!(problems(&t).contains("initial Exact is not allowed"));
    }

    #[test]
    fn start_values_checked() {
        let t = vec![at(real("p"), 0).parameter()];
        assert!(problems(&t).contains("'p': a start value is required"));
        let t = vec![at(real("u"), 0).input()];
        assert!(problems(&t).contains("'u': a start value is required"));
        let t = vec![at(real("y"), 0).output().start(1.0)];
        assert!(problems(&t).contains("must not have a start value"));
        let t = vec![at(real("y"), 0).output().exact()];
        assert!(problems(&t).contains("a start value is required"));
        let t = vec![at(real("p"), 0).parameter().start(5.0).max(2.0)];
        assert!(problems(&t).contains("outside [min, max]"));
        let t = vec![at(integer("p"), 0).parameter().start(1).min(3).max(2)];
        assert!(problems(&t).contains("min 3 is greater than max 2"));
        let t = vec![at(real("p"), 0).parameter().start(f64::NAN)];
        assert!(problems(&t).contains("not finite"));
    }

    #[test]
    fn dependencies_checked() {
        let t = vec![
            at(real("u"), 0).input().start(0.0),
            at(real("y"), 1).output().depends_on(&["nope"]),
        ];
        assert!(problems(&t).contains("depends on unknown variable 'nope'"));
        let t = vec![
            at(real("p"), 0).parameter().start(0.0),
            at(real("y"), 1).output().depends_on(&["p"]),
        ];
        assert!(problems(&t).contains("not an input"));
        let t = vec![at(real("u"), 0).input().start(0.0).depends_on(&["u"])];
        assert!(problems(&t).contains("only outputs declare dependencies"));
    }

    #[test]
    #[should_panic(expected = "variable 'i': start value Real(0.5) has the wrong type")]
    fn start_type_mismatch_panics() {
        let _ = at(integer("i"), 0).start(0.5);
    }
}
