//! One 10 ms `fmi2DoStep` of the plant through its FMI functions, as a host
//! calls it (inputs set, step, every Real output read).

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, Kind};
use fmi_test_host::Host;

fn do_step(c: &mut Criterion) {
    let fmu = Host::<fmu_plant::Model>::new("bench");
    assert_eq!(fmu.initialise(0.0), fmi2Status::fmi2OK);
    let inputs = [fmu.vr("u_s"), fmu.vr("u_l1"), fmu.vr("u_l2")];
    let outputs = fmu.vrs(Kind::Real, Causality::Output);
    let mut values = vec![0.0; outputs.len()];
    let mut t = 0.0f64;
    c.bench_function(
        &format!(
            "plant fmi2DoStep 10 ms (set inputs, step, get {} outputs)",
            outputs.len()
        ),
        |b| {
            b.iter(|| {
                let u = [
                    0.3 * (0.7 * t).sin(),
                    0.05 * (0.5 * t).sin(),
                    -0.04 * (0.9 * t + 0.3).sin(),
                ];
                fmu.set_reals(&inputs, &u);
                let st = fmu.do_step(t, 0.01);
                assert_eq!(st, fmi2Status::fmi2OK);
                t += 0.01;
                fmu.get_reals(&outputs, &mut values);
            })
        },
    );
}

criterion_group!(benches, do_step);
criterion_main!(benches);
