//! The landing approach (the host's feature `landing-approach`): from a phase τ_a on, the
//! desired outputs leave the gait for a swing foot that stops moving forward and comes
//! straight down at a bounded rate, the other outputs held, until a touchdown ends the step
//! (`docs/robustness.md`, "Stepping down until contact").
//!
//! Owns the setting ([`LandingApproach`]: τ_a as a fraction of the gait's nominal step, 0:
//! off; the blend's length; the swing knee's extension rate; the fraction of the hip's
//! advance the swing slope takes back) and the desired outputs it makes. Does not own the
//! touchdown (the robot loop's contact monitor) nor τ (the hip's, as always).
//!
//! Past τ_a each relative-degree-two output's desired curve G(τ) is blended into the
//! straight line A(τ) = G(τ_a) + r (τ − τ_a):
//!
//! - θ_sk, θ_tor, θ_nsf: r = 0, held;
//! - θ_nsk: r = −`knee_rate`, the swing knee extending, which lowers the swing foot;
//! - δm_nsl: r = `stop` · v_hip / (L_c + L_t): the linearised swing slope (the swing ankle
//!   behind the hip over the leg's length) moving as the hip advances, so that with
//!   `stop` = 1 the swing ankle keeps its horizontal place (δp_hip − (L_c + L_t) δm_nsl
//!   constant; δp_hip advances at v_hip per unit of τ by τ's definition).
//!
//! The blend is y_d = (1 − s) G + s A with s the quintic smoothstep of (τ − τ_a)/`blend`
//! (s, s′, s″ zero at τ_a, one and zero from τ_a + `blend`), so y_d and its first two
//! τ-derivatives are continuous: y_d′ = (1 − s) G′ + s A′ + s′ (A − G) and
//! y_d″ = (1 − s) G″ + 2 s′ (A′ − G′) + s″ (A − G).
//!
//! Why: on a step down the gait's phase ends with the swing foot above the lower tile
//! (past its guard the fitted swing sole bottoms out 4.2 mm under the stance sole's level and
//! rises again), and on a step up the foot meets the tile while still moving forward at
//! about 0.19 m/s, where the impulse leaves the friction cone.

use super::barriers::ConstrainedSignal;
use super::desired::{DesiredOutputs, Gait, RELATIVE_DEGREE_TWO};
use super::layout::Barrier;
use crate::ParameterError;

/// Indices of the relative-degree-two outputs in [`DesiredOutputs`] (the order of
/// [`crate::biped::output`], stance knee first).
const SWING_KNEE: usize = 1;
const SWING_SLOPE: usize = 2;

/// The landing approach's setting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandingApproach {
    /// τ_a over the gait's nominal step time: where the approach begins; 0: off (the
    /// default).
    pub start: f64,
    /// The blend from the gait's curves into the approach's, s of τ (positive).
    pub blend: f64,
    /// The swing knee's extension rate in the approach, rad per s of τ (non-negative).
    pub knee_rate: f64,
    /// The fraction of the hip's advance the swing slope takes back: 1 holds the swing
    /// ankle's horizontal place (linearised), 0 holds the slope (the foot moves with the
    /// hip). In [0, 2].
    pub stop: f64,
    /// The step after a landing made in the approach begins on the outputs the impact left,
    /// blending into the gait's over this fraction of its step time (an
    /// [`super::OutputTransition`]; 0: none). Non-negative.
    pub transition: f64,
    /// The step after a landing made in the approach takes its phase from where the last
    /// step begun after an ordinary landing had its hip (δp_hip(q⁺) of that step), not from
    /// its own q⁺: the approach lets the hip advance over the stopped foot, and τ from the
    /// late landing's q⁺ would hold the new stance leg leaning that much further forward
    /// at every phase of the step.
    pub anchor: bool,
    /// CBF2 and CBF3 measure the swing sole's height h_R from the stance sole's level, not
    /// from z = 0: the robot loop's odometry carries each landing's height, so after a step
    /// down (up) z = 0 lies above (below) the stance sole, and f_l and f_u, written for a
    /// swing foot over the stance foot's ground, stand that much too high (low).
    pub sole_level: bool,
    /// With `sole_level`, CBF2 measures from the higher of the stance sole and the sole the
    /// last step stood on (the swing foot's own ground at its lift-off): after a step down
    /// the swing foot's lane stays at the old level up to a ledge under the middle of the
    /// stance sole, which the nominal swing passes 9 mm above the stance sole's level.
    pub ledge: bool,
    /// L_c + L_t of the controller's model, m (set with the model).
    pub leg_length: f64,
}

