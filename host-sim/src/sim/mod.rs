//! The plant side of every host run: the fixed-rate control loop, the hybrid walking
//! simulator built on it, and the failure taxonomy that decides whether a run walked. The
//! one integrator they use is [`controller::integrate::rk4_step`].

pub mod control_loop;
pub mod failure;
pub mod hybrid;

pub use control_loop::{ControlClock, Plant, Stopped, run_fixed_rate};
pub use failure::{Failure, FailureKind, Knee, Outcome};
pub use hybrid::{HybridSimulator, ImpactEvent, Sample, SimulationSettings, Trajectory};
