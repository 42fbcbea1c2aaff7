//! A table's fields that hold values, its groups flattened ([`Leaf`]).

use super::{FieldId, Meta, Spec};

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
