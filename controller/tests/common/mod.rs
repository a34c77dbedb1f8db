//! What the robot-loop test files share: the model and the walking controller the project
//! walks.

use controller::biped::{BipedModel, BipedParameters};
use controller::walking::WalkingParameters;

/// The default biped.
pub fn model() -> BipedModel {
    BipedModel::new(BipedParameters::default()).unwrap()
}

/// The walking controller the project walks.
pub fn walking() -> WalkingParameters {
    WalkingParameters::default()
}
