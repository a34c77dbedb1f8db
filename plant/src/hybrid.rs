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

use super::control_loop::{Advance, Plant, Stopped, run_fixed_rate};
use super::double_support::FootHold;
use super::failure::{Failure, FailureKind, Outcome};
use crossing::locate_crossing;

mod contact;
mod crossing;
mod settings;
use controller::ParameterError;
use controller::biped::{
    BipedModel, BipedState, ContactWrench, Coordinates, DomainViolation, DynamicsError, Kinematics,
    StepContext, TorqueController, Torques, index, relabel_torques,
};
use controller::integrate::rk4_step;
pub use settings::{IMPACT_DURATION, SimulationSettings};

/// Relative slack of the contact checks for round-off: a controller that puts the wrench
/// exactly on the friction cone or the centre of pressure exactly on the sole's edge (as a
/// QP with active contact rows does) computes it through different arithmetic than the
/// plant, so ties differ by a few ulps; 1e-9 of the force is far below anything physical.
const ROUND_OFF: f64 = 1e-9;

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
    /// The ground's wrench on the stance foot at t with those torques.
    pub wrench: ContactWrench,
    /// The ground's wrench on the swing foot at t while the ground holds it too (double
    /// support: a trailing foot still down after a landing, a landing foot turning about the
    /// corner it struck).
    pub held_foot_wrench: Option<ContactWrench>,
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
    /// (non-negative: it leaves the ground; zero when it stays on it).
    pub trailing_foot_velocity: [f64; 2],
    /// The ground's impulse on the trailing foot (x, z, moment, at its ankle), N·s, when the
    /// impact left it on the ground: driven into it (held flat), or left at rest on a corner
    /// ([`Self::trailing_hold`]).
    pub trailing_impulse: Option<[f64; 3]>,
    /// How the ground holds the trailing foot after the impact, if it does.
    pub trailing_hold: Option<FootHold>,
    /// The stopping landing only: the ground's wrench on the old stance foot just before
    /// it, (F^fx, F^fz, F^my) at its ankle, N and N·m: the load its impulse deficit is
    /// measured against over [`SimulationSettings::impact_duration`].
    pub trailing_load: Option<[f64; 3]>,
    /// When the trailing foot left the ground, s: the impact's time, or the end of the
    /// double support that followed; `None` if the run ended with it still down.
    pub lift_off: Option<f64>,
    /// The corner strike the landing began with, if the swing foot came down pitched (then
    /// `t` is when it turned flat).
    pub strike: Option<CornerStrike>,
}

/// A landing foot striking the ground on one corner, the foot pitched: the corner stops and
/// the foot turns about it until it is flat, which is the landing's impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornerStrike {
    /// When, s.
    pub t: f64,
    /// The toe (otherwise the heel).
    pub toe: bool,
    /// The ground's impulse on the corner as an ankle wrench (x, z, moment), N·s.
    pub impulse: [f64; 3],
    /// The foot's angle to the ground at the strike, rad.
    pub pitch: f64,
}

/// Which feet the ground holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Support {
    /// The stance foot only.
    Single,
    /// The stance foot and the swing foot, held as the [`FootHold`] says: a trailing foot
    /// still down after a landing (flat, then rolling on its toe) until its normal force
    /// falls to zero, or a landing foot turning about the corner it struck until it is flat
    /// ([`crate::double_support`]).
    Double(FootHold),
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

/// How a run starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Start {
    /// In single support (a walk).
    Walking,
    /// In double support, the other foot flat, free to lift off (gait initiation).
    DoubleSupport,
    /// Standing: in double support, a change of support a failure.
    Standing,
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

/// The contact in a state with the torques held: which feet the ground holds (a held foot
/// no longer pressed is lifting off, so single support), the accelerations, and the
/// ground's wrench on each foot it holds.
#[derive(Clone, Copy, Debug)]
struct Contact {
    support: Support,
    acceleration: Coordinates,
    stance: ContactWrench,
    held: Option<ContactWrench>,
}

/// The dynamics a check evaluated at `state` with `torques` and `push` held, in `support`.
/// A sub-step's end check and a tick's start check evaluate exactly the rate that the next
/// RK4 step starts from (same state, torques, push and support), so that step takes it as
/// its first stage instead of evaluating it again: checking every sub-step costs no extra
/// dynamics.
#[derive(Clone, Copy)]
struct Evaluated {
    state: BipedState,
    torques: Torques,
    push: Option<f64>,
    support: Support,
    acceleration: Coordinates,
}

