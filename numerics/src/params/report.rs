//! A model's outputs as a table, like its parameters: each block of values
//! named after the model's quantities, with its description and where its
//! values live in the model's report `R`.

use super::Value;
use crate::quantity::Quantity;

/// A block of outputs: one value per quantity, named after it with a
/// suffix (`x_p` and `_est`: `x_p_est`).
pub struct Output<R: 'static> {
    pub quantities: &'static [Quantity],
    pub suffix: &'static str,
    /// The description of the value of a quantity (with its 1-based
    /// position in the block).
    pub describe: fn(&Quantity, usize) -> String,
    /// Until the first update each value is the one of the input named
    /// after its quantity with this suffix (e.g. a manual command).
    pub initially: Option<&'static str>,
    /// Where the values live: a real, an array of reals or a Boolean.
    pub value: for<'a> fn(&'a R) -> Value<'a>,
}

impl<R> Output<R> {
    /// The block's output names.
    pub fn names(&self) -> impl Iterator<Item = String> + '_ {
        self.quantities
            .iter()
            .map(|q| format!("{}{}", q.name, self.suffix))
    }
}
