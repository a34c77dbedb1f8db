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

use controller::ParameterError;
use controller::walking::desired::RELATIVE_DEGREE_TWO;
use controller::walking::{CanonicalWalkingFunction, Gait};

use super::motion::{Instant, Motion, StepAnalysis};

/// Number of decision variables.
pub const VARIABLES: usize = 23;
/// Position of τ_g in x.
pub const TAU_END: usize = 21;
/// Position of p* in x.
pub const START: usize = 22;

/// A point counts as feasible if no scaled constraint is below −FEASIBLE (1e-6 of a unit:
/// 1e-8 m of centre of pressure, 1e-5 N·m of torque).
pub const FEASIBLE: f64 = 1e-6;

/// What the fit demands of the perfect-tracking step; every value is stated in the output
/// file's header. Physical limits carry margins: the plant's friction is μ = 0.8, the fit
/// asks 0.6; the sole runs from −0.0508 m to 0.1524 m, the fit keeps the centre of pressure
/// 2 cm from the heel and 1 cm from the toe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Centre-of-pressure margin from the toe, m.
    pub cop_margin_toe: f64,
    /// Centre-of-pressure margin from the heel, m (more than the toe's: the closed loop's
    /// post-impact transient pushes the centre of pressure heelwards).
    pub cop_margin_heel: f64,
    /// |F^fx| ≤ friction · F^fz in single support.
    pub friction: f64,
    /// |Λx| ≤ impact_friction · Λz for the impact impulse.
    pub impact_friction: f64,
    /// Impulsive centre-of-pressure margin from heel and toe, m.
    pub impact_cop_margin: f64,
    /// Smallest normal force in single support, N.
    pub min_normal: f64,
    /// Smallest normal impulse at the impact, N·s.
    pub min_normal_impulse: f64,
    /// |u_j| ≤ torque, N·m.
    pub torque: f64,
    /// Both knees within [lower, upper], rad (the simulator allows [−0.01, 2.4]).
    pub knee_range: [f64; 2],
    /// Mid-step clearance of the swing heel and toe, m; near touchdown the envelope falls
    /// at `clearance_rate` m/s, near lift-off it rises as `clearance_accel` t² (the old
    /// stance toe barely moves in the impact, so the new swing foot rises by acceleration):
    /// clearance ≥ min(c, v t + a t², r (T − t)), v the linear rise `clearance_lift`.
    pub clearance: f64,
    /// See `clearance`, m/s.
    pub clearance_lift: f64,
    /// See `clearance`, m/s.
    pub clearance_rate: f64,
    /// See `clearance`, m/s².
    pub clearance_accel: f64,
    /// A definite touchdown: ḣ_R ≤ −touchdown_rate at the guard, m/s.
    pub touchdown_rate: f64,
    /// The touchdown limits (rate, normal impulse, impact friction) hold also for a
    /// touchdown up to this long before the guard (the ground higher, or the closed loop
    /// ahead of the nominal step), s: checked at [`EARLY_POINTS`] instants of the last
    /// `early_window` of the step, as if the ground were under the swing sole there.
    pub early_window: f64,
    /// The touchdown limits hold for a landing anywhere within this height of the nominal
    /// ground, above it (a step up: the sole meets it while descending) or below (a step
    /// down: the sole carries on past the guard, the stance foot's limits holding until it
    /// gets there), m: checked at [`BAND_POINTS`] levels each side.
    pub landing_band: f64,
    /// Check the step-up edge also where the step after the earliest landing of the band
    /// puts it: that step is shorter by the distance the sole had still to travel, and the
    /// trailing toe, lifting from the lower tile, starts nearer the edge by as much.
    pub band_after_early_landing: bool,
    /// The old stance heel and toe rise at least this fast after the impact, m/s.
    pub liftoff_rate: f64,
    /// How long the pre-impact torques (relabelled) act after the impact before the
    /// controller's own arrive, s: up to a control tick with one tick of delay.
    pub stale_time: f64,
    /// The old stance heel and toe still rise at least this fast after `stale_time` of the
    /// pre-impact torques, m/s.
    pub stale_liftoff_rate: f64,
    /// Under those torques just after the impact, the new stance foot's centre of pressure
    /// at least this far from heel and toe, m (negative: allowed off the sole by as much).
    pub stale_cop_margin: f64,
    /// … and its |F^fx| ≤ this · F^fz.
    pub stale_friction: f64,
    /// ḣ_R of the new swing ankle at τ = 0 at least this, m/s.
    pub ankle_liftoff_rate: f64,
    /// |y₂(q⁺) − y_d(0)| ≤ this, rad (partial hybrid zero dynamics: nearly invariant).
    pub position_tol: f64,
    /// |ẏ₂⁺ − y_d′(0) τ̇⁺| ≤ this for θ_sk, θ_nsk, δm_nsl, θ_tor, rad/s.
    pub rate_tol: f64,
    /// The same for θ_nsf, rad/s.
    pub rate_tol_nsf: f64,
    /// r_min ≤ δṗ_hip⁺/v_hip ≤ r_max: the hip velocity after the impact is consistent
    /// with the transient the timing assumes.
    pub hip_ratio: [f64; 2],
    /// Rate at which the hip velocity returns to v_hip after an impact, 1/s (`fit-gait`
    /// sets it to the output CLF1's rate, `tuning::hip_rate`).
    pub k_hip: f64,
    /// |P(p*) − p*| ≤ this, m (periodic).
    pub start_tol: f64,
    /// |h_R| ≤ this at both ends of the step, m.
    pub ground_tol: f64,
    /// |dP/dp| ≤ this (the step-to-step map contracts).
    pub slope: f64,
    /// Smallest step length, m.
    pub min_length: f64,
    /// Hip height floor, m.
    pub min_hip: f64,
    /// Torso centre-of-mass height floor, m.
    pub min_torso: f64,
    /// Cost weight on (v_hip − v_hip^H)², (s/m)².
    pub w_speed: f64,
    /// Samples along the step (N: N + 1 instants).
    pub samples: usize,
    /// Guard search horizon, s of τ.
    pub horizon: f64,
    /// Inside the optimiser every scaled constraint must exceed this instead of 0, so that
    /// the step solved afresh (initial-condition procedure, guard search, more samples)
    /// still meets every stated limit.
    pub safety: f64,
    /// Bounds on v_hip, m/s.
    pub v_bounds: [f64; 2],
    /// Upper bound of p*, m: the hip starts at least this far behind the new stance ankle.
    /// The initial-condition procedure's equations have a mirror root at −p* (the hip as
    /// far ahead), and the two meet at p* = 0, where the start is ill-conditioned; the
    /// procedure finds the root behind.
    pub max_start: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl Limits {
    /// The investigation's values (`h-gait`, README and `src/fit.rs`), with the two ground
    /// bands tightened from 1e-7 to 1e-8 m so that the step solved afresh meets the bands
    /// (at 1e-7 its post-impact rate errors exceeded theirs by 1 %), and the robustness
    /// thresholds the search of docs/robust_refit.md chose (`scripts/robust-refit-search`):
    /// a touchdown at ḣ_R ≤ −0.1 m/s (the first fit: −0.03), the impact's friction within
    /// 0.55 of its normal impulse (0.6; the plant's μ is 0.8) and 2 cm of mid-step swing
    /// clearance (1 cm).
    pub const DEFAULT: Self = Self {
        cop_margin_toe: 0.01,
        cop_margin_heel: 0.02,
        friction: 0.6,
        impact_friction: 0.55,
        impact_cop_margin: 0.01,
        min_normal: 30.0,
        min_normal_impulse: 0.1,
        torque: 30.0,
        knee_range: [0.02, 2.38],
        clearance: 0.02,
        clearance_lift: 0.0,
        clearance_rate: 0.03,
        clearance_accel: 0.5,
        touchdown_rate: 0.1,
        early_window: 0.0,
        landing_band: 0.0,
        band_after_early_landing: false,
        liftoff_rate: 0.0,
        stale_time: 0.001,
        stale_liftoff_rate: -1.0,
        stale_cop_margin: -0.1,
        stale_friction: 2.0,
        ankle_liftoff_rate: 0.0,
        position_tol: 2e-4,
        rate_tol: 3e-3,
        rate_tol_nsf: 2e-2,
        hip_ratio: [0.85, 1.02],
        k_hip: 10.0,
        start_tol: 2e-4,
        ground_tol: 1e-8,
        slope: 0.5,
        min_length: 0.03,
        min_hip: 0.55,
        min_torso: 0.64,
        w_speed: 0.01,
        samples: 80,
        horizon: 2.0,
        safety: 0.005,
        v_bounds: [0.05, 0.5],
        max_start: -0.02,
    };

    /// The thresholds of the first fit (gaits/refit.toml before the robust refit), where
    /// the search starts its continuation in them ([`Self::blend`]); the stale-torque
    /// limits, which it did not have, as loose as that gait's values allow (the old stance
    /// toe came down at 0.2 m/s after a tick of its pre-impact torques, their centre of
    /// pressure 2.7 cm inside the heel, their friction ratio 0.7).
    pub const LENIENT: Self = Self {
        cop_margin_toe: 0.01,
        cop_margin_heel: 0.02,
        impact_friction: 0.6,
        min_normal_impulse: 0.1,
        clearance: 0.01,
        clearance_lift: 0.0,
        clearance_accel: 0.5,
        clearance_rate: 0.03,
        touchdown_rate: 0.03,
        early_window: 0.0,
        landing_band: 0.0,
        band_after_early_landing: false,
        liftoff_rate: 0.0,
        stale_liftoff_rate: -1.0,
        stale_cop_margin: -0.1,
        stale_friction: 2.0,
        ..Self::DEFAULT
    };

    /// `self`'s thresholds a fraction `f` of the way to `target`'s (0: `self`, 1: `target`),
    /// every other field `target`'s: the robustness thresholds (centre-of-pressure
    /// margins, impact friction, normal impulse, the clearance envelope, touchdown and
    /// lift-off rates, the stale-torque limits) tightened step by step.
    #[must_use]
    pub fn blend(&self, target: &Self, f: f64) -> Self {
        let mix = |a: f64, b: f64| if f >= 1.0 { b } else { a + f * (b - a) };
        Self {
            cop_margin_toe: mix(self.cop_margin_toe, target.cop_margin_toe),
            cop_margin_heel: mix(self.cop_margin_heel, target.cop_margin_heel),
            impact_friction: mix(self.impact_friction, target.impact_friction),
            min_normal_impulse: mix(self.min_normal_impulse, target.min_normal_impulse),
            clearance: mix(self.clearance, target.clearance),
            clearance_lift: mix(self.clearance_lift, target.clearance_lift),
            clearance_accel: mix(self.clearance_accel, target.clearance_accel),
            clearance_rate: mix(self.clearance_rate, target.clearance_rate),
            touchdown_rate: mix(self.touchdown_rate, target.touchdown_rate),
            early_window: mix(self.early_window, target.early_window),
            landing_band: mix(self.landing_band, target.landing_band),
            liftoff_rate: mix(self.liftoff_rate, target.liftoff_rate),
            stale_liftoff_rate: mix(self.stale_liftoff_rate, target.stale_liftoff_rate),
            stale_cop_margin: mix(self.stale_cop_margin, target.stale_cop_margin),
            stale_friction: mix(self.stale_friction, target.stale_friction),
            ..*target
        }
    }

    /// Checks every limit's range; the error names the field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        for (name, v) in [
            ("cop_margin_toe", self.cop_margin_toe),
            ("cop_margin_heel", self.cop_margin_heel),
            ("impact_cop_margin", self.impact_cop_margin),
            ("min_normal", self.min_normal),
            ("min_normal_impulse", self.min_normal_impulse),
            ("clearance", self.clearance),
            ("clearance_lift", self.clearance_lift),
            ("stale_time", self.stale_time),
            ("early_window", self.early_window),
            ("landing_band", self.landing_band),
            ("stale_friction", self.stale_friction),
            ("safety", self.safety),
            ("min_length", self.min_length),
        ] {
            ParameterError::require_non_negative(name, v)?;
        }
        for (name, v) in [
            ("friction", self.friction),
            ("impact_friction", self.impact_friction),
            ("torque", self.torque),
            ("clearance_rate", self.clearance_rate),
            ("clearance_accel", self.clearance_accel),
            ("position_tol", self.position_tol),
            ("rate_tol", self.rate_tol),
            ("rate_tol_nsf", self.rate_tol_nsf),
            ("start_tol", self.start_tol),
            ("ground_tol", self.ground_tol),
            ("slope", self.slope),
            ("w_speed", self.w_speed),
            ("horizon", self.horizon),
        ] {
            ParameterError::require_positive(name, v)?;
        }
        for (name, v) in [
            ("touchdown_rate", self.touchdown_rate),
            ("liftoff_rate", self.liftoff_rate),
            ("stale_liftoff_rate", self.stale_liftoff_rate),
            ("stale_cop_margin", self.stale_cop_margin),
            ("ankle_liftoff_rate", self.ankle_liftoff_rate),
            ("min_hip", self.min_hip),
            ("min_torso", self.min_torso),
        ] {
            ParameterError::require_finite(name, v)?;
        }
        ParameterError::require_non_negative("k_hip", self.k_hip)?;
        let ordered = |[a, b]: [f64; 2]| a.is_finite() && b.is_finite() && a < b;
        ParameterError::require(
            "knee_range",
            self.knee_range[0],
            ordered(self.knee_range),
            "finite with lower < upper",
        )?;
        ParameterError::require(
            "hip_ratio",
            self.hip_ratio[0],
            ordered(self.hip_ratio) && self.hip_ratio[0] > 0.0,
            "finite with 0 < lower < upper",
        )?;
        ParameterError::require(
            "v_bounds",
            self.v_bounds[0],
            ordered(self.v_bounds) && self.v_bounds[0] > 0.0,
            "finite with 0 < lower < upper",
        )?;
        ParameterError::require(
            "max_start",
            self.max_start,
            self.max_start > -0.3 && self.max_start <= 0.2,
            "in (-0.3, 0.2] m (the box of p* starts at -0.3 m)",
        )?;
        ParameterError::require(
            "samples",
            self.samples as f64,
            (2..=100_000).contains(&self.samples),
            "in 2..=100000",
        )
    }
}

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

