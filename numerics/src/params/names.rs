//! How messages spell fields ([`Names`]) and errors that name them
//! ([`Explain`]).

use super::check::{element_name, FieldError};
use super::table::leaf;
use super::{FieldId, Meta, Spec};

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
