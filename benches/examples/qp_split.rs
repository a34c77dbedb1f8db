//! Rough split of a cold solve's time into the fixed part and the iterations: the same
//! 1,000 problems solved as given and with every inequality relaxed out of reach.
use controller::walking::{WalkingActiveSet, WalkingSolver};
use qp_lite::Settings;
use std::time::Instant;
use testkit::qp_fixtures::ProblemGenerator;
fn main() {
    let problems = ProblemGenerator::new(2024).amber2_sequence(1000);
    let mut relaxed = problems.clone();
    for p in &mut relaxed {
        p.ineq_rhs = [1e9; controller::walking::INEQUALITIES];
    }
    let mut solver = WalkingSolver::new(Settings::default()).expect("valid");
    if std::env::args().any(|a| a == "--profile-fixed") {
        for _ in 0..2000 {
            for p in relaxed.iter() {
                std::hint::black_box(solver.solve(std::hint::black_box(p), None));
            }
        }
        return;
    }
    if std::env::args().any(|a| a == "--profile-cold") {
        for _ in 0..1000 {
            for p in problems.iter() {
                std::hint::black_box(solver.solve(std::hint::black_box(p), None));
            }
        }
        return;
    }
    for (name, set) in [("as given", &problems), ("no inequality active", &relaxed)] {
        let mut best = f64::INFINITY;
        for _ in 0..20 {
            let start = Instant::now();
            for p in set.iter() {
                std::hint::black_box(solver.solve(std::hint::black_box(p), None));
            }
            best = best.min(start.elapsed().as_secs_f64() / set.len() as f64);
        }
        println!("{name}: {:.3} µs per solve (best of 20 passes)", best * 1e6);
    }
    let mut best = f64::INFINITY;
    for _ in 0..20 {
        let mut previous = WalkingActiveSet::empty();
        let start = Instant::now();
        for p in problems.iter() {
            let solution = solver.solve(std::hint::black_box(p), Some(&previous));
            previous = solution.active_set;
        }
        best = best.min(start.elapsed().as_secs_f64() / problems.len() as f64);
    }
    println!(
        "warm-started along the sequence: {:.3} µs per solve (best of 20 passes)",
        best * 1e6
    );
}
