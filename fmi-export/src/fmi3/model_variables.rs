//! The FMI 3.0 view of a variable table: what an FMI 3.0 importer sees
//! (one array variable where FMI 2.0 lists `Q[1]` ... `Q[n]`, an
//! independent `time`, value references unique over all types) and where
//! each value lives in the shared [`Store`](crate::store::Store).
//!
//! The table is the one source of truth; this view adds no name, unit or
//! description. What it needs from the table is written down in
//! [`ArrayGroup`]: the runs of consecutive entries the table declares
//! elements of one array ([`Variable::array`], set by the parameter
//! tables' fixed-length arrays such as `Q_LQR`); elements must agree in
//! everything but their start values. An entry named `name[k]` without
//! that declaration stays a scalar of that name.

use std::collections::HashMap;

use crate::variables::{VarType, Variable};

/// The FMI 3.0 type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Fmi3Type {
    Float64,
    Int32,
    /// A seed ([`Variable::seed`]): the Integer's 32 bits, unsigned.
    UInt64,
    /// Read and written with `fmi3GetInt64`/`fmi3SetInt64`.
    Enumeration,
    Boolean,
    String,
}

impl Fmi3Type {
    /// The element name in `<ModelVariables>`.
    pub fn element(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::UInt64 => "UInt64",
            Fmi3Type::Enumeration => "Enumeration",
            Fmi3Type::Boolean => "Boolean",
            Fmi3Type::String => "String",
        }
    }

    /// The `fmi3Get/Set` function family that reads this type.
    pub fn access(self) -> &'static str {
        match self {
            Fmi3Type::Float64 => "Float64",
            Fmi3Type::Int32 => "Int32",
            Fmi3Type::UInt64 => "UInt64",
            Fmi3Type::Enumeration => "Int64",
            Fmi3Type::Boolean => "Boolean",
            Fmi3Type::String => "String",
        }
    }

    fn of(v: &Variable) -> Fmi3Type {
        match v.ty {
            VarType::Real { .. } => Fmi3Type::Float64,
            VarType::Integer { .. } if v.seed => Fmi3Type::UInt64,
            VarType::Integer { .. } => Fmi3Type::Int32,
            VarType::Enumeration { .. } => Fmi3Type::Enumeration,
            VarType::Boolean { .. } => Fmi3Type::Boolean,
            VarType::String { .. } => Fmi3Type::String,
        }
    }
}

/// What the view needs from the table to declare an FMI 3.0 array: a run
/// of consecutive table entries that form one variable `name` of `len`
/// elements (FMI 2.0 writes them as `name[1]` ... `name[len]`). The
/// elements share type, causality, variability, unit, bounds and
/// description; only start values differ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrayGroup {
    pub name: String,
    /// Index of the first element in the table.
    pub first: usize,
    pub len: usize,
}

/// One FMI 3.0 variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Fmi3Variable {
    pub name: String,
    /// Unique over all types (FMI 3.0); `time` is 0.
    pub value_reference: u32,
    pub ty: Fmi3Type,
    /// The table entries it is made of (one for a scalar); `None` for the
    /// independent variable `time`, which lives in the instance.
    pub elements: Option<std::ops::Range<usize>>,
    /// Declared with `<Dimension start="n"/>`.
    pub array: bool,
}

