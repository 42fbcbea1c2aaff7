//! The tables of every kind of field, their checks and names.

use super::*;

crate::choice! {
    /// A test choice.
    pub enum Colour as "Colour", "A colour" {
        Red = "red", "The first";
        Green = "green", "The second";
    }
}

crate::parameters! {
    /// Nested test parameters.
    #[derive(Copy)]
    pub struct Inner {
        x: "x", "m", Finite, 3.0, "inner";
    }
}

crate::parameters! {
    /// Test parameters.
    #[derive(Copy)]
    pub struct Sample {
        a: "a", "m", Positive, 2.0, "first";
        b: "b_name", "", NonNegative, 0.0, "second";
        c: "c", "rad", Finite, -1.0, "third";
        w: [f64; 3] = reals("w", "", NonNegative, [1.0, 2.0, 3.0], "weights");
        n: usize = integer("n", 2, "count", range(1, 5));
        on: bool = boolean("on", true, "switch");
        colour: Colour = choice("colour", Colour::Green, "which");
        inner: Inner = group("nested");
        r: f64 = real("r", "s", Positive, 0.5, "ranged", range(0.1, 1.0));
        t0: f64 = internal(7.0);
    }
}

#[test]
fn defaults_fields_and_checks() {
    let s = Sample::default();
    assert_eq!(
        (s.a, s.b, s.c, s.w, s.n, s.on),
        (2.0, 0.0, -1.0, [1.0, 2.0, 3.0], 2, true)
    );
    assert_eq!(
        (s.colour, s.inner.x, s.r, s.t0),
        (Colour::Green, 3.0, 0.5, 7.0)
    );
    let names: Vec<_> = Sample::leaves().iter().map(|l| l.meta.name).collect();
    assert_eq!(
        names,
        ["a", "b_name", "c", "w", "n", "on", "colour", "x", "r"]
    );
    assert_eq!(
        Sample::FIELDS.len(),
        9,
        "internal fields are not in the table"
    );
    assert_eq!(s.validate(), Ok(()));
    for (i, bad) in [(0, 0.0), (1, -1e-9), (2, f64::NAN), (0, f64::INFINITY)] {
        let mut t = s;
        match t.slot(FieldId::field(i)) {
            Some(Slot::Real(v)) => *v = bad,
            _ => panic!("a real field"),
        }
        let e = t.validate().unwrap_err();
        assert_eq!(e.field, FieldId::field(i));
        assert_eq!(e.name, Sample::FIELDS[i].name);
        assert!(e.to_string().contains(match Sample::FIELDS[i].spec {
            Spec::Real { rule, .. } => rule.wording(),
            _ => unreachable!(),
        }));
    }
}

#[test]
fn arrays_integers_groups_and_ranges() {
    let mut s = Sample::default();
    s.w[2] = -1.0;
    let e = s.validate().unwrap_err();
    assert_eq!(e.field, Sample::w.at(2));
    assert_eq!(
        e.to_string(),
        "parameter 'w[3]': must be a finite number >= 0, got -1"
    );
    s.w[2] = 1.0;
    s.n = 6;
    assert_eq!(
        s.validate().unwrap_err().to_string(),
        "parameter 'n': must be within [1, 5], got 6"
    );
    s.n = 1;
    s.inner.x = f64::NAN;
    assert_eq!(
        s.validate().unwrap_err().field,
        Sample::inner.then(Inner::x)
    );
    s.inner.x = 0.0;
    s.r = 2.0;
    assert_eq!(s.validate().unwrap_err().field, Sample::r);
    s.r = 0.5;
    // Written through the slots, read back through the values.
    match s.slot(Sample::inner.then(Inner::x)) {
        Some(Slot::Real(v)) => *v = 4.0,
        _ => panic!("inner x"),
    }
    match s.slot(Sample::colour) {
        Some(Slot::Choice(c)) => assert!(c.set_item(0) && !c.set_item(2)),
        _ => panic!("colour"),
    }
    match s.slot(Sample::n) {
        Some(Slot::Integer(n)) => assert!(n.set(3) && !n.set(-1)),
        _ => panic!("n"),
    }
    assert_eq!((s.inner.x, s.colour, s.n), (4.0, Colour::Red, 3));
    assert!(matches!(s.get(Sample::colour), Some(Value::Choice(0))));
    assert!(s.get(FieldId::field(9)).is_none());
    let leaf = leaf(Sample::FIELDS, Sample::inner.then(Inner::x)).unwrap();
    assert_eq!((leaf.meta.name, leaf.note), ("x", "nested"));
}

#[test]
fn names_and_choices() {
    assert_eq!(Colour::TYPE.items[1].name, "green");
    assert_eq!(
        (Colour::Green.index(), Colour::from_index(0)),
        (1, Some(Colour::Red))
    );
    assert_eq!(Colour::from_index(2), None);
    let n = TableNames(Sample::FIELDS);
    assert_eq!(n.field(Sample::w.at(0)), "w[1]");
    assert_eq!(n.field(Sample::inner.then(Inner::x)), "x");
    assert_eq!(n.choice(Sample::colour, 1), "green");
    struct Both;
    impl Explain for Both {
        fn fields(&self) -> Vec<FieldId> {
            vec![Sample::a, Sample::colour]
        }
        fn explain(&self, names: &dyn Names) -> String {
            format!(
                "needs {} = {}",
                names.field(Sample::colour),
                names.choice(Sample::colour, 0)
            )
        }
    }
    assert_eq!(
        Both.message(&n),
        "parameter 'a, colour': needs colour = red"
    );
}
