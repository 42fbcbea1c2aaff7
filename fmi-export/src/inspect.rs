//! Looking into any serde value: the first non-finite number it holds and
//! the first leaf where it differs from another value, each with its path
//! (`controller.1.estimator.filter.mean[3]`). A model uses them to check a
//! restored state (see [`CoSimModel::load_state`](crate::CoSimModel::load_state))
//! without writing out every field; the walk allocates nothing until it has
//! found something.

use std::fmt;

use serde::ser::{self, Serialize, Serializer};

/// The path of the first non-finite `f64` or `f32` in `value`, if any.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<String> {
    let mut walk = Walk {
        path: Vec::new(),
        on_leaf: |path: &[Segment], leaf: Leaf| match leaf {
            Leaf::Float(x) if !x.is_finite() => Err(Stop(format!("{} = {x}", render(path)))),
            _ => Ok(()),
        },
    };
    value.serialize(&mut walk).err().map(|s| s.0)
}

/// The first leaf where `a` and `b` differ (numbers compared bit for bit),
/// as `path: a-value vs b-value`, if any.
pub fn first_difference<T: Serialize + ?Sized>(a: &T, b: &T) -> Option<String> {
    let (la, lb) = (leaves(a), leaves(b));
    for (x, y) in la.iter().zip(&lb) {
        if x != y {
            return Some(if x.0 == y.0 {
                format!("{} = {} vs {}", x.0, x.1, y.1)
            } else {
                format!("{} vs {}", x.0, y.0)
            });
        }
    }
    (la.len() != lb.len()).then(|| format!("{} vs {} values", la.len(), lb.len()))
}

/// Every leaf of `value` with its path.
fn leaves<T: Serialize + ?Sized>(value: &T) -> Vec<(String, Leaf)> {
    let mut out = Vec::new();
    let mut walk = Walk {
        path: Vec::new(),
        on_leaf: |path: &[Segment], leaf: Leaf| {
            out.push((render(path), leaf));
            Ok(())
        },
    };
    // Collecting never stops the walk.
    let _ = value.serialize(&mut walk);
    out
}

/// A scalar of a value.
#[derive(Clone, Debug)]
enum Leaf {
    Float(f64),
    Int(i128),
    Bool(bool),
    Text(String),
    Nothing,
}

impl PartialEq for Leaf {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Leaf::Float(a), Leaf::Float(b)) => a.to_bits() == b.to_bits(),
            (Leaf::Int(a), Leaf::Int(b)) => a == b,
            (Leaf::Bool(a), Leaf::Bool(b)) => a == b,
            (Leaf::Text(a), Leaf::Text(b)) => a == b,
            (Leaf::Nothing, Leaf::Nothing) => true,
            _ => false,
        }
    }
}

impl fmt::Display for Leaf {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Leaf::Float(x) => write!(f, "{x}"),
            Leaf::Int(x) => write!(f, "{x}"),
            Leaf::Bool(x) => write!(f, "{x}"),
            Leaf::Text(x) => write!(f, "{x:?}"),
            Leaf::Nothing => write!(f, "none"),
        }
    }
}

/// One step of a path.
#[derive(Clone, Copy, Debug)]
enum Segment {
    Field(&'static str),
    Index(usize),
}

fn render(path: &[Segment]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            Segment::Field(name) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(name);
            }
            Segment::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    if s.is_empty() {
        s.push_str("(value)");
    }
    s
}

/// Ends a walk: what was found.
#[derive(Debug)]
struct Stop(String);

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Stop(msg.to_string())
    }
}

/// A serializer that visits every leaf with its path.
struct Walk<F> {
    path: Vec<Segment>,
    on_leaf: F,
}

type Done = Result<(), Stop>;

impl<F: FnMut(&[Segment], Leaf) -> Done> Walk<F> {
    fn leaf(&mut self, leaf: Leaf) -> Done {
        (self.on_leaf)(&self.path, leaf)
    }
    fn child<T: Serialize + ?Sized>(&mut self, seg: Segment, value: &T) -> Done {
        self.path.push(seg);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

macro_rules! leaf_methods {
    ($($method:ident: $ty:ty => $leaf:expr;)*) => {$(
        fn $method(self, v: $ty) -> Done {
            #[allow(clippy::redundant_closure_call)]
            self.leaf(($leaf)(v))
        }
    )*};
}

impl<'w, F: FnMut(&[Segment], Leaf) -> Done> Serializer for &'w mut Walk<F> {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Items<'w, F>;
    type SerializeTuple = Items<'w, F>;
    type SerializeTupleStruct = Items<'w, F>;
    type SerializeTupleVariant = Items<'w, F>;
    type SerializeMap = Items<'w, F>;
    type SerializeStruct = Items<'w, F>;
    type SerializeStructVariant = Items<'w, F>;

    leaf_methods! {
        serialize_bool: bool => Leaf::Bool;
        serialize_i8: i8 => |v| Leaf::Int(i128::from(v));
        serialize_i16: i16 => |v| Leaf::Int(i128::from(v));
        serialize_i32: i32 => |v| Leaf::Int(i128::from(v));
        serialize_i64: i64 => |v| Leaf::Int(i128::from(v));
        serialize_i128: i128 => Leaf::Int;
        serialize_u8: u8 => |v| Leaf::Int(i128::from(v));
        serialize_u16: u16 => |v| Leaf::Int(i128::from(v));
        serialize_u32: u32 => |v| Leaf::Int(i128::from(v));
        serialize_u64: u64 => |v| Leaf::Int(i128::from(v));
        serialize_f32: f32 => |v| Leaf::Float(f64::from(v));
        serialize_f64: f64 => Leaf::Float;
        serialize_char: char => |v: char| Leaf::Text(v.to_string());
        serialize_str: &str => |v: &str| Leaf::Text(v.to_owned());
        serialize_bytes: &[u8] => |v: &[u8]| Leaf::Text(format!("{v:?}"));
    }

    fn serialize_u128(self, v: u128) -> Done {
        self.leaf(i128::try_from(v).map_or(Leaf::Text(v.to_string()), Leaf::Int))
    }
    fn serialize_none(self) -> Done {
        self.leaf(Leaf::Nothing)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Done {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Done {
        self.leaf(Leaf::Nothing)
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Done {
        self.leaf(Leaf::Nothing)
    }
    fn serialize_unit_variant(self, _name: &'static str, _i: u32, variant: &'static str) -> Done {
        self.leaf(Leaf::Text(variant.to_owned()))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _name: &'static str, v: &T) -> Done {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        _i: u32,
        variant: &'static str,
        v: &T,
    ) -> Done {
        self.child(Segment::Field(variant), v)
    }
    fn serialize_seq(self, _len: Option<usize>) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, None))
    }
    fn serialize_tuple(self, _len: usize) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, None))
    }
    fn serialize_tuple_struct(
        self,
        _name: &'static str,
        _len: usize,
    ) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, None))
    }
    fn serialize_tuple_variant(
        self,
        _name: &'static str,
        _i: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, Some(variant)))
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, None))
    }
    fn serialize_struct(self, _name: &'static str, _len: usize) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, None))
    }
    fn serialize_struct_variant(
        self,
        _name: &'static str,
        _i: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Items<'w, F>, Stop> {
        Ok(Items::new(self, Some(variant)))
    }
}

