//! fit-gait: a short fit from a fixed seed meets the margins it reports and is
//! reproducible; the committed `gaits/refit.toml` meets every margin on its nominal step,
//! keeps its barriers slack there, follows the model's dynamics, and walks 20 steps with
//! and without CBFs.

use std::path::PathBuf;

use controller::biped::BipedModel;
use experiments::config::{Config, Provenance};
use experiments::runs::fit_gait::constraints::{Limits, evaluate_at, evaluate_gait};
use experiments::runs::fit_gait::motion::Motion;
use experiments::runs::fit_gait::optimise::SearchSettings;
use experiments::runs::fit_gait::{FitGaitSettings, boundary, report, run, tuning};
use experiments::runs::walk::{self, WalkSettings};

fn committed_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../gaits/refit.toml")
}

fn committed() -> Config {
    Config::load(&committed_path(), &Config::default()).expect("gaits/refit.toml loads")
}

fn motion(config: &Config) -> Motion {
    Motion::new(BipedModel::new(config.biped_parameters()).unwrap()).unwrap()
}

/// A short fit that has to work: from the committed gait (peak torque 29.95 N·m) under a
/// 29 N·m bound, so its start is infeasible; two starts (the committed gait and one
/// perturbed by the seed), 30 objective evaluations each, the final stage's 80 samples and
/// safety margin. The point it returns meets every constraint at the values it reports
/// (re-evaluated independently), its step solved afresh meets them too, and the same seed
/// gives the same point bit for bit.
#[test]
fn a_short_fit_from_a_fixed_seed_meets_the_margins_it_reports() {
    let base = committed();
    let mut settings = FitGaitSettings::new(base.clone());
    settings.search = SearchSettings {
        seed: 3,
        starts: 2,
        max_evals: 30,
        torque_path: vec![29.0],
        robust_path: vec![1.0],
        first_samples: 80,
        first_safety: 0.005,
        progress: false,
        ..SearchSettings::default()
    };
    settings.limits.samples = 80;
    settings.check_samples = 200;
    settings.walk = false;
    settings.command = "test".into();
    let fit = run(&settings).unwrap();
    let committed_gait = base.walking_parameters().unwrap().gait;
    let start = evaluate_gait(&motion(&base), &committed_gait, &settings.final_limits());
    assert!(
        !start.constraints.feasible(),
        "the start should violate 29 N·m"
    );
    let reported = &fit.at_optimum.constraints;
    assert!(
        reported.feasible(),
        "the fit reports a violation:\n{}",
        reported.describe()
    );
    let again = evaluate_at(
        &motion(&base),
        &fit.variables.to_vector(),
        &settings.final_limits(),
    );
    assert_eq!(&again.constraints, reported);
    assert_eq!(again.cost, fit.at_optimum.cost);
    assert!(
        fit.nominal.constraints.feasible(),
        "{}",
        fit.nominal.constraints.describe()
    );
    assert!(fit.verified());
    let twice = run(&settings).unwrap();
    assert_eq!(twice.variables, fit.variables);
    assert_eq!(twice.config, fit.config);
    // The file it writes is a complete configuration that reads back as itself.
    let text = fit.file();
    assert!(text.starts_with("# Gait refit"), "{text}");
    let parsed = Config::parse(&text, &committed_path(), &Config::default()).unwrap();
    assert_eq!(parsed, fit.config);
}

/// The committed gait's nominal step, solved afresh at 1000 samples, meets every limit of
/// the fit; the inverse-dynamics torques reproduce the demanded accelerations through the
/// model's constrained dynamics; the boundaries stay 5 mm from the swing foot's path and
/// every CBF gain exceeds B·Ḃ along it.
#[test]
fn the_committed_refit_meets_its_margins_and_keeps_its_barriers_slack() {
    let config = committed();
    let m = motion(&config);
    let p = config.walking_parameters().unwrap();
    // The fit's own limits (its hip-velocity transient is this configuration's CLF1's).
    let limits = Limits {
        samples: 1000,
        ..FitGaitSettings::new(config.clone()).limits
    };
    let e = evaluate_gait(&m, &p.gait, &limits);
    assert!(e.constraints.feasible(), "{}", e.constraints.describe());
    let step = e.step.unwrap();
    let residual = step.samples.iter().map(|s| s.residual).fold(0.0, f64::max);
    assert!(residual < 1e-11, "inverse dynamics residual {residual:e}");
    let peak = step
        .samples
        .iter()
        .flat_map(|s| s.torques.iter().map(|u| u.abs()))
        .fold(0.0, f64::max);
    assert!(peak <= 30.0, "peak torque {peak}");
    let path_margin = step
        .samples
        .iter()
        .map(|s| {
            let lower = s.h_r - p.boundaries.lower(s.x_foot)[0];
            let upper = p.boundaries.upper(s.x_foot)[0] - s.h_r;
            lower.min(upper)
        })
        .fold(f64::INFINITY, f64::min);
    assert!(
        path_margin >= boundary::BoundaryRule::default().margin - 1e-6,
        "{path_margin}"
    );
    let load = tuning::barrier_load(&m, &p.gait, &p.boundaries, &p.barriers, &step).unwrap();
    for (gamma, b) in p.barriers.gamma.iter().zip(load.max_b_rate) {
        assert!(*gamma > b, "gamma {gamma} <= max B·Ḃ {b}");
    }
    let table = report::comparison_table(&p.gait, &step);
    assert!(table.contains("| θ_sk (stance knee) | refit |"), "{table}");
    assert!(table.contains("step length"), "{table}");
    let rms = report::rms_distance(&p.gait, step.tau_duration, 200);
    assert!(rms.iter().all(|d| d.is_finite() && *d < 0.2), "{rms:?}");
    let svg = report::output_figure(&p.gait, step.tau_duration).unwrap();
    assert!(svg.contains("<svg") && svg.contains("refit"));
}

/// The committed configuration walks 20 steps from the thesis's initial condition with the
/// CLF-CBF-QP and with the CLF-QP, every physical check holding.
#[test]
fn the_committed_refit_walks_twenty_steps_with_and_without_cbfs() {
    let settings = WalkSettings::from_config(&committed(), Provenance::compiled_in()).unwrap();
    for s in [settings.clone(), settings.without_barriers()] {
        let s = WalkSettings {
            cross_check: false,
            ..s
        };
        let w = walk::run(&s).unwrap();
        assert_eq!(w.summary.failure, None, "{}", s.name);
        assert_eq!(w.summary.steps_completed, 20, "{}", s.name);
    }
}
