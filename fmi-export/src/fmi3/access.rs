//! What one `fmi3Get{Type}`/`fmi3Set{Type}` call touches: the value
//! references are checked (known, of the function's type) and `nValues`
//! against the sum of the variables' lengths before anything is read or
//! written; then every value maps to its slot in the shared store (or to
//! the instance's time). Nothing here allocates, so a get or set at a
//! communication point stays allocation-free.

use super::model_variables::{Fmi3Type, ModelVariables};
use crate::variables::{Kind, Variable};

/// Where one exchanged value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// The independent variable: the instance's current time.
    Time,
    /// `store.<kind>s[index]`, the value of table entry `table`.
    Store {
        kind: Kind,
        index: usize,
        table: usize,
    },
}

/// The function family of a type (`"Float64"`, `"Int64"` for
/// enumerations, ...), for messages.
fn family(ty: Fmi3Type) -> &'static str {
    ty.access()
}

/// Checks a call of `fmi3Get<access>`/`fmi3Set<access>` (`access` as in
/// [`Fmi3Type::access`]) on `vrs` exchanging `n_values` values; the error
/// names the variable or the lengths that do not fit.
pub fn check(
    view: &ModelVariables,
    model: &str,
    function: &str,
    access: &str,
    vrs: &[u32],
    n_values: usize,
) -> Result<(), String> {
    let mut total = 0usize;
    for &vr in vrs {
        let v = view.get(vr).ok_or_else(|| {
            format!("{function}: value reference {vr} is not a variable of {model}")
        })?;
        if family(v.ty) != access {
            return Err(format!(
                "{function}: '{}' (value reference {vr}) is a {} variable, read and written with fmi3Get{}/fmi3Set{}",
                v.name,
                v.ty.element(),
                family(v.ty),
                family(v.ty)
            ));
        }
        total += v.len();
    }
    if total != n_values {
        let shown: Vec<String> = vrs
            .iter()
            .take(4)
            .filter_map(|&vr| view.get(vr))
            .map(|v| {
                if v.array {
                    format!("'{}' ({} values)", v.name, v.len())
                } else {
                    format!("'{}'", v.name)
                }
            })
            .collect();
        let more = if vrs.len() > 4 { ", ..." } else { "" };
        return Err(format!(
            "{function}: nValues = {n_values}, but the {} variables asked for ({}{more}) hold {total} values",
            vrs.len(),
            shown.join(", ")
        ));
    }
    Ok(())
}

/// The slots of the values of `vrs`, in the order the call exchanges
/// them (array elements in order). Call after [`check`] succeeded.
pub fn slots<'a>(
    view: &'a ModelVariables,
    vars: &'a [Variable],
    vrs: &'a [u32],
) -> impl Iterator<Item = Slot> + 'a {
    vrs.iter()
        .filter_map(move |&vr| view.get(vr))
        .flat_map(move |v| {
            let (time, range) = match &v.elements {
                None => (Some(Slot::Time), 0..0),
                Some(r) => (None, r.clone()),
            };
            time.into_iter().chain(range.map(move |t| Slot::Store {
                kind: vars[t].kind(),
                index: vars[t].vr as usize,
                table: t,
            }))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Table;
    use crate::variables::{boolean, enumeration, real};

    fn setup() -> (Vec<Variable>, ModelVariables) {
        let mut t = Table::new();
        t.real(real("u").input().start(0.0));
        for k in 1..=3 {
            t.real(
                real(format!("Q[{k}]"))
                    .parameter()
                    .start(1.0)
                    .element_of("Q"),
            );
        }
        t.integer(enumeration("mode", "Mode").parameter().start(0));
        t.boolean(boolean("go").input());
        let vars = t.into_variables();
        let view = ModelVariables::of_table(&vars).unwrap();
        (vars, view)
    }

    #[test]
    fn arrays_count_their_elements() {
        let (vars, view) = setup();
        // time (0), u (1), Q (2, three values).
        check(&view, "M", "fmi3GetFloat64", "Float64", &[2, 1, 0], 5).unwrap();
        let got: Vec<Slot> = slots(&view, &vars, &[2, 1, 0]).collect();
        let store = |index, table| Slot::Store {
            kind: Kind::Real,
            index,
            table,
        };
        assert_eq!(
            got,
            [
                store(1, 1),
                store(2, 2),
                store(3, 3),
                store(0, 0),
                Slot::Time
            ]
        );
    }

    #[test]
    fn wrong_counts_types_and_references_are_named() {
        let (_, view) = setup();
        let e = check(&view, "M", "fmi3SetFloat64", "Float64", &[2], 2).unwrap_err();
        assert!(
            e.contains("nValues = 2") && e.contains("'Q' (3 values)") && e.contains("hold 3"),
            "{e}"
        );
        let e = check(&view, "M", "fmi3GetFloat64", "Float64", &[3], 1).unwrap_err();
        assert!(e.contains("'mode'") && e.contains("fmi3GetInt64"), "{e}");
        check(&view, "M", "fmi3GetInt64", "Int64", &[3], 1).unwrap();
        let e = check(&view, "M", "fmi3GetBoolean", "Boolean", &[99], 1).unwrap_err();
        assert!(
            e.contains("value reference 99 is not a variable of M"),
            "{e}"
        );
        // An empty call is fine.
        check(&view, "M", "fmi3GetBoolean", "Boolean", &[], 0).unwrap();
    }
}
