//! The planar 7-link biped with flat feet (thesis section 3; the project's conventions are
//! in `docs/conventions.md`): parameters, rigid-body model in extended coordinates, the
//! outputs the controller uses, and the state a control tick consumes. Shared by the
//! controller and the host's plant simulation, so both use one model.

pub mod domain;
pub mod joints;
pub mod model;
pub mod outputs;
pub mod parameters;
pub mod state;

pub use domain::{Domain, DomainViolation, Knee};
pub use joints::{COORDINATE_KEYS, Joint};
pub use model::{
    BipedModel, ConstrainedDynamics, ContactWrench, Coordinates, DOF, DynamicsError,
    EquationsOfMotion, FootPoints, Impact, JOINTS, Kinematics, Link, PointMotion, Skeleton,
    SwingFootMotion, Torques, actuation_matrix, index, relabel_joints, relabel_torques,
    stance_constraint_jacobian,
};
pub use outputs::{OUTPUTS, OutputMotion, OutputVector, WalkingOutputs, output};
pub use parameters::{BipedParameters, Foot, LegLink, Torso};
pub use state::{BipedState, StepContext, TorqueController};

/// The thesis's initial joint rates q̇0 (section 5), as printed, for θ_sa … θ_nsa: what a
/// recomputed initial condition is compared with.
pub const THESIS_INITIAL_RATES: [f64; JOINTS] =
    [-0.7807, -0.1932, 0.2514, -0.2094, 0.2446, -1.3356];

/// The thesis's initial configuration (section 5) for the joints (θ_sa, θ_sk, θ_sh,
/// θ_nsh, θ_nsk, θ_nsa), with the stance foot flat at the origin and its ankle at
/// `ankle_height` above the ground.
#[must_use]
pub fn thesis_initial_configuration(ankle_height: f64) -> Coordinates {
    Coordinates::from([
        0.0,
        ankle_height,
        0.0,
        0.2707,
        0.1569,
        -0.3525,
        0.2056,
        0.3370,
        -0.4675,
    ])
}