impl LandingApproach {
    /// Off.
    pub const OFF: Self = Self {
        start: 0.0,
        blend: 0.05,
        knee_rate: 0.0,
        stop: 1.0,
        transition: 0.0,
        anchor: false,
        sole_level: false,
        ledge: false,
        leg_length: 0.0,
    };

    /// Whether it is on.
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.start > 0.0
    }

    /// `start` in [0, 3) nominal steps (0: off), `blend` positive, `knee_rate`
    /// non-negative, `stop` in [0, 2]; the error names the field as the configuration's
    /// `[controller]` section does (`approach_start`, …).
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "approach_start",
            self.start,
            self.start >= 0.0 && self.start < super::PHASE_RANGE[1],
            "in [0, 3) nominal steps (0: off)",
        )?;
        ParameterError::require_positive("approach_blend", self.blend)?;
        ParameterError::require_non_negative("approach_knee_rate", self.knee_rate)?;
        ParameterError::require_non_negative("approach_transition", self.transition)?;
        ParameterError::require(
            "approach_stop",
            self.stop,
            (0.0..=2.0).contains(&self.stop),
            "in [0, 2]",
        )
    }

    /// Whether τ is past τ_a, the approach on (false for a NaN τ).
    #[must_use]
    pub fn active(&self, gait: &Gait, tau: f64) -> bool {
        self.is_on() && tau > self.start * gait.step_time
    }

    /// The desired outputs `desired` (the gait's at τ, with any transition) blended into the
    /// approach when on and past τ_a; before τ_a, or off, untouched.
    pub fn apply(&self, gait: &Gait, tau: f64, desired: &mut DesiredOutputs) {
        if !self.active(gait, tau) {
            return;
        }
        let start = self.start * gait.step_time;
        let elapsed = tau - start;
        let at_start = gait.desired(start);
        let mut line_rate = [0.0; RELATIVE_DEGREE_TWO];
        line_rate[SWING_KNEE] = -self.knee_rate;
        if self.leg_length > 0.0 {
            line_rate[SWING_SLOPE] = self.stop * gait.v_hip / self.leg_length;
        }
        let (s, s1, s2) = smoothstep(elapsed / self.blend);
        let (s1, s2) = (s1 / self.blend, s2 / (self.blend * self.blend));
        for i in 0..RELATIVE_DEGREE_TWO {
            let (g, g1, g2) = (desired.value[i], desired.rate[i], desired.acceleration[i]);
            let (a, a1) = (at_start.value[i] + line_rate[i] * elapsed, line_rate[i]);
            desired.value[i] = (1.0 - s) * g + s * a;
            desired.rate[i] = (1.0 - s) * g1 + s * a1 + s1 * (a - g);
            desired.acceleration[i] = (1.0 - s) * g2 + 2.0 * s1 * (a1 - g1) + s2 * (a - g);
        }
    }
}

impl Default for LandingApproach {
    fn default() -> Self {
        Self::OFF
    }
}

/// The barriers' signals with CBF2 (h_R − f_l) measured from the level `lower_level` and
/// CBF3 (f_u − h_R) from the stance sole at height `stance_sole` (the stance foot is held
/// still, so only the margins move: the stance sole's rate and acceleration are zero in the
/// QP's contact rows).
#[must_use]
pub fn from_stance_sole(
    mut signals: [ConstrainedSignal; 5],
    stance_sole: f64,
    lower_level: f64,
) -> [ConstrainedSignal; 5] {
    if let Some(lower) = signals.get_mut(Barrier::FootAboveLower as usize) {
        lower.margin -= lower_level;
    }
    if let Some(upper) = signals.get_mut(Barrier::FootBelowUpper as usize) {
        upper.margin += stance_sole;
    }
    signals
}

/// The level CBF2 measures from with the stance sole at `stance_sole` and the last step's at
/// `before` (if known): the stance sole, or with `ledge` the higher of the two.
#[must_use]
pub fn lower_level(before: Option<f64>, stance_sole: f64, ledge: bool) -> f64 {
    match before {
        Some(before) if ledge => stance_sole.max(before),
        _ => stance_sole,
    }
}

