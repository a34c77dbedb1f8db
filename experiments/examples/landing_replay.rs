//! A sweep run replayed around its landings, for the model-error and ground-step rows
//! (`docs/robustness.md`, "Model error and the 1 cm steps: the landing"): per plant sample in
//! the last `WINDOW` before each landing, the swing foot as the plant has it (its own model:
//! heel and toe heights over the stance sole's level, their velocities, the foot's pitch)
//! and as the controller sees it (its model on the state it was given), the phase τ and the
//! swing-foot angle output θ_nsf with its desired value; at each landing, the corner struck,
//! the impulse and its friction ratio.
//!
//! ```sh
//! cargo run --release -p experiments --example landing_replay -- 'mass_inertia_pm10pct|clf-cbf-qp|30Nm|0' [CONFIG] [EVERY_MS]
//! ```

use controller::biped::{BipedModel, BipedState, Kinematics, index};
use experiments::runs::sweep;

/// How long before a landing the samples are printed, s.
const WINDOW: f64 = 0.06;

/// Heel and toe: height over `level`, horizontal and vertical velocity; the foot's pitch.
fn foot(model: &BipedModel, x: &BipedState, level: f64) -> ([f64; 6], f64) {
    let k = Kinematics::new(&x.q, &x.qd);
    let [heel, toe] = model.swing_heel_toe(&k);
    let v = |p: &controller::biped::PointMotion| p.jacobian * x.qd;
    let (vh, vt) = (v(&heel), v(&toe));
    let pitch = model.swing_foot(&k).pose.z;
    (
        [
            heel.position.y - level,
            vh.x,
            vh.y,
            toe.position.y - level,
            vt.x,
            vt.y,
        ],
        pitch,
    )
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let key = args
        .next()
        .ok_or("usage: landing_replay KEY [CONFIG|-] [EVERY_MS]")?;
    let config = args.next();
    let every: f64 = args.next().map_or(Ok(5.0), |s| s.parse())? * 1e-3;
    let (settings, run) = sweep::replay_key(&key, config.as_deref())?;
    let nominal = BipedModel::new(settings.model)?;
    let plant = BipedModel::new(settings.perturbation.plant_model.unwrap_or(settings.model))?;
    let ankle = settings.model.foot.ankle_height;
    println!(
        "{key}: {} steps, {:?}",
        run.summary.steps_completed, run.trajectory.outcome
    );
    let mut last = 0.0;
    let mut impacts: Vec<_> = run.trajectory.impacts.iter().map(|i| Some(*i)).collect();
    impacts.push(None);
    for impact in impacts {
        let end = impact.map_or(run.trajectory.end_time, |i| i.strike.map_or(i.t, |s| s.t));
        println!("\nlanding {:?} at t = {end:.5} s", impact.map(|i| i.step));
        println!(
            "  t tau | plant: heel z, vx, vz; toe z, vx, vz; pitch | controller: heel z, vx, vz; toe z, vx, vz; pitch | nsf y, y_d"
        );
        let mut next = end - WINDOW;
        for tick in run
            .ticks
            .iter()
            .filter(|t| t.t >= end - WINDOW && t.t <= end + 1e-9 && t.t > last)
        {
            if tick.t + 1e-9 < next {
                continue;
            }
            next = tick.t + every;
            let Some(sample) = run.trajectory.samples.iter().find(|s| s.t >= tick.t - 1e-9) else {
                continue;
            };
            let level = sample.state.q[index::PZ] - ankle;
            let (p, pp) = foot(&plant, &sample.state, level);
            let clevel = tick.state.q[index::PZ] - ankle;
            let (c, cp) = foot(&nominal, &tick.state, clevel);
            let (tau, nsf, nsf_d) =
                tick.report
                    .as_ref()
                    .map_or((f64::NAN, f64::NAN, f64::NAN), |r| {
                        (
                            r.tau,
                            r.outputs[r.outputs.len() - 1],
                            r.desired[r.desired.len() - 1],
                        )
                    });
            println!(
                "  {:.4} {:.4} | {:+7.4} {:+6.3} {:+6.3}; {:+7.4} {:+6.3} {:+6.3}; {:+.4} | {:+7.4} {:+6.3} {:+6.3}; {:+7.4} {:+6.3} {:+6.3}; {:+.4} | {:+.4} {:+.4}",
                tick.t,
                tau,
                p[0],
                p[1],
                p[2],
                p[3],
                p[4],
                p[5],
                pp,
                c[0],
                c[1],
                c[2],
                c[3],
                c[4],
                c[5],
                cp,
                nsf,
                nsf_d
            );
        }
        if let Some(i) = impact {
            if let Some(s) = i.strike {
                println!(
                    "  strike at {:.5}: {} pitch {:+.4} impulse {:.4?} |Λx|/Λz {:.3}",
                    s.t,
                    if s.toe { "toe" } else { "heel" },
                    s.pitch,
                    s.impulse,
                    s.impulse[0].abs() / s.impulse[1]
                );
            }
            println!(
                "  impact at {:.5}: impulse {:.4?} |Λx|/Λz {:.3}, height rate {:+.4}",
                i.t,
                i.impulse,
                i.impulse[0].abs() / i.impulse[1],
                i.height_rate
            );
            last = i.t;
        }
    }
    Ok(())
}
