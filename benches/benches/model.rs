//! The biped model's per-tick costs and the simulator's throughput: the kinematics
//! snapshot, D(q), D and H together, the stance-held dynamics (D, H, a 6×6 Cholesky and
//! the wrench) at the thesis's initial state, and 10 s of single support at 1 kHz (10 RK4 sub-steps per tick, a joint-PD
//! posture controller, every physical check on).

use std::hint::black_box;

use controller::biped::{
    BipedModel, BipedParameters, BipedState, Coordinates, Kinematics, Torques,
    thesis_initial_configuration,
};
use criterion::{Criterion, criterion_group, criterion_main};
use plant::{HybridSimulator, Outcome, SimulationSettings};
use testkit::controllers::JointPd;
use testkit::postures::{joint_angles, one_legged_stance};

fn state(model: &BipedModel) -> (Coordinates, Coordinates) {
    let q = thesis_initial_configuration(model.parameters().foot.ankle_height);
    let qd = Coordinates::from([0.0, 0.0, 0.0, -1.1, 0.4, 0.6, 0.9, -0.8, 0.3]);
    (q, qd)
}

fn model_terms(c: &mut Criterion) {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let (q, qd) = state(&model);
    let u = Torques::from([5.0, -10.0, 3.0, 2.0, -4.0, 1.0]);
    let mut group = c.benchmark_group("biped-model");
    // Each benchmark includes the kinematics snapshot (one sine and cosine per link), as
    // a tick that calls only that function would pay it.
    group.bench_function("kinematics", |b| {
        b.iter(|| Kinematics::new(black_box(&q), black_box(&qd)))
    });
    group.bench_function("mass_matrix", |b| {
        b.iter(|| model.mass_matrix(&Kinematics::at_rest(black_box(&q))))
    });
    group.bench_function("equations_of_motion", |b| {
        b.iter(|| model.equations_of_motion(&Kinematics::new(black_box(&q), black_box(&qd))))
    });
    group.bench_function("constrained_dynamics", |b| {
        b.iter(|| {
            let k = Kinematics::new(black_box(&q), black_box(&qd));
            model.constrained_dynamics(&k, black_box(&u))
        })
    });
    group.finish();
}

fn simulation(c: &mut Criterion) {
    let model = BipedModel::new(BipedParameters::default()).unwrap();
    let q = one_legged_stance(&model, 0.05);
    let target = joint_angles(&q);
    let mut settings = SimulationSettings::for_model(&model, 10.0);
    settings.record_every = 100;
    let sim = HybridSimulator::new(model, settings).unwrap();
    let mut group = c.benchmark_group("hybrid-simulator");
    group.sample_size(10);
    group.bench_function("single_support_10s_at_1kHz", |b| {
        b.iter(|| {
            let mut pd = JointPd::new(model, target, 300.0, 30.0);
            let run = sim.run(
                &mut pd,
                BipedState {
                    q,
                    qd: Coordinates::zeros(),
                },
            );
            assert_eq!(run.outcome, Outcome::Completed);
            run.end_time
        })
    });
    group.finish();
}

criterion_group!(benches, model_terms, simulation);
criterion_main!(benches);
