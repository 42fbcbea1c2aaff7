//! Many instances, and instances on their own threads: no shared state.

use crate::host::*;

fn trajectory(force: f64, steps: usize) -> Vec<Vec<u64>> {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::F, force), fmi2OK);
    (0..steps)
        .map(|k| {
            assert_eq!(h.step(k as f64 * 0.01, 0.01), fmi2OK);
            h.outputs()
        })
        .collect()
}

#[test]
fn a_hundred_interleaved_instances() {
    let hosts: Vec<Host> = (0..100).map(|i| Host::named(&format!("i{i}"))).collect();
    for (i, h) in hosts.iter().enumerate() {
        assert!(!h.c.is_null());
        h.init();
        assert_eq!(h.set_real(demo::F, i as f64 * 0.1), fmi2OK);
    }
    let mut out: Vec<Vec<Vec<u64>>> = vec![Vec::new(); 100];
    for k in 0..20 {
        for (i, h) in hosts.iter().enumerate() {
            assert_eq!(h.step(k as f64 * 0.01, 0.01), fmi2OK);
            out[i].push(h.outputs());
        }
    }
    for i in [0, 1, 37, 99] {
        assert_eq!(out[i], trajectory(i as f64 * 0.1, 20), "instance {i}");
    }
    // One failing instance does not disturb the others.
    assert_eq!(hosts[5].step(0.0, 0.01), fmi2Error);
    assert_eq!(hosts[6].step(0.2, 0.01), fmi2OK);
}

#[test]
fn instances_on_their_own_threads() {
    let expected: Vec<_> = (0..8).map(|i| trajectory(f64::from(i), 300)).collect();
    let handles: Vec<_> = (0..8)
        .map(|i| std::thread::spawn(move || trajectory(f64::from(i), 300)))
        .collect();
    for (i, handle) in handles.into_iter().enumerate() {
        assert_eq!(handle.join().unwrap(), expected[i], "thread {i}");
    }
}

#[test]
fn an_instance_may_move_between_threads() {
    let h = Host::new();
    h.init();
    let c = h.c as usize;
    std::thread::spawn(move || {
        let c = c as fmi2Component;
        // SAFETY: an instance this thread owns for the call.
        assert_eq!(unsafe { fmi2DoStep(c, 0.0, 0.1, 0) }, fmi2OK);
    })
    .join()
    .unwrap();
    assert_eq!(h.time(), 0.1);
}
