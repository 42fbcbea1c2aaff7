//! Outputs declared from a model's output table
//! ([`mbs_numerics::params::Output`]): each block of variables named after
//! the model's quantities, written from where its values live in the
//! model's report `R`, in one loop.

use fmi_export::{boolean, real, Boolean, Real, Reals, Store, Table, Variable};
use mbs_numerics::params::{Output, Value};

use crate::units::quantity;

/// The variables of a block.
#[derive(Clone, Copy, Debug)]
enum Handle {
    Reals(Reals),
    Real(Real),
    Boolean(Boolean),
}

/// Where a block's values live in the report `R`.
type Values<R> = for<'a> fn(&'a R) -> Value<'a>;

/// The outputs of a model, in declaration order.
pub struct Outputs<R: 'static> {
    blocks: Vec<(Handle, Values<R>)>,
}

impl<R> Clone for Outputs<R> {
    fn clone(&self) -> Self {
        Outputs {
            blocks: self.blocks.clone(),
        }
    }
}

impl<R> std::fmt::Debug for Outputs<R> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Outputs({} blocks)", self.blocks.len())
    }
}

impl<R> Default for Outputs<R> {
    fn default() -> Self {
        Outputs { blocks: Vec::new() }
    }
}

impl<R: Default> Outputs<R> {
    /// Declares the blocks of `table` as outputs that change only at
    /// samples (discrete, no direct feedthrough).
    pub fn sampled(&mut self, t: &mut Table, table: &[Output<R>]) {
        let probe = R::default();
        for out in table {
            let kind = (out.value)(&probe);
            let vars: Vec<Variable> = out
                .quantities
                .iter()
                .zip(out.names())
                .enumerate()
                .map(|(i, (q, name))| {
                    let text = (out.describe)(q, i + 1);
                    if let Value::Boolean(_) = kind {
                        return boolean(name).output().describe(text);
                    }
                    let v = quantity(real(name).output().discrete().describe(text), q.unit);
                    match out.initially {
                        Some(s) => v.initially_depends_on(&[&format!("{}{s}", q.name)]),
                        None => v,
                    }
                })
                .collect();
            let handle = match kind {
                Value::Reals(_) => Handle::Reals(t.reals(vars)),
                Value::Real(_) => Handle::Real(t.real(vars.into_iter().next().expect("one"))),
                Value::Boolean(_) => {
                    Handle::Boolean(t.boolean(vars.into_iter().next().expect("one")))
                }
                _ => unreachable!("outputs are reals or Booleans"),
            };
            self.blocks.push((handle, out.value));
        }
    }
}

impl<R> Outputs<R> {
    /// Writes every output from `r`.
    pub fn write(&self, store: &mut Store, r: &R) {
        for (handle, value) in &self.blocks {
            match (*handle, value(r)) {
                (Handle::Reals(h), Value::Reals(v)) => store.set_reals(h, v),
                (Handle::Real(h), Value::Real(x)) => store.set_real(h, x),
                (Handle::Boolean(h), Value::Boolean(b)) => store.set_boolean(h, b),
                _ => unreachable!("a block's values are of its kind"),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::{Causality, VarType};
    use mbs_numerics::quantity::Quantity;

    #[derive(Default)]
    struct Report {
        x: [f64; 2],
        y: f64,
        on: bool,
    }

    const XS: [Quantity; 2] = [Quantity::new("a", "m", "A"), Quantity::new("b", "rad", "B")];
    const Y: [Quantity; 1] = [Quantity::new("y", "", "Y")];

    #[test]
    fn declares_the_table_and_writes_every_block() {
        let table = [
            Output {
                quantities: &XS,
                suffix: "_est",
                describe: |q, i| format!("{} {i}", q.description),
                initially: Some("_in"),
                value: |r: &Report| Value::Reals(&r.x),
            },
            Output {
                quantities: &Y,
                suffix: "",
                describe: |q, _| q.description.into(),
                initially: None,
                value: |r: &Report| Value::Real(r.y),
            },
            Output {
                quantities: &Y,
                suffix: "_on",
                describe: |_, _| "on".into(),
                initially: None,
                value: |r: &Report| Value::Boolean(r.on),
            },
        ];
        let mut t = Table::new();
        for q in ["a_in", "b_in"] {
            t.real(real(q).input().start(0.0));
        }
        let mut out = Outputs::<Report>::default();
        out.sampled(&mut t, &table);
        let vars = &t.variables()[2..];
        let names: Vec<_> = vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a_est", "b_est", "y", "y_on"]);
        assert_eq!(vars[1].description.as_deref(), Some("B 2"));
        assert_eq!(vars[1].initially_depends_on, ["b_in"]);
        assert!(matches!(&vars[1].ty, VarType::Real { unit: Some(u), .. } if u == "rad"));
        assert!(vars.iter().all(|v| v.causality == Causality::Output));
        let mut store = Store::from_table(t.variables());
        let r = Report {
            x: [1.0, 2.0],
            y: 3.0,
            on: true,
        };
        out.write(&mut store, &r);
        match (out.blocks[0].0, out.blocks[1].0, out.blocks[2].0) {
            (Handle::Reals(x), Handle::Real(y), Handle::Boolean(on)) => {
                assert_eq!(store.reals(x), [1.0, 2.0]);
                assert_eq!((store.real(y), store.boolean(on)), (3.0, true));
            }
            _ => panic!("the blocks in declaration order"),
        }
    }
}
