//! The fit's problem: its decision variables, its cost and every constraint, evaluated on a
//! perfect-tracking step of [`super::motion`].
//!
//! Owns the limits ([`Limits`]), the cost and the constraint groups, each written
//! c(x) ≥ 0 and scaled so that one unit is a meaningful amount (a centimetre of centre of
//! pressure, 10 N·m of torque, the tolerance of a band); it does not search
//! ([`super::optimise`] does).
//!
//! Decision variables x = (v_hip, α_sk, α_nsk, α_nsl, α_tor, τ_g, p*) ∈ R²³ (α_nsf = 0,
//! the thesis's): the gait, the step's length in τ and its start hip position. Cost, with
//! s_k = k/N phase-normalised and T_H = 0.57 s the human fit's step:
//!
//! J = Σ_{i ∈ {sk, nsk, nsl, tor}} (1/(N+1)) Σ_k (y_H(s_k τ_g, α_i) − y_H(s_k T_H, α_i^H))²
//!     + w_v (v_hip − v_hip^H)².

use controller::walking::desired::RELATIVE_DEGREE_TWO;
use controller::walking::{CanonicalWalkingFunction, Gait};

use super::motion::{Instant, Motion, StepAnalysis};

mod landing_band;
mod limits;

use landing_band::landing_band;
pub use landing_band::{BAND_CLEARANCE, BAND_HORIZON, BAND_POINTS, LATE_SAMPLES, STEP_UP_DENSITY};
pub use limits::Limits;

/// Number of decision variables.
pub const VARIABLES: usize = 23;
/// Position of τ_g in x.
pub const TAU_END: usize = 21;
/// Position of p* in x.
pub const START: usize = 22;

/// A point counts as feasible if no scaled constraint is below −FEASIBLE (1e-6 of a unit:
/// 1e-8 m of centre of pressure, 1e-5 N·m of torque).
pub const FEASIBLE: f64 = 1e-6;

/// One constraint group: its values, each ≥ 0 when satisfied, in units of `unit`.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// What c ≥ 0 says.
    pub name: String,
    /// One scaled unit in physical units.
    pub unit: f64,
    /// The physical unit's name.
    pub unit_name: &'static str,
    /// Whether the optimiser asks it to exceed the safety margin (every group but the
    /// two ground bands, whose width is their tolerance).
    pub safety: bool,
    /// The values (one per sample for path constraints, one or two for point constraints).
    pub values: Vec<f64>,
}

impl Group {
    /// The smallest value (the group's margin), in scaled units.
    #[must_use]
    pub fn margin(&self) -> f64 {
        self.values.iter().copied().fold(f64::INFINITY, f64::min)
    }
}

/// Every constraint group of one evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraints {
    /// The groups, in a fixed order.
    pub groups: Vec<Group>,
}

/// Instants of the early-touchdown window ([`Limits::early_window`]) at which the
/// touchdown limits are checked besides the guard.
pub const EARLY_POINTS: usize = 4;

/// Instants of the unloading window ([`Limits::unload_window`]), the guard included, at
/// which the stance ankle's torque is bounded: 2 ms apart in a 30 ms window, denser than
/// the step's samples (about 11 ms).
pub const UNLOAD_POINTS: usize = 16;

/// Value pushed for a constraint that could not be evaluated (no step, non-finite).
const FAILED: f64 = -100.0;

impl Constraints {
    fn push(&mut self, name: impl Into<String>, unit: f64, unit_name: &'static str, v: &[f64]) {
        let values = v
            .iter()
            .map(|x| if x.is_finite() { *x } else { FAILED })
            .collect();
        self.groups.push(Group {
            name: name.into(),
            unit,
            unit_name,
            safety: true,
            values,
        });
    }

    /// The smallest value of each group.
    #[must_use]
    pub fn margins(&self) -> Vec<f64> {
        self.groups.iter().map(Group::margin).collect()
    }

    /// Every value in one vector (its length depends only on the number of samples).
    #[must_use]
    pub fn flat(&self) -> Vec<f64> {
        self.groups
            .iter()
            .flat_map(|g| g.values.iter().copied())
            .collect()
    }

    /// The largest violation (0 when every constraint holds).
    #[must_use]
    pub fn max_violation(&self) -> f64 {
        self.margins().iter().fold(0.0f64, |m, &v| m.max(-v))
    }

