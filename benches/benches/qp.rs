//! qp-lite against its peers on two sequences of the AMBER2 CLF-CBF-QP (12 variables,
//! 3 equalities, 24 inequalities): 1,000 synthetic problems of its shape (weights
//! 1e-5..1e10; group `amber2-qp`) and every QP the walking controller solves along the main
//! job's walk (group `walk-qp`), all in one run:
//!
//! - `qp-lite/cold`: every problem from scratch;
//! - `qp-lite/warm`: each problem warm-started from the previous one's active set, along a
//!   slowly varying sequence (as successive 1 kHz control ticks are);
//! - `clarabel/update`: Clarabel through its data-update path (one solver, new values each
//!   solve; presolve off, verbose off);
//! - `osqp/update`: OSQP 0.6 (the C library, through the `osqp` crate; 1.0 downloads a
//!   dependency at build time, which CI cannot) through its update path, ε = 1e-6, polishing on.
//!   Opt-in (`--features osqp`): its build needs cmake, which a fresh machine lacks.
//!
//! One criterion iteration is one solve; the problems are visited in ping-pong order so that
//! consecutive solves are always neighbours in the sequence.

use std::hint::black_box;

use clarabel::solver::{DefaultSolver, IPSolver};
use controller::walking::layout::{WalkingActiveSet, WalkingQp, WalkingSolver};
use criterion::{Criterion, criterion_group, criterion_main};
use experiments::runs::walk::{self, WalkSettings};
use qp_lite::Settings;
use qp_oracle::{self as oracle, ConicData};
use testkit::qp_fixtures::ProblemGenerator;

const PROBLEMS: usize = 1000;

type Amber2Qp = WalkingQp;

fn sequence() -> Vec<Amber2Qp> {
    ProblemGenerator::new(2024).amber2_sequence(PROBLEMS)
}

/// 0, 1, …, n−1, n−2, …, 1, 0, 1, … : neighbours are always adjacent problems.
struct PingPong {
    index: usize,
    step: isize,
    len: usize,
}

impl PingPong {
    fn new(len: usize) -> Self {
        Self {
            index: 0,
            step: 1,
            len,
        }
    }

    fn next(&mut self) -> usize {
        let current = self.index;
        if self.len > 1 {
            if (self.index == self.len - 1 && self.step > 0) || (self.index == 0 && self.step < 0) {
                self.step = -self.step;
            }
            self.index = (self.index as isize + self.step) as usize;
        }
        current
    }
}

fn qp_lite_benches(c: &mut Criterion, group_name: &str, problems: &[Amber2Qp]) {
    let mut group = c.benchmark_group(group_name);
    let mut solver = WalkingSolver::new(Settings::default()).expect("valid settings");
    for problem in problems {
        assert!(
            solver.solve(problem, None).status.is_solved(),
            "benchmark problems must be solvable"
        );
    }
    let mut order = PingPong::new(problems.len());
    group.bench_function("qp-lite/cold", |b| {
        b.iter(|| solver.solve(black_box(&problems[order.next()]), None))
    });
    let mut order = PingPong::new(problems.len());
    let mut previous = WalkingActiveSet::empty();
    group.bench_function("qp-lite/warm", |b| {
        b.iter(|| {
            let solution = solver.solve(black_box(&problems[order.next()]), Some(&previous));
            previous = solution.active_set;
            solution
        })
    });
    group.finish();
}

/// Clarabel's P values, q, A values and b for one problem.
type ClarabelValues = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

