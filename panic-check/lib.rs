//! Whether any panic is reachable from the `no_std` crates' control path, decided by the
//! linker rather than by reading: this crate exports every function a control tick calls,
//! and after fat LTO the archive holds only what those reach. `.ci/panic-check` fails if
//! the panic handler (`rust_begin_unwind`) or any `core::panicking` function is among it.
//!
//! Exported (each `#[no_mangle]`, so each is a root the linker must keep):
//! - qp-lite: solver construction and a warm-started solve of the walking QP;
//! - the biped model: construction, the kinematics snapshot, D and H, the stance-held
//!   dynamics, the impact, the swing foot's pose, height and heel/toe motion, the linear
//!   outputs;
//! - the section 2.5 example controller: construction and one tick;
//! - the walking controller's tick, which calls everything above it does per tick;
//! - the walking controller's construction, by value and in place (validation, the three
//!   CAREs, the solver's set-up): what the firmware runs at boot;
//! - the robot loop: its set-up in place, one tick (frame checks, angles, the rate
//!   estimate, touchdown with the impact map, the walking tick, the supervisor, the limits),
//!   its reset, and the motors ↔ coordinates map;
//! - with the feature `standing` (the controller's, which the firmware leaves off), the
//!   standing controller: its construction (validation, its CARE, the solver), one tick,
//!   the moving set-point a stop gives it each tick, and the held foot's load limit that gait
//!   initiation lowers each tick.
//!
//! Not exported: the thesis's initial condition. It runs on the host only (the plant's
//! starting state), and its Newton steps call nalgebra's LU, whose row-pivot indexing keeps
//! bounds checks the optimiser cannot remove (the pivot comes from a search over the
//! column). The CAREs use the controller's own panic-free inverse instead (`dense.rs`).
#![no_std]
// `no_mangle` is an unsafe attribute; it is what makes the functions roots.
#![allow(unsafe_code)]

use core::panic::PanicInfo;

use controller::ParameterError;
use controller::SetupError;
use controller::biped::{
    BipedModel, BipedParameters, BipedState, ConstrainedDynamics, Coordinates, DynamicsError,
    EquationsOfMotion, Impact, Kinematics, OutputMotion, OutputVector, PointMotion, StepContext,
    SwingFootMotion, Torques, WalkingOutputs,
};
use controller::example::{ExampleController, ExampleOutput, ExampleParameters};
use controller::robot::{
    Leg, MotorTorques, RobotLoop, RobotOutput, RobotParameters, SensorFrame, to_joints, to_motors,
};
#[cfg(feature = "standing")]
use controller::standing::{
    PostureReference, SolvedStandingClf, StandingController, StandingParameters, StandingReport,
};
use controller::walking::{
    TickReport, WalkingActiveSet, WalkingController, WalkingParameters, WalkingQp, WalkingSolution,
    WalkingSolver,
};
use qp_lite::{Settings, SettingsError};

/// One warm-started solve of the walking QP, as the control loop makes it.
#[unsafe(no_mangle)]
pub fn qp_lite_solve_walking(
    solver: &mut WalkingSolver,
    problem: &WalkingQp,
    warm_start: &WalkingActiveSet,
) -> WalkingSolution {
    solver.solve(problem, Some(warm_start))
}

/// Solver construction, which validates the settings.
#[unsafe(no_mangle)]
pub fn qp_lite_new_walking(settings: Settings) -> Result<WalkingSolver, SettingsError> {
    WalkingSolver::new(settings)
}

/// Model construction, which validates the parameters.
#[unsafe(no_mangle)]
pub fn biped_model_new(parameters: BipedParameters) -> Result<BipedModel, ParameterError> {
    BipedModel::new(parameters)
}

/// The kinematics snapshot of a state.
#[unsafe(no_mangle)]
pub fn biped_kinematics(q: &Coordinates, qd: &Coordinates) -> Kinematics {
    Kinematics::new(q, qd)
}

/// D(q) and H(q, q̇).
#[unsafe(no_mangle)]
pub fn biped_equations_of_motion(model: &BipedModel, k: &Kinematics) -> EquationsOfMotion {
    model.equations_of_motion(k)
}

/// The stance-foot-held dynamics.
#[unsafe(no_mangle)]
pub fn biped_constrained_dynamics(
    model: &BipedModel,
    k: &Kinematics,
    torques: &Torques,
) -> Result<ConstrainedDynamics, DynamicsError> {
    model.constrained_dynamics(k, torques)
}

/// The plastic impact and relabelling.
#[unsafe(no_mangle)]
pub fn biped_impact(model: &BipedModel, k: &Kinematics) -> Result<Impact, DynamicsError> {
    model.impact(k)
}

/// The swing foot's pose, Jacobian and J̇q̇.
#[unsafe(no_mangle)]
pub fn biped_swing_foot(model: &BipedModel, k: &Kinematics) -> SwingFootMotion {
    model.swing_foot(k)
}

