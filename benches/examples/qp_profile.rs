//! Solves the benchmark sequence many times, for instruction-level profiling under
//! `valgrind --tool=callgrind` (wall time is not measured here).
use controller::walking::{WalkingActiveSet, WalkingSolver};
use qp_lite::Settings;
use testkit::qp_fixtures::ProblemGenerator;
fn main() {
    let problems = ProblemGenerator::new(2024).amber2_sequence(1000);
    let mut solver = WalkingSolver::new(Settings::default()).expect("valid");
    let warm = std::env::args().any(|a| a == "--warm");
    let mut previous = WalkingActiveSet::empty();
    let mut iterations = 0u64;
    for _ in 0..5 {
        for p in &problems {
            let s = solver.solve(std::hint::black_box(p), warm.then_some(&previous));
            previous = s.active_set;
            iterations += u64::from(s.iterations);
        }
    }
    println!("mean iterations {}", iterations as f64 / 5000.0);
}
