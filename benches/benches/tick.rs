//! The walking controller's cost: one control tick (model, outputs, CLFs, CBFs, QP
//! assembly and solve, warm-started as in the walk) replayed along the states of the main
//! job's walk, and the main job's whole walk without the Clarabel cross-check.
//!
//! One criterion iteration of `walking-tick/tick` is one tick; the recorded states are
//! replayed in order, wrapping around, so each tick warm-starts from its predecessor as it
//! does in the walk. The worst tick is measured by `examples/tick_times.rs` (criterion
//! reports central statistics).

use std::hint::black_box;

use controller::biped::BipedModel;
use controller::walking::WalkingController;
use criterion::{Criterion, criterion_group, criterion_main};
use experiments::runs::walk::{self, WalkSettings};

fn tick(c: &mut Criterion) {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    let run = walk::run(&settings).expect("the main job's walk runs");
    let model = BipedModel::new(settings.model).expect("valid model");
    let mut controller =
        WalkingController::new(model, settings.controller).expect("valid controller");
    let ticks = &run.ticks;
    let mut next = 0;
    let mut group = c.benchmark_group("walking-tick");
    group.bench_function("tick", |b| {
        b.iter(|| {
            let t = &ticks[next];
            next = (next + 1) % ticks.len();
            controller.update(black_box(&t.state), black_box(&t.context))
        })
    });
    group.finish();
}

fn whole_walk(c: &mut Criterion) {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    let mut group = c.benchmark_group("walk");
    group.sample_size(10);
    group.bench_function("main-job-no-clarabel", |b| {
        b.iter(|| {
            walk::run(black_box(&settings))
                .expect("runs")
                .summary
                .steps_completed
        })
    });
    group.finish();
}

criterion_group!(benches, tick, whole_walk);
criterion_main!(benches);