    /// Whether every constraint holds to [`FEASIBLE`].
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.max_violation() <= FEASIBLE
    }

    /// One line per group: what it says, its margin in scaled and in physical units.
    #[must_use]
    pub fn describe(&self) -> String {
        let mut s = String::new();
        for g in &self.groups {
            let m = g.margin();
            s.push_str(&format!(
                "  {:<64} {m:+10.4} units = {:+.4e} {}{}\n",
                g.name,
                m * g.unit,
                g.unit_name,
                if m < -FEASIBLE { "  VIOLATED" } else { "" }
            ));
        }
        s
    }
}

/// The decision variables as a gait, τ_g and p*.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variables {
    /// v_hip and α (α_nsf = 0; `step_time` = τ_g).
    pub gait: Gait,
    /// τ_g, the path's length, s.
    pub tau_end: f64,
    /// p*, the start hip position, m.
    pub start: f64,
}

/// Rows of α in x after v_hip: the controller's output order without θ_nsf.
const ALPHA_ROWS: usize = RELATIVE_DEGREE_TWO - 1;

impl Variables {
    /// x.
    #[must_use]
    pub fn to_vector(&self) -> [f64; VARIABLES] {
        let mut x = [0.0; VARIABLES];
        x[0] = self.gait.v_hip;
        for (r, f) in self.gait.outputs.iter().take(ALPHA_ROWS).enumerate() {
            x[1 + 5 * r..6 + 5 * r].copy_from_slice(&f.alpha);
        }
        x[TAU_END] = self.tau_end;
        x[START] = self.start;
        x
    }

    /// From x (at least [`VARIABLES`] entries; missing ones are 0).
    #[must_use]
    pub fn from_vector(x: &[f64]) -> Self {
        let at = |i: usize| x.get(i).copied().unwrap_or(0.0);
        let mut outputs = [CanonicalWalkingFunction::ZERO; RELATIVE_DEGREE_TWO];
        for (r, f) in outputs.iter_mut().take(ALPHA_ROWS).enumerate() {
            f.alpha = core::array::from_fn(|c| at(1 + 5 * r + c));
        }
        Self {
            gait: Gait {
                v_hip: at(0),
                step_time: at(TAU_END),
                outputs,
            },
            tau_end: at(TAU_END),
            start: at(START),
        }
    }
}

/// Variable scales: the optimiser works in z = (x − x₀)/scale, so one unit of z is a
/// comparable change of each.
#[must_use]
pub fn scales() -> [f64; VARIABLES] {
    let mut s = [0.0; VARIABLES];
    s[0] = 0.02;
    for r in 0..ALPHA_ROWS {
        s[1 + 5 * r..6 + 5 * r].copy_from_slice(&[0.02, 0.5, 0.02, 0.5, 0.02]);
    }
    s[TAU_END] = 0.02;
    s[START] = 0.005;
    s
}

/// Box bounds on x.
#[must_use]
pub fn bounds(limits: &Limits) -> [(f64, f64); VARIABLES] {
    let mut b = [(0.0, 0.0); VARIABLES];
    b[0] = (limits.v_bounds[0], limits.v_bounds[1]);
    for r in 0..ALPHA_ROWS {
        b[1 + 5 * r..6 + 5 * r].copy_from_slice(&[
            (-1.5, 1.5),
            (0.5, 25.0),
            (-1.5, 1.5),
            (-12.0, 12.0),
            (-1.5, 1.5),
        ]);
    }
    b[TAU_END] = (0.2, 1.5);
    b[START] = (-0.3, limits.max_start);
    b
}

/// Mean squared distance of each output (sk, nsk, nsl, tor) to the human curve over one
/// phase-normalised step of `n` + 1 samples: the refit over [0, τ_g], the human fit over
/// [0, T_H].
#[must_use]
pub fn curve_distance(gait: &Gait, tau_end: f64, n: usize) -> [f64; ALPHA_ROWS] {
    let human = Gait::HUMAN;
    let n = n.max(1);
    core::array::from_fn(|i| {
        let sum: f64 = (0..=n)
            .map(|k| {
                let s = k as f64 / n as f64;
                let a = gait.outputs[i].evaluate(s * tau_end)[0];
                let b = human.outputs[i].evaluate(s * human.step_time)[0];
                (a - b) * (a - b)
            })
            .sum();
        sum / (n + 1) as f64
    })
}

