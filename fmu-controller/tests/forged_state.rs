//! What a forged FMU state of the controller can make it allocate: a real
//! state after 50 closed-loop samples (a tabulated reference with LTV
//! gains), forged at every byte of its payload with f64 values far out of
//! range, its checksum recomputed, restored through the C functions, five
//! steps after each accepted one; every allocation measured by a counting
//! allocator. The decoding is bounded by its budgets, and a forged
//! configuration that initialisation accepts builds no larger tables than
//! that initialisation does.

#[allow(dead_code)] // the helpers of the other tests
mod support;

use alloc_count::{installed, usage, CountingAllocator, Usage};
use fmi_export::types::fmi2Status;
use support::{command_vrs, reading_vrs, Controller, Plant};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The reference's duration, a value no other parameter has.
const DURATION: f64 = 9.75;

fn controller(duration: f64) -> Controller {
    let c = Controller::new("controller");
    for (name, v) in [
        ("x_p_d_start", 4.0),
        ("z_p_d_start", 4.0),
        ("x_p_d_end", 6.0),
        ("z_p_d_end", 6.0),
        ("t_ref_start", 0.25),
        ("t_ref_duration", duration),
        ("ltv_horizon", 4.0),
        ("s_start", 4.0),
        ("x_p_start", 4.0),
        ("z_p_start", 4.0),
    ] {
        assert_eq!(c.set_real(name, v), fmi2Status::fmi2OK, "{name}");
    }
    assert_eq!(c.set_integer("controller", 2), fmi2Status::fmi2OK);
    assert_eq!(
        c.set_boolean("init_from_readings", false),
        fmi2Status::fmi2OK
    );
    c
}

/// The controller after 50 samples in closed loop, and its state.
fn after_50_samples() -> (Controller, Vec<u8>) {
    let c = controller(DURATION);
    assert_eq!(c.initialise(0.0), fmi2Status::fmi2OK);
    let (readings, commands) = (reading_vrs(&c), command_vrs(&c));
    let mut plant = Plant::new(1);
    let mut u = [0.0; 3];
    for k in 0..50 {
        assert_eq!(
            c.set_reals(&readings, &plant.readings(&u)),
            fmi2Status::fmi2OK
        );
        assert_eq!(c.do_step(k as f64 * 0.01, 0.01), fmi2Status::fmi2OK);
        assert_eq!(c.get_reals(&commands, &mut u), fmi2Status::fmi2OK);
        plant.step(&u);
    }
    let s = c.get_state();
    let bytes = c.serialize(&s);
    (c, bytes)
}

/// FNV-1a 64, the envelope's checksum.
fn fnv1a(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325, |h, &x| {
        (h ^ u64::from(x)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The payload's range in a sealed state (after the magic, the version,
/// the GUID, the layout and the payload length).
fn payload(state: &[u8]) -> std::ops::Range<usize> {
    let u32_at = |i: usize| u32::from_le_bytes(state[i..i + 4].try_into().unwrap()) as usize;
    let guid = 12;
    let layout = guid + 4 + u32_at(guid);
    let start = layout + 4 + u32_at(layout) + 8;
    start..state.len() - 8
}

fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = fnv1a(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

/// Restores `forged` (then five steps if accepted, every output finite)
/// and puts `good` back; what the restore and the steps took.
fn try_forged(c: &Controller, forged: &[u8], good: &[u8], t: f64) -> (bool, Usage) {
    let outputs = c.vrs(fmi_export::Kind::Real, fmi_export::Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let (accepted, used) = usage(|| {
        let st = c.restore(forged);
        assert!(
            st == fmi2Status::fmi2OK || st == fmi2Status::fmi2Error,
            "{st:?}"
        );
        if st == fmi2Status::fmi2OK {
            for k in 0..5 {
                if c.do_step(t + k as f64 * 0.01, 0.01) != fmi2Status::fmi2OK {
                    break;
                }
                assert_eq!(c.get_reals(&outputs, &mut values), fmi2Status::fmi2OK);
                assert!(values.iter().all(|v| v.is_finite()));
            }
        }
        st == fmi2Status::fmi2OK
    });
    assert_eq!(c.restore(good), fmi2Status::fmi2OK);
    (accepted, used)
}

#[test]
fn forged_states_allocate_within_their_bounds() {
    assert!(installed());
    let (c, good) = after_50_samples();
    let range = payload(&good);
    let mut largest = Usage::default();
    let mut accepted = 0;
    let mut forged = 0;
    for i in range.start..range.end - 8 {
        for v in [1e300, -1e300, 5.7344e4, -1.0, f64::from_bits(u64::MAX)] {
            let mut b = good.clone();
            b[i..i + 8].copy_from_slice(&v.to_le_bytes());
            let (ok, used) = try_forged(&c, &reseal(b), &good, 0.5);
            forged += 1;
            accepted += usize::from(ok);
            if used.largest > largest.largest {
                largest = used;
            }
        }
    }
    println!(
        "{forged} forged states of {} bytes, {accepted} accepted; largest allocation {} bytes, peak {} bytes",
        good.len(),
        largest.largest,
        largest.peak
    );
    assert!(accepted > 0 && accepted < forged);
    // Decoding stays within the store's and the model's budgets (1 MiB of
    // text at most, the model 4 KiB plus the gains of the longest table of
    // this configuration, about 300 kB), a growing sequence at most twice
    // its elements; the configuration being the instance's own, no table
    // is rebuilt.
    assert!(largest.largest <= 1 << 20, "{largest:?}");
    assert!(largest.peak <= 2 << 20, "{largest:?}");
}

#[test]
fn a_forged_configuration_builds_no_more_than_initialisation_does() {
    assert!(installed());
    let (c, good) = after_50_samples();
    let range = payload(&good);
    let old = DURATION.to_le_bytes();
    let with_duration = |d: f64| {
        let mut b = good.clone();
        let mut at = range.start;
        while let Some(k) = b[at..range.end].windows(8).position(|w| w == old) {
            b[at + k..at + k + 8].copy_from_slice(&d.to_le_bytes());
            at += k + 8;
        }
        reseal(b)
    };
    // In the parameters and in the controller's configuration alike: what
    // initialisation would build for it, and no more.
    let d = 99.75;
    let (ok, restored) = try_forged(&c, &with_duration(d), &good, 0.5);
    assert!(ok, "a configuration initialisation accepts");
    let fresh = controller(d);
    let (st, init) = usage(|| fresh.initialise(0.0));
    assert_eq!(st, fmi2Status::fmi2OK);
    println!("t_ref_duration = {d} s: restore {restored:?}, initialisation {init:?}");
    assert!(restored.largest <= init.largest, "{restored:?} vs {init:?}");
    // The duration of the allocation (57 344 s at Ts = 10 ms):
    // refused at restore before any table is built, as the set call refuses
    // it (outside the parameter's range).
    let (ok, refused) = try_forged(&c, &with_duration(57_343.74), &good, 0.5);
    assert!(!ok);
    assert!(refused.largest < 1 << 20, "{refused:?}");
    let fresh = controller(DURATION);
    assert_eq!(
        fresh.set_real("t_ref_duration", 57_343.74),
        fmi2Status::fmi2Error
    );
}
