//! One 10 ms `fmi2DoStep` of the plant, called through the exported C ABI
//! exactly as a host calls it (inputs set, step, outputs read).

use std::ffi::CString;
use std::ptr;

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::{fmi2CallbackFunctions, fmi2Status};
use fmu_plant::__fmi2_exports as fmi;

fn do_step(c: &mut Criterion) {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(fmi_export::guid::<fmu_plant::Model>()).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    unsafe {
        let inst = fmi::fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!inst.is_null());
        assert_eq!(
            fmi::fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi::fmi2EnterInitializationMode(inst), fmi2Status::fmi2OK);
        assert_eq!(fmi::fmi2ExitInitializationMode(inst), fmi2Status::fmi2OK);
        // Value references by name, as a host reads them from the XML.
        let vars = fmi_export::variables::<fmu_plant::Model>();
        let vr = |name: &str| vars.iter().find(|v| v.name == name).unwrap().vr;
        let inputs = [vr("u_s"), vr("u_l1"), vr("u_l2")];
        let outputs: Vec<u32> = vars
            .iter()
            .filter(|v| {
                v.causality == fmi_export::Causality::Output && v.kind() == fmi_export::Kind::Real
            })
            .map(|v| v.vr)
            .collect();
        assert_eq!(outputs.len(), 29);
        let mut values = vec![0.0; outputs.len()];
        let mut t = 0.0f64;
        c.bench_function(
            "plant fmi2DoStep 10 ms (set inputs, step, get 29 outputs)",
            |b| {
                b.iter(|| {
                    let u = [
                        0.3 * (0.7 * t).sin(),
                        0.05 * (0.5 * t).sin(),
                        -0.04 * (0.9 * t + 0.3).sin(),
                    ];
                    fmi::fmi2SetReal(inst, inputs.as_ptr(), 3, u.as_ptr());
                    let st = fmi::fmi2DoStep(inst, t, 0.01, 1);
                    assert_eq!(st, fmi2Status::fmi2OK);
                    t += 0.01;
                    fmi::fmi2GetReal(inst, outputs.as_ptr(), outputs.len(), values.as_mut_ptr());
                })
            },
        );
        fmi::fmi2FreeInstance(inst);
    }
}

criterion_group!(benches, do_step);
criterion_main!(benches);