/// Levels of the landing band ([`Limits::landing_band`]) checked on each side of the
/// nominal ground.
pub const BAND_POINTS: usize = 4;

/// Longest search for a level of the landing band from the guard, s.
pub const BAND_HORIZON: f64 = 0.3;

/// The step-up clearance's grid, in instants per interval of the samples.
pub const STEP_UP_DENSITY: usize = 4;

/// How far the swing heel and toe keep from a step up the landing band's height, m.
pub const BAND_CLEARANCE: f64 = 0.005;

/// Instants past the guard, down to the band's lowest level, at which the stance foot's
/// limits are checked.
pub const LATE_SAMPLES: usize = 6;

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
    let per =
        |f: &dyn Fn(&super::motion::Instant) -> f64| -> Vec<f64> { xs.iter().map(f).collect() };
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
            let impulse = motion
                .impact(gait, &x.q, &x.qd, &x.torques)
                .map_or([f64::NAN; 3], |i| i.impulse);
            (x.h_r_rate, impulse)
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
            .flat_map(|(_, [lx, lz, _])| {
                [
                    (lz - s.min_normal_impulse) / 0.1,
                    (s.impact_friction * lz - lx) / 0.1,
                    (s.impact_friction * lz + lx) / 0.1,
                ]
            })
            .collect::<Vec<_>>(),
    );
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

