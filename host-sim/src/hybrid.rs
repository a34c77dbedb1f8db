//! The hybrid walking simulator: single support with the stance foot held, a controller
//! sampled at a fixed rate with a zero-order hold, the swing-foot guard located in time,
//! the plastic impact with relabelling, and named failures when the physics says the robot
//! did not walk.
//!
//! Owns the integration, the event handling and the physical-validity checks. The model
//! (D, H, contact wrench, impact) is [`controller::biped`]; the controller is anything that
//! implements [`TorqueController`].
//!
//! # Integrator
//!
//! Between ticks the torque is constant and, with the stance foot held, the joints follow
//! the smooth ODE D₂₂θ̈ = u − H₂ — nothing switches inside a tick except at the guard. So
//! classical RK4 on a fixed sub-step (default 10 per 1 ms tick) is accurate and cheap: it
//! conserves the unactuated model's energy to ~1e-9 over 2 s (the tests), and a fixed grid
//! keeps every control tick exactly on a step boundary. The guard is located by re-taking
//! the sub-step with a shorter length s and solving h_R(x(s)) = 0 for s by the Illinois
//! method to 1e-12 s, well inside the 1e-9 s the design asks for.

use std::fmt;

use controller::ParameterError;
use controller::biped::{
    BipedModel, ContactWrench, Coordinates, DynamicsError, JOINTS, Torques, index,
};

/// Position and velocity of the biped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BipedState {
    /// Extended configuration q.
    pub q: Coordinates,
    /// q̇.
    pub qd: Coordinates,
}

/// What the controller knows about the current step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepContext {
    /// Steps completed so far (0 during the first).
    pub step: usize,
    /// Time the current step began, s.
    pub started_at: f64,
    /// q⁺, the configuration latched at the start of the step (after relabelling).
    pub start_configuration: Coordinates,
}

/// A torque law sampled once per control tick.
pub trait TorqueController {
    /// Joint torques (θ_sa … θ_nsa order) for the state at time `t`.
    fn torques(&mut self, t: f64, state: &BipedState, step: &StepContext) -> Torques;
}

/// Limits that decide whether the robot is still walking, and how to integrate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationSettings {
    /// Simulated time, s.
    pub duration: f64,
    /// Control ticks per second (zero-order hold in between).
    pub control_rate: f64,
    /// RK4 sub-steps per tick.
    pub substeps: usize,
    /// Physical friction coefficient between foot and ground used to detect slipping
    /// (not the QP's μ_k). 0.8: rubber sole on a hard floor.
    pub friction: f64,
    /// How far heel or toe may be under the ground away from the guard before it counts as
    /// scuffing, m.
    pub penetration_tolerance: f64,
    /// Lowest allowed hip height, m.
    pub min_hip_height: f64,
    /// Lowest allowed height of the torso's centre of mass, m.
    pub min_torso_height: f64,
    /// Most negative knee angle allowed (negative bends the knee backwards), rad.
    pub min_knee_angle: f64,
    /// Stop after this many steps (impacts), if set.
    pub max_steps: Option<usize>,
    /// Keep one sample every this many ticks in the trajectory.
    pub record_every: usize,
}

impl SimulationSettings {
    /// Checks every setting: durations, rates, friction and tolerance finite and positive;
    /// sub-steps and the recording stride at least 1. The height and knee limits are free.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let positive = ParameterError::require_positive;
        positive("duration", self.duration)?;
        positive("control_rate", self.control_rate)?;
        positive("friction", self.friction)?;
        positive("penetration_tolerance", self.penetration_tolerance)?;
        for (name, count) in [
            ("substeps", self.substeps),
            ("record_every", self.record_every),
        ] {
            if count == 0 {
                return Err(ParameterError {
                    name,
                    value: 0.0,
                    requirement: ">= 1",
                });
            }
        }
        ParameterError::require_finite("min_hip_height", self.min_hip_height)?;
        ParameterError::require_finite("min_torso_height", self.min_torso_height)?;
        ParameterError::require_finite("min_knee_angle", self.min_knee_angle)?;
        Ok(())
    }

    /// Defaults for `model`: 1 kHz, 10 sub-steps, μ = 0.8, 1 mm penetration, hip above 60 %
    /// of the leg length, torso centre of mass above 70 % of it, knees not past −0.01 rad.
    #[must_use]
    pub fn for_model(model: &BipedModel, duration: f64) -> Self {
        let p = model.parameters();
        let leg = p.calf.length + p.thigh.length + p.foot.ankle_height;
        Self {
            duration,
            control_rate: 1000.0,
            substeps: 10,
            friction: 0.8,
            penetration_tolerance: 1e-3,
            min_hip_height: 0.6 * leg,
            min_torso_height: 0.7 * leg,
            min_knee_angle: -0.01,
            max_steps: None,
            record_every: 1,
        }
    }
}

