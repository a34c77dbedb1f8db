//! The hybrid walking simulator: single support with the stance foot held, a controller
//! sampled at a fixed rate with a zero-order hold ([`super::control_loop`]), the swing-foot
//! guard located in time, the plastic impact with relabelling, and a named
//! [`FailureKind`] as soon as the physics says the robot did not walk.
//!
//! Owns the plant's integration between ticks, the event handling and the physical-validity
//! checks. The model (D, H, contact wrench, impact) is [`controller::biped`]; the controller
//! is anything that implements [`TorqueController`].
//!
//! # Integrator
//!
//! Between ticks the torque is constant and, with the stance foot held, the joints follow
//! the smooth ODE D₂₂θ̈ = u − H₂ — nothing switches inside a tick except at the guard. So
//! classical RK4 ([`controller::integrate::rk4_step`]) on a fixed sub-step (default 10 per
//! 1 ms tick) is accurate and cheap: it conserves the unactuated model's energy to ~1e-9
//! over 2 s (the tests), and the fixed grid keeps every control tick exactly on a step
//! boundary. The guard is located by re-taking the sub-step with a shorter length s and
//! solving h_R(x(s)) = 0 for s by the Illinois method to 1e-12 s.

use std::cell::Cell;

use controller::ParameterError;
use controller::biped::{
    BipedModel, BipedState, ConstrainedDynamics, ContactWrench, Coordinates, Domain,
    DomainViolation, DynamicsError, Kinematics, StepContext, TorqueController, Torques, index,
    relabel_torques,
};
use controller::integrate::rk4_step;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::control_loop::{Advance, ControlClock, Plant, Stopped, run_fixed_rate};
use super::failure::{Failure, FailureKind, Outcome};

/// Relative slack of the contact checks for round-off: a controller that puts the wrench
/// exactly on the friction cone or the centre of pressure exactly on the sole's edge (as a
/// QP with active contact rows does) computes it through different arithmetic than the
/// plant, so ties differ by a few ulps; 1e-9 of the force is far below anything physical.
const ROUND_OFF: f64 = 1e-9;

/// Limits that decide whether the robot is still walking, and how to integrate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationSettings {
    /// Simulated time, s.
    pub duration: f64,
    /// Control rate and integration sub-steps.
    pub clock: ControlClock,
    /// Physical friction coefficient between foot and ground, for the stance foot and the
    /// impact impulse (not the QP's μ_k). 0.8: rubber sole on a hard floor.
    pub friction: f64,
    /// The model's domain: how far heel or toe may be under the ground away from the guard
    /// before it counts as scuffing, and the knees' range. The controller holds its torques
    /// outside the same domain.
    pub domain: Domain,
    /// How fast the trailing foot may move into the ground just after an impact before the
    /// robot counts as staying in double support, m/s.
    pub lift_off_tolerance: f64,
    /// Lowest allowed hip height, m.
    pub min_hip_height: f64,
    /// Lowest allowed height of the torso's centre of mass, m.
    pub min_torso_height: f64,
    /// Stop after this many steps (impacts), if set.
    pub max_steps: Option<usize>,
    /// Sample the controller again at each impact (a touchdown switch), instead of holding
    /// the pre-impact torques, which belong to the other stance, until the next tick.
    pub resample_at_impact: bool,
    /// Keep one sample every this many ticks in the trajectory.
    pub record_every: usize,
    /// A horizontal push on the torso, if any.
    pub push: Option<Push>,
    /// The ground's steps or roughness, if any (otherwise it is flat at z = 0).
    pub ground: Option<Ground>,
}

/// A horizontal force on the torso's centre of mass, held over whole control ticks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Push {
    /// When it starts, s (it acts from the first tick at or after this).
    pub start: f64,
    /// How long it lasts, s.
    pub duration: f64,
    /// The force, N (positive forward); the impulse is force × duration.
    pub force: f64,
}

