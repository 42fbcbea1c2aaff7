//! `InverseMarcher::step` allocates nothing: a counting global allocator
//! (this test binary's own) counts the heap allocations of the calling
//! thread over 500 grid steps of the cable robot's inverse model along the
//! S3 move, with a retarget of the move in between.

use alloc_count::{allocations, installed, CountingAllocator};
use cable_robot::{CableRobot, CableRobotParams};
use mbs_numerics::inverse::{InverseMarcher, InverseSettings};
use mbs_numerics::reference::Move;
use nalgebra::Vector3;

#[path = "support/s3.rs"]
mod s3;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn marcher_steps_do_not_allocate() {
    assert!(installed(), "the counting allocator counts");
    let (_, n) = allocations(|| vec![1.0; 4]);
    assert_eq!(n, 1, "the counter sees allocations at all");

    let model = CableRobot::new(CableRobotParams::default());
    let guess = s3::start_coordinates(&model);
    let s3 = Move::rest_to_rest(
        Vector3::new(4.0, 4.0, 0.0),
        Vector3::new(6.0, 6.0, 0.0),
        0.0,
        10.0,
    );
    let mut marcher = InverseMarcher::at_rest(
        &model,
        s3.start().value(),
        &guess,
        0.0,
        &InverseSettings::default(),
    )
    .unwrap();
    let (first, n_first) = allocations(|| marcher.step(&model, &s3).unwrap());
    assert!((first.t - 0.01).abs() < 1e-12);
    let stats_before = *marcher.stats();

    let mut reference = s3;
    let (last, n) = allocations(|| {
        let mut last = first;
        for k in 0..500 {
            if k == 250 {
                // A new target in mid-move, at the current grid time.
                reference = reference.retarget(marcher.time(), Vector3::new(5.0, 4.5, 0.0), 8.0);
            }
            last = marcher.step(&model, &reference).unwrap();
        }
        last
    });
    let stats = marcher.stats();
    println!(
        "allocations: first step {n_first}, next 500 steps {n}; \
         in these {} BDF steps, {} Newton iterations, {} Newton matrices",
        stats.steps - stats_before.steps,
        stats.newton_iterations - stats_before.newton_iterations,
        stats.jacobians - stats_before.jacobians
    );
    assert_eq!(n, 0, "InverseMarcher::step allocated");
    assert!((last.t - 5.01).abs() < 1e-9);
    assert_eq!(stats.steps - stats_before.steps, 2000);
    // The simplified Newton iteration keeps the matrix of the first step
    // over these; that first step, which computed and factorised it (dual
    // numbers through the residual), allocated nothing either.
    assert_eq!(stats_before.jacobians, 1);
    assert_eq!(n_first, 0, "the first step (Newton matrix) allocated");
    assert!(last.u.iter().all(|x| x.is_finite()));
}