/// Which knee.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Knee {
    /// Stance knee θ_sk.
    Stance,
    /// Non-stance knee θ_nsk.
    Swing,
}

/// Why a run ended before its duration.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum FailureKind {
    /// The stance foot would need the ground to pull it down (F^fz < 0).
    PullingContact {
        /// F^fz, N.
        vertical: f64,
    },
    /// The centre of pressure left the sole: the foot would tip about heel or toe.
    Tipping {
        /// Centre of pressure ahead of the ankle, m.
        center_of_pressure: f64,
        /// Sole extent behind (negative) and ahead of the ankle, m.
        sole: [f64; 2],
    },
    /// |F^fx| > μ F^fz: the stance foot would slip.
    Slipping {
        /// F^fx, N.
        horizontal: f64,
        /// F^fz, N.
        vertical: f64,
        /// μ used.
        friction: f64,
    },
    /// Heel or toe of the swing foot under the ground away from the guard, or the guard
    /// reached with the swing foot behind the stance foot.
    Scuffing {
        /// Heel height, m.
        heel_height: f64,
        /// Toe height, m.
        toe_height: f64,
        /// Swing ankle ahead of the stance ankle, m.
        swing_foot_ahead: f64,
    },
    /// The hip fell below its limit.
    HipTooLow {
        /// Hip height, m.
        height: f64,
    },
    /// The torso's centre of mass fell below its limit.
    TorsoTooLow {
        /// Height, m.
        height: f64,
    },
    /// A knee bent backwards past its limit.
    KneeHyperextended {
        /// Which knee.
        knee: Knee,
        /// Its angle, rad.
        angle: f64,
    },
    /// The impact would need the ground to pull the landing foot (vertical impulse ≤ 0).
    ImpactPulls {
        /// Vertical impulse, N·s.
        vertical_impulse: f64,
    },
    /// The controller returned NaN or infinite torques.
    NonFiniteTorque,
    /// The dynamics could not be evaluated.
    Dynamics(DynamicsError),
}

/// A failure: what, when, during which step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Failure {
    /// Time, s.
    pub t: f64,
    /// Steps completed before it.
    pub step: usize,
    /// What happened, with the numbers.
    pub kind: FailureKind,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t = {:.4} s, step {}: ", self.t, self.step)?;
        match self.kind {
            FailureKind::PullingContact { vertical } => {
                write!(f, "stance foot pulled: F^fz = {vertical:.2} N < 0")
            }
            FailureKind::Tipping {
                center_of_pressure,
                sole,
            } => write!(
                f,
                "tipping: centre of pressure {center_of_pressure:+.4} m outside the sole [{:+.4}, {:+.4}] m",
                sole[0], sole[1]
            ),
            FailureKind::Slipping {
                horizontal,
                vertical,
                friction,
            } => write!(
                f,
                "slipping: |F^fx| = {:.2} N > μ F^fz = {:.2} N (μ = {friction})",
                horizontal.abs(),
                friction * vertical
            ),
            FailureKind::Scuffing {
                heel_height,
                toe_height,
                swing_foot_ahead,
            } => write!(
                f,
                "scuffing: swing heel {heel_height:+.4} m, toe {toe_height:+.4} m, {swing_foot_ahead:+.4} m ahead of the stance foot"
            ),
            FailureKind::HipTooLow { height } => write!(f, "hip too low: {height:.4} m"),
            FailureKind::TorsoTooLow { height } => write!(f, "torso too low: {height:.4} m"),
            FailureKind::KneeHyperextended { knee, angle } => {
                write!(f, "{knee:?} knee bent backwards: {angle:+.4} rad")
            }
            FailureKind::ImpactPulls { vertical_impulse } => write!(
                f,
                "impact would pull the landing foot: vertical impulse {vertical_impulse:.4} N·s"
            ),
            FailureKind::NonFiniteTorque => write!(f, "controller returned non-finite torques"),
            FailureKind::Dynamics(e) => write!(f, "dynamics: {e}"),
        }
    }
}