impl Push {
    /// The force during the tick that starts at `t` (ticks of length `h`).
    fn force_at(&self, t: f64, h: f64) -> Option<f64> {
        // Half a tick of slack so that the window is whole ticks despite round-off in t.
        (t >= self.start - 0.5 * h && t < self.start + self.duration - 0.5 * h)
            .then_some(self.force)
    }
}

/// The ground under the walk where it is not flat at z = 0: tiles, one a landing, that the
/// controller does not know of. In the sagittal plane the feet overlap, so each foot has its
/// own lane: the swing foot is over the tile it lifted from while behind the middle of the
/// stance sole and over the tile it lands on once ahead of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ground {
    /// A step up or down: `height` from the landing that ends step `step` on (0: the first
    /// step), and there for the rest of the walk.
    Step {
        /// The step whose landing is the first on the new height.
        step: u32,
        /// The new height, m.
        height: f64,
    },
    /// Rough ground: from the landing that ends step `from_step` on, every landing on its own
    /// height, uniform in ±`amplitude` about z = 0 and independent tile to tile (drawn from
    /// `seed`), so that one landing may be 2 · `amplitude` above or below the last.
    Uneven {
        /// The step whose landing is the first on a drawn height.
        from_step: u32,
        /// Half the range of the heights, m.
        amplitude: f64,
        /// Seed of the heights.
        seed: u64,
    },
}