/// The cost J of a gait with path length τ_g.
#[must_use]
pub fn cost(gait: &Gait, tau_end: f64, limits: &Limits) -> f64 {
    let d: f64 = curve_distance(gait, tau_end, limits.samples).iter().sum();
    d + limits.w_speed * (gait.v_hip - Gait::HUMAN.v_hip).powi(2)
}

/// One evaluation: the cost, every constraint, and the step (if it could be formed).
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// J.
    pub cost: f64,
    /// Every group, without the safety margin.
    pub constraints: Constraints,
    /// The perfect-tracking step.
    pub step: Option<StepAnalysis>,
}

/// Cost and constraints at the optimiser's x: the step from p* whose path ends at τ_g,
/// with h_R(0) = h_R(τ_g) = 0 as bands (smooth in x: no root finding inside the fit).
#[must_use]
pub fn evaluate_at(motion: &Motion, x: &[f64], limits: &Limits) -> Evaluation {
    let v = Variables::from_vector(x);
    let step = motion
        .step_between(&v.gait, v.start, v.tau_end, limits.samples, limits.k_hip)
        .ok();
    finish(motion, &v.gait, v.tau_end, step, limits)
}

/// Cost and constraints of a gait with its start found by the thesis's initial-condition
/// procedure and its end by the guard search (the controller's view: h_R = 0 at both
/// ends), with `limits.samples` samples.
#[must_use]
pub fn evaluate_gait(motion: &Motion, gait: &Gait, limits: &Limits) -> Evaluation {
    let step = motion
        .step(gait, limits.samples, limits.horizon, limits.k_hip)
        .ok();
    let tau_end = step.as_ref().map_or(gait.step_time, |s| s.tau_duration);
    finish(motion, gait, tau_end, step, limits)
}

fn finish(
    motion: &Motion,
    gait: &Gait,
    tau_end: f64,
    step: Option<StepAnalysis>,
    limits: &Limits,
) -> Evaluation {
    let cost = cost(gait, tau_end, limits);
    let constraints = match &step {
        Some(s) => assess(motion, gait, s, limits),
        None => failed(motion, gait, limits),
    };
    Evaluation {
        cost,
        constraints,
        step,
    }
}

/// The same groups as a real evaluation, every value violated by 100 units.
fn failed(motion: &Motion, gait: &Gait, limits: &Limits) -> Constraints {
    let mut c = assess(
        motion,
        gait,
        &StepAnalysis::undefined(limits.samples),
        limits,
    );
    for g in &mut c.groups {
        g.name.push_str(" (no step)");
    }
    c
}