/// A recorded instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Steps completed.
    pub step: usize,
    /// State at t.
    pub state: BipedState,
    /// Torques applied from t to the next tick.
    pub torques: Torques,
    /// Contact wrench at t with those torques.
    pub wrench: ContactWrench,
    /// Kinetic plus potential energy, J.
    pub energy: f64,
}

/// A swing-foot impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactEvent {
    /// Time of the guard crossing, s.
    pub t: f64,
    /// Number of the step that ended.
    pub step: usize,
    /// State just before impact (old labelling).
    pub before: BipedState,
    /// State just after impact and relabelling.
    pub after: BipedState,
    /// Ground impulse on the landing foot (x, z, moment), N·s.
    pub impulse: [f64; 3],
    /// Swing-foot height rate at the guard, m/s (negative).
    pub height_rate: f64,
    /// Kinetic energy before and after, J.
    pub kinetic_energy: [f64; 2],
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The full duration (or step count) was simulated.
    Completed,
    /// The physics said the robot did not walk.
    Failed(Failure),
}

/// Everything a run produced.
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// Samples at control ticks.
    pub samples: Vec<Sample>,
    /// Impacts in order.
    pub impacts: Vec<ImpactEvent>,
    /// How it ended.
    pub outcome: Outcome,
    /// Simulated time reached, s.
    pub end_time: f64,
}

/// The simulator for one model.
pub struct HybridSimulator {
    model: BipedModel,
    settings: SimulationSettings,
}

enum SubstepResult {
    Continue(BipedState),
    Guard { s: f64, state: BipedState },
}

impl HybridSimulator {
    /// Checks the settings.
    pub fn new(model: BipedModel, settings: SimulationSettings) -> Result<Self, ParameterError> {
        settings.validate()?;
        Ok(Self { model, settings })
    }

    /// The model.
    #[must_use]
    pub fn model(&self) -> &BipedModel {
        &self.model
    }

    /// Joint accelerations with the stance foot held.
    fn acceleration(&self, x: &BipedState, u: &Torques) -> Result<Coordinates, DynamicsError> {
        Ok(self
            .model
            .constrained_dynamics(&x.q, &x.qd, u)?
            .acceleration)
    }