impl Evaluated {
    /// The acceleration, if it was evaluated at exactly these inputs.
    fn at(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        support: Support,
    ) -> Option<Coordinates> {
        (self.state == *x && self.torques == *u && self.push == push && self.support == support)
            .then_some(self.acceleration)
    }
}

/// The walking biped as a [`Plant`]: it integrates, finds the guard, applies the impact,
/// holds the trailing foot while the ground presses it and finds its lift-off, checks the
/// contact and the posture after every sub-step (with the held torques and the push that
/// acted over it) and the contact at the guard, and keeps the step context.
///
/// The guard h_R = 0, ḣ_R < 0 is armed once the swing sole has risen the scuffing tolerance
/// above the ground in the current step: a foot that has just lifted off sits at h_R = 0 to
/// round-off, and a dip of 1e-12 m there is not a touchdown (a real one, deeper than the
/// tolerance, is scuffing).
struct Walker<'a> {
    simulator: &'a HybridSimulator,
    support: Support,
    /// The corner strike that began the landing under way, for its impact's record.
    strike: Option<CornerStrike>,
    guard_armed: bool,
    context: StepContext,
    impacts: Vec<ImpactEvent>,
    end_time: f64,
    /// The last check's dynamics, for the next RK4 step's first stage.
    evaluated: Cell<Option<Evaluated>>,
    /// Standing: both feet must stay flat on the ground, and a change of support is a
    /// failure ([`FailureKind::StandingFootLeftFlat`]), not a lift-off.
    standing: bool,
}

impl Walker<'_> {
    /// Keeps a check's dynamics at `x` with `u` and `push` for the next step from `x`.
    fn keep(&self, x: &BipedState, u: &Torques, push: Option<f64>, contact: &Contact) {
        self.evaluated.set(Some(Evaluated {
            state: *x,
            torques: *u,
            push,
            support: contact.support,
            acceleration: contact.acceleration,
        }));
    }

    /// The kept acceleration at `x` with `u` and `push` in `support`, if the last check
    /// evaluated it.
    fn known(
        &self,
        x: &BipedState,
        u: &Torques,
        push: Option<f64>,
        support: Support,
    ) -> Option<Coordinates> {
        self.evaluated.get().and_then(|e| e.at(x, u, push, support))
    }

    /// The other foot is held as `support` says from `t` on; single support: it has left
    /// the ground. Standing, any change is the failure.
    fn change_support(&mut self, support: Support, t: f64) -> Result<(), Halt> {
        if self.standing && support != self.support {
            return Err(Halt::failed(
                t,
                FailureKind::StandingFootLeftFlat {
                    lifted_off: support == Support::Single,
                },
            ));
        }
        self.support = support;
        if support == Support::Single
            && let Some(landing) = self.impacts.last_mut()
            && landing.lift_off.is_none()
        {
            landing.lift_off = Some(t);
        }
        Ok(())
    }

    /// Integrates double support from `t` for up to `h`: to the end, or to the next change
    /// of the other foot's contact ([`HybridSimulator::hold_event`]: a trailing foot rolls
    /// onto its toe or lifts off, a landing foot turning about a corner comes down flat or
    /// bounces off), located in time like the guard.
    fn advance_both_feet(
        &mut self,
        t: f64,
        state: &mut BipedState,
        u: &mut Torques,
        h: f64,
    ) -> Result<Advance, Halt> {
        let simulator = self.simulator;
        let push = simulator.push_at(t, h);
        let now = simulator
            .contact(state, u, push, self.support)
            .map_err(|e| Halt::failed(t, e))?;
        if now.support != self.support {
            self.change_support(now.support, t)?;
            return Ok(Advance {
                elapsed: 0.0,
                resample: false,
            });
        }
        let Support::Double(hold) = self.support else {
            return Ok(Advance::full(0.0));
        };
        let held = *u;
        let event = |x: &BipedState| simulator.hold_event(x, &held, push, hold);
        let f0 = event(state).map_err(|e| Halt::failed(t, e))?;
        let known = self.known(state, u, push, self.support);
        let support = self.support;
        let step = |s: f64| simulator.rk4(state, &held, s, push, known, support);
        let next = step(h).map_err(|e| Halt::failed(t, e))?;
        let f1 = event(&next).map_err(|e| Halt::failed(t, e))?;
        if f1 > 0.0 || f0 <= 0.0 {
            *state = next;
            self.end_time = t + h;
            let contact = simulator
                .check(state, u, push, &self.context, support)
                .map_err(|kind| Halt::failed(t + h, kind))?;
            self.keep(state, u, push, &contact);
            return Ok(Advance::full(h));
        }
        let (s, at) =
            locate_crossing(h, [f0, f1], next, step, event).map_err(|e| Halt::failed(t, e))?;
        if simulator.comes_down_flat(&at, hold) {
            // The landing foot turned about its corner until flat: the landing's impact.
            let landed = self.land(&at, t + s, u, push, false)?;
            *state = landed.0;
            return Ok(Advance {
                elapsed: s,
                resample: landed.1,
            });
        }
        *state = at;
        let after = simulator
            .contact(state, u, push, support)
            .map_err(|e| Halt::failed(t + s, e))?;
        self.change_support(after.support, t + s)?;
        Ok(Advance {
            elapsed: s,
            resample: false,
        })
    }

    /// The landing at `at_guard` at `t_impact`, the swing foot flat: the impact with its
    /// checks, the relabelling (state, held torques, step context), the record, the step
    /// limit and the posture after it. Returns the state after and whether to sample the
    /// controller again (`resample`, and the settings'; not when a corner strike already did).
    fn land(
        &mut self,
        at_guard: &BipedState,
        t_impact: f64,
        u: &mut Torques,
        push: Option<f64>,
        resample: bool,
    ) -> Result<(BipedState, bool), Halt> {
        let simulator = self.simulator;
        let at_impact = |kind| Halt::failed(t_impact, kind);
        // The stance foot carries the held torques up to the touchdown.
        let contact = simulator
            .check_contact(at_guard, u, push, self.support)
            .map_err(at_impact)?;
        let stop = simulator.settings.stop_at_landing == Some(self.context.step as usize + 1);
        let mut event = if stop {
            simulator.stop_impact(at_guard, t_impact, &self.context, &contact.stance)
        } else {
            simulator.impact(at_guard, t_impact, &self.context)
        }
        .map_err(at_impact)?;
        event.strike = self.strike.take();
        let state = event.after;
        self.support = event.trailing_hold.map_or(Support::Single, Support::Double);
        // From the stop on, both feet stay down: a change of support is a failure.
        self.standing |= stop;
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
        self.end_time = t_impact;
        if simulator.settings.max_steps == Some(self.context.step as usize) {
            return Err(Halt::StepLimit);
        }
        simulator
            .check_posture(&state, &self.context, self.support)
            .map_err(at_impact)?;
        Ok((state, resample && simulator.settings.resample_at_impact))
    }
}

