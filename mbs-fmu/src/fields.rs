//! A block of FMU parameters declared from a parameter table
//! ([`mbs_numerics::params::Fields`]): one fixed Real parameter per field,
//! with its name, unit, default and description, read back into the
//! struct and checked by its rules.

use std::marker::PhantomData;

use fmi_export::{real, Reals, Store, Table};
use mbs_numerics::params::Fields;

use crate::units::quantity;

/// The parameters of a `S`, as consecutive Real variables.
#[derive(Debug)]
pub struct FieldBlock<S> {
    reals: Reals,
    _s: PhantomData<fn() -> S>,
}

impl<S> Clone for FieldBlock<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for FieldBlock<S> {}

impl<S: Fields> FieldBlock<S> {
    /// Declares every field of `S` as a fixed parameter with the value of
    /// `defaults` as start; `note` is appended to each description (e.g.
    /// "(the controller's model)").
    pub fn declare(t: &mut Table, defaults: &S, note: &str) -> Self {
        let reals = t.reals(S::FIELDS.iter().map(|f| {
            let text = if note.is_empty() {
                f.description.to_owned()
            } else {
                format!("{} ({note})", f.description)
            };
            // No min/max: a value outside the rule is refused at
            // fmi2ExitInitializationMode with the rule's wording.
            let v = real(f.name)
                .parameter()
                .start((f.get)(defaults))
                .describe(text);
            quantity(v, f.unit)
        }));
        FieldBlock {
            reals,
            _s: PhantomData,
        }
    }

    /// The values in the store, checked; the error names the parameter.
    pub fn read(&self, store: &Store, mut into: S) -> Result<S, String> {
        for (f, &v) in S::FIELDS.iter().zip(store.reals(self.reals)) {
            (f.set)(&mut into, v);
        }
        into.validate().map_err(|e| e.to_string())?;
        Ok(into)
    }
}
