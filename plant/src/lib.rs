//! The plant of every host run, our rigid-contact model of the robot: the fixed-rate control
//! loop, the hybrid walking simulator built on it (with the pushes and ground steps a
//! robustness sweep applies), the failure taxonomy that decides whether a run walked, and
//! what the controller is told (sensor noise, quantisation, delay). The one integrator they
//! use is [`controller::integrate::rk4_step`].
//!
//! No command line, plotting, serialisation or Clarabel here: a change to the plant rebuilds
//! and retests without them.

pub mod control_loop;
pub mod double_support;
pub mod failure;
pub mod hybrid;
pub mod robot;
pub mod sensing;
pub mod world;

pub use control_loop::{ControlClock, Plant, Stopped, run_fixed_rate};
pub use double_support::FootHold;
pub use failure::{Failure, FailureKind, Knee, Outcome};
pub use hybrid::{
    HybridSimulator, IMPACT_DURATION, ImpactEvent, Sample, SimulationSettings, Support, Trajectory,
};
pub use robot::{FootFault, ImuModel, MotorController, MotorLag, SensorModel, Wired};
pub use sensing::{Sensed, Sensing};
pub use world::{Ground, Push};