/// The elements or fields of one compound value.
struct Items<'w, F> {
    walk: &'w mut Walk<F>,
    next: usize,
    /// An enum variant: its name is a segment of the path.
    variant: bool,
}

impl<'w, F: FnMut(&[Segment], Leaf) -> Done> Items<'w, F> {
    fn new(walk: &'w mut Walk<F>, variant: Option<&'static str>) -> Self {
        if let Some(v) = variant {
            walk.path.push(Segment::Field(v));
        }
        Items {
            walk,
            next: 0,
            variant: variant.is_some(),
        }
    }
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        let i = self.next;
        self.next += 1;
        self.walk.child(Segment::Index(i), v)
    }
    fn field<T: Serialize + ?Sized>(&mut self, name: &'static str, v: &T) -> Done {
        self.walk.child(Segment::Field(name), v)
    }
    fn end(self) -> Done {
        if self.variant {
            self.walk.path.pop();
        }
        Ok(())
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeSeq for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        self.element(v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeTuple for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        self.element(v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeTupleStruct for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        self.element(v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeTupleVariant for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        self.element(v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeMap for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Done {
        self.element(k)
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Done {
        self.element(v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeStruct for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, name: &'static str, v: &T) -> Done {
        self.field(name, v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

impl<F: FnMut(&[Segment], Leaf) -> Done> ser::SerializeStructVariant for Items<'_, F> {
    type Ok = ();
    type Error = Stop;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, name: &'static str, v: &T) -> Done {
        self.field(name, v)
    }
    fn end(self) -> Done {
        Items::end(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Inner {
        v: Vec<f64>,
        e: Option<(u8, f64)>,
    }

    #[derive(serde::Serialize)]
    enum Kind {
        Plain,
        Wrapped(Inner),
        Named { x: f64 },
    }

    #[derive(serde::Serialize)]
    struct Outer {
        a: f64,
        inner: Inner,
        kinds: [Kind; 3],
        name: String,
    }

    fn sample() -> Outer {
        Outer {
            a: 1.0,
            inner: Inner {
                v: vec![0.0, -0.0, 2.5],
                e: Some((3, 4.0)),
            },
            kinds: [
                Kind::Plain,
                Kind::Wrapped(Inner {
                    v: vec![1.0],
                    e: None,
                }),
                Kind::Named { x: 5.0 },
            ],
            name: "n".into(),
        }
    }

    #[test]
    fn finds_the_first_non_finite_number_with_its_path() {
        let mut s = sample();
        assert_eq!(first_non_finite(&s), None);
        s.inner.v[2] = f64::NAN;
        assert_eq!(first_non_finite(&s).unwrap(), "inner.v[2] = NaN");
        s.inner.v[2] = 0.0;
        s.kinds[2] = Kind::Named {
            x: f64::NEG_INFINITY,
        };
        assert_eq!(first_non_finite(&s).unwrap(), "kinds[2].Named.x = -inf");
        s.kinds[2] = Kind::Plain;
        s.inner.e = Some((3, f64::INFINITY));
        assert_eq!(first_non_finite(&s).unwrap(), "inner.e[1] = inf");
        assert_eq!(first_non_finite(&f64::NAN).unwrap(), "(value) = NaN");
    }

    #[test]
    fn finds_the_first_difference_bit_for_bit() {
        let (a, mut b) = (sample(), sample());
        assert_eq!(first_difference(&a, &b), None);
        b.inner.v[1] = 0.0; // -0.0 and 0.0 differ in their bits
        assert_eq!(first_difference(&a, &b).unwrap(), "inner.v[1] = -0 vs 0");
        let mut b = sample();
        b.kinds[1] = Kind::Plain;
        assert_eq!(
            first_difference(&a, &b).unwrap(),
            "kinds[1].Wrapped.v[0] vs kinds[1]"
        );
        let mut b = sample();
        b.inner.v.push(1.0);
        assert!(first_difference(&a, &b).unwrap().contains("inner.v[3]"));
        let mut b = sample();
        b.name = "m".into();
        assert_eq!(first_difference(&a, &b).unwrap(), "name = \"n\" vs \"m\"");
    }
}