impl Ground {
    /// Height of tile `j`: tile 0 is where the walk starts, tile j + 1 is where step j lands.
    #[must_use]
    pub fn tile(&self, j: i64) -> f64 {
        match *self {
            Self::Step { step, height } => {
                if j > i64::from(step) {
                    height
                } else {
                    0.0
                }
            }
            Self::Uneven {
                from_step,
                amplitude,
                seed,
            } => {
                if j > i64::from(from_step) {
                    // Its own generator for each tile, so a tile's height does not depend on
                    // which tiles were asked for before it.
                    let tile_seed =
                        seed.wrapping_add((j as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
                    let u: f64 = ChaCha8Rng::seed_from_u64(tile_seed).random();
                    amplitude * (2.0 * u - 1.0)
                } else {
                    0.0
                }
            }
        }
    }
}

impl SimulationSettings {
    /// Checks every setting: duration, clock, friction and tolerances finite and positive;
    /// the domain's limits; the recording stride at least 1.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.clock.validate()?;
        self.clock.ticks_in(self.duration)?;
        let positive = ParameterError::require_positive;
        positive("friction", self.friction)?;
        self.domain.validate()?;
        positive("lift_off_tolerance", self.lift_off_tolerance)?;
        ParameterError::require(
            "record_every",
            self.record_every as f64,
            self.record_every >= 1,
            ">= 1",
        )?;
        ParameterError::require_finite("min_hip_height", self.min_hip_height)?;
        ParameterError::require_finite("min_torso_height", self.min_torso_height)?;
        if let Some(push) = &self.push {
            ParameterError::require_non_negative("push.start", push.start)?;
            ParameterError::require_positive("push.duration", push.duration)?;
            ParameterError::require_finite("push.force", push.force)?;
        }
        let (name, height) = match self.ground {
            Some(Ground::Step { height, .. }) => ("ground.height", height),
            Some(Ground::Uneven { amplitude, .. }) => ("ground.amplitude", amplitude),
            None => ("ground", 0.0),
        };
        ParameterError::require(
            name,
            height,
            height.is_finite() && height.abs() < 0.2,
            "finite and within ±0.2 m",
        )?;
        Ok(())
    }

    /// Defaults for `model`: 1 kHz, 10 sub-steps, μ = 0.8, the default domain (1 mm
    /// penetration, knees in [−0.01, 2.4] rad), 1 mm/s of lift-off slack, hip above 60 % of
    /// the leg length, torso centre of mass above 70 % of it, the controller sampled again
    /// at each impact.
    #[must_use]
    pub fn for_model(model: &BipedModel, duration: f64) -> Self {
        let p = model.parameters();
        let leg = p.calf.length + p.thigh.length + p.foot.ankle_height;
        Self {
            duration,
            clock: ControlClock::DEFAULT,
            friction: 0.8,
            domain: Domain::PHYSICAL,
            lift_off_tolerance: 1e-3,
            min_hip_height: 0.6 * leg,
            min_torso_height: 0.7 * leg,
            max_steps: None,
            resample_at_impact: true,
            record_every: 1,
            push: None,
            ground: None,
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
    /// Vertical velocity of the trailing foot's heel and toe just after the impact, m/s
    /// (non-negative: it leaves the ground).
    pub trailing_foot_velocity: [f64; 2],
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

/// The ground under the swing foot in one step: the tile it lifted from (behind the stance
/// ankle) and the one it lands on (ahead).
#[derive(Clone, Copy, Debug)]
struct SwingGround {
    behind: f64,
    ahead: f64,
}

/// The simulator for one model.
#[derive(Clone, Debug)]
pub struct HybridSimulator {
    model: BipedModel,
    settings: SimulationSettings,
}

/// Why the plant stopped: the physics, at the time the failure was found (a tick, the end
/// of a sub-step, the guard), or the step limit.
enum Halt {
    Failed { t: f64, kind: FailureKind },
    StepLimit,
}

impl Halt {
    /// A failure found at time `t`.
    fn failed(t: f64, kind: impl Into<FailureKind>) -> Self {
        Self::Failed {
            t,
            kind: kind.into(),
        }
    }
}

/// A ground reaction on a flat foot (the stance foot's contact wrench, or the landing
/// foot's impact impulse) that breaks one of the contact limits.
enum ContactLimit {
    /// Its normal component is not above the floor: the ground would have to pull.
    Pulls,
    /// Its centre of pressure, m ahead of the ankle, is off the sole.
    OffSole(f64),
    /// It lies outside the friction cone.
    Slips,
}

/// The constrained dynamics a check evaluated at `state` with `torques` and `push` held.
/// A sub-step's end check and a tick's start check evaluate exactly the rate that the next
/// RK4 step starts from (same state, torques and push), so that step takes it as its first
/// stage instead of evaluating it again: checking every sub-step costs no extra dynamics.
#[derive(Clone, Copy)]
struct Evaluated {
    state: BipedState,
    torques: Torques,
    push: Option<f64>,
    acceleration: Coordinates,
}

impl Evaluated {
    /// The acceleration, if it was evaluated at exactly these inputs.
    fn at(&self, x: &BipedState, u: &Torques, push: Option<f64>) -> Option<Coordinates> {
        (self.state == *x && self.torques == *u && self.push == push).then_some(self.acceleration)
    }
}

/// The biped in single support as a [`Plant`]: it integrates, finds the guard, applies
/// the impact, checks the contact and the posture after every sub-step (with the held
/// torques and the push that acted over it) and the contact at the guard, and keeps the
/// step context.
///
/// The guard h_R = 0, ḣ_R < 0 is armed once the swing sole has risen the scuffing tolerance
/// above the ground in the current step: a foot that has just lifted off sits at h_R = 0 to
/// round-off, and a dip of 1e-12 m there is not a touchdown (a real one, deeper than the
/// tolerance, is scuffing).
struct SingleSupport<'a> {
    simulator: &'a HybridSimulator,
    guard_armed: bool,
    context: StepContext,
    impacts: Vec<ImpactEvent>,
    end_time: f64,
    /// The last check's dynamics, for the next RK4 step's first stage.
    evaluated: Cell<Option<Evaluated>>,
}

impl SingleSupport<'_> {
    /// Keeps a check's dynamics at `x` with `u` and `push` for the next step from `x`.
    fn keep(&self, x: &BipedState, u: &Torques, push: Option<f64>, dynamics: &ConstrainedDynamics) {
        self.evaluated.set(Some(Evaluated {
            state: *x,
            torques: *u,
            push,
            acceleration: dynamics.acceleration,
        }));
    }

    /// The kept acceleration at `x` with `u` and `push`, if the last check evaluated it.
    fn known(&self, x: &BipedState, u: &Torques, push: Option<f64>) -> Option<Coordinates> {
        self.evaluated.get().and_then(|e| e.at(x, u, push))
    }
}

impl Plant for SingleSupport<'_> {
    type State = BipedState;
    type Input = Torques;
    type Stop = Halt;

    fn advance(
        &mut self,
        t: f64,
        state: &mut BipedState,
        u: &mut Torques,
        h: f64,
    ) -> Result<Advance, Halt> {
        let simulator = self.simulator;
        let push = simulator.push_at(t, h);
        let ground = simulator.ground(self.context.step);
        let mut elapsed = 0.0;
        while elapsed < h {
            let remaining = h - elapsed;
            let now = t + elapsed;
            let known = self.known(state, u, push);
            let next = simulator
                .rk4(state, u, remaining, push, known)
                .map_err(|e| Halt::failed(now, e))?;
            let (g0, g1) = (
                simulator.guard(state, &ground),
                simulator.guard(&next, &ground),
            );
            if !self.guard_armed && g1 >= simulator.settings.domain.penetration_tolerance {
                self.guard_armed = true;
            }
            if self.guard_armed && g0 >= 0.0 && g1 < 0.0 {
                let (s, at_guard) = simulator
                    .locate_guard(remaining, [g0, g1], next, &ground, |s| {
                        simulator.rk4(state, u, s, push, known)
                    })
                    .map_err(|e| Halt::failed(now, e))?;
                elapsed += s;
                let t_impact = t + elapsed;
                let at_impact = |kind| Halt::failed(t_impact, kind);
                // The stance foot carries the held torques up to the touchdown.
                simulator
                    .check_contact(&at_guard, u, push)
                    .map_err(at_impact)?;
                let event = simulator
                    .impact(&at_guard, t_impact, &self.context)
                    .map_err(at_impact)?;
                *state = event.after;
                // The motors keep their torques through the impact until the next tick; the
                // relabelling moves each to the other leg's index.
                *u = relabel_torques(u);
                self.guard_armed = false;
                self.context = StepContext {
                    step: self.context.step + 1,
                    started_at: t_impact,
                    start_configuration: state.q,
                };
                self.impacts.push(event);
                if simulator.settings.max_steps == Some(self.context.step as usize) {
                    self.end_time = t_impact;
                    return Err(Halt::StepLimit);
                }
                if simulator.settings.resample_at_impact {
                    self.end_time = t_impact;
                    simulator
                        .check_posture(state, self.context.step)
                        .map_err(at_impact)?;
                    return Ok(Advance {
                        elapsed,
                        resample: true,
                    });
                }
            } else {
                *state = next;
                elapsed = h;
            }
        }
        self.end_time = t + h;
        let dynamics = simulator
            .check(state, u, push, self.context.step)
            .map_err(|kind| Halt::failed(t + h, kind))?;
        self.keep(state, u, push, &dynamics);
        Ok(Advance::full(h))
    }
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

    /// The settings.
    #[must_use]
    pub fn settings(&self) -> &SimulationSettings {
        &self.settings
    }

    /// The ground's wrench on the stance foot in state `x` with torques `u` held and the push
    /// acting at `t`: what a load sensor under the stance foot bears.
    pub fn wrench(
        &self,
        x: &BipedState,
        u: &Torques,
        t: f64,
    ) -> Result<ContactWrench, DynamicsError> {
        let push = self.push_at(t, self.settings.clock.period());
        Ok(self
            .dynamics(&Kinematics::new(&x.q, &x.qd), u, push)?
            .wrench)
    }

    /// The push's force during the tick starting at `t`, if one acts then.
    fn push_at(&self, t: f64, h: f64) -> Option<f64> {
        self.settings.push.and_then(|p| p.force_at(t, h))
    }

    /// The generalised force Jᵀ(f, 0) of a horizontal force f on the torso's centre of mass.
    fn push_force(&self, k: &Kinematics, force: f64) -> Coordinates {
        let torso = self.model.torso_com_motion(k);
        torso.jacobian.row(0).transpose() * force
    }

    fn dynamics(
        &self,
        k: &Kinematics,
        u: &Torques,
        push: Option<f64>,
    ) -> Result<controller::biped::ConstrainedDynamics, DynamicsError> {
        let external = push.map(|f| self.push_force(k, f));
        self.model
            .constrained_dynamics_pushed(k, u, external.as_ref())
    }

    /// The ground under the swing foot during `step`.
    fn ground(&self, step: u32) -> SwingGround {
        let step = i64::from(step);
        match &self.settings.ground {
            None => SwingGround {
                behind: 0.0,
                ahead: 0.0,
            },
            Some(g) => SwingGround {
                behind: g.tile(step - 1),
                ahead: g.tile(step + 1),
            },
        }
    }

    /// The guard function: the swing sole's height above the tile it lands on.
    fn guard(&self, x: &BipedState, ground: &SwingGround) -> f64 {
        self.swing_height(x) - ground.ahead
    }

    /// One RK4 step of length `h` from `x` with `u` and `push` held; `known`, if given, is
    /// the acceleration at `x` (a check's), taken as the first stage.
    fn rk4(
        &self,
        x: &BipedState,
        u: &Torques,
        h: f64,
        push: Option<f64>,
        known: Option<Coordinates>,
    ) -> Result<BipedState, DynamicsError> {
        let mut known = known;
        let mut next = rk4_step(x, h, |s| {
            let acceleration = match known.take() {
                Some(acceleration) if s == x => acceleration,
                _ => {
                    self.dynamics(&Kinematics::new(&s.q, &s.qd), u, push)?
                        .acceleration
                }
            };
            Ok(BipedState {
                q: s.qd,
                qd: acceleration,
            })
        })?;
        // The stance foot is held exactly (its accelerations are zero to rounding anyway).
        for i in [index::PX, index::PZ, index::SF] {
            next.q[i] = x.q[i];
            next.qd[i] = 0.0;
        }
        Ok(next)
    }

    fn swing_height(&self, x: &BipedState) -> f64 {
        self.model.swing_height(&Kinematics::at_rest(&x.q)).value
    }

    /// The sub-step length s in (0, h] at which h_R crosses zero, by Illinois (modified
    /// regula falsi) on s ↦ h_R(`step`(s)), and the state there. `step`(s) is the RK4 step of
    /// length s from the sub-step's start, `end` = `step`(h) with guard values [g0, g1] at
    /// its two ends.
    fn locate_guard(
        &self,
        h: f64,
        [g0, g1]: [f64; 2],
        end: BipedState,
        ground: &SwingGround,
        step: impl Fn(f64) -> Result<BipedState, DynamicsError>,
    ) -> Result<(f64, BipedState), DynamicsError> {
        let (mut a, mut fa, mut b, mut fb) = (0.0, g0, h, g1);
        let mut side = 0;
        let mut state_b = end;
        while b - a > 1e-12 {
            let s = (a * fb - b * fa) / (fb - fa);
            let s = if s > a && s < b { s } else { 0.5 * (a + b) };
            let trial = step(s)?;
            let fs = self.guard(&trial, ground);
            if fs == 0.0 {
                return Ok((s, trial));
            }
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
        }
        Ok((b, state_b))
    }

    /// Checks the physical validity of the state `x` with torques `u` (and the push acting)
    /// during `step`: the contact ([`Self::check_contact`]), then the posture. Called at
    /// every tick's start with the new torques and at every sub-step's end with the held
    /// ones; returns the dynamics.
    fn check(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        step: u32,
    ) -> Result<ConstrainedDynamics, FailureKind> {
        let dynamics = self.check_contact(x, u, push)?;
        self.check_posture(x, step)?;
        Ok(dynamics)
    }

    /// The stance foot's contact limits in state `x` with torques `u` and the push acting: a
    /// normal force above round-off of the weight, the centre of pressure on the sole and
    /// the force inside the friction cone ([`Self::contact_limits`]). The one contact check
    /// of single support, at ticks, sub-step ends and the guard; returns the dynamics.
    fn check_contact(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
    ) -> Result<ConstrainedDynamics, FailureKind> {
        let p = self.model.parameters();
        let dynamics = self.dynamics(&Kinematics::new(&x.q, &x.qd), u, push)?;
        let w = dynamics.wrench;
        // A normal force at round-off of the weight is contact lost, not a centre of
        // pressure: the ratio (F^my − a F^fx)/F^fz of two round-off values means nothing.
        let weight = p.total_mass() * p.gravity;
        self.contact_limits(&w, ROUND_OFF * weight)
            .map_err(|limit| match limit {
                ContactLimit::Pulls => FailureKind::PullingContact {
                    vertical: w.vertical,
                },
                ContactLimit::OffSole(center_of_pressure) => FailureKind::Tipping {
                    center_of_pressure,
                    sole: self.sole(),
                },
                ContactLimit::Slips => FailureKind::Slipping {
                    horizontal: w.horizontal,
                    vertical: w.vertical,
                    friction: self.settings.friction,
                },
            })?;
        Ok(dynamics)
    }

    /// The sole's extent behind (negative) and ahead of the ankle, m.
    fn sole(&self) -> [f64; 2] {
        let foot = self.model.parameters().foot;
        [-foot.heel, foot.toe]
    }

    /// The limits of a flat foot's contact, for a force and an impulse alike (both act at
    /// the ankle as (x, z, moment)): the normal component above `floor`, the centre of
    /// pressure ([`ContactWrench::center_of_pressure`]) on the sole, the tangential
    /// component inside the friction cone, in that order; ties within [`ROUND_OFF`].
    fn contact_limits(&self, reaction: &ContactWrench, floor: f64) -> Result<(), ContactLimit> {
        let foot = self.model.parameters().foot;
        if reaction.vertical <= floor {
            return Err(ContactLimit::Pulls);
        }
        let sole = self.sole();
        let slack = ROUND_OFF * (foot.heel + foot.toe);
        if let Some(cop) = reaction
            .center_of_pressure(foot.ankle_height)
            .filter(|cop| *cop < sole[0] - slack || *cop > sole[1] + slack)
        {
            return Err(ContactLimit::OffSole(cop));
        }
        if reaction.horizontal.abs()
            > self.settings.friction * reaction.vertical * (1.0 + ROUND_OFF)
        {
            return Err(ContactLimit::Slips);
        }
        Ok(())
    }

    fn check_posture(&self, x: &BipedState, step: u32) -> Result<(), FailureKind> {
        let s = &self.settings;
        let skeleton = self.model.skeleton(&Kinematics::at_rest(&x.q));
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
        let ground = self.ground(step);
        // The swing lane's tile edge lies under the middle of the stance sole: the sole the
        // swing foot lifted from ends before it, and the one it lands on starts after it, for
        // any step longer than half a foot (0.10 m here). An edge at the stance ankle would
        // put the trailing toe, which reaches past the ankle after a short step, over the
        // next tile at the impact.
        let edge = 0.5 * (skeleton.stance_foot.heel.x + skeleton.stance_foot.toe.x);
        let under = |at: f64| {
            if at >= edge {
                ground.ahead
            } else {
                ground.behind
            }
        };
        let swing_sole = [skeleton.swing_foot.heel, skeleton.swing_foot.toe];
        match s.domain.check(&x.q, &swing_sole, under) {
            Ok(()) => {}
            Err(DomainViolation::KneeOutOfRange { knee, angle, range }) => {
                return Err(FailureKind::KneeOutOfRange { knee, angle, range });
            }
            Err(DomainViolation::SwingSoleBelowGround {
                heel_height,
                toe_height,
            }) => {
                return Err(FailureKind::Scuffing {
                    heel_height,
                    toe_height,
                    swing_foot_ahead: skeleton.swing_foot.ankle.x - x.q[index::PX],
                });
            }
        }
        Ok(())
    }

    /// Runs `controller` from `initial` (whose stance foot must be flat on the ground).
    pub fn run<C: TorqueController>(&self, controller: &mut C, initial: BipedState) -> Trajectory {
        self.run_controlled(initial, |t, x, context, _| {
            controller.torques(t, x, context)
        })
    }

    /// Runs the plant with `torques(t, state, step, impacts)` sampled at every tick (and at
    /// each impact when the settings resample there); `impacts` are the impacts since the
    /// last call, which a sensor model turns into the landing foot's load.
    pub fn run_controlled(
        &self,
        initial: BipedState,
        mut torques: impl FnMut(f64, &BipedState, &StepContext, &[ImpactEvent]) -> Torques,
    ) -> Trajectory {
        let mut seen_impacts = 0;
        let mut plant = SingleSupport {
            simulator: self,
            guard_armed: false,
            context: StepContext::first(&initial.q),
            impacts: Vec::new(),
            end_time: 0.0,
            evaluated: Cell::new(None),
        };
        let mut samples = Vec::new();
        let mut state = initial;
        // Validated at construction, so this count exists.
        let ticks = self
            .settings
            .clock
            .ticks_in(self.settings.duration)
            .unwrap_or(0);
        let result = run_fixed_rate(
            &mut plant,
            &self.settings.clock,
            ticks,
            &mut state,
            |plant, tick, t, x| {
                let new_impacts = plant.impacts.get(seen_impacts..).unwrap_or_default();
                seen_impacts = plant.impacts.len();
                let u = torques(t, x, &plant.context, new_impacts);
                if !u.iter().all(|v| v.is_finite()) {
                    return Err(Halt::failed(t, FailureKind::NonFiniteTorque));
                }
                let push = self.push_at(t, self.settings.clock.period());
                let dynamics = self
                    .check(x, &u, push, plant.context.step)
                    .map_err(|kind| Halt::failed(t, kind))?;
                plant.keep(x, &u, push, &dynamics);
                let wrench = dynamics.wrench;
                if tick % self.settings.record_every == 0 {
                    let k = Kinematics::new(&x.q, &x.qd);
                    samples.push(Sample {
                        t,
                        step: plant.context.step as usize,
                        state: *x,
                        torques: u,
                        wrench,
                        energy: self.model.kinetic_energy(&k) + self.model.potential_energy(&k),
                    });
                }
                Ok(u)
            },
        );
        let (outcome, end_time) = match result {
            Ok(()) => (Outcome::Completed, plant.end_time),
            Err(Stopped {
                reason: Halt::StepLimit,
                ..
            }) => (Outcome::Completed, plant.end_time),
            Err(Stopped {
                reason: Halt::Failed { t, kind },
                ..
            }) => {
                let failure = Failure {
                    t,
                    step: plant.context.step as usize,
                    kind,
                };
                (Outcome::Failed(failure), t)
            }
        };
        Trajectory {
            samples,
            impacts: plant.impacts,
            outcome,
            end_time,
        }
    }

    /// What the simulator does at the guard: the plastic impact of the swing foot in state
    /// `x` at time `t`, its checks (the swing foot ahead of the stance foot; the impulse
    /// (Λx, Λz, Λφ) on the landing foot at its ankle with a positive normal component, its
    /// centre of pressure (Λφ − a Λx)/Λz on the new stance sole and inside the friction cone;
    /// the trailing foot leaving the ground) and the relabelling.
    pub fn impact(
        &self,
        x: &BipedState,
        t: f64,
        context: &StepContext,
    ) -> Result<ImpactEvent, FailureKind> {
        let k = Kinematics::new(&x.q, &x.qd);
        let ahead = self.model.swing_foot_ahead(&k);
        let height = self.model.swing_height(&k);
        if ahead.value <= 0.0 {
            let skeleton = self.model.skeleton(&k);
            return Err(FailureKind::Scuffing {
                heel_height: skeleton.swing_foot.heel.y,
                toe_height: skeleton.swing_foot.toe.y,
                swing_foot_ahead: ahead.value,
            });
        }
        let impact = self.model.impact(&k)?;
        let impulse = ContactWrench::from_constraint_order(&impact.impulse);
        self.contact_limits(&impulse, 0.0)
            .map_err(|limit| match limit {
                ContactLimit::Pulls => FailureKind::ImpactPulls {
                    vertical_impulse: impulse.vertical,
                },
                ContactLimit::OffSole(center_of_pressure) => FailureKind::ImpactOffSole {
                    center_of_pressure,
                    sole: self.sole(),
                },
                ContactLimit::Slips => FailureKind::ImpactSlips {
                    horizontal_impulse: impulse.horizontal,
                    vertical_impulse: impulse.vertical,
                    friction: self.settings.friction,
                },
            })?;
        let mut after = BipedState {
            q: impact.q,
            qd: impact.qd,
        };
        // The new stance foot is at rest by construction (to rounding); hold it exactly.
        for i in [index::PX, index::PZ, index::SF] {
            after.qd[i] = 0.0;
        }
        // The old stance foot is the new swing foot, on the ground: it must leave it.
        let after_kinematics = Kinematics::new(&after.q, &after.qd);
        let trailing = self
            .model
            .swing_heel_toe(&after_kinematics)
            .map(|point| point.velocity(&after.qd).y);
        if trailing
            .iter()
            .any(|v| *v < -self.settings.lift_off_tolerance)
        {
            return Err(FailureKind::TrailingFootIntoGround {
                heel_toe_velocity: trailing,
            });
        }
        Ok(ImpactEvent {
            t,
            step: context.step as usize,
            before: *x,
            after,
            impulse: [impact.impulse.x, impact.impulse.y, impact.impulse.z],
            height_rate: height.rate(&x.qd),
            kinetic_energy: [
                self.model.kinetic_energy(&k),
                self.model
                    .kinetic_energy(&Kinematics::new(&x.q, &impact.velocity_after)),
            ],
            trailing_foot_velocity: trailing,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uneven_ground_is_flat_until_its_step_then_drawn_within_its_amplitude() {
        let ground = Ground::Uneven {
            from_step: 2,
            amplitude: 0.01,
            seed: 7,
        };
        for j in -3..=2 {
            assert_eq!(ground.tile(j), 0.0);
        }
        let tiles: Vec<f64> = (3..2003).map(|j| ground.tile(j)).collect();
        assert!(tiles.iter().all(|h| h.abs() <= 0.01));
        let mean = tiles.iter().sum::<f64>() / tiles.len() as f64;
        assert!(mean.abs() < 5e-4, "mean {mean}");
        let (lo, hi) = tiles
            .iter()
            .fold((0.0_f64, 0.0_f64), |(lo, hi), &h| (lo.min(h), hi.max(h)));
        assert!(lo < -0.0099 && hi > 0.0099, "range {lo}..{hi}");
        // A tile is its own draw: asked again, or after others, the same height.
        assert_eq!(ground.tile(10), tiles[7]);
        let other = Ground::Uneven {
            from_step: 2,
            amplitude: 0.01,
            seed: 8,
        };
        assert_ne!(other.tile(10), ground.tile(10));
    }

    #[test]
    fn a_ground_step_is_the_new_height_from_its_landing_on() {
        let ground = Ground::Step {
            step: 4,
            height: -0.02,
        };
        // Step 4 lands on tile 5.
        assert_eq!(ground.tile(4), 0.0);
        assert_eq!(ground.tile(5), -0.02);
        assert_eq!(ground.tile(60), -0.02);
    }
}
