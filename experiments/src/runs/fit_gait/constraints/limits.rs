//! What the fit demands of the perfect-tracking step ([`Limits`]): each threshold, the
//! defaults the searches chose, the first fit's lenient ones and the blend between them
//! that the continuation walks, and their ranges.

use controller::ParameterError;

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
    /// ahead of the nominal step), s: checked at [`EARLY_POINTS`](super::EARLY_POINTS) instants of the last
    /// `early_window` of the step, as if the ground were under the swing sole there.
    pub early_window: f64,
    /// The touchdown limits hold for a landing anywhere within this height of the nominal
    /// ground, above it (a step up: the sole meets it while descending) or below (a step
    /// down: the sole carries on past the guard, the stance foot's limits holding until it
    /// gets there), m: checked at [`BAND_POINTS`](super::BAND_POINTS) levels each side.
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
    /// The stance ankle's |u| ≤ `unload_torque` over the last `unload_window` s before the
    /// guard (0: not asked): with a tick of delay, or motors that lag, the pre-impact
    /// ankle torque goes on acting after the impact, on what is then the trailing foot.
    pub unload_window: f64,
    /// See `unload_window`, N·m.
    pub unload_torque: f64,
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
    /// The speed asked (`fit-gait --speed`): the step's mean forward speed, step length /
    /// step duration, held within `speed_tol` of this, m/s. `None` (the default): no speed
    /// is asked, and the fit has exactly the constraints it had before the option.
    pub speed: Option<f64>,
    /// Half-width of the speed band, m/s.
    pub speed_tol: f64,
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
        unload_window: 0.0,
        unload_torque: 30.0,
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
        speed: None,
        speed_tol: 1e-3,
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
            unload_torque: mix(self.unload_torque, target.unload_torque),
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
            ("unload_window", self.unload_window),
            ("unload_torque", self.unload_torque),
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
            ("speed_tol", self.speed_tol),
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
        if let Some(v) = self.speed {
            ParameterError::require(
                "speed",
                v,
                v.is_finite() && v > 0.0 && v <= self.v_bounds[1],
                "finite, > 0 and at most the largest v_hip",
            )?;
        }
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
