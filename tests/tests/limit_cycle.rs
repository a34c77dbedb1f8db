//! The main job's gait is a stable limit cycle, and the walk converges to it as the
//! linearisation says: a walk started off the fixed point (the stance knee's rate 0.1 rad/s
//! off) comes back step by step at the rate of the Poincaré map's dominant eigenvalue, along
//! that eigenvalue's eigenvector, alternating sides as its negative sign says, until it
//! reaches the floor of the map's own round-off jitter (2–5e-6).

use host_sim::runs::poincare::{self, SectionPoint, StepMap, section_point};
use host_sim::runs::walk::{self, WalkSettings};

/// Errors below this are at the jitter floor and say nothing about the rate.
const FLOOR: f64 = 1e-5;

#[test]
fn a_walk_started_off_the_limit_cycle_converges_at_the_rate_of_its_eigenvalues() {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.steps = 12;
    // The fixed point, from the post-impact state after a walk of 12 steps.
    let approach = walk::run(&settings).unwrap();
    let last = approach
        .trajectory
        .impacts
        .last()
        .expect("the main job walks");
    let map = StepMap::new(&settings).unwrap();
    let (fixed, newton) =
        poincare::fixed_point(&map, &section_point(&last.after), 1e-4, 1e-10, 6).unwrap();
    println!("Newton: {newton:?}");
    let jacobian = map.jacobian(&fixed, 5e-5).unwrap();
    let (dominant, direction) = {
        // Power iteration: the other eigenvalues are below 0.011 in modulus, so twenty
        // products leave only the dominant one.
        let mut v = SectionPoint::from_element(1.0).normalize();
        let mut lambda = 0.0;
        for _ in 0..20 {
            let w = jacobian * v;
            lambda = w.dot(&v);
            v = w.normalize();
        }
        (lambda, v)
    };
    let largest = poincare::eigenvalues(&jacobian)
        .iter()
        .map(|[re, im]| re.hypot(*im))
        .fold(0.0, f64::max);
    println!("dominant eigenvalue {dominant:.4}, max |λ| {largest:.4}");
    assert!((dominant.abs() - largest).abs() < 1e-6);
    assert!(largest < 1.0, "the limit cycle is not stable: {largest}");

    // The walk itself from x* + δ.
    let mut delta = SectionPoint::zeros();
    delta[8] = 0.1; // θ̇_sk
    let ankle = map.model().parameters().foot.ankle_height;
    settings.start = Some(poincare::state_at(&(fixed + delta), ankle));
    settings.steps = 8;
    let run = walk::run(&settings).unwrap();
    assert_eq!(run.summary.steps_completed, 8, "{:?}", run.summary.failure);
    let errors: Vec<SectionPoint> = run
        .trajectory
        .impacts
        .iter()
        .map(|impact| section_point(&impact.after) - fixed)
        .collect();
    let mut checked = 0;
    for k in 1..errors.len() {
        let (before, after) = (&errors[k - 1], &errors[k]);
        let ratio = after.norm() / before.norm();
        let along = after.dot(&direction) / after.norm();
        println!(
            "step {}: ‖x − x*‖ = {:.3e}, ratio {ratio:.3}, cos to the eigenvector {along:+.3}",
            k + 1,
            after.norm()
        );
        // The first two steps carry the start's fast and non-linear parts; after them, above
        // the floor, the error is the dominant mode's.
        if k >= 2 && after.norm() > FLOOR {
            assert!(
                (ratio - dominant.abs()).abs() < 0.05,
                "step {}: contraction {ratio} against |λ| {}",
                k + 1,
                dominant.abs()
            );
            assert!(along.abs() > 0.95, "step {}: off the eigenvector", k + 1);
            let sides = after.dot(&direction) * before.dot(&direction);
            assert_eq!(
                sides < 0.0,
                dominant < 0.0,
                "step {}: the side alternates as the eigenvalue's sign says",
                k + 1
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 2,
        "too few steps above the floor to measure the rate"
    );
    assert!(
        errors.last().unwrap().norm() < FLOOR,
        "not back on the cycle"
    );
}