/// The quintic smoothstep 10x³ − 15x⁴ + 6x⁵ on x clamped to [0, 1], with its first two
/// derivatives in x.
fn smoothstep(x: f64) -> (f64, f64, f64) {
    if x >= 1.0 {
        return (1.0, 0.0, 0.0);
    }
    let x = x.max(0.0);
    let x2 = x * x;
    (
        x2 * x * (10.0 - 15.0 * x + 6.0 * x2),
        30.0 * x2 * (1.0 - x) * (1.0 - x),
        60.0 * x * (1.0 - x) * (1.0 - 2.0 * x),
    )
}

/// Where the walking controller's steps take their phase from, with the approach's anchor on:
/// δp_hip(q⁺) of the last step begun after an ordinary landing, and the step that is
/// anchored to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct PhaseAnchor {
    /// δp_hip(q⁺) of the last step begun after an ordinary landing (NaN: none yet), m.
    pub(super) start_hip: f64,
    /// The step taking its phase from `start_hip`, if any.
    pub(super) step: Option<u32>,
}

/// The stance sole's level on the last tick and on the last tick of the step before.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Soles {
    pub(super) step: u32,
    pub(super) last: f64,
    pub(super) before: f64,
}

impl Soles {
    pub(super) const NONE: Self = Self {
        step: 0,
        last: f64::NAN,
        before: f64::NAN,
    };

    /// Records this tick of `step` with the stance sole at `stance_sole`; the sole the last
    /// step stood on, if known.
    pub(super) fn update(&mut self, step: u32, stance_sole: f64) -> Option<f64> {
        if self.step != step {
            self.before = self.last;
            self.step = step;
        }
        self.last = stance_sole;
        self.before.is_finite().then_some(self.before)
    }
}

impl PhaseAnchor {
    pub(super) const NONE: Self = Self {
        start_hip: f64::NAN,
        step: None,
    };
}

/// The approach's setting on the walking controller.
impl super::WalkingController {
    /// On a new step (or the first tick): whether the step that ended went past τ_a
    /// (`reached`); if so, with the anchor on and an ordinary step's hip known, the new step
    /// is anchored; else the new step's δp_hip(q⁺) is the anchor's.
    pub(super) fn follow_approach(&mut self, step: &super::StepContext, reached: bool) {
        use crate::biped::output;
        let hip = self.outputs.values(&step.start_configuration)[output::HIP_POSITION];
        let known = self.anchor.start_hip.is_finite();
        if reached && self.approach.anchor && known {
            self.anchor.step = Some(step.step);
        } else {
            self.anchor = PhaseAnchor {
                start_hip: hip,
                step: None,
            };
        }
    }

    /// `step` with its q⁺ moved, in the stance ankle only, so that its δp_hip is the
    /// anchor's, on the anchored step (the outputs other than δp_hip do not read q⁺, and τ
    /// reads nothing else of it); `None` on any other.
    pub(super) fn anchored(&self, step: &super::StepContext) -> Option<super::StepContext> {
        use crate::biped::{index, output};
        if self.anchor.step != Some(step.step) {
            return None;
        }
        let c = self.outputs.matrix();
        let slope = c[(output::HIP_POSITION, index::SA)];
        let hip = self.outputs.values(&step.start_configuration)[output::HIP_POSITION];
        let shift = (self.anchor.start_hip - hip) / slope;
        if !(shift.is_finite() && slope != 0.0) {
            return None;
        }
        let mut anchored = *step;
        anchored.start_configuration[index::SA] += shift;
        Some(anchored)
    }

    /// Sets the landing approach ([`super::approach`]; `approach.start` 0, the default:
    /// off). Host only (feature `landing-approach`): a robustness experiment, not the
    /// firmware's. `leg_length` is taken from the controller's model. On an invalid
    /// setting nothing changes.
    pub fn set_landing_approach(
        &mut self,
        approach: LandingApproach,
    ) -> Result<(), crate::SetupError> {
        approach.validate()?;
        let p = self.model.parameters();
        self.approach = LandingApproach {
            leg_length: p.calf.length + p.thigh.length,
            ..approach
        };
        self.approach_reached = false;
        Ok(())
    }