/// The landing band's groups ([`Limits::landing_band`]): the swing heel and toe clear a
/// step up as high as the band, the sole descends through every level of ±band at the
/// touchdown rate, a landing at each level is an impact inside the friction cone, and past
/// the guard, down to the lowest level, the stance foot keeps its limits
/// ([`stance_limits`]). A band of 0 asks nothing: every value is a constant 1 (a step that
/// did not form: failed), so the vector's length and the optimiser's problem keep their shape.
fn landing_band(
    c: &mut Constraints,
    motion: &Motion,
    gait: &Gait,
    step: &StepAnalysis,
    s: &Limits,
) {
    let tg = step.duration;
    let first = c.groups.len();
    let grid = (STEP_UP_DENSITY * step.samples.len().saturating_sub(1)).saturating_sub(1);
    let past_guard = format!("past the guard to −{} m: ", s.landing_band);
    if s.landing_band <= 0.0 || !tg.is_finite() {
        let value = if tg.is_finite() { 1.0 } else { FAILED };
        landing_groups(
            c,
            s,
            &vec![value; 2 * grid + 2],
            &[value; 2 * BAND_POINTS],
            &[value; 6 * BAND_POINTS],
        );
        stance_limits(
            c,
            motion,
            s,
            &vec![step.touchdown; LATE_SAMPLES],
            &past_guard,
            "",
        );
        for g in &mut c.groups[first..] {
            g.values.fill(value);
        }
        return;
    }
    // Half a step, but never more than the band takes to cross at a crawl (a trial step of
    // the search can be seconds long).
    let horizon = (0.5 * tg).min(BAND_HORIZON);
    let levels = (1..=BAND_POINTS).flat_map(|k| {
        let h = s.landing_band * k as f64 / BAND_POINTS as f64;
        [h, -h]
    });
    let mut rates = Vec::new();
    let mut impulses = Vec::new();
    let mut deepest = tg;
    let mut top = tg;
    let mut shortest = step.length;
    for level in levels {
        let at = motion.level_crossing(gait, step.start, &step.timing, tg, level, horizon);
        if level < 0.0 {
            deepest = deepest.max(at.t);
        }
        let x = motion.instant(gait, step.start, at.t, &step.timing);
        if level > 0.0 && at.t < top {
            (top, shortest) = (at.t, x.x_foot);
        }
        rates.push((-x.h_r_rate - s.touchdown_rate) / 0.03 - at.miss / 0.005);
        let [lx, lz, _] = motion
            .impact(gait, &x.q, &x.qd, &x.torques)
            .map_or([f64::NAN; 3], |i| i.impulse);
        impulses.extend([
            (lz - s.min_normal_impulse) / 0.1,
            (s.impact_friction * lz - lx) / 0.1,
            (s.impact_friction * lz + lx) / 0.1,
        ]);
    }
    // A step up's edge lies under the middle of the stance sole (the plant's tiles): each
    // swing corner keeps out of the quadrant ahead of it and below its top, by its distance
    // to that quadrant, until the sole comes down onto the step at T₊. Asked, the edge is
    // moved back by how much shorter the step after the earliest landing is.
    let shortening = if s.band_after_early_landing {
        (step.length - shortest).max(0.0)
    } else {
        0.0
    };
    let edge = 0.5 * (motion.toe - motion.heel) - shortening;
    let outside = |x: f64, z: f64| {
        let (ahead, below) = (x - edge, s.landing_band - z);
        match (ahead >= 0.0, below >= 0.0) {
            (true, true) => -ahead.min(below),
            (false, true) => -ahead,
            (true, false) => -below,
            (false, false) => ahead.hypot(below),
        }
    };
    // On the kinematics alone, so on a grid STEP_UP_DENSITY times the samples' (a corner
    // dips between samples as it lifts off and lands); the corner that passes over the
    // edge is also checked where it passes, bisected between the grid's instants.
    let n = STEP_UP_DENSITY * (step.samples.len() - 1);
    let grid: Vec<(f64, [[f64; 2]; 2])> = (1..n)
        .map(|k| {
            let t = tg * k as f64 / n as f64;
            (t, motion.swing_corners(gait, step.start, &step.timing, t))
        })
        .collect();
    let clear = |t: f64, [x, z]: [f64; 2]| {
        let needed = BAND_CLEARANCE.min(s.clearance_rate * (top - t));
        if t < top {
            (outside(x, z) - needed) / 0.005
        } else {
            1.0
        }
    };
    let mut step_up: Vec<f64> = grid
        .iter()
        .flat_map(|&(t, corners)| corners.map(|c| clear(t, c)))
        .collect();
    for corner in [0, 1] {
        let passes = grid
            .windows(2)
            .find(|w| w[0].1[corner][0] < edge && w[1].1[corner][0] >= edge && w[1].0 < top);
        step_up.push(passes.map_or(1.0, |w| {
            let (mut behind, mut over) = (w[0].0, w[1].0);
            for _ in 0..50 {
                let mid = 0.5 * (behind + over);
                if motion.swing_corners(gait, step.start, &step.timing, mid)[corner][0] >= edge {
                    over = mid;
                } else {
                    behind = mid;
                }
            }
            clear(
                over,
                motion.swing_corners(gait, step.start, &step.timing, over)[corner],
            )
        }));
    }
    let late: Vec<Instant> = (1..=LATE_SAMPLES)
        .map(|k| {
            let t = tg + (deepest - tg) * k as f64 / LATE_SAMPLES as f64;
            motion.instant(gait, step.start, t, &step.timing)
        })
        .collect();
    landing_groups(c, s, &step_up, &rates, &impulses);
    stance_limits(c, motion, s, &late, &past_guard, "");
}