/// h_R and x_foot with their Jacobians.
#[unsafe(no_mangle)]
pub fn biped_swing_height_and_ahead(model: &BipedModel, k: &Kinematics) -> [OutputMotion; 2] {
    [model.swing_height(k), model.swing_foot_ahead(k)]
}

/// The swing heel's and toe's motion.
#[unsafe(no_mangle)]
pub fn biped_swing_heel_toe(model: &BipedModel, k: &Kinematics) -> [PointMotion; 2] {
    model.swing_heel_toe(k)
}

/// The linear outputs: construction and values.
#[unsafe(no_mangle)]
pub fn biped_outputs(model: &BipedModel, q: &Coordinates) -> OutputVector {
    WalkingOutputs::new(model).values(q)
}

/// The section 2.5 controller's construction.
#[unsafe(no_mangle)]
pub fn example_controller_new(
    parameters: ExampleParameters,
) -> Result<ExampleController, SetupError> {
    ExampleController::new(parameters)
}

/// One tick of the section 2.5 controller.
#[unsafe(no_mangle)]
pub fn example_controller_update(
    controller: &mut ExampleController,
    t: f64,
    x: [f64; 2],
) -> ExampleOutput {
    controller.update(t, x)
}

/// The walking controller's construction: parameters validated, three CAREs solved.
#[unsafe(no_mangle)]
pub fn walking_controller_new(
    model: BipedModel,
    parameters: WalkingParameters,
) -> Result<WalkingController, SetupError> {
    WalkingController::new(model, parameters)
}

/// The same, in place (the firmware's boot).
#[unsafe(no_mangle)]
pub fn walking_controller_set_up(
    controller: &mut WalkingController,
    model: &BipedParameters,
    parameters: &WalkingParameters,
) -> Result<(), SetupError> {
    controller.set_up(model, parameters)
}

/// One walking tick: measured state in, torques, status and diagnostics out.
#[unsafe(no_mangle)]
pub fn walking_controller_update(
    controller: &mut WalkingController,
    state: &BipedState,
    step: &StepContext,
) -> TickReport {
    controller.update(state, step)
}

/// The robot loop's set-up in place (the firmware's boot).
#[unsafe(no_mangle)]
pub fn robot_loop_set_up(
    robot_loop: &mut RobotLoop,
    model: &BipedParameters,
    walking: &WalkingParameters,
    robot: &RobotParameters,
) -> Result<(), SetupError> {
    robot_loop.set_up(model, walking, robot)
}

/// One robot tick: a sensor frame (or none) in, motor torques, status and diagnostics out.
#[unsafe(no_mangle)]
pub fn robot_loop_tick(robot_loop: &mut RobotLoop, frame: Option<&SensorFrame>) -> RobotOutput {
    robot_loop.tick(frame)
}

/// The robot loop's reset (out of SafeDamping or MotorsOff).
#[unsafe(no_mangle)]
pub fn robot_loop_reset(robot_loop: &mut RobotLoop) {
    robot_loop.reset();
}

/// The motors ↔ coordinates map, both ways.
#[unsafe(no_mangle)]
pub fn robot_motor_map(values: &MotorTorques, stance: Leg) -> ([f64; 6], MotorTorques) {
    let joints = to_joints(values, stance);
    (joints, to_motors(&joints, stance))
}

/// The standing controller's construction, which validates the parameters and solves its
/// CARE.
#[cfg(feature = "standing")]
#[unsafe(no_mangle)]
pub fn standing_controller_new(
    model: BipedModel,
    parameters: StandingParameters,
) -> Result<StandingController, SetupError> {
    StandingController::new(model, parameters)
}

/// The standing controller's construction from its CLF solved beforehand (the firmware's
/// way: no CARE solver), which validates the parameters and the solution's header.
#[cfg(feature = "standing")]
#[unsafe(no_mangle)]
pub fn standing_controller_new_solved(
    model: BipedModel,
    parameters: StandingParameters,
    solved: &SolvedStandingClf,
) -> Result<StandingController, SetupError> {
    StandingController::new_solved(model, parameters, solved)
}

/// One standing tick: measured state in, torques, status and diagnostics out.
#[cfg(feature = "standing")]
#[unsafe(no_mangle)]
pub fn standing_controller_update(
    controller: &mut StandingController,
    state: &BipedState,
) -> StandingReport {
    controller.update(state)
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

/// The standing controller's set-point moved for the next tick (a stop's posture
/// trajectory), validated.
#[cfg(feature = "standing")]
#[unsafe(no_mangle)]
pub fn standing_controller_set_reference(
    controller: &mut StandingController,
    reference: &PostureReference,
) -> Result<(), SetupError> {
    controller.set_reference(reference)
}

/// The standing controller's held-foot load limit for the next tick (gait initiation's
/// unloading), validated.
#[cfg(feature = "standing")]
#[unsafe(no_mangle)]
pub fn standing_controller_set_held_foot_limit(
    controller: &mut StandingController,
    limit: Option<f64>,
) -> Result<(), SetupError> {
    controller.set_held_foot_limit(limit)
}
