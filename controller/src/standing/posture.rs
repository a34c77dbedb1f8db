//! The posture a standing robot holds: three outputs that fix its three free degrees of
//! freedom in double support, their motion (value, Jacobian, J̇q̇), the configuration that
//! has a given posture, and the procedure that chooses the default posture from the model.
//!
//! # Why these three outputs
//!
//! With both feet flat and held, the 9 coordinates have 6 constraints and 3 degrees of
//! freedom. Each leg is two links (calf, thigh) between an ankle the ground holds and the
//! hip; the hip's position (x, z) fixes both legs' knee and ankle angles (with the knees'
//! bend, the branch the posture starts on), and the torso, hinged at the hip, is then free
//! only in its angle. So (hip x, hip z, torso angle) determine the configuration, and their
//! Jacobian on the constrained motion is invertible as long as no knee is straight: the
//! output map is a change of coordinates of the 3-DOF mechanism, and holding the outputs
//! holds the whole posture. They are measured from the feet, not the world:
//!
//! | output | what |
//! |---|---|
//! | y₀ | hip x − the midpoint of the two ankles' x, m |
//! | y₁ | hip z − the stance sole's z (p_z − ankle height), m |
//! | y₂ | the torso's absolute angle φ_tor, rad |
//!
//! # The default posture ([`balanced_posture`])
//!
//! The walking gait's first configuration q₀ (its initial condition, [`initial_condition`])
//! has both feet flat on the ground, the swing foot one step behind: it is the gait's own
//! double support. The default posture keeps those feet, q₀'s hip height and torso angle,
//! and moves the hip horizontally until the whole robot's centre of mass is over the middle
//! of the support polygon (rear heel to front toe): the six joints solve six equations
//! (height, torso, the held foot's pose, the centre of mass's x) by Newton's method
//! ([`balanced_on_feet`]). So it is the gait's stance with its weight centred between the
//! feet, computed, not typed in.

use core::fmt;

use nalgebra::{SMatrix, SVector, Vector3};

use crate::ParameterError;
use crate::biped::{BipedModel, Coordinates, DOF, JOINTS, Kinematics, Link, index};
use crate::walking::Gait;
use crate::walking::initial::{InitialConditionError, initial_condition};

/// Number of posture outputs.
pub const POSTURE_OUTPUTS: usize = 3;

/// A posture set-point: the three outputs' desired values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Posture {
    /// The hip ahead of the midpoint of the two ankles, m.
    pub hip_ahead: f64,
    /// The hip above the stance sole, m.
    pub hip_height: f64,
    /// The torso's absolute angle, rad (0 upright, positive leaning back; the angle
    /// convention of `docs/conventions.md`).
    pub torso: f64,
}

impl Posture {
    /// Every output zero (a placeholder for storage not yet set up).
    pub const ZERO: Self = Self {
        hip_ahead: 0.0,
        hip_height: 0.0,
        torso: 0.0,
    };

    /// Checks each output's range; the error names the field (`posture.…`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require_finite("posture.hip_ahead", self.hip_ahead)?;
        ParameterError::require_positive("posture.hip_height", self.hip_height)?;
        ParameterError::require(
            "posture.torso",
            self.torso,
            self.torso.is_finite() && self.torso.abs() < core::f64::consts::FRAC_PI_2,
            "finite and within ±π/2 rad of upright",
        )
    }

    /// The outputs in order (y₀, y₁, y₂).
    #[must_use]
    pub const fn outputs(&self) -> [f64; POSTURE_OUTPUTS] {
        [self.hip_ahead, self.hip_height, self.torso]
    }
}

/// A moving posture set-point: the outputs' desired values, rates and accelerations (a
/// trajectory sampled at one tick).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PostureReference {
    /// y_d.
    pub value: Posture,
    /// ẏ_d, in the outputs' order.
    pub rate: [f64; POSTURE_OUTPUTS],
    /// ÿ_d.
    pub acceleration: [f64; POSTURE_OUTPUTS],
}

/// The posture outputs at one state: y, ∂y/∂q and J̇q̇, so ÿ = J q̈ + J̇q̇.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PostureMotion {
    /// y = (hip ahead, hip height, torso angle).
    pub value: Vector3<f64>,
    /// ∂y/∂q.
    pub jacobian: SMatrix<f64, POSTURE_OUTPUTS, DOF>,
    /// J̇q̇.
    pub bias: Vector3<f64>,
}