    /// The landing approach's setting.
    #[must_use]
    pub fn landing_approach(&self) -> &LandingApproach {
        &self.approach
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn approach() -> LandingApproach {
        LandingApproach {
            start: 0.9,
            blend: 0.06,
            knee_rate: 1.5,
            stop: 1.0,
            transition: 0.0,
            anchor: false,
            sole_level: false,
            ledge: false,
            leg_length: 0.8,
        }
    }

    fn desired(approach: &LandingApproach, tau: f64) -> DesiredOutputs {
        let gait = Gait::REFIT;
        let mut d = gait.desired(tau);
        approach.apply(&gait, tau, &mut d);
        d
    }

    #[test]
    fn off_or_before_the_start_the_gaits_outputs_bit_for_bit() {
        let gait = Gait::REFIT;
        for tau in [0.0, 0.3, 0.7, 0.85, 1.2, f64::NAN] {
            let off = desired(&LandingApproach::OFF, tau);
            let plain = gait.desired(tau);
            assert_eq!(format!("{off:?}"), format!("{plain:?}"));
        }
        let a = approach();
        for tau in [0.0, 0.5, 0.9 * gait.step_time] {
            assert_eq!(desired(&a, tau), gait.desired(tau));
        }
    }

    /// Past the blend: the stance knee, torso and swing foot held at their values at τ_a,
    /// the swing knee extending at its rate, the slope moving with the hip; in the blend,
    /// the τ-derivatives are the central differences of the values.
    #[test]
    fn past_the_blend_the_outputs_are_the_approachs_lines_and_the_blend_is_smooth() {
        let gait = Gait::REFIT;
        let a = approach();
        let start = a.start * gait.step_time;
        let at_start = gait.desired(start);
        let tau = start + a.blend + 0.1;
        let d = desired(&a, tau);
        let elapsed = tau - start;
        for i in [0, 3, 4] {
            assert!((d.value[i] - at_start.value[i]).abs() < 1e-15);
            assert_eq!(d.rate[i], 0.0);
            assert_eq!(d.acceleration[i], 0.0);
        }
        assert!((d.value[SWING_KNEE] - (at_start.value[SWING_KNEE] - 1.5 * elapsed)).abs() < 1e-12);
        assert!((d.rate[SWING_KNEE] + 1.5).abs() < 1e-15);
        let slope_rate = gait.v_hip / 0.8;
        assert!((d.rate[SWING_SLOPE] - slope_rate).abs() < 1e-15);
        let h = 1e-6;
        for tau in [start + 1e-3, start + 0.02, start + 0.045, start + 0.0599] {
            let (mid, up, down) = (desired(&a, tau), desired(&a, tau + h), desired(&a, tau - h));
            for i in 0..RELATIVE_DEGREE_TWO {
                let rate = (up.value[i] - down.value[i]) / (2.0 * h);
                let acceleration = (up.rate[i] - down.rate[i]) / (2.0 * h);
                assert!(
                    (mid.rate[i] - rate).abs() < 1e-6 * (1.0 + rate.abs()),
                    "{i} {tau}"
                );
                assert!(
                    (mid.acceleration[i] - acceleration).abs() < 1e-4 * (1.0 + acceleration.abs()),
                    "{i} {tau}: {} against {acceleration}",
                    mid.acceleration[i]
                );
            }
        }
        // Continuous at τ_a with the gait, value and first two derivatives.
        let (just, plain) = (desired(&a, start + 1e-9), gait.desired(start + 1e-9));
        for i in 0..RELATIVE_DEGREE_TWO {
            assert!((just.value[i] - plain.value[i]).abs() < 1e-12);
            assert!((just.rate[i] - plain.rate[i]).abs() < 1e-8);
            assert!((just.acceleration[i] - plain.acceleration[i]).abs() < 1e-4);
        }
    }

    fn signals() -> [ConstrainedSignal; 5] {
        core::array::from_fn(|i| ConstrainedSignal {
            margin: 0.01 * (i as f64 + 1.0),
            rate: -0.1,
            acceleration_gain: crate::biped::Coordinates::zeros(),
            acceleration_bias: 0.0,
        })
    }

    fn walking_state() -> (crate::biped::BipedModel, crate::biped::Kinematics) {
        use crate::biped::{BipedModel, BipedParameters, Kinematics};
        use crate::walking::WalkingParameters;
        use crate::walking::initial::initial_condition;
        let model = BipedModel::new(BipedParameters::default()).unwrap();
        let x = initial_condition(&model, &WalkingParameters::refit().gait).unwrap();
        let k = Kinematics::new(&x.q, &x.qd);
        (model, k)
    }

    /// CBF2's margin falls by the level it measures from and CBF3's rises by the stance
    /// sole's height; the others and every rate stay.
    #[test]
    fn from_the_stance_sole_the_foot_barriers_margins_move_by_its_height() {
        let plain = signals();
        let moved = from_stance_sole(plain, -0.01, 0.005);
        for (i, (m, p)) in moved.iter().zip(&plain).enumerate() {
            let shift = match i {
                1 => -0.005,
                2 => -0.01,
                _ => 0.0,
            };
            assert!((m.margin - p.margin - shift).abs() < 1e-15, "{i}");
            assert_eq!(m.rate, p.rate);
            assert_eq!(m.acceleration_gain, p.acceleration_gain);
        }
    }

    /// The level CBF2 measures from: the stance sole, or with the ledge the higher of it and
    /// the last step's (known from the second step on).
    #[test]
    fn the_lower_barriers_level_is_the_higher_of_the_stance_and_the_last_sole() {
        let mut soles = Soles::NONE;
        assert_eq!(soles.update(0, 0.0), None);
        assert_eq!(soles.update(0, 0.0001), None);
        // A step down of 1 cm: the last step's sole is 1 cm higher.
        assert_eq!(soles.update(1, -0.0099), Some(0.0001));
        assert_eq!(soles.update(1, -0.0099), Some(0.0001));
        // Then a step on the same ground.
        assert_eq!(soles.update(2, -0.0098), Some(-0.0099));
        assert_eq!(lower_level(Some(0.0001), -0.0099, true), 0.0001);
        assert_eq!(lower_level(Some(0.0001), -0.0099, false), -0.0099);
        assert_eq!(lower_level(Some(-0.02), -0.0099, true), -0.0099);
        assert_eq!(lower_level(None, -0.0099, true), -0.0099);
    }

    /// The step after a landing made in the approach takes its phase from the hip of the
    /// last step begun after an ordinary landing: its q⁺ moved in the stance ankle only, its
    /// δp_hip that step's; the next ordinary step is its own again.
    #[test]
    fn the_step_after_an_approach_landing_takes_its_phase_from_the_last_ordinary_step() {
        use crate::biped::{StepContext, index, output};
        use crate::walking::{WalkingController, WalkingParameters};
        let (model, k) = walking_state();
        let mut c = WalkingController::new(model, WalkingParameters::refit()).unwrap();
        c.set_landing_approach(LandingApproach {
            anchor: true,
            ..approach()
        })
        .unwrap();
        let first = StepContext::first(k.q());
        c.follow_approach(&first, false);
        assert_eq!(c.anchored(&first), None);
        // A late landing: the hip 1.6 cm further ahead of the new stance ankle.
        let mut late = first;
        late.step = 1;
        late.start_configuration[index::SA] -= 0.02;
        c.follow_approach(&late, true);
        let anchored = c.anchored(&late).unwrap();
        let hip = |q: &crate::biped::Coordinates| c.outputs.values(q)[output::HIP_POSITION];
        assert!((hip(&late.start_configuration) - hip(k.q())).abs() > 0.01);
        assert!((hip(&anchored.start_configuration) - hip(k.q())).abs() < 1e-12);
        for i in 0..crate::biped::DOF {
            if i != index::SA {
                assert_eq!(anchored.start_configuration[i], late.start_configuration[i]);
            }
        }
        let mut next = late;
        next.step = 2;
        c.follow_approach(&next, false);
        assert_eq!(c.anchored(&next), None);
        // Without the anchor, a late landing's step is its own.
        c.set_landing_approach(approach()).unwrap();
        let mut after = next;
        after.step = 3;
        c.follow_approach(&after, true);
        assert_eq!(c.anchored(&after), None);
    }

    #[test]
    fn settings_outside_their_ranges_are_refused_by_name() {
        assert!(approach().validate().is_ok());
        assert!(LandingApproach::OFF.validate().is_ok());
        let bad = |f: fn(&mut LandingApproach)| {
            let mut a = approach();
            f(&mut a);
            a.validate().unwrap_err().name
        };
        assert_eq!(bad(|a| a.start = -0.1), "approach_start");
        assert_eq!(bad(|a| a.start = 3.0), "approach_start");
        assert_eq!(bad(|a| a.blend = 0.0), "approach_blend");
        assert_eq!(bad(|a| a.knee_rate = f64::NAN), "approach_knee_rate");
        assert_eq!(bad(|a| a.stop = 2.5), "approach_stop");
        assert_eq!(bad(|a| a.transition = -1.0), "approach_transition");
    }
}