impl Fmi3Variable {
    /// How many values `fmi3Get/Set` exchange for it.
    pub fn len(&self) -> usize {
        self.elements.as_ref().map_or(1, |r| r.len())
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The FMI 3.0 variables of a table, in table order after `time`.
#[derive(Clone, Debug)]
pub struct ModelVariables {
    pub vars: Vec<Fmi3Variable>,
    by_vr: HashMap<u32, usize>,
    by_name: HashMap<String, usize>,
}

/// Value reference of the independent variable.
pub const TIME_VR: u32 = 0;

/// Everything but the start value, for comparing array elements.
fn same_but_start(a: &Variable, b: &Variable) -> bool {
    let strip = |v: &Variable| {
        let mut t = v.ty.clone();
        match &mut t {
            VarType::Real { start, .. } => *start = None,
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => *start = None,
            VarType::Boolean { start } => *start = None,
            VarType::String { start } => *start = None,
        }
        t
    };
    strip(a) == strip(b)
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && a.description == b.description
        && a.depends_on == b.depends_on
        && a.initially_depends_on == b.initially_depends_on
}

/// The array groups the table declares: maximal runs of consecutive
/// entries that name the same array.
pub fn array_groups(vars: &[Variable]) -> Vec<ArrayGroup> {
    let mut groups = Vec::new();
    let mut i = 0;
    while i < vars.len() {
        let Some(name) = &vars[i].array else {
            i += 1;
            continue;
        };
        let len = vars[i..]
            .iter()
            .take_while(|v| v.array.as_ref() == Some(name))
            .count();
        groups.push(ArrayGroup {
            name: name.clone(),
            first: i,
            len,
        });
        i += len;
    }
    groups
}

impl ModelVariables {
    /// The view of `vars` with `groups` as arrays.
    pub fn new(vars: &[Variable], groups: &[ArrayGroup]) -> Result<ModelVariables, String> {
        let mut out = vec![Fmi3Variable {
            name: "time".to_owned(),
            value_reference: TIME_VR,
            ty: Fmi3Type::Float64,
            elements: None,
            array: false,
        }];
        let mut i = 0;
        while i < vars.len() {
            let (name, len, array) = match groups.iter().find(|g| g.first == i) {
                Some(g) => {
                    if g.len == 0 || i + g.len > vars.len() {
                        return Err(format!("array '{}' runs past the table", g.name));
                    }
                    if let Some(odd) = vars[i + 1..i + g.len]
                        .iter()
                        .find(|e| !same_but_start(&vars[i], e))
                    {
                        return Err(format!(
                            "array '{}': element '{}' differs from the first in more than its start value",
                            g.name, odd.name
                        ));
                    }
                    (g.name.clone(), g.len, true)
                }
                None => (vars[i].name.clone(), 1, false),
            };
            if name == "time" {
                return Err("'time' is the FMI 3.0 independent variable; rename it".to_owned());
            }
            out.push(Fmi3Variable {
                name,
                value_reference: out.len() as u32,
                ty: Fmi3Type::of(&vars[i]),
                elements: Some(i..i + len),
                array,
            });
            i += len;
        }
        let by_vr = out
            .iter()
            .enumerate()
            .map(|(k, v)| (v.value_reference, k))
            .collect();
        let mut by_name = HashMap::new();
        for (k, v) in out.iter().enumerate() {
            if by_name.insert(v.name.clone(), k).is_some() {
                return Err(format!("FMI 3.0 variable '{}' declared twice", v.name));
            }
        }
        Ok(ModelVariables {
            vars: out,
            by_vr,
            by_name,
        })
    }

    /// The view with the groups found by [`array_groups`].
    pub fn of_table(vars: &[Variable]) -> Result<ModelVariables, String> {
        ModelVariables::new(vars, &array_groups(vars))
    }

    pub fn get(&self, vr: u32) -> Option<&Fmi3Variable> {
        self.by_vr.get(&vr).map(|&k| &self.vars[k])
    }

    pub fn by_name(&self, name: &str) -> Option<&Fmi3Variable> {
        self.by_name.get(name).map(|&k| &self.vars[k])
    }

    /// The FMI 3.0 variable a table entry belongs to.
    pub fn containing(&self, table_index: usize) -> Option<&Fmi3Variable> {
        self.vars.iter().find(|v| {
            v.elements
                .as_ref()
                .is_some_and(|r| r.contains(&table_index))
        })
    }

    /// The FMI 3.0 value reference of the variable named `name` in the
    /// table (an element name `Q[3]` gives its array's).
    pub fn vr_of_table_name(&self, vars: &[Variable], name: &str) -> Option<u32> {
        let i = vars.iter().position(|v| v.name == name)?;
        self.containing(i).map(|v| v.value_reference)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Table;
    use crate::variables::{enumeration, integer, real};

    fn table() -> Vec<Variable> {
        let mut t = Table::new();
        t.real(real("u").input().start(0.0));
        for (k, q) in [1.0, 2.0, 3.0].iter().enumerate() {
            t.real(
                real(format!("Q[{}]", k + 1))
                    .parameter()
                    .start(*q)
                    .describe("weights")
                    .element_of("Q"),
            );
        }
        // Structured names without a declaration: scalars.
        t.real(real("w[1]").parameter().start(1.0).describe("a"));
        t.real(real("w[2]").parameter().start(1.0).describe("b"));
        t.integer(integer("n").parameter().start(2));
        t.integer(enumeration("mode", "Mode").parameter().start(1));
        t.real(real("y").output());
        t.into_variables()
    }

    #[test]
    fn arrays_as_the_table_declares() {
        let vars = table();
        let groups = array_groups(&vars);
        assert_eq!(
            groups,
            [ArrayGroup {
                name: "Q".into(),
                first: 1,
                len: 3
            },]
        );
        let m = ModelVariables::new(&vars, &groups).unwrap();
        let names: Vec<&str> = m.vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["time", "u", "Q", "w[1]", "w[2]", "n", "mode", "y"]);
        let q = m.by_name("Q").unwrap();
        assert!(q.array);
        assert_eq!(q.len(), 3);
        assert_eq!(q.elements, Some(1..4));
        assert_eq!(q.value_reference, 2);
        assert_eq!(m.get(2), Some(q));
        assert_eq!(m.vr_of_table_name(&vars, "Q[2]"), Some(2));
        assert_eq!(m.by_name("mode").unwrap().ty.access(), "Int64");
        assert_eq!(m.get(TIME_VR).unwrap().elements, None);
        // Unique references over all types.
        for (k, v) in m.vars.iter().enumerate() {
            assert_eq!(v.value_reference, k as u32);
        }
    }

    #[test]
    fn a_group_of_unlike_elements_is_refused() {
        let vars = table();
        let bad = [ArrayGroup {
            name: "w".into(),
            first: 4,
            len: 2,
        }];
        let e = ModelVariables::new(&vars, &bad).unwrap_err();
        assert!(e.contains("'w[2]'"), "{e}");
        // Two groups of one name.
        let twice = [
            ArrayGroup {
                name: "w".into(),
                first: 4,
                len: 1,
            },
            ArrayGroup {
                name: "w".into(),
                first: 5,
                len: 1,
            },
        ];
        assert!(ModelVariables::new(&vars, &twice).is_err());
        let past = [ArrayGroup {
            name: "y".into(),
            first: 8,
            len: 2,
        }];
        assert!(ModelVariables::new(&vars, &past).is_err());
    }
}
