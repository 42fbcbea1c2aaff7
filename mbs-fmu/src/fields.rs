//! A block of FMU parameters declared from a parameter table
//! ([`mbs_numerics::params::Fields`]): one fixed parameter per field (a
//! Real, a Real per element of an array, an Integer, a Boolean, an
//! Integer for a choice), with its name, unit, start and description, read
//! back into the struct and checked by its rules; and the names errors
//! about these fields are told with ([`Names`]).
//!
//! FMI 2.0 spells an array `Q_LQR` as `Q_LQR[1]` .. `Q_LQR[n]`. A choice is
//! declared as an enumeration of its choice type ([`enumeration_types`]);
//! the FMI 2.0 XML writes it as an `Integer` from 0 to its last item
//! (libcosim ignores FMI 2.0 enumerations and Ecos cannot set them), FMI
//! 3.0 as its `Enumeration`. Its items are named in the descriptions
//! (`{controller:maggi_ltv}` reads `2 (maggi_ltv)`).

use std::marker::PhantomData;

use fmi_export::{
    boolean, enumeration, integer, real, seed, Boolean, EnumType, Integer, ModelInfo, Real, Reals,
    Store, Table, Variable,
};
use mbs_numerics::params::{
    element_name, leaves, Explain, FieldId, Fields, Leaf, Names, Slot, Spec,
};

use crate::units::quantity;

/// The variables of one field.
#[derive(Clone, Copy, Debug)]
enum Handle {
    Real(Real),
    Reals(Reals),
    Integer(Integer),
    Boolean(Boolean),
}

/// The parameters of a `S`, in the order of its table.
#[derive(Debug)]
pub struct FieldBlock<S> {
    fields: Vec<(Leaf, Handle)>,
    _s: PhantomData<fn() -> S>,
}

impl<S> Clone for FieldBlock<S> {
    fn clone(&self) -> Self {
        FieldBlock {
            fields: self.fields.clone(),
            _s: PhantomData,
        }
    }
}

/// `text` with each `{field:item}` replaced by the item's code.
fn render(text: &str, table: &[Leaf]) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let close = open
            + rest[open..]
                .find('}')
                .expect("a '{' in a description is closed");
        let (field, item) = rest[open + 1..close]
            .split_once(':')
            .expect("a description names an item as {field:item}");
        let code = table
            .iter()
            .find_map(|l| match l.meta.spec {
                Spec::Choice(t) if l.meta.name == field => {
                    t.items.iter().position(|i| i.name == item)
                }
                _ => None,
            })
            .unwrap_or_else(|| panic!("a description names {field}:{item}, no item of a field"));
        out.push_str(&format!("{code} ({item})"));
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The variable of a field with the start value `v`.
fn parameter(leaf: &Leaf, name: String, text: String) -> Variable {
    let v = match leaf.meta.spec {
        Spec::Choice(t) => enumeration(name, t.name),
        Spec::Integer { .. } => integer(name),
        Spec::Seed => seed(name),
        Spec::Boolean => boolean(name),
        _ => real(name),
    };
    v.parameter().describe(text)
}

