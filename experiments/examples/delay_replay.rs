//! A sweep run replayed around its impacts, for the told actuation delay
//! (`controller.actuation_delay`, `docs/robustness.md`): per controller tick in the last
//! `WINDOW` before each impact, the swing sole's height over the stance sole and its rate
//! as the controller sees them (its model on the state it was given) and as the plant has
//! them (the same model on the plant's state at that time), the touchdown each predicts
//! (−h/ḣ), the time to the plant's impact, and whether the tick planned past the impact.
//!
//! ```sh
//! cargo run --release -p experiments --example delay_replay -- 'delay_1_tick_known|clf-cbf-qp|none|0' [CONFIG|-]
//! ```

use controller::biped::{BipedModel, BipedState, Kinematics, index};
use experiments::runs::sweep;

/// How long before an impact the ticks are printed, s.
const WINDOW: f64 = 0.004;

/// The swing sole's height under the ankle over the stance sole, and its rate.
fn sole(model: &BipedModel, x: &BipedState) -> (f64, f64) {
    let k = Kinematics::new(&x.q, &x.qd);
    let h = model.swing_height(&k);
    let stance = x.q[index::PZ] - model.parameters().foot.ankle_height;
    (h.value - stance, h.rate(&x.qd))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let key = args.next().ok_or("usage: delay_replay KEY [CONFIG|-]")?;
    let (settings, run) = sweep::replay_key(&key, args.next().as_deref())?;
    let model = BipedModel::new(settings.model)?;
    let delay = settings.controller.actuation_delay;
    println!(
        "{key}: told {:.4} s, plant delay {} samples; {} steps, {:?}",
        delay,
        settings.perturbation.sensing.delay_ticks,
        run.summary.steps_completed,
        run.trajectory.outcome
    );
    for impact in &run.trajectory.impacts {
        println!(
            "impact {} at t = {:.6} s; ticks: t, to impact ms | loop h mm, hd mm/s, -h/hd ms | plant h, hd, -h/hd | planned past",
            impact.step, impact.t
        );
        println!(
            "  strike {:?}, landing foot's pitch {:+.3e} rad, stance's after {:+.3e}",
            impact.strike.map(|s| s.toe),
            impact.before.q[2],
            impact.after.q[2]
        );
        for tick in run
            .ticks
            .iter()
            .filter(|t| t.t >= impact.t - WINDOW && t.t <= impact.t + 1e-9)
        {
            let Some(report) = &tick.report else {
                continue;
            };
            let (h, hd) = sole(&model, &tick.state);
            let plant = run
                .trajectory
                .samples
                .iter()
                .find(|s| (s.t - tick.t).abs() < 1e-9 && s.step as u32 == tick.step)
                .map(|s| sole(&model, &s.state));
            let (ph, phd) = plant.unwrap_or((f64::NAN, f64::NAN));
            if std::env::var_os("DELAY_REPLAY_ANGLES").is_some()
                && let Some(s) = run
                    .trajectory
                    .samples
                    .iter()
                    .find(|s| (s.t - tick.t).abs() < 1e-9 && s.step as u32 == tick.step)
            {
                let e: Vec<String> = (0..9)
                    .map(|i| format!("{:+.2e}", tick.state.q[i] - s.state.q[i]))
                    .collect();
                println!(
                    "    q loop − plant: {} | θ_sf loop {:+.3e} plant {:+.3e}",
                    e.join(" "),
                    tick.state.q[2],
                    s.state.q[2]
                );
            }
            let past = (tick.context.step as usize == impact.step) && report.tau < 0.05;
            println!(
                "  {:.6} {:6.3} | {:8.4} {:8.2} {:6.3} | {:8.4} {:8.2} {:6.3} | {}",
                tick.t,
                (impact.t - tick.t) * 1e3,
                h * 1e3,
                hd * 1e3,
                -h / hd * 1e3,
                ph * 1e3,
                phd * 1e3,
                -ph / phd * 1e3,
                if past { "PAST" } else { "" }
            );
        }
    }
    Ok(())
}
