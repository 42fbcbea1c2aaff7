//! A field's value as any tool reads ([`Value`]) and writes ([`Slot`]) it,
//! whatever the Rust type of the field.

use super::{AnyFields, Choice};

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
