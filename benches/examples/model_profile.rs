//! Evaluates the stance-held dynamics (snapshot, D, H, 6×6 Cholesky, wrench) 100,000 times
//! at the thesis's initial state, for instruction counting under
//! `valgrind --tool=callgrind` (wall time is not measured here).
use controller::biped::{
    BipedModel, BipedParameters, Coordinates, Kinematics, Torques, thesis_initial_configuration,
};
fn main() {
    let model = BipedModel::new(BipedParameters::default()).expect("valid");
    let q = thesis_initial_configuration(model.parameters().foot.ankle_height);
    let qd = Coordinates::from([0.0, 0.0, 0.0, -1.1, 0.4, 0.6, 0.9, -0.8, 0.3]);
    let u = Torques::from([5.0, -10.0, 3.0, 2.0, -4.0, 1.0]);
    let mut sum = 0.0;
    for _ in 0..100_000 {
        let k = Kinematics::new(std::hint::black_box(&q), std::hint::black_box(&qd));
        let c = model.constrained_dynamics(&k, &u).expect("finite");
        sum += c.wrench.vertical;
    }
    println!("{sum}");
}
