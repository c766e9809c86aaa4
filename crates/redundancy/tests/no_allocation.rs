//! One gradient-projection step does not allocate once its workspace exists: the
//! Liégeois rate (FK, task Jacobian, criterion gradient, saturated null-space projection,
//! damped J⁺ẋ) with the joint-limit criterion and manipulability, and the Newton
//! re-projection onto the task. Counted with dhat's heap profiler (this binary only).

mod common;

use common::panda;
use faultline_redundancy::{
    gradient_projection_rate, project_onto_task, Criterion, GpOptions, GpScratch, JointLimitCriterion,
    Manipulability, ProjectionOptions, ProjectionScratch, Task, TaskKind,
};
use nalgebra::Vector6;

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

#[test]
fn a_gradient_projection_step_does_not_allocate() {
    let chain = panda();
    let q0 = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let task = Task::at(TaskKind::Pose, &chain, &q0).unwrap();
    let limits = JointLimitCriterion::new(&chain).unwrap();
    let manip = Manipulability::new(TaskKind::Pose);
    let criteria: [&dyn Criterion; 2] = [&limits, &manip];
    let mut ws = GpScratch::new(&chain);
    let mut ps = ProjectionScratch::new(7);
    let mut rate = [0.0; 7];
    let mut q = q0;
    let xdot = Vector6::new(0.01, 0.0, -0.01, 0.0, 0.02, 0.0);
    let opts = GpOptions::default();
    let popt = ProjectionOptions::default();

    let _profiler = dhat::Profiler::builder().testing().build();
    let before = dhat::HeapStats::get();
    for c in criteria {
        for _ in 0..3 {
            gradient_projection_rate(&chain, &task, c, &q, &xdot, 0.5, &opts, &mut ws, &mut rate).unwrap();
            for i in 0..7 {
                q[i] += 1e-3 * rate[i];
            }
            project_onto_task(&chain, &task, &mut q, &mut ws.frames, &mut ps, &popt).unwrap();
        }
    }
    let after = dhat::HeapStats::get();
    dhat::assert_eq!(after.total_blocks - before.total_blocks, 0);
    // The check can fail: an allocating call is seen.
    let _ = Task::at(TaskKind::Pose, &chain, &q).unwrap();
    let later = dhat::HeapStats::get();
    dhat::assert!(later.total_blocks > after.total_blocks);
}