impl PostureMotion {
    /// The outputs of `model` at `k` (the swing foot of the coordinates is the second,
    /// held foot).
    #[must_use]
    pub fn new(model: &BipedModel, k: &Kinematics) -> Self {
        let hip = model.hip_motion(k);
        let held = model.swing_foot(k);
        let q = k.q();
        let ankle_height = model.parameters().foot.ankle_height;
        let mut jacobian = SMatrix::<f64, POSTURE_OUTPUTS, DOF>::zeros();
        for c in 0..DOF {
            jacobian[(0, c)] = hip.jacobian[(0, c)] - 0.5 * held.jacobian[(0, c)];
            jacobian[(1, c)] = hip.jacobian[(1, c)];
        }
        jacobian[(0, index::PX)] -= 0.5;
        jacobian[(1, index::PZ)] -= 1.0;
        for (c, a) in Link::Torso.angle_map().into_iter().enumerate() {
            jacobian[(2, c)] = a;
        }
        Self {
            value: Vector3::new(
                hip.position.x - 0.5 * (q[index::PX] + held.pose.x),
                hip.position.y - (q[index::PZ] - ankle_height),
                k.link_angle(Link::Torso),
            ),
            jacobian,
            bias: Vector3::new(hip.bias.x - 0.5 * held.bias.x, hip.bias.y, 0.0),
        }
    }

    /// ẏ = J q̇.
    #[must_use]
    pub fn rate(&self, qd: &Coordinates) -> Vector3<f64> {
        self.jacobian * qd
    }
}

/// Why no configuration, or no default posture, was found.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PostureError {
    /// The walking gait has no initial condition to take the feet from.
    InitialCondition(InitialConditionError),
    /// Newton's method did not converge: the posture is out of the
    /// legs' reach from these feet, or a knee is straight. Its last residual.
    NotConverged {
        /// The largest residual at the last iterate (m or rad).
        residual: f64,
    },
    /// A Jacobian was singular (a straight knee).
    Singular,
}

impl fmt::Display for PostureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InitialCondition(e) => write!(f, "the gait's initial condition: {e}"),
            Self::NotConverged { residual } => write!(
                f,
                "no configuration has this posture on these feet (residual {residual:e})"
            ),
            Self::Singular => write!(f, "singular posture Jacobian (a straight knee)"),
        }
    }
}

impl core::error::Error for PostureError {}

/// Newton's tolerance on the posture equations, m and rad.
const NEWTON_TOLERANCE: f64 = 1e-12;
/// Newton's iteration cap.
const NEWTON_ITERATIONS: u32 = 50;

/// The configuration with posture `posture` whose stance foot is `guess`'s and whose held
/// foot's pose (ankle x, z, angle) is `held_pose`, by Newton's method on the six joint
/// angles from `guess` (which chooses the knees' bend): the three posture equations and
/// the held foot's three pose equations.
pub fn configuration(
    model: &BipedModel,
    posture: &Posture,
    held_pose: &Vector3<f64>,
    guess: &Coordinates,
) -> Result<Coordinates, PostureError> {
    let target = Vector3::from(posture.outputs());
    let mut q = *guess;
    let mut residual = f64::INFINITY;
    for _ in 0..NEWTON_ITERATIONS {
        let k = Kinematics::at_rest(&q);
        let outputs = PostureMotion::new(model, &k);
        let foot = model.swing_foot(&k);
        let mut r = SVector::<f64, JOINTS>::zeros();
        let mut j = SMatrix::<f64, JOINTS, JOINTS>::zeros();
        for i in 0..3 {
            r[i] = outputs.value[i] - target[i];
            r[3 + i] = foot.pose[i] - held_pose[i];
            for c in 0..JOINTS {
                j[(i, c)] = outputs.jacobian[(i, index::JOINT_START + c)];
                j[(3 + i, c)] = foot.jacobian[(i, index::JOINT_START + c)];
            }
        }
        residual = r.amax();
        if residual < NEWTON_TOLERANCE {
            return Ok(q);
        }
        // The set-up's panic-free inverse, as the walking gait's initial condition uses.
        let mut work = [0.0; JOINTS * JOINTS];
        if !crate::dense::invert(j.as_mut_slice(), &mut work, JOINTS) {
            return Err(PostureError::Singular);
        }
        let step = j * r;
        for (i, s) in step.iter().enumerate() {
            q[index::JOINT_START + i] -= s;
        }
    }
    Err(PostureError::NotConverged { residual })
}

/// The middle of the support polygon of `q`'s two flat feet (from the rear heel to the
/// front toe), m.
#[must_use]
pub fn support_middle(model: &BipedModel, q: &Coordinates) -> f64 {
    let held = model.swing_foot(&Kinematics::at_rest(q)).pose.x;
    support_middle_of(model, q[index::PX], held)
}

/// The support polygon's middle of two flat feet whose ankles are at `stance` and `held` m.
fn support_middle_of(model: &BipedModel, stance: f64, held: f64) -> f64 {
    let foot = model.parameters().foot;
    let (rear, front) = (stance.min(held), stance.max(held));
    0.5 * ((rear - foot.heel) + (front + foot.toe))
}

/// A default posture and the configuration that has it ([`balanced_posture`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BalancedPosture {
    /// The posture.
    pub posture: Posture,
    /// Its configuration: the gait's q₀ feet, the centre of mass over [`support_middle`].
    pub q: Coordinates,
    /// The centre of mass's horizontal distance from the support polygon's middle at the
    /// last Newton iterate, m.
    pub residual: f64,
}