    fn rk4(&self, x: &BipedState, u: &Torques, h: f64) -> Result<BipedState, DynamicsError> {
        let f = |s: &BipedState| -> Result<(Coordinates, Coordinates), DynamicsError> {
            Ok((s.qd, self.acceleration(s, u)?))
        };
        let shift = |k: &(Coordinates, Coordinates), a: f64| BipedState {
            q: x.q + k.0 * a,
            qd: x.qd + k.1 * a,
        };
        let k1 = f(x)?;
        let k2 = f(&shift(&k1, h / 2.0))?;
        let k3 = f(&shift(&k2, h / 2.0))?;
        let k4 = f(&shift(&k3, h))?;
        let mut next = BipedState {
            q: x.q + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0),
            qd: x.qd + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0),
        };
        // The stance foot is held exactly (its accelerations are zero to rounding anyway).
        for i in [index::PX, index::PZ, index::SF] {
            next.q[i] = x.q[i];
            next.qd[i] = 0.0;
        }
        Ok(next)
    }

    fn swing_height(&self, x: &BipedState) -> f64 {
        self.model.swing_height(&x.q, &x.qd).value
    }

    /// One sub-step, stopping at the guard if h_R crosses zero downwards inside it.
    fn substep(&self, x: &BipedState, u: &Torques, h: f64) -> Result<SubstepResult, DynamicsError> {
        let next = self.rk4(x, u, h)?;
        let (g0, g1) = (self.swing_height(x), self.swing_height(&next));
        if !(g0 >= 0.0 && g1 < 0.0) {
            return Ok(SubstepResult::Continue(next));
        }
        // Illinois (modified regula falsi) on s ↦ h_R(RK4 step of length s).
        let (mut a, mut fa, mut b, mut fb) = (0.0, g0, h, g1);
        let mut side = 0;
        let mut state_b = next;
        while b - a > 1e-12 {
            let s = (a * fb - b * fa) / (fb - fa);
            let s = if s > a && s < b { s } else { 0.5 * (a + b) };
            let trial = self.rk4(x, u, s)?;
            let fs = self.swing_height(&trial);
            if fs < 0.0 {
                (b, fb, state_b) = (s, fs, trial);
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            } else {
                (a, fa) = (s, fs);
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
            if fs == 0.0 {
                (b, state_b) = (s, trial);
                break;
            }
        }
        Ok(SubstepResult::Guard {
            s: b,
            state: state_b,
        })
    }

    /// Checks the physical validity of the state with torques `u`; returns the wrench.
    fn check(&self, x: &BipedState, u: &Torques) -> Result<ContactWrench, FailureKind> {
        let p = self.model.parameters();
        let s = &self.settings;
        let dynamics = self
            .model
            .constrained_dynamics(&x.q, &x.qd, u)
            .map_err(FailureKind::Dynamics)?;
        let w = dynamics.wrench;
        if w.vertical <= 0.0 {
            return Err(FailureKind::PullingContact {
                vertical: w.vertical,
            });
        }
        let sole = [-p.foot.heel, p.foot.toe];
        let outside_sole = |cop: &f64| *cop < sole[0] || *cop > sole[1];
        if let Some(cop) = w
            .center_of_pressure(p.foot.ankle_height)
            .filter(outside_sole)
        {
            return Err(FailureKind::Tipping {
                center_of_pressure: cop,
                sole,
            });
        }
        if w.horizontal.abs() > s.friction * w.vertical {
            return Err(FailureKind::Slipping {
                horizontal: w.horizontal,
                vertical: w.vertical,
                friction: s.friction,
            });
        }
        self.check_posture(x)?;
        Ok(w)
    }

    fn check_posture(&self, x: &BipedState) -> Result<(), FailureKind> {
        let s = &self.settings;
        let skeleton = self.model.skeleton(&x.q);
        if skeleton.hip.y < s.min_hip_height {
            return Err(FailureKind::HipTooLow {
                height: skeleton.hip.y,
            });
        }
        if skeleton.torso_com.y < s.min_torso_height {
            return Err(FailureKind::TorsoTooLow {
                height: skeleton.torso_com.y,
            });
        }
        for (knee, i) in [(Knee::Stance, index::SK), (Knee::Swing, index::NSK)] {
            if x.q[i] < s.min_knee_angle {
                return Err(FailureKind::KneeHyperextended {
                    knee,
                    angle: x.q[i],
                });
            }
        }
        let (heel, toe) = (skeleton.swing_foot.heel.y, skeleton.swing_foot.toe.y);
        if heel < -s.penetration_tolerance || toe < -s.penetration_tolerance {
            return Err(FailureKind::Scuffing {
                heel_height: heel,
                toe_height: toe,
                swing_foot_ahead: skeleton.swing_foot.ankle.x - x.q[index::PX],
            });
        }
        Ok(())
    }

    /// Runs `controller` from `initial` (whose stance foot must be flat on the ground).
    pub fn run<C: TorqueController>(&self, controller: &mut C, initial: BipedState) -> Trajectory {
        let dt = 1.0 / self.settings.control_rate;
        let h = dt / self.settings.substeps as f64;
        let ticks = (self.settings.duration * self.settings.control_rate).round() as usize;
        let mut x = initial;
        let mut context = StepContext {
            step: 0,
            started_at: 0.0,
            start_configuration: x.q,
        };
        let mut samples = Vec::new();
        let mut impacts = Vec::new();
        let energy = |x: &BipedState| {
            self.model.kinetic_energy(&x.q, &x.qd) + self.model.potential_energy(&x.q)
        };
        let fail = |t: f64, step: usize, kind, samples, impacts| Trajectory {
            samples,
            impacts,
            outcome: Outcome::Failed(Failure { t, step, kind }),
            end_time: t,
        };
        for tick in 0..ticks {
            let t = tick as f64 * dt;
            let u = controller.torques(t, &x, &context);
            if !u.iter().all(|v| v.is_finite()) {
                return fail(
                    t,
                    context.step,
                    FailureKind::NonFiniteTorque,
                    samples,
                    impacts,
                );
            }
            let wrench = match self.check(&x, &u) {
                Ok(w) => w,
                Err(kind) => return fail(t, context.step, kind, samples, impacts),
            };
            if tick % self.settings.record_every == 0 {
                samples.push(Sample {
                    t,
                    step: context.step,
                    state: x,
                    torques: u,
                    wrench,
                    energy: energy(&x),
                });
            }
            // Integrate to the next tick, handling any impacts on the way.
            let mut elapsed = 0.0;
            for k in 0..self.settings.substeps {
                // The last sub-step ends exactly on the tick.
                let length = if k + 1 == self.settings.substeps {
                    dt - elapsed
                } else {
                    h
                };
                let mut remaining = length;
                while remaining > 0.0 {
                    let result = match self.substep(&x, &u, remaining) {
                        Ok(r) => r,
                        Err(e) => {
                            return fail(
                                t + elapsed,
                                context.step,
                                FailureKind::Dynamics(e),
                                samples,
                                impacts,
                            );
                        }
                    };
                    match result {
                        SubstepResult::Continue(next) => {
                            x = next;
                            elapsed += remaining;
                            remaining = 0.0;
                        }
                        SubstepResult::Guard { s, state } => {
                            elapsed += s;
                            remaining -= s;
                            let t_impact = t + elapsed;
                            match self.impact(&state, t_impact, &context) {
                                Ok(event) => {
                                    x = event.after;
                                    context = StepContext {
                                        step: context.step + 1,
                                        started_at: t_impact,
                                        start_configuration: x.q,
                                    };
                                    impacts.push(event);
                                    if self.settings.max_steps == Some(context.step) {
                                        return Trajectory {
                                            samples,
                                            impacts,
                                            outcome: Outcome::Completed,
                                            end_time: t_impact,
                                        };
                                    }
                                }
                                Err(kind) => {
                                    return fail(t_impact, context.step, kind, samples, impacts);
                                }
                            }
                        }
                    }
                }
                if let Err(kind) = self.check_posture(&x) {
                    return fail(t + elapsed, context.step, kind, samples, impacts);
                }
            }
        }
        Trajectory {
            samples,
            impacts,
            outcome: Outcome::Completed,
            end_time: ticks as f64 * dt,
        }
    }

    fn impact(
        &self,
        x: &BipedState,
        t: f64,
        context: &StepContext,
    ) -> Result<ImpactEvent, FailureKind> {
        let ahead = self.model.swing_foot_ahead(&x.q, &x.qd);
        let height = self.model.swing_height(&x.q, &x.qd);
        if ahead.value <= 0.0 {
            let skeleton = self.model.skeleton(&x.q);
            return Err(FailureKind::Scuffing {
                heel_height: skeleton.swing_foot.heel.y,
                toe_height: skeleton.swing_foot.toe.y,
                swing_foot_ahead: ahead.value,
            });
        }
        let impact = self
            .model
            .impact(&x.q, &x.qd)
            .map_err(FailureKind::Dynamics)?;
        if impact.impulse.y <= 0.0 {
            return Err(FailureKind::ImpactPulls {
                vertical_impulse: impact.impulse.y,
            });
        }
        let mut after = BipedState {
            q: impact.q,
            qd: impact.qd,
        };
        // The new stance foot is at rest by construction (to rounding); hold it exactly.
        for i in [index::PX, index::PZ, index::SF] {
            after.qd[i] = 0.0;
        }
        Ok(ImpactEvent {
            t,
            step: context.step,
            before: *x,
            after,
            impulse: [impact.impulse.x, impact.impulse.y, impact.impulse.z],
            height_rate: height.jacobian.dot(&x.qd),
            kinetic_energy: [
                self.model.kinetic_energy(&x.q, &x.qd),
                self.model.kinetic_energy(&x.q, &impact.velocity_after),
            ],
        })
    }
}