/// Every constraint group of a formed step of `gait`.
#[must_use]
pub fn assess(motion: &Motion, gait: &Gait, step: &StepAnalysis, s: &Limits) -> Constraints {
    let mut c = Constraints { groups: Vec::new() };
    let xs = &step.samples;
    let per = |f: &dyn Fn(&Instant) -> f64| -> Vec<f64> { xs.iter().map(f).collect() };
    let cm = 0.01;
    let p = motion.model.parameters();
    let mg = p.total_mass() * p.gravity;
    let friction_unit = 0.1 * mg;
    stance_limits(&mut c, motion, s, xs, "", " (single support)");
    let [lo, hi] = s.knee_range;
    for (name, i) in [
        ("θ_sk", controller::biped::index::SK),
        ("θ_nsk", controller::biped::index::NSK),
    ] {
        let v: Vec<f64> = xs
            .iter()
            .flat_map(|x| [(x.q[i] - lo) / 0.02, (hi - x.q[i]) / 0.02])
            .collect();
        c.push(format!("{name} in [{lo}, {hi}] rad"), 0.02, "rad", &v);
    }
    let tg = step.duration;
    let interior = xs.get(1..xs.len().saturating_sub(1)).unwrap_or(&[]);
    let clearance: Vec<f64> = interior
        .iter()
        .map(|x| {
            let envelope = s
                .clearance
                .min(s.clearance_lift * x.t + s.clearance_accel * x.t * x.t)
                .min(s.clearance_rate * (tg - x.t));
            (x.heel_height.min(x.toe_height) - envelope) / 0.005
        })
        .collect();
    c.push(
        format!(
            "swing heel and toe ≥ min({} m, {} t + {} t², {} (T − t))",
            s.clearance, s.clearance_lift, s.clearance_accel, s.clearance_rate
        ),
        0.005,
        "m",
        &clearance,
    );
    c.push(
        format!("hip height ≥ {} m", s.min_hip),
        0.1,
        "m",
        &per(&|x| (x.hip_height - s.min_hip) / 0.1),
    );
    c.push(
        format!("torso centre of mass height ≥ {} m", s.min_torso),
        0.1,
        "m",
        &per(&|x| (x.torso_height - s.min_torso) / 0.1),
    );
    let td = &step.touchdown;
    c.push(
        format!(
            "ḣ_R at the guard ≤ −{} m/s (definite touchdown)",
            s.touchdown_rate
        ),
        0.03,
        "m/s",
        &[(-td.h_r_rate - s.touchdown_rate) / 0.03],
    );
    // A touchdown earlier than the guard, at EARLY_POINTS instants of the last
    // `early_window` s: the impact there as if the ground were under the swing sole.
    let early: Vec<(f64, [f64; 3])> = (1..=EARLY_POINTS)
        .map(|k| {
            let t = tg - s.early_window * k as f64 / EARLY_POINTS as f64;
            let x = motion.instant(gait, step.start, t, &step.timing);
            (x.h_r_rate, landing_impulse(motion, gait, &x, s))
        })
        .collect();
    c.push(
        format!(
            "ḣ_R ≤ −{} m/s up to {} s before the guard",
            s.touchdown_rate, s.early_window
        ),
        0.03,
        "m/s",
        &early
            .iter()
            .map(|(rate, _)| (-rate - s.touchdown_rate) / 0.03)
            .collect::<Vec<_>>(),
    );
    c.push(
        format!(
            "a touchdown up to {} s early: Λz ≥ {} N·s, |Λx| ≤ {} Λz",
            s.early_window, s.min_normal_impulse, s.impact_friction
        ),
        0.1,
        "N·s",
        &early
            .iter()
            .flat_map(|(_, values)| *values)
            .collect::<Vec<_>>(),
    );
    if s.unload_window > 0.0 {
        // The stance ankle unloaded before the guard, at UNLOAD_POINTS instants of the last
        // `unload_window` s, the guard included.
        let torques: Vec<f64> = (0..UNLOAD_POINTS)
            .flat_map(|k| {
                let t = tg - s.unload_window * k as f64 / (UNLOAD_POINTS - 1) as f64;
                let u = motion.instant(gait, step.start, t, &step.timing).torques[0];
                [(s.unload_torque - u) / 10.0, (s.unload_torque + u) / 10.0]
            })
            .collect();
        c.push(
            format!(
                "stance ankle |u| ≤ {} N·m over the last {} s",
                s.unload_torque, s.unload_window
            ),
            10.0,
            "N·m",
            &torques,
        );
    }
    landing_band(&mut c, motion, gait, step, s);
    let first_rate = xs.first().map_or(f64::NAN, |x| x.h_r_rate);
    c.push(
        format!("ḣ_R at lift-off ≥ {} m/s", s.ankle_liftoff_rate),
        0.03,
        "m/s",
        &[(first_rate - s.ankle_liftoff_rate) / 0.03],
    );
    c.push(
        format!("step length ≥ {} m", s.min_length),
        cm,
        "m",
        &[(step.length - s.min_length) / cm],
    );
    if let Some(v) = s.speed {
        c.push(
            format!("|L/T − {v} m/s| ≤ {} m/s (the speed asked)", s.speed_tol),
            s.speed_tol,
            "m/s",
            &speed_band(step, v, s.speed_tol),
        );
    }
    let im = &step.impact;
    let [lx, lz, _] = im.impulse;
    c.push(
        format!(
            "Λz ≥ {} N·s (normal impulse positive)",
            s.min_normal_impulse
        ),
        1.0,
        "N·s",
        &[lz - s.min_normal_impulse],
    );
    c.push(
        format!("|Λx| ≤ {} Λz (impact friction)", s.impact_friction),
        0.1,
        "N·s",
        &[
            (s.impact_friction * lz - lx) / 0.1,
            (s.impact_friction * lz + lx) / 0.1,
        ],
    );
    c.push(
        format!("impulsive CoP ≥ heel + {} m", s.impact_cop_margin),
        cm,
        "m",
        &[(im.cop + motion.heel - s.impact_cop_margin) / cm],
    );
    c.push(
        format!("impulsive CoP ≤ toe − {} m", s.impact_cop_margin),
        cm,
        "m",
        &[(motion.toe - s.impact_cop_margin - im.cop) / cm],
    );
    c.push(
        format!(
            "old stance heel rises after the impact ≥ {} m/s",
            s.liftoff_rate
        ),
        0.03,
        "m/s",
        &[(im.liftoff_heel_rate - s.liftoff_rate) / 0.03],
    );
    c.push(
        format!(
            "old stance toe rises after the impact ≥ {} m/s",
            s.liftoff_rate
        ),
        0.03,
        "m/s",
        &[(im.liftoff_toe_rate - s.liftoff_rate) / 0.03],
    );
    for (name, rate, acceleration) in [
        ("heel", im.liftoff_heel_rate, im.stale_heel_acceleration),
        ("toe", im.liftoff_toe_rate, im.stale_toe_acceleration),
    ] {
        c.push(
            format!(
                "old stance {name} after {} s of the pre-impact torques ≥ {} m/s",
                s.stale_time, s.stale_liftoff_rate
            ),
            0.03,
            "m/s",
            &[(rate + s.stale_time * acceleration - s.stale_liftoff_rate) / 0.03],
        );
    }
    let stale = &im.stale_wrench;
    c.push(
        format!(
            "pre-impact torques after the impact: CoP ≥ heel + {} m",
            s.stale_cop_margin
        ),
        cm,
        "m",
        &[(im.stale_cop + motion.heel - s.stale_cop_margin) / cm],
    );
    c.push(
        format!(
            "pre-impact torques after the impact: CoP ≤ toe − {} m",
            s.stale_cop_margin
        ),
        cm,
        "m",
        &[(motion.toe - s.stale_cop_margin - im.stale_cop) / cm],
    );
    c.push(
        format!(
            "pre-impact torques after the impact: |F^fx| ≤ {} F^fz",
            s.stale_friction
        ),
        friction_unit,
        "N",
        &[
            (s.stale_friction * stale.vertical - stale.horizontal) / friction_unit,
            (s.stale_friction * stale.vertical + stale.horizontal) / friction_unit,
        ],
    );
    let band = |e: f64, tol: f64| [(tol - e) / tol, (tol + e) / tol];
    let names = ["θ_sk", "θ_nsk", "δm_nsl", "θ_tor", "θ_nsf"];
    for (name, e) in names.iter().zip(im.position_error) {
        c.push(
            format!("|y₂⁺ − y_d(0)| ≤ {} rad, {name} (PHZD)", s.position_tol),
            s.position_tol,
            "rad",
            &band(e, s.position_tol),
        );
    }
    for (i, (name, e)) in names.iter().zip(im.rate_error).enumerate() {
        let tol = if i == RELATIVE_DEGREE_TWO - 1 {
            s.rate_tol_nsf
        } else {
            s.rate_tol
        };
        c.push(
            format!("|ẏ₂⁺ − y_d′(0) τ̇⁺| ≤ {tol} rad/s, {name} (PHZD)"),
            tol,
            "rad/s",
            &band(e, tol),
        );
    }
    let [r_min, r_max] = s.hip_ratio;
    let r = im.hip_rate_ratio;
    c.push(
        format!("{r_min} ≤ δṗ_hip⁺/v_hip ≤ {r_max}"),
        0.01,
        "1",
        &[(r_max - r) / 0.01, (r - r_min) / 0.01],
    );
    c.push(
        format!("|P(p*) − p*| ≤ {} m (periodic)", s.start_tol),
        s.start_tol,
        "m",
        &band(im.next_start - step.start, s.start_tol),
    );
    c.push(
        format!("|dP/dp| ≤ {}", s.slope),
        0.1,
        "1",
        &[(s.slope - step.slope.abs()) / 0.1],
    );
    c.push(
        format!("|h_R| ≤ {:e} m at lift-off", s.ground_tol),
        1e-4,
        "m",
        &band(step.start_height, s.ground_tol).map(|v| v * s.ground_tol / 1e-4),
    );
    c.push(
        format!("|h_R| ≤ {:e} m at the guard", s.ground_tol),
        1e-4,
        "m",
        &band(td.h_r, s.ground_tol).map(|v| v * s.ground_tol / 1e-4),
    );
    for g in c.groups.iter_mut().rev().take(2) {
        g.safety = false;
    }
    c
}

