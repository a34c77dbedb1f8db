//! What landing can hold both feet (issue 21's stop): the plant's six-constraint impact
//! ([`both_feet_impact`], the stopping landing's) at the configurations a closing step can
//! land in, for every direction of the landing foot's velocity at touchdown.
//!
//! In single support the old stance foot is at rest, so the six constraints' velocity before
//! the impact is J q̇⁻ = (v, 0) with v = (ẋ, ż, φ̇) the landing foot's at its ankle, and the
//! impulses Λ = −(J D⁻¹ Jᵀ)⁻¹ (v, 0) depend on the configuration and on v only — not on how
//! fast the body moves — and linearly on v: whether a landing holds both feet depends on the
//! configuration and on v's direction, never on its size. So for each configuration of the
//! grid (both feet flat, the landing ankle d ahead of the stance ankle, the hip x_h ahead of
//! the stance ankle, the default posture's hip height lowered by dz, its torso lean) this
//! samples v on the unit sphere of (ẋ, ż, ℓφ̇), ℓ = 0.1 m, keeps the touchdowns whose sole
//! comes down (neither heel nor toe rising), and counts those whose two impulses press, have
//! their centres of pressure on their soles and lie inside the cone μ (0.8: the plant's and
//! the QPs' μ_k; 0.6: a margin). It prints, per configuration, those shares, the share with
//! both normal impulses positive (sole and cone not asked), and the vertical descent
//! v = (0, −1 m/s, 0): both normal impulses, and what the walking impact (the old stance foot
//! free) does to that foot's heel and toe; then the extremes over the grid.
//!
//! `scripts/closing-step-landings` runs it and writes docs/stop/closing_landings.txt.

use controller::biped::{
    BipedModel, BipedParameters, ContactWrench, Coordinates, JOINTS, Kinematics, index,
};
use controller::nalgebra::Vector3;
use controller::standing::StandingParameters;
use controller::standing::posture::{Posture, configuration};
use controller::walking::WalkingParameters;
use controller::walking::initial::initial_condition;
use plant::FootHold;
use plant::double_support::both_feet_impact;

/// ℓ, m: the length that makes φ̇ a velocity.
const ELL: f64 = 0.1;
/// Polar and azimuthal samples of the unit sphere.
const SAMPLES: usize = 200;
/// The grid: the hip height's change from the default posture's, m.
const HEIGHT_CHANGES: [f64; 6] = [0.0, -0.03, -0.06, -0.09, -0.12, -0.15];
/// The landing ankle ahead of the stance ankle, m: from the gait's step (0.118) to feet
/// beside each other and behind.
const FOOT_AHEAD: [f64; 9] = [0.118, 0.08, 0.06, 0.04, 0.02, 0.01, 0.0, -0.02, -0.05];
/// The hip ahead of the stance ankle, m.
const HIP_AHEAD: [f64; 6] = [-0.02, 0.0, 0.02, 0.04, 0.06, 0.08];

/// The six-constraint impact at `q` with the landing foot moving at `v` (the old stance foot
/// at rest): both impulses as ankle wrenches, and the heel and toe velocities the walking
/// impact (the old stance foot free) gives the old stance foot.
struct Landing {
    landing: ContactWrench,
    trailing: ContactWrench,
    walking_heel_toe: [f64; 2],
}

fn landing(model: &BipedModel, q: &Coordinates, v: &Vector3<f64>) -> Option<Landing> {
    let foot = model.swing_foot(&Kinematics::at_rest(q));
    // The least joint rates that give the landing foot v (any others give the same impulses).
    let jj = foot
        .jacobian
        .fixed_columns::<JOINTS>(index::JOINT_START)
        .into_owned();
    let rates = jj.transpose() * (jj * jj.transpose()).try_inverse()? * v;
    let mut qd = Coordinates::zeros();
    for i in 0..JOINTS {
        qd[index::JOINT_START + i] = rates[i];
    }
    let k = Kinematics::new(q, &qd);
    let both = both_feet_impact(model, &k, FootHold::Flat).ok()?;
    let single = model.impact(&k).ok()?;
    let walking_heel_toe = model
        .swing_heel_toe(&Kinematics::new(&single.q, &single.qd))
        .map(|point| point.velocity(&single.qd).y);
    Some(Landing {
        landing: ContactWrench::from_constraint_order(&both.landing),
        trailing: ContactWrench::from_constraint_order(&both.trailing),
        walking_heel_toe,
    })
}