/// The landing band's own three groups, named and scaled.
fn landing_groups(
    c: &mut Constraints,
    s: &Limits,
    step_up: &[f64],
    rates: &[f64],
    impulses: &[f64],
) {
    c.push(
        format!(
            "swing heel and toe clear a {} m step up at the stance sole's middle{} by min({} m, {} (T₊ − t))",
            s.landing_band,
            if s.band_after_early_landing {
                " and after an early landing"
            } else {
                ""
            },
            BAND_CLEARANCE,
            s.clearance_rate
        ),
        0.005,
        "m",
        step_up,
    );
    c.push(
        format!(
            "h_R falls ≥ {} m/s through every level of ±{} m",
            s.touchdown_rate, s.landing_band
        ),
        0.03,
        "m/s",
        rates,
    );
    c.push(
        format!(
            "a landing in ±{} m: Λz ≥ {} N·s, |Λx| ≤ {} Λz",
            s.landing_band, s.min_normal_impulse, s.impact_friction
        ),
        0.1,
        "N·s",
        impulses,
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

    fn band_groups(c: &Constraints) -> Vec<&Group> {
        let band = [
            "swing heel and toe clear",
            "h_R falls",
            "a landing in",
            "past the guard",
        ];
        c.groups
            .iter()
            .filter(|g| band.iter().any(|b| g.name.starts_with(b)))
            .collect()
    }

    /// A band of 0 asks nothing (constant values) and keeps the problem's shape; on the
    /// shipped gait a 1 cm band fails where the sweep's ground steps do: a landing 1 cm
    /// early slides (|Λx| > 0.55 Λz), and its sole, which bottoms out 4 mm under the
    /// ground, never reaches a floor 1 cm lower.
    #[test]
    fn the_landing_band_finds_the_shipped_gaits_ground_step_failures() {
        use controller::biped::{BipedModel, BipedParameters};
        let m = Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap();
        let off = Limits {
            samples: 40,
            ..Limits::default()
        };
        let on = Limits {
            landing_band: 0.01,
            ..off
        };
        let (a, b) = (
            evaluate_gait(&m, &Gait::REFIT, &off),
            evaluate_gait(&m, &Gait::REFIT, &on),
        );
        assert_eq!(a.constraints.flat().len(), b.constraints.flat().len());
        let (a, b) = (band_groups(&a.constraints), band_groups(&b.constraints));
        assert_eq!(a.len(), 8);
        assert!(a.iter().all(|g| g.values.iter().all(|&v| v == 1.0)));
        let margin = |name: &str| {
            b.iter()
                .find(|g| g.name.starts_with(name))
                .unwrap()
                .margin()
        };
        assert!(margin("a landing in") < -1.0, "{}", margin("a landing in"));
        assert!(margin("h_R falls") < -1.0, "{}", margin("h_R falls"));
    }

    #[test]
    fn default_limits_are_valid() {
        Limits::default().validate().unwrap();
        let bad = Limits {
            knee_range: [1.0, 0.5],
            ..Limits::default()
        };
        assert_eq!(bad.validate().unwrap_err().name, "knee_range");
    }
}