/// The speed band's two values, each ≥ 0 when the step's mean forward speed L/T is within
/// `tol` of `v` (units of `tol`).
fn speed_band(step: &StepAnalysis, v: f64, tol: f64) -> [f64; 2] {
    let e = step.length / step.duration - v;
    [(tol - e) / tol, (tol + e) / tol]
}

/// A landing at `x` as if the ground were under the swing sole there: its impulse's
/// Λz ≥ the least normal impulse and |Λx| ≤ impact friction · Λz both ways (0.1 N·s units).
fn landing_impulse(motion: &Motion, gait: &Gait, x: &Instant, s: &Limits) -> [f64; 3] {
    let [lx, lz, _] = motion
        .impact(gait, &x.q, &x.qd, &x.torques)
        .map_or([f64::NAN; 3], |i| i.impulse);
    [
        (lz - s.min_normal_impulse) / 0.1,
        (s.impact_friction * lz - lx) / 0.1,
        (s.impact_friction * lz + lx) / 0.1,
    ]
}

/// The stance foot's limits at each of `xs`, five groups each ≥ 0 where it holds: the
/// centre of pressure from the heel and from the toe (1 cm units), |F^fx| ≤ friction · F^fz both ways
/// (0.1 mg), F^fz over its floor (mg), every torque within the bound both ways (10 N·m).
/// `prefix` and `suffix` go around each group's name.
fn stance_limits(
    c: &mut Constraints,
    motion: &Motion,
    s: &Limits,
    xs: &[Instant],
    prefix: &str,
    suffix: &str,
) {
    let p = motion.model.parameters();
    let mg = p.total_mass() * p.gravity;
    let cm = 0.01;
    let each = |f: &dyn Fn(&Instant) -> Vec<f64>| -> Vec<f64> { xs.iter().flat_map(f).collect() };
    c.push(
        format!("{prefix}CoP ≥ heel + {} m", s.cop_margin_heel),
        cm,
        "m",
        &each(&|x| vec![(x.cop + motion.heel - s.cop_margin_heel) / cm]),
    );
    c.push(
        format!("{prefix}CoP ≤ toe − {} m", s.cop_margin_toe),
        cm,
        "m",
        &each(&|x| vec![(motion.toe - s.cop_margin_toe - x.cop) / cm]),
    );
    let friction_unit = 0.1 * mg;
    c.push(
        format!("{prefix}|F^fx| ≤ {} F^fz{suffix}", s.friction),
        friction_unit,
        "N",
        &each(&|x| {
            let (fx, fz) = (x.wrench.horizontal, x.wrench.vertical);
            vec![
                (s.friction * fz - fx) / friction_unit,
                (s.friction * fz + fx) / friction_unit,
            ]
        }),
    );
    c.push(
        format!("{prefix}F^fz ≥ {} N", s.min_normal),
        mg,
        "N",
        &each(&|x| vec![(x.wrench.vertical - s.min_normal) / mg]),
    );
    c.push(
        format!("{prefix}|u_j| ≤ {} N·m, every joint", s.torque),
        10.0,
        "N·m",
        &each(&|x| {
            x.torques
                .iter()
                .flat_map(|u| [(s.torque - u) / 10.0, (s.torque + u) / 10.0])
                .collect()
        }),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variables_round_trip() {
        let v = Variables {
            gait: Gait {
                step_time: 0.7,
                ..super::super::TEMPLATE
            },
            tau_end: 0.7,
            start: -0.03,
        };
        assert_eq!(Variables::from_vector(&v.to_vector()), v);
    }

    #[test]
    fn the_human_curves_are_at_distance_zero_from_themselves() {
        let d = curve_distance(&Gait::HUMAN, Gait::HUMAN.step_time, 50);
        assert!(d.iter().all(|&x| x < 1e-30), "{d:?}");
    }

    #[test]
    fn a_failed_evaluation_has_the_shape_of_a_real_one() {
        use controller::biped::{BipedModel, BipedParameters};
        let m = Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap();
        let limits = Limits {
            samples: 10,
            ..Limits::default()
        };
        let real = evaluate_gait(&m, &super::super::TEMPLATE, &limits);
        assert!(real.step.is_some());
        let failed = evaluate_at(&m, &[f64::NAN; VARIABLES], &limits);
        assert!(failed.step.is_none());
        assert_eq!(
            real.constraints.flat().len(),
            failed.constraints.flat().len()
        );
        for (a, b) in real
            .constraints
            .groups
            .iter()
            .zip(&failed.constraints.groups)
        {
            assert!(b.name.starts_with(&a.name) && a.safety == b.safety);
            assert!(b.values.iter().all(|&v| v == FAILED));
        }
    }

    /// The speed band holds at the step's own L/T and fails 2 mm/s either side of it (the
    /// band is 1 mm/s); without a speed asked the group is absent and every other group is
    /// the same.
    #[test]
    fn the_speed_band_holds_at_the_speed_asked_and_fails_away_from_it() {
        use controller::biped::{BipedModel, BipedParameters};
        let m = Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap();
        let gait = super::super::TEMPLATE;
        let limits = Limits {
            samples: 40,
            ..Limits::default()
        };
        let free = evaluate_gait(&m, &gait, &limits);
        let step = free.step.as_ref().unwrap();
        let speed = step.length / step.duration;
        assert!(speed > 0.05 && speed < 0.5, "{speed}");
        let band = |v: f64| {
            let e = evaluate_gait(
                &m,
                &gait,
                &Limits {
                    speed: Some(v),
                    ..limits
                },
            );
            let mut groups = e.constraints.groups;
            let i = groups
                .iter()
                .position(|g| g.name.contains("speed asked"))
                .expect("a speed group");
            let g = groups.remove(i);
            assert_eq!(groups, free.constraints.groups, "the other groups");
            g.margin()
        };
        assert!(
            !free
                .constraints
                .groups
                .iter()
                .any(|g| g.name.contains("speed"))
        );
        let at = band(speed);
        assert!(at > 0.99 && at <= 1.0, "at the step's own speed: {at}");
        assert!(band(speed + 0.0005) > 0.0, "0.5 mm/s off is inside");
        for off in [-0.002, 0.002, -0.05, 0.05] {
            let m = band(speed + off);
            assert!(m < -0.9, "{off} m/s off: margin {m}");
        }
    }

    #[test]
    fn the_shipped_gait_loads_its_stance_ankle_up_to_the_guard() {
        use controller::biped::{BipedModel, BipedParameters};
        let m = Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap();
        let off = Limits {
            samples: 40,
            ..Limits::default()
        };
        let unloading = |torque: f64| Limits {
            unload_window: 0.03,
            unload_torque: torque,
            ..off
        };
        let group = |limits: &Limits| {
            evaluate_gait(&m, &Gait::REFIT, limits)
                .constraints
                .groups
                .into_iter()
                .find(|g| g.name.starts_with("stance ankle |u|"))
        };
        assert!(group(&off).is_none());
        // The fit's perfect tracking ends the step with the stance ankle at about 30 N·m:
        // 10 N·m is violated by about 2 units of 10 N·m, 35 N·m holds.
        let tight = group(&unloading(10.0)).unwrap();
        assert_eq!(tight.values.len(), 2 * UNLOAD_POINTS);
        assert!(tight.margin() < -1.5, "{}", tight.margin());
        let loose = group(&unloading(35.0)).unwrap();
        assert!(loose.margin() > 0.0, "{}", loose.margin());
    }

    #[test]
    fn default_limits_are_valid() {
        Limits::default().validate().unwrap();
        let bad = Limits {
            knee_range: [1.0, 0.5],
            ..Limits::default()
        };
        assert_eq!(bad.validate().unwrap_err().name, "knee_range");
        for v in [0.0, -0.1, f64::NAN, 0.6] {
            let bad = Limits {
                speed: Some(v),
                ..Limits::default()
            };
            assert_eq!(bad.validate().unwrap_err().name, "speed", "{v}");
        }
    }
}