/// Pressing, on the sole and inside the cone `mu`.
fn holds(model: &BipedModel, w: &ContactWrench, mu: f64) -> bool {
    let sole = model.parameters().foot;
    w.vertical > 0.0
        && w.horizontal.abs() <= mu * w.vertical
        && w.center_of_pressure(sole.ankle_height)
            .is_some_and(|c| c >= -sole.heel && c <= sole.toe)
}

/// Extremes over the grid.
#[derive(Default)]
struct Extremes {
    configurations: usize,
    directions: usize,
    holding: [usize; 2],
    pressing: [f64; 2],
    vertical_ratio: [f64; 2],
    lift: [f64; 2],
    pivot_ratio: [f64; 2],
    pivot_holding: usize,
    /// Of the holding directions, the least ℓφ̇/ż (toe turning down over the ankle's descent).
    least_slap: f64,
}

fn main() {
    let model = BipedModel::new(BipedParameters::default()).expect("the default model");
    let default = StandingParameters::for_model(&model)
        .expect("the default posture")
        .posture;
    let foot = model.parameters().foot;
    let start = initial_condition(&model, &WalkingParameters::refit().gait).expect("the gait's q0");
    let com = model.center_of_mass(&Kinematics::at_rest(&start.q));
    let omega = (model.parameters().gravity / com.y).sqrt();
    println!(
        "# Six-constraint landings (both feet held), the old stance foot at rest; {SAMPLES} x {SAMPLES} directions of (xdot, zdot, {ELL} phidot) on the unit sphere"
    );
    println!(
        "# default posture: hip {:.4} m above the sole, torso {:.4} rad; sole [-{:.4}, {:.4}] m ahead of the ankle",
        default.hip_height, default.torso, foot.heel, foot.toe
    );
    println!(
        "capture point at q0: centre of mass height {:.4} m omega {:.3} 1/s v/omega at 0.12 m/s {:.4} m",
        com.y,
        omega,
        0.12 / omega
    );
    println!(
        "# dz_m: hip height change; d_m: landing ankle ahead of the stance ankle; xh_m: hip ahead of the stance ankle"
    );
    println!(
        "# hold_mu08, hold_mu06: share of the directions with the sole coming down that hold both feet (pressing, on the soles, in the cone mu)"
    );
    println!("# pressing: share with both normal impulses positive (soles and cones not asked)");
    println!(
        "# pivot: the sole slapping flat about its heel at rest (v = (a, -heel, -1)): trailing over landing normal impulse, holds at mu 0.8"
    );
    println!(
        "# vertical descent at 1 m/s: landing_nz, trailing_nz (N s), the landing impulse's cop (m) and |x|/z; the walking impact's old-stance heel and toe velocity (m/s, positive: it lifts)"
    );
    println!(
        "dz_m d_m xh_m hold_mu08 hold_mu06 pressing landing_nz trailing_nz landing_cop_m landing_ratio heel_mps toe_mps pivot_ratio pivot_holds"
    );
    let held_z = model.swing_foot(&Kinematics::at_rest(&start.q)).pose.y;
    let mut e = Extremes {
        pressing: [f64::INFINITY, f64::NEG_INFINITY],
        vertical_ratio: [f64::INFINITY, f64::NEG_INFINITY],
        lift: [f64::INFINITY, f64::NEG_INFINITY],
        pivot_ratio: [f64::INFINITY, f64::NEG_INFINITY],
        least_slap: f64::INFINITY,
        ..Extremes::default()
    };
    for dz in HEIGHT_CHANGES {
        // Newton's first guess, continued along the grid from the gait's q0.
        let mut guess = start.q;
        for d in FOOT_AHEAD {
            for xh in HIP_AHEAD {
                let posture = Posture {
                    hip_ahead: xh - 0.5 * d,
                    hip_height: default.hip_height + dz,
                    ..default
                };
                let held = Vector3::new(guess[index::PX] + d, held_z, 0.0);
                let Ok(q) = configuration(&model, &posture, &held, &guess) else {
                    println!("{dz} {d} {xh} no-configuration");
                    continue;
                };
                guess = q;
                let (mut down, mut hold, mut pressing) = (0_usize, [0_usize; 2], 0_usize);
                for a in 0..SAMPLES {
                    for b in 0..SAMPLES {
                        let polar = std::f64::consts::PI * (a as f64 + 0.5) / SAMPLES as f64;
                        let azimuth = std::f64::consts::TAU * b as f64 / SAMPLES as f64;
                        let v = Vector3::new(
                            polar.sin() * azimuth.cos(),
                            polar.cos(),
                            polar.sin() * azimuth.sin() / ELL,
                        );
                        if v.y - v.z * foot.heel > 0.0 || v.y + v.z * foot.toe > 0.0 {
                            continue;
                        }
                        down += 1;
                        let Some(w) = landing(&model, &q, &v) else {
                            continue;
                        };
                        if w.landing.vertical > 0.0 && w.trailing.vertical > 0.0 {
                            pressing += 1;
                        }
                        for (i, mu) in [0.8, 0.6].into_iter().enumerate() {
                            if holds(&model, &w.landing, mu) && holds(&model, &w.trailing, mu) {
                                hold[i] += 1;
                                if i == 0 {
                                    e.least_slap = e.least_slap.min(ELL * v.z / v.y);
                                }
                            }
                        }
                    }
                }
                let Some(vertical) = landing(&model, &q, &Vector3::new(0.0, -1.0, 0.0)) else {
                    println!("{dz} {d} {xh} no-impact");
                    continue;
                };
                // The sole slapping flat about its heel at rest (a heel strike turned flat):
                // heel velocity (ẋ + φ̇a, ż − φ̇·heel) = 0, the toe coming down (φ̇ < 0).
                let pivot = Vector3::new(foot.ankle_height, -foot.heel, -1.0);
                let Some(slap) = landing(&model, &q, &pivot) else {
                    println!("{dz} {d} {xh} no-impact");
                    continue;
                };
                let slap_holds =
                    holds(&model, &slap.landing, 0.8) && holds(&model, &slap.trailing, 0.8);
                let slap_ratio = slap.trailing.vertical / slap.landing.vertical;
                let share = |n: usize| n as f64 / down as f64;
                let ratio = vertical.trailing.vertical / vertical.landing.vertical;
                println!(
                    "{dz} {d} {xh} {:.6} {:.6} {:.4} {:.3} {:.3} {:.4} {:.3} {:.4} {:.4} {:.4} {}",
                    share(hold[0]),
                    share(hold[1]),
                    share(pressing),
                    vertical.landing.vertical,
                    vertical.trailing.vertical,
                    vertical
                        .landing
                        .center_of_pressure(foot.ankle_height)
                        .unwrap_or(f64::NAN),
                    vertical.landing.horizontal.abs() / vertical.landing.vertical,
                    vertical.walking_heel_toe[0],
                    vertical.walking_heel_toe[1],
                    slap_ratio,
                    slap_holds,
                );
                e.pivot_ratio = [
                    e.pivot_ratio[0].min(slap_ratio),
                    e.pivot_ratio[1].max(slap_ratio),
                ];
                e.pivot_holding += usize::from(slap_holds);
                e.configurations += 1;
                e.directions += down;
                e.holding[0] += hold[0];
                e.holding[1] += hold[1];
                e.pressing = [
                    e.pressing[0].min(share(pressing)),
                    e.pressing[1].max(share(pressing)),
                ];
                e.vertical_ratio = [
                    e.vertical_ratio[0].min(ratio),
                    e.vertical_ratio[1].max(ratio),
                ];
                let lift = vertical.walking_heel_toe[0].min(vertical.walking_heel_toe[1]);
                e.lift = [e.lift[0].min(lift), e.lift[1].max(lift)];
            }
        }
    }
    println!(
        "over the grid: configurations {} directions {} holding at mu 0.8: {} at mu 0.6: {}",
        e.configurations, e.directions, e.holding[0], e.holding[1]
    );
    println!(
        "both normal impulses positive, share of the directions: least {:.4} most {:.4}",
        e.pressing[0], e.pressing[1]
    );
    println!(
        "vertical descent, trailing over landing normal impulse: least {:.4} most {:.4}",
        e.vertical_ratio[0], e.vertical_ratio[1]
    );
    println!(
        "vertical descent at 1 m/s, the walking impact lifts the old stance foot's lower corner at: least {:.4} most {:.4} m/s",
        e.lift[0], e.lift[1]
    );
    println!(
        "the sole slapping flat about its heel, trailing over landing normal impulse: least {:.4} most {:.4} configurations where it holds: {}",
        e.pivot_ratio[0], e.pivot_ratio[1], e.pivot_holding
    );
    println!(
        "holding directions at mu 0.8, least toe slap ell phidot over zdot: {:.3}",
        e.least_slap
    );
}
