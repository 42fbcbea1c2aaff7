//! FMU state: rollback, serialisation, refusal of bad bytes and pointers.

use std::ffi::c_void;

use crate::host::*;

fn run(h: &Host, t0: f64, n: usize, dt: f64) -> Vec<Vec<u64>> {
    (0..n)
        .map(|k| {
            // Vary the input so the continuation depends on the time too.
            assert_eq!(h.set_real(demo::F, (t0 + k as f64 * dt).sin()), fmi2OK);
            assert_eq!(h.step(t0 + k as f64 * dt, dt), fmi2OK);
            h.outputs()
        })
        .collect()
}

fn noisy() -> Host {
    let h = Host::new();
    assert_eq!(h.setup(None), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.set_real(demo::NOISE, 0.01), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    h
}

#[test]
fn rollback_reproduces_outputs_bit_for_bit() {
    let h = noisy();
    run(&h, 0.0, 50, 0.01);
    let s = h.get_state();
    let a = run(&h, 0.5, 50, 0.01);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, fmi2OK);
    assert_eq!(h.time(), 0.5);
    let b = run(&h, 0.5, 50, 0.01);
    assert_eq!(a, b);
    // The same state again, and a tunable parameter restored with it.
    assert_eq!(h.set_real(demo::C, 3.0), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, fmi2OK);
    assert_eq!(h.real(demo::C), 0.5);
    assert_eq!(run(&h, 0.5, 50, 0.01), a);
    let mut s = s;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut s) }, fmi2OK);
    assert!(s.is_null());
}

#[test]
fn get_fmu_state_overwrites_a_given_state() {
    let h = noisy();
    let mut s = h.get_state();
    let first = s;
    run(&h, 0.0, 10, 0.01);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut s) }, fmi2OK);
    assert_eq!(s, first, "the memory is reused");
    run(&h, 0.1, 10, 0.01);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, fmi2OK);
    assert_eq!(
        h.time(),
        9.0 * 0.01 + 0.01,
        "the state of the second fmi2GetFMUstate"
    );
}

#[test]
fn serialized_state_continues_in_a_fresh_instance() {
    let h = noisy();
    run(&h, 0.0, 30, 0.01);
    let s = h.get_state();
    let bytes = h.serialize(s);
    let a = run(&h, 0.3, 30, 0.01);

    // A fresh instance, straight from Instantiated (as fmpy does).
    let q = Host::named("other");
    let (st, r) = q.deserialize(&bytes);
    assert_eq!(st, fmi2OK, "{}", q.log_text());
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetFMUstate(q.c, r) },
        fmi2OK,
        "{}",
        q.log_text()
    );
    assert_eq!(q.time(), 0.3);
    assert_eq!(run(&q, 0.3, 30, 0.01), a);
    // Two instances in the same state serialize to the same bytes.
    let s1 = h.get_state();
    let s2 = q.get_state();
    assert_eq!(h.serialize(s1), q.serialize(s2));
}

/// FNV-1a 64, the documented checksum of the format.
fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf29ce484222325u64, |h, &x| {
        (h ^ u64::from(x)).wrapping_mul(0x100000001b3)
    })
}

fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fnv(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn bad_bytes_refused_saying_why() {
    let h = noisy();
    run(&h, 0.0, 5, 0.01);
    let good = h.serialize(h.get_state());
    assert_eq!(&good[..8], b"RSFMI2ST");
    assert_eq!(
        fnv(&good[..good.len() - 8]).to_le_bytes(),
        good[good.len() - 8..]
    );

    let mut cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "garbage",
            (0..good.len()).map(|i| (i * 37 % 251) as u8).collect(),
            "bad magic",
        ),
        ("empty", Vec::new(), "truncated"),
        ("one byte", b"R".to_vec(), "truncated"),
        ("half", good[..good.len() / 2].to_vec(), "truncated"),
        (
            "last byte missing",
            good[..good.len() - 1].to_vec(),
            "truncated",
        ),
        (
            "trailing bytes",
            [good.clone(), vec![0; 8]].concat(),
            "trailing bytes",
        ),
    ];
    let mut flipped = good.clone();
    let mid = good.len() / 2;
    flipped[mid] ^= 0x40;
    cases.push(("flipped bit", flipped, "checksum mismatch"));
    let mut v1 = good.clone();
    v1[8] = 1;
    cases.push((
        "version 1",
        reseal(v1),
        "format version 1, an older layout; this FMU reads version 2",
    ));
    let mut v3 = good.clone();
    v3[8] = 3;
    cases.push((
        "version 3",
        reseal(v3),
        "format version 3, an unknown layout",
    ));
    let mut other = good.clone();
    other[17] = if other[17] == b'a' { b'b' } else { b'a' }; // first GUID digit, after "{"
    cases.push(("other GUID", reseal(other), "belongs to a different FMU"));

    for (case, bytes, expected) in cases {
        let q = Host::new();
        let (st, s) = q.deserialize(&bytes);
        assert_eq!(st, fmi2Error, "{case}");
        assert!(s.is_null(), "{case}");
        q.assert_error_logged("fmi2DeSerializeFMUstate: ");
        q.assert_error_logged(expected);
    }
    // The good bytes still work.
    let q = Host::new();
    let (st, s) = q.deserialize(&good);
    assert_eq!(st, fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(q.c, s) }, fmi2OK);
    assert_eq!(q.step(0.05, 0.01), fmi2OK);
}

#[test]
fn foreign_and_freed_state_pointers_refused() {
    let h = Host::new();
    h.init();
    let mut junk = [0u64; 4];
    let foreign = junk.as_mut_ptr().cast::<c_void>();
    // SAFETY: a live instance; the layer checks the state pointer against its own states before using it.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, foreign) }, fmi2Error);
    h.assert_error_logged("was not created by this instance");

    let a = Host::new();
    a.init();
    let b = Host::new();
    b.init();
    let sa = a.get_state();
    assert_eq!(
        // SAFETY: a live instance; the layer checks the state pointer against its own states before using it.
        unsafe { fmi2SetFMUstate(b.c, sa) },
        fmi2Error,
        "a state of another instance"
    );
    let mut n = 0usize;
    assert_eq!(
        // SAFETY: a live instance; the layer checks the state pointer against its own states before using it.
        unsafe { fmi2SerializedFMUstateSize(b.c, foreign, &mut n) },
        fmi2Error
    );

    let c = Host::new();
    c.init();
    let mut s = c.get_state();
    let copy = s;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2FreeFMUstate(c.c, &mut s) }, fmi2OK);
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2FreeFMUstate(c.c, &mut s) },
        fmi2OK,
        "freeing NULL is ignored"
    );
    // SAFETY: a live instance; the layer checks the state pointer against its own states before using it.
    assert_eq!(unsafe { fmi2SetFMUstate(c.c, copy) }, fmi2Error);
    c.assert_error_logged("was not created by this instance (or was freed)");

    let d = Host::new();
    d.init();
    let mut s = foreign;
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2GetFMUstate(d.c, &mut s) },
        fmi2Error,
        "a non-NULL *FMUstate must be ours"
    );
    assert_eq!(
        // SAFETY: a live instance (or NULL, which the layer refuses); NULL arrays where the test wants them, refused unless empty.
        unsafe { fmi2SetFMUstate(Host::new().c, std::ptr::null_mut()) },
        fmi2Error
    );
}

#[test]
fn serialize_checks_the_buffer() {
    let h = Host::new();
    h.init();
    let s = h.get_state();
    let mut n = 0usize;
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SerializedFMUstateSize(h.c, s, &mut n) },
        fmi2OK
    );
    let mut buf = vec![0u8; n - 1];
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SerializeFMUstate(h.c, s, buf.as_mut_ptr().cast(), n - 1) },
        fmi2Error
    );
    h.assert_error_logged(&format!(
        "buffer of {} bytes is too small, {n} needed",
        n - 1
    ));
}

#[test]
fn set_fmu_state_recovers_from_the_error_state() {
    let h = noisy();
    run(&h, 0.0, 10, 0.01);
    let s = h.get_state();
    let a = run(&h, 0.1, 10, 0.01);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, fmi2OK);
    assert_eq!(h.set_real(demo::F, f64::NAN), fmi2Error);
    assert_eq!(h.step(0.1, 0.01), fmi2Error, "in the Error state");
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, fmi2OK);
    assert_eq!(run(&h, 0.1, 10, 0.01), a);
}