impl<S: Fields> FieldBlock<S> {
    /// Declares every field of `S` as a fixed parameter with the value of
    /// `defaults` as start; the note of the field's group, or else `note`,
    /// is appended to each description (e.g. "(the controller's model)").
    pub fn declare(t: &mut Table, defaults: &S, note: &str) -> Self {
        let table = S::leaves();
        let fields = table
            .iter()
            .map(|leaf| {
                let meta = leaf.meta;
                let note = if leaf.note.is_empty() {
                    note
                } else {
                    leaf.note
                };
                let text = render(meta.description, &table);
                let text = if note.is_empty() {
                    text
                } else {
                    format!("{text} ({note})")
                };
                let var = |name| parameter(leaf, name, text.clone());
                let value = defaults.get(leaf.id).expect("a field of the table");
                use mbs_numerics::params::Value as V;
                let handle = match (meta.spec, value) {
                    (Spec::Real { unit, range, .. }, V::Real(x)) => {
                        let v = quantity(var(meta.name.to_owned()).start(x), unit);
                        Handle::Real(t.real(match range {
                            Some(r) => v.min(r.min).max(r.max),
                            None => v,
                        }))
                    }
                    (Spec::Reals { unit, range, .. }, V::Reals(xs)) => {
                        Handle::Reals(t.reals(xs.iter().enumerate().map(|(e, &x)| {
                            let v = quantity(var(element_name(meta.name, Some(e))).start(x), unit)
                                .element_of(meta.name);
                            match range {
                                Some(r) => v.min(r.min).max(r.max),
                                None => v,
                            }
                        })))
                    }
                    (Spec::Integer { range }, V::Integer(x)) => {
                        let v = var(meta.name.to_owned()).start(x as i32);
                        Handle::Integer(t.integer(match range {
                            Some(r) => v.min(r.min).max(r.max),
                            None => v,
                        }))
                    }
                    (Spec::Seed, V::Integer(x)) => {
                        Handle::Integer(t.integer(var(meta.name.to_owned()).start(x as i32)))
                    }
                    (Spec::Boolean, V::Boolean(b)) => {
                        Handle::Boolean(t.boolean(var(meta.name.to_owned()).start(b)))
                    }
                    (Spec::Choice(_), V::Choice(i)) => {
                        Handle::Integer(t.integer(var(meta.name.to_owned()).start(i as i32)))
                    }
                    _ => unreachable!("a field's value is of its kind"),
                };
                (*leaf, handle)
            })
            .collect();
        FieldBlock {
            fields,
            _s: PhantomData,
        }
    }

    /// The values in the store, checked by the table's rules; the error
    /// names the parameter.
    pub fn read(&self, store: &Store, mut into: S) -> Result<S, String> {
        for (leaf, handle) in &self.fields {
            let slot = into.slot(leaf.id).expect("a field of the table");
            let fits = match (slot, *handle) {
                (Slot::Real(x), Handle::Real(h)) => {
                    *x = store.real(h);
                    true
                }
                (Slot::Reals(xs), Handle::Reals(h)) => {
                    xs.copy_from_slice(store.reals(h));
                    true
                }
                (Slot::Integer(x), Handle::Integer(h)) => x.set(store.integer(h).into()),
                (Slot::Boolean(x), Handle::Boolean(h)) => {
                    *x = store.boolean(h);
                    true
                }
                (Slot::Choice(x), Handle::Integer(h)) => {
                    usize::try_from(store.integer(h)).is_ok_and(|i| x.set_item(i))
                }
                _ => unreachable!("a field's variables are of its kind"),
            };
            if !fits {
                let Handle::Integer(h) = handle else {
                    unreachable!("only integers can fail to fit")
                };
                return Err(format!(
                    "parameter '{}' = {} is not one of its values",
                    leaf.meta.name,
                    store.integer(*h)
                ));
            }
        }
        into.validate().map_err(|e| e.message(self))?;
        Ok(into)
    }

    /// `e` told with the names of this block's variables.
    pub fn message(&self, e: &dyn Explain) -> String {
        e.message(self)
    }

    /// `e` explained (without the fields it names first).
    pub fn explain(&self, e: &dyn Explain) -> String {
        e.explain(self)
    }
}

impl<S: Fields> Names for FieldBlock<S> {
    fn field(&self, id: FieldId) -> String {
        match self.fields.iter().find(|(l, _)| l.id == id.whole()) {
            Some((l, _)) => element_name(l.meta.name, id.element()),
            None => format!("{id:?}"),
        }
    }

    fn choice(&self, id: FieldId, index: usize) -> String {
        let item = self.fields.iter().find_map(|(l, _)| match l.meta.spec {
            Spec::Choice(t) if l.id == id => t.items.get(index),
            _ => None,
        });
        match item {
            Some(i) => format!("{index} ({})", i.name),
            None => index.to_string(),
        }
    }
}

