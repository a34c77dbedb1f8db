//! What the stale-torque rows cost a tick, on the host (`docs/robustness.md`): wall time of
//! their pieces against the tick's model (D, H, the 9×9 Cholesky and inverse, q̈ in ū: 26,000
//! instructions on the firmware, `docs/firmware.md`), and qp-lite's solve of the QPs of the
//! ticks that had them, with the rows and with them made inert, cold-started.
//!
//! ```sh
//! cargo run --release -p experiments --example stale_cost -- configs/stale.toml
//! ```

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use controller::biped::{BipedModel, BipedState, Kinematics};
use controller::walking::dynamics::InputDynamics;
use controller::walking::layout::{self, WalkingSolver, row};
use controller::walking::stale::{self, LandingImpulse, PostImpactContact};
use experiments::config::{Config, Provenance};
use experiments::runs::walk::{self, WalkSettings};

const REPEATS: u32 = 20_000;

fn per_call(mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    for _ in 0..REPEATS {
        f();
    }
    start.elapsed().as_secs_f64() / f64::from(REPEATS) * 1e9
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let config = match std::env::args().nth(1) {
        Some(path) => Config::load(Path::new(&path), &Config::default())?,
        None => Config::default(),
    };
    let mut settings = WalkSettings::from_config(&config, Provenance::compiled_in())?;
    settings.cross_check = false;
    settings.record_qps = true;
    let run = walk::run(&settings)?;
    let model = BipedModel::new(settings.model)?;
    // A pre-impact state of the walk: the last tick before its first impact.
    let impact_t = run.trajectory.impacts.first().ok_or("no impact")?.t;
    let before = run
        .ticks
        .iter()
        .rev()
        .find(|t| t.t < impact_t)
        .ok_or("no tick")?
        .state;
    let k = Kinematics::new(&before.q, &before.qd);
    let mut dynamics = InputDynamics::ZERO;
    let model_ns = per_call(|| {
        let _ = black_box(dynamics.update(black_box(&model), black_box(&k)));
    });
    let impact_ns = per_call(|| {
        let _ = black_box(model.impact(black_box(&k)));
    });
    let impact = model.impact(&k)?;
    let after = BipedState {
        q: impact.q,
        qd: impact.qd,
    };
    let map_ns = per_call(|| {
        let _ = black_box(PostImpactContact::new(black_box(&model), black_box(&after)));
    });
    let contact = PostImpactContact::new(&model, &after)?;
    dynamics.update(&model, &k)?;
    let landing_ns = per_call(|| {
        let _ = black_box(LandingImpulse::new(
            black_box(&model),
            black_box(&k),
            black_box(&dynamics),
            0.003,
        ));
    });
    let mut problem = layout::WalkingQp::zeroed();
    let rows_ns = per_call(|| {
        stale::rows(
            black_box(&mut problem),
            Some(&contact),
            None,
            &settings.controller.contact,
            &settings.stale_rows,
            &settings.model.foot,
        );
    });
    println!(
        "host ns per call: the tick's model {model_ns:.0}; the rows' impact prediction {impact_ns:.0}, post-impact map {map_ns:.0}, rows {rows_ns:.0}: {:.2} of the model's; the landing's impulse {landing_ns:.0}",
        (impact_ns + map_ns + rows_ns) / model_ns
    );
    // The QPs of the ticks with the rows on (one per such tick: the rows' QP is the first
    // problem the tick solved, recorded in order; a tick with the rows is found by its
    // stale rows not being inert).
    let inert = |p: &layout::WalkingQp| {
        row::STALE
            .clone()
            .all(|r| p.ineq_matrix[r].iter().all(|a| *a == 0.0) && p.ineq_rhs[r] == 1.0)
    };
    let with_rows: Vec<_> = run.qps.iter().filter(|p| !inert(p)).copied().collect();
    let mut solver = WalkingSolver::new(settings.controller.qp)?;
    let (mut t_with, mut t_without, mut it_with, mut it_without) = (0.0, 0.0, 0u64, 0u64);
    for p in &with_rows {
        let mut off = *p;
        for r in row::STALE {
            layout::disable_row(&mut off, r);
        }
        let start = Instant::now();
        let s = solver.solve(p, None);
        t_with += start.elapsed().as_secs_f64();
        it_with += u64::from(s.iterations);
        let start = Instant::now();
        let s = solver.solve(&off, None);
        t_without += start.elapsed().as_secs_f64();
        it_without += u64::from(s.iterations);
    }
    let n = with_rows.len().max(1) as f64;
    println!(
        "{} QPs with the rows (of {} solved, {} steps): cold solve {:.0} ns and {:.2} active-set changes with them, {:.0} ns and {:.2} without",
        with_rows.len(),
        run.qps.len(),
        run.summary.steps_completed,
        t_with / n * 1e9,
        it_with as f64 / n,
        t_without / n * 1e9,
        it_without as f64 / n
    );
    let bytes = |rows: usize| match rows {
        24 => {
            std::mem::size_of::<qp_lite::Solver<12, 3, 24>>()
                + std::mem::size_of::<qp_lite::Problem<12, 3, 24>>()
        }
        _ => std::mem::size_of::<WalkingSolver>() + std::mem::size_of::<layout::WalkingQp>(),
    };
    println!(
        "solver and QP: {} B with the rows' layout ({} rows), {} B with 24",
        bytes(layout::INEQUALITIES),
        layout::INEQUALITIES,
        bytes(24)
    );
    Ok(())
}