impl Plant for Walker<'_> {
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
        let mut elapsed = 0.0;
        while self.support != Support::Single {
            if elapsed >= h {
                return Ok(Advance::full(h));
            }
            let both = self.advance_both_feet(t + elapsed, state, u, h - elapsed)?;
            elapsed += both.elapsed;
            if both.resample {
                return Ok(Advance {
                    elapsed,
                    resample: true,
                });
            }
        }
        if elapsed >= h {
            return Ok(Advance::full(h));
        }
        let rest = self.advance_single(t + elapsed, state, u, h - elapsed)?;
        Ok(Advance {
            elapsed: elapsed + rest.elapsed,
            resample: rest.resample,
        })
    }
}

impl Walker<'_> {
    /// Integrates single support from `t` for `h`, to the end or to the landing: the swing
    /// sole reaching the ground flat (the impact) or on one corner first (a corner strike,
    /// then double support on that corner), after which the controller is sampled again if
    /// the settings say so.
    fn advance_single(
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
            let known = self.known(state, u, push, Support::Single);
            let step = |s: f64| simulator.rk4(state, u, s, push, known, Support::Single);
            let next = step(remaining).map_err(|e| Halt::failed(now, e))?;
            if !self.guard_armed
                && simulator.guard(&next, &ground)
                    >= simulator.settings.domain.penetration_tolerance
            {
                self.guard_armed = true;
            }
            if !self.guard_armed {
                let trailing = |x: &BipedState| Ok(simulator.trailing_corner(x, &ground));
                let (c0, c1) = (
                    simulator.trailing_corner(state, &ground),
                    simulator.trailing_corner(&next, &ground),
                );
                if c0 >= 0.0 && c1 < 0.0 {
                    let (s, at) = locate_crossing(remaining, [c0, c1], next, step, trailing)
                        .map_err(|e| Halt::failed(now, e))?;
                    let t_strike = now + s;
                    let toe = simulator.toe_is_lower(&at);
                    let (after, _) = simulator
                        .corner_strike(&at, toe, t_strike, false)
                        .map_err(|kind| Halt::failed(t_strike, kind))?;
                    *state = after;
                    self.support =
                        Support::Double(if toe { FootHold::Toe } else { FootHold::Heel });
                    self.end_time = t_strike;
                    return Ok(Advance {
                        elapsed: elapsed + s,
                        resample: false,
                    });
                }
            }
            let landing = |x: &BipedState| Ok(simulator.landing(x, &ground));
            let (g0, g1) = (
                simulator.landing(state, &ground),
                simulator.landing(&next, &ground),
            );
            if self.guard_armed && g0 >= 0.0 && g1 < 0.0 {
                let (s, at_guard) = locate_crossing(remaining, [g0, g1], next, step, landing)
                    .map_err(|e| Halt::failed(now, e))?;
                elapsed += s;
                let t_landing = t + elapsed;
                let resample = simulator.settings.resample_at_impact;
                let Some(toe) = simulator.struck_corner(&at_guard, &ground) else {
                    let landed = self.land(&at_guard, t_landing, u, push, true)?;
                    *state = landed.0;
                    return Ok(Advance {
                        elapsed,
                        resample: landed.1,
                    });
                };
                let (after, strike) = simulator
                    .corner_strike(&at_guard, toe, t_landing, true)
                    .map_err(|kind| Halt::failed(t_landing, kind))?;
                *state = after;
                self.strike = Some(strike);
                self.support = Support::Double(if toe { FootHold::Toe } else { FootHold::Heel });
                self.end_time = t_landing;
                return Ok(Advance { elapsed, resample });
            }
            *state = next;
            elapsed = h;
        }
        self.end_time = t + h;
        let contact = simulator
            .check(state, u, push, &self.context, Support::Single)
            .map_err(|kind| Halt::failed(t + h, kind))?;
        self.keep(state, u, push, &contact);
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

    /// The ground's wrench on the stance foot and, in double support while the ground still
    /// presses it, on the swing foot it holds, in state `x` with torques `u` held and the push
    /// acting at `t`: what load sensors under the feet bear.
    pub fn wrenches(
        &self,
        x: &BipedState,
        u: &Torques,
        t: f64,
        support: Support,
    ) -> Result<(ContactWrench, Option<ContactWrench>), DynamicsError> {
        let push = self.push_at(t, self.settings.clock.period());
        let contact = self.contact(x, u, push, support)?;
        Ok((contact.stance, contact.held))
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

    /// One RK4 step of length `h` from `x` with `u` and `push` held, in `support`; `known`,
    /// if given, is the acceleration at `x` (a check's), taken as the first stage.
    fn rk4(
        &self,
        x: &BipedState,
        u: &Torques,
        h: f64,
        push: Option<f64>,
        known: Option<Coordinates>,
        support: Support,
    ) -> Result<BipedState, DynamicsError> {
        let mut known = known;
        let mut next = rk4_step(x, h, |s| {
            let acceleration = match (known.take(), support) {
                (Some(acceleration), _) if s == x => acceleration,
                (_, Support::Single) => {
                    self.dynamics(&Kinematics::new(&s.q, &s.qd), u, push)?
                        .acceleration
                }
                (_, Support::Double(hold)) => self.both_feet(s, u, push, hold)?.acceleration,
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

    fn check_posture(
        &self,
        x: &BipedState,
        context: &StepContext,
        support: Support,
    ) -> Result<(), FailureKind> {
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
        let ground = self.ground(context.step);
        // The swing lane's tile edge lies under the middle of the stance sole: the sole the
        // swing foot lifted from ends before it, and the one it lands on starts after it, for
        // any step longer than half a foot (0.10 m here). An edge at the stance ankle would
        // put the trailing toe, which reaches past the ankle after a short step, over the
        // next tile at the impact. After a step shorter than half a foot the swing toe began
        // this step past that middle, standing on the tile it lifted from: the edge lies at
        // that toe instead, since a lane's edge is ahead of the sole that stood behind it.
        let lifted_toe = self
            .model
            .skeleton(&Kinematics::at_rest(&context.start_configuration))
            .swing_foot
            .toe
            .x;
        let edge =
            (0.5 * (skeleton.stance_foot.heel.x + skeleton.stance_foot.toe.x)).max(lifted_toe);
        let under = |at: f64| {
            if at > edge {
                ground.ahead
            } else {
                ground.behind
            }
        };
        let mut swing_sole = [skeleton.swing_foot.heel, skeleton.swing_foot.toe];
        // A corner the ground holds is on it (held where it struck, within the depth).
        let held: &[usize] = match support {
            Support::Single => &[],
            Support::Double(FootHold::Flat) => &[0, 1],
            Support::Double(FootHold::Heel) => &[0],
            Support::Double(FootHold::Toe) => &[1],
        };
        for &corner in held {
            swing_sole[corner].y = under(swing_sole[corner].x);
        }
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
        self.run_controlled(initial, |t, x, context, _, _| {
            controller.torques(t, x, context)
        })
    }

    /// Runs the plant with `torques(t, state, step, support, impacts)` sampled at every tick
    /// (and at each impact when the settings resample there); `support` is which feet the
    /// ground holds, `impacts` the impacts since the last call, which a sensor model turns
    /// into the feet's loads.
    pub fn run_controlled(
        &self,
        initial: BipedState,
        torques: impl FnMut(f64, &BipedState, &StepContext, Support, &[ImpactEvent]) -> Torques,
    ) -> Trajectory {
        self.run_from(initial, Start::Walking, torques)
    }

    /// Runs `controller` standing from `initial`, whose two feet must be flat on the ground
    /// and at rest: the plant starts in double support with the swing foot of the
    /// coordinates held flat ([`Support::Double`]`(`[`FootHold::Flat`]`)`), checks both feet
    /// after every sub-step as in a walk's double support (each one's normal force, centre
    /// of pressure on its sole, friction cone), and fails as soon as the second foot would
    /// leave the ground or roll onto its toe ([`FailureKind::StandingFootLeftFlat`]); the
    /// stance foot's are the walk's failures ([`FailureKind::PullingContact`],
    /// [`FailureKind::Tipping`], [`FailureKind::Slipping`]).
    pub fn run_standing<C: TorqueController>(
        &self,
        controller: &mut C,
        initial: BipedState,
    ) -> Trajectory {
        self.run_standing_controlled(initial, |t, x, context, _, _| {
            controller.torques(t, x, context)
        })
    }

    /// [`Self::run_standing`] with the torques of `torques`, as [`Self::run_controlled`].
    pub fn run_standing_controlled(
        &self,
        initial: BipedState,
        torques: impl FnMut(f64, &BipedState, &StepContext, Support, &[ImpactEvent]) -> Torques,
    ) -> Trajectory {
        self.run_from(initial, Start::Standing, torques)
    }

    /// Gait initiation: runs the plant from `initial`, whose two feet must be flat on the
    /// ground and at rest, in double support with the swing foot of the coordinates held flat,
    /// with a walk's rules: that foot's contact is checked as a trailing foot's (pressing, its
    /// centre of pressure on its sole, inside the cone), it rolls onto its toe when its centre
    /// of pressure reaches the toe, and it lifts off when its normal force falls to zero (both
    /// located in time as the guard is); from then on the run is a walk
    /// ([`Self::run_controlled`]), the first step's context latched at the start.
    pub fn run_from_double_support_controlled(
        &self,
        initial: BipedState,
        torques: impl FnMut(f64, &BipedState, &StepContext, Support, &[ImpactEvent]) -> Torques,
    ) -> Trajectory {
        self.run_from(initial, Start::DoubleSupport, torques)
    }

    /// The run: walking from single support, from double support, or standing.
    fn run_from(
        &self,
        initial: BipedState,
        start: Start,
        mut torques: impl FnMut(f64, &BipedState, &StepContext, Support, &[ImpactEvent]) -> Torques,
    ) -> Trajectory {
        let mut seen_impacts = 0;
        let standing = start == Start::Standing;
        let mut plant = Walker {
            simulator: self,
            support: if start == Start::Walking {
                Support::Single
            } else {
                Support::Double(FootHold::Flat)
            },
            strike: None,
            guard_armed: false,
            context: StepContext::first(&initial.q),
            impacts: Vec::new(),
            end_time: 0.0,
            evaluated: Cell::new(None),
            standing,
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
                let u = torques(t, x, &plant.context, plant.support, new_impacts);
                if !u.iter().all(|v| v.is_finite()) {
                    return Err(Halt::failed(t, FailureKind::NonFiniteTorque));
                }
                let push = self.push_at(t, self.settings.clock.period());
                let contact = self
                    .check(x, &u, push, &plant.context, plant.support)
                    .map_err(|kind| Halt::failed(t, kind))?;
                plant.keep(x, &u, push, &contact);
                if tick % self.settings.record_every == 0 {
                    let k = Kinematics::new(&x.q, &x.qd);
                    samples.push(Sample {
                        t,
                        step: plant.context.step as usize,
                        state: *x,
                        torques: u,
                        wrench: contact.stance,
                        held_foot_wrench: contact.held,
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
}

#[cfg(test)]
mod tests;