/// The default posture of the module's procedure: `gait`'s first configuration q₀ with its
/// feet, hip height and torso angle, the hip moved horizontally until the centre of mass is
/// over the middle of the support polygon.
pub fn balanced_posture(model: &BipedModel, gait: &Gait) -> Result<BalancedPosture, PostureError> {
    let start = initial_condition(model, gait).map_err(PostureError::InitialCondition)?;
    let outputs = PostureMotion::new(model, &Kinematics::at_rest(&start.q)).value;
    let posture = Posture {
        hip_ahead: outputs[0],
        hip_height: outputs[1],
        torso: outputs[2],
    };
    balanced_on_feet(model, posture, &start.q)
}

/// The posture with `posture`'s hip height and torso angle on the feet of `q` (both flat on
/// the ground; `q` is also Newton's first guess, which chooses the knees' bend), the hip
/// where the centre of mass is over the middle of the support polygon: [`balanced_posture`]'s
/// procedure on any feet (a stop's, for one), [`BalanceSearch`] run to its end.
pub fn balanced_on_feet(
    model: &BipedModel,
    posture: Posture,
    q: &Coordinates,
) -> Result<BalancedPosture, PostureError> {
    let mut search = BalanceSearch::new(posture, q);
    loop {
        if let Some(found) = search.step(model)? {
            return Ok(found);
        }
    }
}

/// Newton's method for a balanced posture on given feet, one step at a time, so that a
/// controller can take it a step a tick (a settle's target, [`super::Settle`]): with the
/// feet held the six joints meet six equations (the hip's height and the torso's angle, the
/// held foot's pose, the centre of mass's x over the support polygon's middle), solved
/// together; it converges quadratically, a few steps from a stopping landing's posture. The
/// feet do not move while it runs, so neither does its answer. The feet's geometry (the held
/// foot's pose, the support polygon's middle) is read at the first step, from the
/// kinematics that step evaluates anyway: setting a search up costs nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BalanceSearch {
    posture: Posture,
    held_pose: Vector3<f64>,
    middle: f64,
    q: Coordinates,
    steps: u32,
}

impl BalanceSearch {
    /// The search on the feet of `q`, from `q`, for `posture`'s hip height and torso angle.
    #[must_use]
    pub fn new(posture: Posture, q: &Coordinates) -> Self {
        Self {
            posture,
            held_pose: Vector3::new(0.0, 0.0, 0.0),
            middle: 0.0,
            q: *q,
            steps: 0,
        }
    }

    /// One Newton step: `Some` balanced posture once the residual is below the tolerance
    /// (the iterate is then the answer's configuration, unchanged), `None` while it is not,
    /// an error for a singular Jacobian or when the iteration cap has passed.
    pub fn step(&mut self, model: &BipedModel) -> Result<Option<BalancedPosture>, PostureError> {
        let k = Kinematics::at_rest(&self.q);
        let outputs = PostureMotion::new(model, &k);
        let foot = model.swing_foot(&k);
        let com = model.center_of_mass_motion(&k);
        if self.steps == 0 {
            // The first iterate is the feet's own configuration.
            self.held_pose = foot.pose;
            self.middle = support_middle_of(model, self.q[index::PX], foot.pose.x);
        }
        let mut r = SVector::<f64, JOINTS>::zeros();
        let mut j = SMatrix::<f64, JOINTS, JOINTS>::zeros();
        r[0] = outputs.value[1] - self.posture.hip_height;
        r[1] = outputs.value[2] - self.posture.torso;
        r[5] = com.position.x - self.middle;
        for c in 0..JOINTS {
            let column = index::JOINT_START + c;
            j[(0, c)] = outputs.jacobian[(1, column)];
            j[(1, c)] = outputs.jacobian[(2, column)];
            j[(5, c)] = com.jacobian[(0, column)];
        }
        for i in 0..3 {
            r[2 + i] = foot.pose[i] - self.held_pose[i];
            for c in 0..JOINTS {
                j[(2 + i, c)] = foot.jacobian[(i, index::JOINT_START + c)];
            }
        }
        let residual = r.amax();
        if residual < NEWTON_TOLERANCE {
            return Ok(Some(BalancedPosture {
                posture: Posture {
                    hip_ahead: outputs.value[0],
                    ..self.posture
                },
                q: self.q,
                residual: r[5],
            }));
        }
        if self.steps >= NEWTON_ITERATIONS {
            return Err(PostureError::NotConverged { residual });
        }
        self.steps += 1;
        let mut work = [0.0; JOINTS * JOINTS];
        if !crate::dense::invert(j.as_mut_slice(), &mut work, JOINTS) {
            return Err(PostureError::Singular);
        }
        let step = j * r;
        for (i, s) in step.iter().enumerate() {
            self.q[index::JOINT_START + i] -= s;
        }
        Ok(None)
    }
}