/// Joint PD with gravity compensation about a fixed posture: u = G₂(q) + K_p(θ* − θ) −
/// K_d θ̇. A test and benchmark controller, not a walking controller.
pub struct JointPd {
    model: BipedModel,
    /// Target joint angles (θ_sa … θ_nsa).
    pub target: [f64; JOINTS],
    /// Proportional gain, N·m/rad.
    pub kp: f64,
    /// Derivative gain, N·m·s/rad.
    pub kd: f64,
}

impl JointPd {
    /// A PD law holding `target`.
    #[must_use]
    pub fn new(model: BipedModel, target: [f64; JOINTS], kp: f64, kd: f64) -> Self {
        Self {
            model,
            target,
            kp,
            kd,
        }
    }
}

impl TorqueController for JointPd {
    fn torques(&mut self, _t: f64, state: &BipedState, _step: &StepContext) -> Torques {
        let gravity = self.model.bias_forces(&state.q, &Coordinates::zeros());
        Torques::from_fn(|i, _| {
            let j = index::JOINT_START + i;
            gravity[j] + self.kp * (self.target[i] - state.q[j]) - self.kd * state.qd[j]
        })
    }
}

/// A one-legged standing posture for tests and benchmarks: stance foot flat at the origin,
/// stance knee bent 0.1 rad, torso upright, swing leg lifted forward (hip −0.4, knee 0.8 rad)
/// with its foot flat, and the stance ankle angle found by bisection so that the centre of
/// mass is `com_ahead` m in front of the stance ankle.
#[must_use]
pub fn one_legged_stance(model: &BipedModel, com_ahead: f64) -> Coordinates {
    let ankle_height = model.parameters().foot.ankle_height;
    let posture = |theta_sa: f64| {
        let (sk, nsh, nsk) = (0.1, -0.4, 0.8);
        let sh = -(theta_sa + sk);
        // φ_nsf = φ_tor − θ_nsh − θ_nsk − θ_nsa = 0 with φ_tor = 0.
        let nsa = -nsh - nsk;
        Coordinates::from_row_slice(&[0.0, ankle_height, 0.0, theta_sa, sk, sh, nsh, nsk, nsa])
    };
    let (mut lo, mut hi) = (-0.4, 0.4);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        // A larger θ_sa tips the leg back (−x), so the COM's x decreases with θ_sa.
        if model.center_of_mass(&posture(mid)).x > com_ahead {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    posture(0.5 * (lo + hi))
}

/// The six joint angles of `q` (θ_sa … θ_nsa), e.g. as a [`JointPd`] target.
#[must_use]
pub fn joint_angles(q: &Coordinates) -> [f64; JOINTS] {
    let mut joints = [0.0; JOINTS];
    for (j, value) in joints.iter_mut().zip(q.iter().skip(index::JOINT_START)) {
        *j = *value;
    }
    joints
}

/// Zero torque on every joint.
pub struct Limp;

impl TorqueController for Limp {
    fn torques(&mut self, _t: f64, _state: &BipedState, _step: &StepContext) -> Torques {
        Torques::zeros()
    }
}
