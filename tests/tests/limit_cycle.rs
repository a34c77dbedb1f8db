//! The main job's gait is a stable limit cycle, and the walk converges to it as the
//! linearisation says: a walk started off the fixed point (the stance knee's rate 0.1 rad/s
//! off) comes back step by step as the Poincaré map's Jacobian predicts, each step's error
//! J times the last one's (whatever the eigenvalues: the refit's largest are a complex pair,
//! |λ| 0.064), until it reaches the floor of the map's own round-off jitter (2–5e-6).

use experiments::runs::poincare::{self, SectionPoint, StepMap, section_point};
use experiments::runs::walk::{self, Interface, WalkSettings};

/// Errors below this are at the jitter floor and say nothing about the rate.
const FLOOR: f64 = 1e-5;

/// The part of a step's error the linearisation may miss: this fraction of the error it
/// starts from (the map's second-order terms), plus the jitter floor.
const NONLINEAR: f64 = 0.05;

#[test]
fn a_walk_started_off_the_limit_cycle_converges_as_its_linearisation_predicts() {
    let mut settings = WalkSettings::main_job();
    // The plant's own state to the controller: the map the Poincaré analysis linearises.
    settings.interface = Interface::Privileged;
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
    let eigenvalues = poincare::eigenvalues(&jacobian);
    let largest = eigenvalues
        .iter()
        .map(|[re, im]| re.hypot(*im))
        .fold(0.0, f64::max);
    println!("max |λ| {largest:.4}; eigenvalues {eigenvalues:?}");
    assert!(largest < 1.0, "the limit cycle is not stable: {largest}");

    // The walk itself from x* + δ.
    let mut delta = SectionPoint::zeros();
    delta[8] = 0.1; // θ̇_sk
    let ankle = map.model().parameters().foot.ankle_height;
    settings.start = Some(poincare::state_at(&(fixed + delta), ankle));
    settings.steps = 8;
    let run = walk::run(&settings).unwrap();
    assert_eq!(run.summary.steps_completed, 8, "{:?}", run.summary.failure);
    // δ, then the error after each impact.
    let errors: Vec<SectionPoint> = std::iter::once(delta)
        .chain(
            run.trajectory
                .impacts
                .iter()
                .map(|impact| section_point(&impact.after) - fixed),
        )
        .collect();
    let mut checked = 0;
    for k in 1..errors.len() {
        let (before, after) = (&errors[k - 1], &errors[k]);
        let missed = (after - jacobian * before).norm();
        println!(
            "impact {k}: ‖x − x*‖ = {:.3e}, ratio {:.4}, ‖x − x* − J (x₋ − x*)‖ = {missed:.3e}",
            after.norm(),
            after.norm() / before.norm()
        );
        if before.norm() > FLOOR {
            assert!(
                missed < NONLINEAR * before.norm() + FLOOR,
                "impact {k}: the linearisation misses {missed:e} of an error {:e} → {:e}",
                before.norm(),
                after.norm()
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 2,
        "too few steps above the floor to compare with the linearisation"
    );
    assert!(
        errors.last().unwrap().norm() < FLOOR,
        "not back on the cycle"
    );
}
