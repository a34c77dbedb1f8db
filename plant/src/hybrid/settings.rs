//! What a simulation run is allowed and asked to do: its duration and control clock, the
//! ground's friction and impact duration, the domain, the limits that decide the robot is
//! still walking, and how the run records and perturbs. Validated before a run starts.

use controller::ParameterError;
use controller::biped::{BipedModel, Domain};

use crate::control_loop::ControlClock;
use crate::world::{Ground, Push};

/// A landing's impact duration on the default ground, s: MuJoCo's stiff contact (solref
/// 0.002 1, the contact on which MuJoCo's walk matches our plant's to 0.4 %), the shipped
/// gait's ordinary walking landings: the landing foot's normal force rises to its peak in
/// 0.1–0.3 ms and has settled within 10 % of its level 2.8 and 3.0 ms after first contact
/// (`mujoco/stop.py`, docs/mujoco.md "The stop in MuJoCo"); the shorter is taken. MuJoCo's
/// default contact (solref 0.02 1) lasts longer, 22–24 ms.
pub const IMPACT_DURATION: f64 = 2.8e-3;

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
    /// How long a landing's impact lasts on this ground, s: the time over which a real
    /// (compliant) contact delivers what the plastic impact gives at once. A ground property
    /// like `friction`, used by the stopping landing only ([`HybridSimulator::stop_impact`](super::HybridSimulator::stop_impact)):
    /// the old stance foot stays down when the load it carries covers its impulse deficit
    /// over this time, Λ + F·t_impact. [`IMPACT_DURATION`] by default (MuJoCo's measured
    /// landing transient); 0 is the rigid limit, in which any pull lifts the foot.
    pub impact_duration: f64,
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
    /// The stop, if set: the landing that completes this many steps (1: the first landing)
    /// holds both feet ([`HybridSimulator::stop_impact`](super::HybridSimulator::stop_impact): the plastic impact with the landing
    /// foot and the old stance foot both held flat, six constraints, both impulses checked),
    /// and the plant goes on in double support as a standing run does
    /// ([`HybridSimulator::run_standing`](super::HybridSimulator::run_standing)): either foot leaving flat contact is then a
    /// failure, not a lift-off.
    pub stop_at_landing: Option<usize>,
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

impl SimulationSettings {
    /// Checks every setting: duration, clock, friction and tolerances finite and positive;
    /// the domain's limits; the recording stride at least 1.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.clock.validate()?;
        self.clock.ticks_in(self.duration)?;
        let positive = ParameterError::require_positive;
        positive("friction", self.friction)?;
        ParameterError::require(
            "impact_duration",
            self.impact_duration,
            self.impact_duration.is_finite() && (0.0..=0.1).contains(&self.impact_duration),
            "finite, in [0, 0.1] s",
        )?;
        self.domain.validate()?;
        positive("lift_off_tolerance", self.lift_off_tolerance)?;
        if let Some(n) = self.stop_at_landing {
            ParameterError::require("stop_at_landing", n as f64, n >= 1, ">= 1")?;
        }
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

    /// Defaults for `model`: 1 kHz, 10 sub-steps, μ = 0.8, an impact lasting
    /// [`IMPACT_DURATION`], the default domain (1 mm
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
            impact_duration: IMPACT_DURATION,
            domain: Domain::PHYSICAL,
            lift_off_tolerance: 1e-3,
            min_hip_height: 0.6 * leg,
            min_torso_height: 0.7 * leg,
            max_steps: None,
            stop_at_landing: None,
            resample_at_impact: true,
            record_every: 1,
            push: None,
            ground: None,
        }
    }
}
