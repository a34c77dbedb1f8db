//! Every tick of the main job's walk timed on its own, and every QP of it solved by each
//! solver on its own: the worst cases criterion's central statistics do not show.
//!
//! Each tick is replayed `REPEATS` times through a controller whose warm start is the one
//! the walk had (restored before each repetition), and the median of the repetitions is
//! its time; the report gives the median and the maximum of those over the walk. The same
//! for each QP with qp-lite (cold, and warm from the previous QP's active set), Clarabel and,
//! with `--features osqp`, OSQP. `cargo run --release -p benches --example tick_times`.
use std::time::Instant;

use controller::biped::BipedModel;
use controller::walking::{WalkingActiveSet, WalkingController, WalkingSolver};
use experiments::runs::walk::{self, WalkSettings};
use qp_oracle as oracle;

const REPEATS: usize = 15;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn report(name: &str, times: Vec<f64>) {
    let worst = times.iter().copied().fold(0.0, f64::max);
    println!(
        "{name:<28} median {:8.2} µs   max {:8.2} µs   over {} samples",
        median(times.clone()) * 1e6,
        worst * 1e6,
        times.len()
    );
}

fn main() {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.record_qps = true;
    let run = walk::run(&settings).expect("the main job's walk runs");
    println!(
        "{}: {} ticks, {} QPs, {} of {} steps",
        run.summary.name,
        run.ticks.len(),
        run.qps.len(),
        run.summary.steps_completed,
        run.summary.steps_requested
    );
    let model = BipedModel::new(settings.model).expect("valid");
    let base = WalkingController::new(model, settings.controller).expect("valid");
    // Each tick's controller state is the walk's: replay to tick k, clone, time tick k.
    let mut live = base.clone();
    let mut tick_times = Vec::with_capacity(run.ticks.len());
    for t in &run.ticks {
        let mut samples = Vec::with_capacity(REPEATS);
        for _ in 0..REPEATS {
            let mut trial = live.clone();
            let start = Instant::now();
            std::hint::black_box(trial.update(&t.state, &t.context));
            samples.push(start.elapsed().as_secs_f64());
        }
        tick_times.push(median(samples));
        live.update(&t.state, &t.context);
    }
    report("walking tick", tick_times);

    let mut solver = WalkingSolver::new(settings.controller.qp).expect("valid");
    let time_each = |solve: &mut dyn FnMut(usize)| -> Vec<f64> {
        (0..run.qps.len())
            .map(|i| {
                median(
                    (0..REPEATS)
                        .map(|_| {
                            let start = Instant::now();
                            solve(i);
                            start.elapsed().as_secs_f64()
                        })
                        .collect(),
                )
            })
            .collect()
    };
    report(
        "qp-lite cold",
        time_each(&mut |i| {
            std::hint::black_box(solver.solve(&run.qps[i], None));
        }),
    );
    let warm_sets: Vec<WalkingActiveSet> = {
        let mut previous = WalkingActiveSet::empty();
        run.qps
            .iter()
            .map(|p| {
                let set = previous;
                previous = solver.solve(p, Some(&previous)).active_set;
                set
            })
            .collect()
    };
    report(
        "qp-lite warm (previous set)",
        time_each(&mut |i| {
            std::hint::black_box(solver.solve(&run.qps[i], Some(&warm_sets[i])));
        }),
    );
    let clarabel: Vec<f64> = run
        .qps
        .iter()
        .map(|p| {
            let start = Instant::now();
            std::hint::black_box(oracle::solve(p, oracle::benchmark_settings()));
            start.elapsed().as_secs_f64()
        })
        .collect();
    report("Clarabel (set-up + solve)", clarabel);
    #[cfg(feature = "osqp")]
    report("OSQP 0.6 (set-up + solve)", osqp_times(&run.qps));
}

/// OSQP on each QP from scratch (set-up and solve), ε = 1e-6, polishing on, as in the qp
/// benchmark.
#[cfg(feature = "osqp")]
fn osqp_times(qps: &[controller::walking::WalkingQp]) -> Vec<f64> {
    use controller::walking::layout::{EQUALITIES, INEQUALITIES, VARIABLES};
    use osqp::{CscMatrix, Problem, Settings};
    let settings = Settings::default()
        .verbose(false)
        .eps_abs(1e-6)
        .eps_rel(1e-6)
        .polish(true);
    qps.iter()
        .map(|p| {
            let start = Instant::now();
            let hessian = CscMatrix::from_row_iter_dense(
                VARIABLES,
                VARIABLES,
                p.hessian.iter().flatten().copied(),
            )
            .into_upper_tri();
            let a = CscMatrix::from_row_iter_dense(
                EQUALITIES + INEQUALITIES,
                VARIABLES,
                p.eq_matrix.iter().chain(&p.ineq_matrix).flatten().copied(),
            );
            let lower: Vec<f64> = p
                .eq_rhs
                .iter()
                .copied()
                .chain(std::iter::repeat_n(f64::NEG_INFINITY, INEQUALITIES))
                .collect();
            let upper: Vec<f64> = p.eq_rhs.iter().chain(&p.ineq_rhs).copied().collect();
            if let Ok(mut problem) = Problem::new(hessian, &p.linear, a, &lower, &upper, &settings)
            {
                std::hint::black_box(problem.solve().x().map(|x| x[0]));
            }
            start.elapsed().as_secs_f64()
        })
        .collect()
}