fn clarabel_bench(c: &mut Criterion, group_name: &str, problems: &[Amber2Qp]) {
    let data: Vec<ClarabelValues> = problems
        .iter()
        .map(|p| {
            let conic = ConicData::new(p);
            (conic.p.nzval, conic.q, conic.a.nzval, conic.b)
        })
        .collect();
    let first = ConicData::new(&problems[0]);
    let mut solver = DefaultSolver::new(
        &first.p,
        &first.q,
        &first.a,
        &first.b,
        &first.cones,
        oracle::benchmark_settings(),
    )
    .expect("Clarabel accepts the problem");
    let mut order = PingPong::new(problems.len());
    let mut group = c.benchmark_group(group_name);
    group.bench_function("clarabel/update", |b| {
        b.iter(|| {
            let (p, q, a, rhs) = &data[order.next()];
            solver.update_P(p).expect("pattern fits");
            solver.update_q(q).expect("size fits");
            solver.update_A(a).expect("pattern fits");
            solver.update_b(rhs).expect("size fits");
            solver.solve();
            black_box(solver.solution.status)
        })
    });
    group.finish();
}

#[cfg(feature = "osqp")]
fn osqp_bench(c: &mut Criterion, group_name: &str, problems: &[Amber2Qp]) {
    use controller::walking::layout::{EQUALITIES, INEQUALITIES, VARIABLES};
    use osqp::{CscMatrix, Problem as Osqp, Settings as OsqpSettings};
    let upper = |p: &Amber2Qp| {
        CscMatrix::from_row_iter_dense(VARIABLES, VARIABLES, p.hessian.iter().flatten().copied())
            .into_upper_tri()
    };
    let constraints = |p: &Amber2Qp| {
        CscMatrix::from_row_iter_dense(
            EQUALITIES + INEQUALITIES,
            VARIABLES,
            p.eq_matrix.iter().chain(&p.ineq_matrix).flatten().copied(),
        )
    };
    let bounds = |p: &Amber2Qp| {
        let lower: Vec<f64> = p
            .eq_rhs
            .iter()
            .copied()
            .chain(std::iter::repeat_n(f64::NEG_INFINITY, INEQUALITIES))
            .collect();
        let upper: Vec<f64> = p.eq_rhs.iter().chain(&p.ineq_rhs).copied().collect();
        (lower, upper)
    };
    let settings = OsqpSettings::default()
        .verbose(false)
        .eps_abs(1e-6)
        .eps_rel(1e-6)
        .polish(true);
    let (l0, u0) = bounds(&problems[0]);
    let mut solver = Osqp::new(
        upper(&problems[0]),
        &problems[0].linear,
        constraints(&problems[0]),
        &l0,
        &u0,
        &settings,
    )
    .expect("OSQP accepts the problem");
    let data: Vec<_> = problems
        .iter()
        .map(|p| (upper(p), constraints(p), p.linear, bounds(p)))
        .collect();
    let mut order = PingPong::new(problems.len());
    let mut group = c.benchmark_group(group_name);
    group.bench_function("osqp/update", |b| {
        b.iter(|| {
            let (p, a, q, (l, u)) = &data[order.next()];
            solver.update_P_A(p, a);
            solver.update_lin_cost(q);
            solver.update_bounds(l, u);
            black_box(solver.solve().x().map(|x| x[0]))
        })
    });
    group.finish();
}

fn amber2_shaped(c: &mut Criterion) {
    let problems = sequence();
    run_all(c, "amber2-qp", &problems);
}

/// Every QP the walking controller solves along the main job's walk, in tick order.
fn walk_recorded(c: &mut Criterion) {
    let mut settings = WalkSettings::main_job();
    settings.cross_check = false;
    settings.record_qps = true;
    let run = walk::run(&settings).expect("the main job's walk runs");
    println!(
        "walk-qp: {} QPs from {} ticks ({} of {} steps)",
        run.qps.len(),
        run.ticks.len(),
        run.summary.steps_completed,
        run.summary.steps_requested
    );
    run_all(c, "walk-qp", &run.qps);
}

fn run_all(c: &mut Criterion, group: &str, problems: &[Amber2Qp]) {
    qp_lite_benches(c, group, problems);
    clarabel_bench(c, group, problems);
    #[cfg(feature = "osqp")]
    osqp_bench(c, group, problems);
}

criterion_group!(benches, amber2_shaped, walk_recorded);
criterion_main!(benches);
