//! What the lead puts in the README about a fitted gait: the table "human vs refit" (α of
//! each output, v_hip, step length, speed, period), the RMS distance per output, and a
//! figure of the human and the refit output curves over one phase-normalised step.
//!
//! Owns those three; each is a library function of a gait (and its nominal step), so it
//! can be called on any configuration file's gait.

use std::fmt::Write as _;

use controller::walking::Gait;

use super::constraints::curve_distance;
use super::motion::StepAnalysis;
use crate::plot::{Panel, PlotError, Series, colors, panel_grid};

/// The four fitted outputs, in the controller's order, with their names and units.
pub const OUTPUT_NAMES: [(&str, &str); 4] = [
    ("θ_sk (stance knee)", "rad"),
    ("θ_nsk (swing knee)", "rad"),
    ("δm_nsl (swing-leg slope)", "rad"),
    ("θ_tor (torso)", "rad"),
];

/// RMS distance of each fitted output (θ_sk, θ_nsk, δm_nsl, θ_tor) to the human curve
/// over one phase-normalised step (`samples` + 1 points): the refit over [0, `tau_end`],
/// the human fit over its 0.57 s, rad.
#[must_use]
pub fn rms_distance(gait: &Gait, tau_end: f64, samples: usize) -> [f64; 4] {
    curve_distance(gait, tau_end, samples).map(f64::sqrt)
}

/// The table "human vs refit" as Markdown: α of each output, then v_hip, step length,
/// speed, period, τ_g and the RMS distance per output. The human curves have no periodic
/// step on this model (see the README), so their step length and speed are left out and
/// their period is the fit's nominal 0.57 s.
#[must_use]
pub fn comparison_table(refit: &Gait, step: &StepAnalysis) -> String {
    let human = Gait::HUMAN;
    let mut s = String::new();
    let _ = writeln!(s, "| output | gait | α1 | α2 | α3 | α4 | α5 |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for (i, (name, _)) in OUTPUT_NAMES.iter().enumerate() {
        for (label, g) in [("human", &human), ("refit", refit)] {
            let a = g.outputs[i].alpha;
            let _ = writeln!(
                s,
                "| {name} | {label} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} |",
                a[0], a[1], a[2], a[3], a[4]
            );
        }
    }
    let _ = writeln!(s);
    let rms = rms_distance(refit, step.tau_duration, 200);
    let _ = writeln!(s, "| | human fit | refit |");
    let _ = writeln!(s, "|---|---|---|");
    let _ = writeln!(
        s,
        "| v_hip, m/s | {:.4} | {:.4} |",
        human.v_hip, refit.v_hip
    );
    let _ = writeln!(
        s,
        "| step length (swing ankle ahead of stance ankle at impact), m | no periodic step on this model | {:.4} |",
        step.length
    );
    let _ = writeln!(
        s,
        "| speed (step length / period), m/s | — | {:.4} |",
        step.length / step.duration
    );
    let _ = writeln!(
        s,
        "| period (step duration), s | {:.3} (nominal) | {:.4} |",
        human.step_time, step.duration
    );
    let _ = writeln!(
        s,
        "| τ_g (path length in τ), s | {:.3} | {:.4} |",
        human.step_time, step.tau_duration
    );
    for ((name, unit), d) in OUTPUT_NAMES.iter().zip(rms) {
        let _ = writeln!(
            s,
            "| RMS distance to the human curve, {name}, {unit} | 0 | {d:.4} |"
        );
    }
    s
}

/// The human and the refit output curves over one step, phase-normalised (s = τ/τ_g for
/// the refit, t/0.57 s for the human fit), one panel per fitted output, as SVG.
pub fn output_figure(refit: &Gait, tau_end: f64) -> Result<String, PlotError> {
    let human = Gait::HUMAN;
    let n = 200;
    let curve = |g: &Gait, i: usize, duration: f64| -> Vec<(f64, f64)> {
        (0..=n)
            .map(|k| {
                let s = f64::from(k) / f64::from(n);
                (s, g.outputs[i].evaluate(s * duration)[0])
            })
            .collect()
    };
    type Curve = Vec<(f64, f64)>;
    let curves: Vec<(Curve, Curve)> = (0..OUTPUT_NAMES.len())
        .map(|i| (curve(&human, i, human.step_time), curve(refit, i, tau_end)))
        .collect();
    let panels: Vec<Panel<'_>> = OUTPUT_NAMES
        .iter()
        .zip(&curves)
        .map(|((name, unit), (h, r))| Panel {
            title: (*name).to_string(),
            x_label: "phase s (τ/τ_g; human: t/0.57 s)",
            y_label: unit,
            series: vec![
                Series::dashed("human fit", h, colors::DESIRED),
                Series::solid("refit", r, colors::ACTUAL),
            ],
        })
        .collect();
    panel_grid(
        &format!(
            "Outputs over one step: human fit (0.57 s) and refit (τ_g = {tau_end:.3} s, v_hip = {:.4} m/s)",
            refit.v_hip
        ),
        &panels,
        2,
    )
}
