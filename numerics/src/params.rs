//! Named physical parameters of a model, declared once with their unit,
//! default, admissible range and description: the struct, its `Default`,
//! its checks and a table of its fields that tools (an FMU's variable
//! table, a report) iterate over, so that no parameter list is ever
//! written out twice.
//!
//! ```
//! use mbs_numerics::parameters;
//! use mbs_numerics::params::{Fields, Rule};
//! parameters! {
//!     /// A pendulum.
//!     pub struct Pendulum {
//!         /// Length (m).
//!         l: "l", "m", Positive, 1.0, "Length of the rod";
//!         /// Damping (N.s/m).
//!         d: "d", "N.s/m", NonNegative, 0.0, "Viscous damping";
//!     }
//! }
//! let mut p = Pendulum::default();
//! assert_eq!(Pendulum::FIELDS[0].name, "l");
//! (Pendulum::FIELDS[0].set)(&mut p, -1.0);
//! assert_eq!(p.validate().unwrap_err().name, "l");
//! ```

/// What values a parameter may take.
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

/// One field of a parameter struct.
pub struct Field<S> {
    /// The name users see (e.g. an FMU variable name).
    pub name: &'static str,
    /// Unit (`""`: none), in the FMI unit notation (`m/s2`, `N.s/m`).
    pub unit: &'static str,
    pub rule: Rule,
    pub default: f64,
    pub description: &'static str,
    pub get: fn(&S) -> f64,
    pub set: fn(&mut S, f64),
}

/// A parameter that cannot work, with the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Name of the offending parameter.
    pub name: &'static str,
    /// Why it is refused.
    pub reason: String,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "parameter '{}': {}", self.name, self.reason)
    }
}

impl std::error::Error for ParamError {}

/// A struct of named parameters (see [`parameters!`](crate::parameters)).
pub trait Fields: Sized + 'static {
    /// The fields in declaration order.
    const FIELDS: &'static [Field<Self>];

    /// Refuse values outside their rule, naming the first such parameter.
    fn validate(&self) -> Result<(), ParamError> {
        for f in Self::FIELDS {
            let v = (f.get)(self);
            if !f.rule.admits(v) {
                return Err(ParamError {
                    name: f.name,
                    reason: format!("must be {}, got {v}", f.rule.wording()),
                });
            }
        }
        Ok(())
    }

    /// The values in field order.
    fn values(&self) -> Vec<f64> {
        Self::FIELDS.iter().map(|f| (f.get)(self)).collect()
    }
}

/// Declares a `Copy` struct of `f64` parameters with `Default`, serde and
/// [`Fields`]: one line per parameter,
/// `field: "name", "unit", Rule, default, "description";`.
#[macro_export]
macro_rules! parameters {
    (
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident : $pname:literal, $unit:literal, $rule:ident, $default:expr, $desc:literal;
            )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        $vis struct $name {
            $( $(#[$fmeta])* pub $field: f64, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        impl $crate::params::Fields for $name {
            const FIELDS: &'static [$crate::params::Field<Self>] = &[
                $(
                    $crate::params::Field {
                        name: $pname,
                        unit: $unit,
                        rule: $crate::params::Rule::$rule,
                        default: $default,
                        description: $desc,
                        get: |s: &Self| s.$field,
                        set: |s: &mut Self, v: f64| s.$field = v,
                    },
                )*
            ];
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::parameters! {
        /// Test parameters.
        pub struct Sample {
            a: "a", "m", Positive, 2.0, "first";
            b: "b_name", "", NonNegative, 0.0, "second";
            c: "c", "rad", Finite, -1.0, "third";
        }
    }

    #[test]
    fn defaults_fields_and_checks() {
        let s = Sample::default();
        assert_eq!((s.a, s.b, s.c), (2.0, 0.0, -1.0));
        let names: Vec<_> = Sample::FIELDS.iter().map(|f| f.name).collect();
        assert_eq!(names, ["a", "b_name", "c"]);
        assert_eq!(s.values(), vec![2.0, 0.0, -1.0]);
        assert_eq!(s.validate(), Ok(()));
        for (i, bad) in [(0, 0.0), (1, -1e-9), (2, f64::NAN), (0, f64::INFINITY)] {
            let mut t = s;
            (Sample::FIELDS[i].set)(&mut t, bad);
            let e = t.validate().unwrap_err();
            assert_eq!(e.name, Sample::FIELDS[i].name);
            assert!(e.reason.contains(Sample::FIELDS[i].rule.wording()));
        }
    }
}
