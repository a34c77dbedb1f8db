//! A sweep run replayed around its impacts, for the stale-torque rows
//! (`controller.stale_horizon`, `docs/robustness.md`): per controller tick in the last
//! `WINDOW` before each impact, whether the rows were on, binding or dropped and the wrench
//! F⁺ they predicted for the new stance foot under the tick's torques; per plant sample from
//! there to a few ticks after the impact, the torques the motors applied and the ground's
//! wrench on the stance foot (and on a foot it still holds); and at each impact, F⁺ of the
//! torques in force then, evaluated at the plant's own post-impact state (what the rows
//! would have had to predict).
//!
//! ```sh
//! cargo run --release -p experiments --example stale_replay -- 'delay_1_tick|clf-cbf-qp|30Nm|0' configs/stale.toml
//! ```
//!
//! The second argument (a configuration file over the compiled-in one) is optional.

use controller::biped::{BipedModel, ContactWrench, relabel_torques};
use controller::walking::stale::PostImpactContact;
use experiments::runs::sweep;

/// How long before an impact the ticks are printed, s.
const WINDOW: f64 = 0.012;
/// How long after it the plant's samples are printed, s.
const AFTER: f64 = 0.004;

fn cop(w: &ContactWrench, ankle_height: f64) -> f64 {
    w.center_of_pressure(ankle_height).unwrap_or(f64::NAN)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let key = args.next().ok_or("usage: stale_replay KEY [CONFIG|-]")?;
    let (settings, run) = sweep::replay_key(&key, args.next().as_deref())?;
    let model = BipedModel::new(settings.model)?;
    let ankle = settings.model.foot.ankle_height;
    println!(
        "{key}: stale rows {:?}; {} steps, {:?}",
        settings.stale_rows, run.summary.steps_completed, run.trajectory.outcome
    );
    for impact in &run.trajectory.impacts {
        println!(
            "\nimpact {} at t = {:.5} s: impulse {:.3?} N·s, trailing hold {:?}, trailing heel/toe rate {:.3?} m/s",
            impact.step,
            impact.t,
            impact.impulse,
            impact.trailing_hold,
            impact.trailing_foot_velocity
        );
        println!(
            "  ticks before it: t, step, tau, stale on/binding/dropped, F⁺ (x, z, my) under the tick's torques, its CoP, F⁺z/|F⁺x|, torques (sa..nsa)"
        );
        for tick in run
            .ticks
            .iter()
            .filter(|t| t.t >= impact.t - WINDOW && t.t <= impact.t + AFTER)
        {
            let Some(report) = &tick.report else {
                continue;
            };
            let stale = report.stale.map_or("off".to_owned(), |s| {
                let w = ContactWrench::from_constraint_order(&s.wrench.into());
                let landing = s.landing.map_or(String::new(), |l| {
                    format!(
                        " Λ ({:.3}, {:.3}) |Λx|/Λz {:.3}",
                        l[0],
                        l[1],
                        l[0].abs() / l[1]
                    )
                });
                format!(
                    "on {}{} F⁺ ({:7.2}, {:7.2}, {:6.2}) cop {:+.4} μ {:.2}{landing}",
                    if s.binding { "B" } else { "-" },
                    if s.dropped { "D" } else { "-" },
                    s.wrench[0],
                    s.wrench[1],
                    s.wrench[2],
                    cop(&w, ankle),
                    s.wrench[0].abs() / s.wrench[1]
                )
            });
            println!(
                "  {:.5} {} {:.4} {:?} {stale} u {:6.2?}",
                tick.t,
                tick.step,
                report.tau,
                report.status,
                report.torques.as_slice()
            );
        }
        println!(
            "  plant samples: t, step, torques applied, stance wrench (x, z, my), CoP, held foot's wrench"
        );
        for sample in run
            .trajectory
            .samples
            .iter()
            .filter(|s| s.t >= impact.t - 0.003 && s.t <= impact.t + AFTER)
        {
            println!(
                "  {:.5} {} u {:6.2?} F ({:7.2}, {:7.2}, {:6.2}) cop {:+.4} held {:?}",
                sample.t,
                sample.step,
                sample.torques.as_slice(),
                sample.wrench.horizontal,
                sample.wrench.vertical,
                sample.wrench.moment,
                cop(&sample.wrench, ankle),
                sample
                    .held_foot_wrench
                    .map(|w| (w.horizontal, w.vertical, w.moment))
            );
        }
        // The torques in force just after the impact: the first sample's after it (in the
        // new labelling; the map takes them in the old one).
        if let Some(after) = run
            .trajectory
            .samples
            .iter()
            .find(|s| s.t >= impact.t && s.step == impact.step + 1)
        {
            let contact = PostImpactContact::new(&model, &impact.after)?;
            let f = contact.wrench(&relabel_torques(&after.torques));
            let w = ContactWrench::from_constraint_order(&f);
            println!(
                "  F⁺ at the plant's post-impact state under the torques in force at {:.5} s: ({:.2}, {:.2}, {:.2}), cop {:+.4}, |F⁺x|/F⁺z {:.2}",
                after.t,
                f.x,
                f.y,
                f.z,
                cop(&w, ankle),
                f.x.abs() / f.y
            );
        }
        if impact.step >= 3 {
            break;
        }
    }
    Ok(())
}
