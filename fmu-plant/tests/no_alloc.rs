//! After initialisation `fmi2DoStep` allocates nothing: 1000 steps of
//! 10 ms with changing inputs and every output read, counted by a global
//! allocator that counts this thread's allocations.

use alloc_count::{allocations, installed, CountingAllocator};
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};
use fmi_test_host::Host;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn a_thousand_plant_steps_allocate_nothing() {
    assert!(installed());
    let fmu = Host::<fmu_plant::Model>::new("plant");
    assert_eq!(fmu.initialise(0.0), fmi2Status::fmi2OK);
    let inputs = [fmu.vr("u_s"), fmu.vr("u_l1"), fmu.vr("u_l2")];
    let outputs = fmu.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let ((), n) = allocations(|| {
        for k in 0..1000 {
            let t = k as f64 * 0.01;
            let u = [
                0.3 * (0.7 * t).sin(),
                0.05 * (0.5 * t).sin(),
                -0.04 * (0.9 * t + 0.3).sin(),
            ];
            assert_eq!(fmu.set_reals(&inputs, &u), fmi2Status::fmi2OK);
            assert_eq!(fmu.do_step(t, 0.01), fmi2Status::fmi2OK);
            assert_eq!(fmu.get_reals(&outputs, &mut values), fmi2Status::fmi2OK);
        }
    });
    assert!(values.iter().all(|v| v.is_finite()));
    // The trolley moved: the steps did work.
    assert!((fmu.real("s") - 16.0).abs() > 1e-3, "s = {}", fmu.real("s"));
    assert_eq!(n, 0, "{n} heap allocations in 1000 plant steps");
}
