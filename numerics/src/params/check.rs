//! The checks a field's declaration makes: its rule and its range.

use short_float::Short;

use super::{FieldId, Fields, Meta, Range, Rule, Spec, Value};

/// Why a value is refused by its field's declaration.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FieldProblem {
    #[error("must be {}, got {}", .rule.wording(), Short(*.value))]
    Rule { rule: Rule, value: f64 },
    #[error("must be within [{}, {}], got {}", Short(*.min), Short(*.max), Short(*.value))]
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

pub(super) fn validate<S: Fields>(s: &S) -> Result<(), FieldError> {
    for leaf in S::leaves() {
        let v = s.get(leaf.id).expect("a leaf of the table has a value");
        check(leaf.meta, leaf.id, v)?;
    }
    Ok(())
}