/// `info` with the enumeration types of `S`'s choice fields
/// ([`enumeration_types`]).
pub fn with_enumerations<S: Fields>(info: ModelInfo) -> ModelInfo {
    enumeration_types::<S>()
        .into_iter()
        .fold(info, ModelInfo::enumeration_type)
}

/// The enumeration types of the choice fields of `S` (each once, in the
/// order of the table), for the model's type definitions.
pub fn enumeration_types<S: Fields>() -> Vec<EnumType> {
    let mut out: Vec<EnumType> = Vec::new();
    for leaf in leaves(S::FIELDS) {
        if let Spec::Choice(t) = leaf.meta.spec {
            if out.iter().all(|e| e.name != t.name) {
                let mut e = EnumType::new(t.name, t.description);
                for (i, item) in t.items.iter().enumerate() {
                    e = e.item(item.name, i as i32, item.description);
                }
                out.push(e);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::VarType;

    mbs_numerics::choice! {
        /// A test choice.
        pub enum Mode as "Mode", "The mode" {
            Off = "off", "Nothing";
            On = "on", "Something";
        }
    }

    mbs_numerics::parameters! {
        /// Test parameters.
        #[derive(Copy)]
        pub struct Sample {
            a: "a", "m", Positive, 2.0, "first";
            w: [f64; 2] = reals("w", "", NonNegative, [1.0, 2.0], "weights");
            n: usize = integer("n", 2, "count", range(1, 5));
            on: bool = boolean("on", true, "switch");
            mode: Mode = choice("mode", Mode::On, "{mode:off} off, {mode:on} on");
            ts: f64 = real("ts", "s", Positive, 0.01, "step", range(1e-4, 1.0));
        }
    }

    #[test]
    fn declares_reads_and_names_every_kind() {
        let mut t = Table::new();
        let block = FieldBlock::declare(&mut t, &Sample::default(), "note");
        let names: Vec<_> = t.variables().iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a", "w[1]", "w[2]", "n", "on", "mode", "ts"]);
        // A range beside the rule is the variable's min and max.
        assert!(matches!(
            t.variables()[6].ty,
            VarType::Real { min: Some(lo), max: Some(hi), .. } if (lo, hi) == (1e-4, 1.0)
        ));
        let mode = &t.variables()[5];
        assert_eq!(
            mode.description.as_deref(),
            Some("0 (off) off, 1 (on) on (note)")
        );
        // An enumeration of its choice type in the table (the FMI 2.0 XML
        // writes it as an Integer over the items).
        assert!(
            matches!(&mode.ty, VarType::Enumeration { declared_type, start: Some(1) } if declared_type == "Mode")
        );
        assert!(matches!(
            t.variables()[3].ty,
            VarType::Integer {
                start: Some(2),
                min: Some(1),
                max: Some(5)
            }
        ));
        let mut store = Store::from_table(t.variables());
        assert_eq!(block.read(&store, Sample::default()), Ok(Sample::default()));
        let (w, mode) = match (block.fields[1].1, block.fields[4].1) {
            (Handle::Reals(w), Handle::Integer(m)) => (w, m),
            _ => panic!("handles of the kinds"),
        };
        store.set_integer(mode, 0);
        assert_eq!(
            block.read(&store, Sample::default()).unwrap().mode,
            Mode::Off
        );
        store.set_integer(mode, 2);
        assert!(block
            .read(&store, Sample::default())
            .unwrap_err()
            .contains("'mode' = 2"));
        store.set_integer(mode, 1);
        store.set_reals(w, &[1.0, -1.0]);
        assert_eq!(
            block.read(&store, Sample::default()).unwrap_err(),
            "parameter 'w[2]': must be a finite number >= 0, got -1"
        );
        assert_eq!(block.choice(Sample::mode, 1), "1 (on)");
        assert_eq!(block.field(Sample::w.at(0)), "w[1]");
        let types = enumeration_types::<Sample>();
        assert_eq!((types.len(), types[0].name.as_str()), (1, "Mode"));
    }
}
