//! Kinematics and rigid-body dynamics of the planar biped in extended coordinates
//! (`docs/conventions.md`): q = (p_x, p_z, θ_sf, θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa).
//!
//! Owns forward kinematics, Jacobians and J̇q̇ of every point, D(q), H(q, q̇), the energies,
//! the stance-foot-held dynamics and the plastic impact with relabelling. It knows nothing
//! about control; outputs for the controller are in [`super::outputs`].
//!
//! # Method
//!
//! Every link k has an absolute angle φ_k = a_kᵀq (a_k a constant 0/±1 row) and every
//! point of the robot is the stance ankle plus a sum of link vectors R(φ_k)v_k fixed in
//! the links' frames. So a point's Jacobian is [I₂ on (p_x, p_z)] + Σ perp(R(φ_k)v_k) a_kᵀ
//! and J̇q̇ = −Σ R(φ_k)v_k φ̇_k², both exact. The equations of motion are Newton–Euler
//! projected on q: D = Σ m J_cᵀJ_c + I a aᵀ and H = Σ m J_cᵀ(J̇_c q̇) + m g J_{c,z}ᵀ, which
//! equals Lagrange's D q̈ + H for a planar chain (no gyroscopic term in the plane). The
//! tests check both against finite differences of the energies computed from positions
//! alone.

use core::fmt;

use nalgebra::{Cholesky, Const, SMatrix, SVector, Vector2, Vector3};

use super::parameters::{BipedParameters, Foot, LegLink, Torso};
use crate::ParameterError;

/// Number of extended coordinates.
pub const DOF: usize = 9;
/// Number of actuated joints.
pub const JOINTS: usize = 6;
/// Extended configuration or velocity.
pub type Coordinates = SVector<f64, DOF>;
/// Joint torques (θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa order).
pub type Torques = SVector<f64, JOINTS>;

/// The ground's wrench on the stance foot, conjugate to h(q) = (p_x, p_z, θ_sf): it acts
/// on the dynamics as J_hᵀ(F^fx, F^fz, F^my).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactWrench {
    /// F^fx, horizontal force, N (positive forward).
    pub horizontal: f64,
    /// F^fz, vertical force, N (positive pushes the foot up: a compressive contact).
    pub vertical: f64,
    /// F^my, moment about the ankle axis, N·m (counter-clockwise positive).
    pub moment: f64,
}

impl ContactWrench {
    /// From (F^fx, F^fz, F^my), the order of h(q).
    #[must_use]
    pub fn from_constraint_order(v: &Vector3<f64>) -> Self {
        Self {
            horizontal: v.x,
            vertical: v.y,
            moment: v.z,
        }
    }

    /// Centre of pressure on the sole, m ahead of the ankle: the ground force's moment
    /// about the ankle is (x_cop)F^fz + (ankle height)F^fx. `None` without contact force.
    #[must_use]
    pub fn center_of_pressure(&self, ankle_height: f64) -> Option<f64> {
        if self.vertical > 0.0 {
            Some((self.moment - ankle_height * self.horizontal) / self.vertical)
        } else {
            None
        }
    }

    /// The same wrench as (F^fx, F^fz, F^my), the order of h(q) and of the QP's wrench
    /// variables.
    #[must_use]
    pub fn constraint_order(&self) -> Vector3<f64> {
        Vector3::new(self.horizontal, self.vertical, self.moment)
    }
}

/// Indices of the extended coordinates.
pub mod index {
    /// Stance ankle x.
    pub const PX: usize = 0;
    /// Stance ankle z.
    pub const PZ: usize = 1;
    /// Stance foot angle.
    pub const SF: usize = 2;
    /// Stance ankle.
    pub const SA: usize = 3;
    /// Stance knee.
    pub const SK: usize = 4;
    /// Stance hip.
    pub const SH: usize = 5;
    /// Non-stance hip.
    pub const NSH: usize = 6;
    /// Non-stance knee.
    pub const NSK: usize = 7;
    /// Non-stance ankle.
    pub const NSA: usize = 8;
    /// First joint coordinate: q[JOINT_START..] are the six actuated joints.
    pub const JOINT_START: usize = 3;
}

/// The seven links, in the order of their absolute angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Link {
    /// φ_sf = θ_sf.
    StanceFoot = 0,
    /// φ_sc = φ_sf + θ_sa.
    StanceCalf = 1,
    /// φ_st = φ_sc + θ_sk.
    StanceThigh = 2,
    /// φ_tor = φ_st + θ_sh.
    Torso = 3,
    /// φ_nst = φ_tor − θ_nsh.
    SwingThigh = 4,
    /// φ_nsc = φ_nst − θ_nsk.
    SwingCalf = 5,
    /// φ_nsf = φ_nsc − θ_nsa.
    SwingFoot = 6,
}

const LINKS: usize = 7;

impl Link {
    /// Every link, in order.
    pub const ALL: [Link; LINKS] = [
        Link::StanceFoot,
        Link::StanceCalf,
        Link::StanceThigh,
        Link::Torso,
        Link::SwingThigh,
        Link::SwingCalf,
        Link::SwingFoot,
    ];

    /// The link's position in [`Link::ALL`]; below 7 by construction, so indexing a
    /// per-link array with it never fails.
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// a_k with φ_k = a_kᵀ q.
    #[must_use]
    pub const fn angle_map(self) -> [f64; DOF] {
        // φ_k sums θ_sf and the joints up the chain; the swing leg's joints enter with a minus
        // sign (docs/conventions.md).
        const MAP: [[f64; DOF]; LINKS] = [
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, -1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, -1.0, -1.0, 0.0],
            [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, -1.0, -1.0, -1.0],
        ];
        MAP[self as usize]
    }

    /// How many leading coordinates φ_k depends on: (p_x, p_z) for its position, θ_sf and
    /// the joints up to this link for its angle.
    const fn coordinates_used(self) -> usize {
        self as usize + 3
    }
}

/// φ_k = a_kᵀ v for a configuration or a velocity.
fn link_angle(link: Link, v: &Coordinates) -> f64 {
    link.angle_map()
        .iter()
        .zip(v.iter())
        .map(|(a, x)| a * x)
        .sum()
}

/// The trigonometry of one configuration and the link rates of one velocity, computed once
/// per tick and shared by every model function: a tick evaluates each link's sine and
/// cosine once, however many Jacobians it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    q: Coordinates,
    qd: Coordinates,
    angle: [f64; LINKS],
    rate: [f64; LINKS],
    cos: [f64; LINKS],
    sin: [f64; LINKS],
}

impl Kinematics {
    /// The snapshot of state (q, q̇).
    #[must_use]
    pub fn new(q: &Coordinates, qd: &Coordinates) -> Self {
        let angle = Link::ALL.map(|link| link_angle(link, q));
        Self {
            q: *q,
            qd: *qd,
            angle,
            rate: Link::ALL.map(|link| link_angle(link, qd)),
            cos: angle.map(libm::cos),
            sin: angle.map(libm::sin),
        }
    }

    /// The snapshot of configuration q at rest (for positions and D(q) alone).
    #[must_use]
    pub fn at_rest(q: &Coordinates) -> Self {
        Self::new(q, &Coordinates::zeros())
    }

    /// q.
    #[must_use]
    pub fn q(&self) -> &Coordinates {
        &self.q
    }

    /// q̇.
    #[must_use]
    pub fn qd(&self) -> &Coordinates {
        &self.qd
    }

    /// Absolute angle φ of `link`.
    #[must_use]
    pub fn link_angle(&self, link: Link) -> f64 {
        self.angle[link.index()]
    }

    /// Whether q and q̇ are finite (the angles and trigonometry then are too).
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qd.iter()).all(|v| v.is_finite())
    }

    /// R(φ_k)·(forward, up).
    fn rotate(&self, link: Link, v: [f64; 2]) -> [f64; 2] {
        let (c, s) = (self.cos[link.index()], self.sin[link.index()]);
        [c * v[0] - s * v[1], s * v[0] + c * v[1]]
    }
}

/// A point fixed in the robot: the stance ankle plus link vectors (forward, up) in the
/// frames of the listed links.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ChainPoint {
    terms: [(Link, [f64; 2]); LINKS],
    len: usize,
}

impl ChainPoint {
    const ANKLE: Self = Self {
        terms: [(Link::StanceFoot, [0.0; 2]); LINKS],
        len: 0,
    };

    fn then(mut self, link: Link, forward: f64, up: f64) -> Self {
        if let Some(slot) = self.terms.get_mut(self.len) {
            *slot = (link, [forward, up]);
            self.len += 1;
        }
        self
    }

    fn terms(&self) -> &[(Link, [f64; 2])] {
        self.terms.get(..self.len).unwrap_or(&[])
    }
}

/// A point's position, Jacobian and J̇q̇.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMotion {
    /// (x, z).
    pub position: Vector2<f64>,
    /// ∂(x, z)/∂q.
    pub jacobian: SMatrix<f64, 2, DOF>,
    /// J̇q̇.
    pub bias: Vector2<f64>,
}

impl PointMotion {
    /// Velocity J q̇.
    #[must_use]
    pub fn velocity(&self, qd: &Coordinates) -> Vector2<f64> {
        self.jacobian * qd
    }
}

fn point_position(k: &Kinematics, point: &ChainPoint) -> Vector2<f64> {
    let mut p = Vector2::new(k.q[index::PX], k.q[index::PZ]);
    for &(link, v) in point.terms() {
        let r = k.rotate(link, v);
        p.x += r[0];
        p.y += r[1];
    }
    p
}

fn point_motion(k: &Kinematics, point: &ChainPoint) -> PointMotion {
    let mut position = Vector2::new(k.q[index::PX], k.q[index::PZ]);
    let mut jacobian = SMatrix::<f64, 2, DOF>::zeros();
    jacobian[(0, index::PX)] = 1.0;
    jacobian[(1, index::PZ)] = 1.0;
    let mut bias = Vector2::zeros();
    for &(link, v) in point.terms() {
        let r = k.rotate(link, v);
        position.x += r[0];
        position.y += r[1];
        // ∂(R v)/∂φ = perp(R v) = (−r_z, r_x), spread over the coordinates φ depends on.
        for (j, a) in link.angle_map().into_iter().enumerate() {
            if a != 0.0 {
                jacobian[(0, j)] -= r[1] * a;
                jacobian[(1, j)] += r[0] * a;
            }
        }
        let rate = k.rate[link.index()];
        bias.x -= r[0] * rate * rate;
        bias.y -= r[1] * rate * rate;
    }
    PointMotion {
        position,
        jacobian,
        bias,
    }
}

/// A rigid body of the model: its mass, inertia, link and centre of mass.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Body {
    mass: f64,
    inertia: f64,
    link: Link,
    com: ChainPoint,
}

/// Points of one foot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootPoints {
    /// Ankle axis.
    pub ankle: Vector2<f64>,
    /// Heel (sole, back edge).
    pub heel: Vector2<f64>,
    /// Toe (sole, front edge).
    pub toe: Vector2<f64>,
    /// Absolute foot angle (0 flat).
    pub angle: f64,
}

/// Positions of every joint and foot point at one configuration, for drawing and checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Skeleton {
    /// Stance foot.
    pub stance_foot: FootPoints,
    /// Stance knee.
    pub stance_knee: Vector2<f64>,
    /// Hip.
    pub hip: Vector2<f64>,
    /// End of the torso's centre-of-mass offset (a point on the torso axis).
    pub torso_com: Vector2<f64>,
    /// Swing knee.
    pub swing_knee: Vector2<f64>,
    /// Swing foot.
    pub swing_foot: FootPoints,
    /// Whole-robot centre of mass.
    pub center_of_mass: Vector2<f64>,
}

/// The swing foot's pose (ankle x, ankle z, angle), its Jacobian and J̇q̇: the three
/// constraints of a flat foot on the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingFootMotion {
    /// (x, z, φ_nsf).
    pub pose: Vector3<f64>,
    /// ∂pose/∂q.
    pub jacobian: SMatrix<f64, 3, DOF>,
    /// J̇q̇.
    pub bias: Vector3<f64>,
}

/// Why the dynamics could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// q, q̇ or the torques hold NaN or infinity.
    NonFinite,
    /// The inertia matrix (or its constrained block) is not numerically positive definite.
    SingularInertia,
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite => write!(f, "state or torques are not finite"),
            Self::SingularInertia => write!(f, "inertia matrix is not positive definite"),
        }
    }
}

impl core::error::Error for DynamicsError {}

/// D(q) and H(q, q̇) of D q̈ + H = B u + J_hᵀ F, in extended coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquationsOfMotion {
    /// The inertia matrix D(q), symmetric positive definite.
    pub mass_matrix: SMatrix<f64, DOF, DOF>,
    /// H(q, q̇): Coriolis, centrifugal and gravity terms.
    pub bias_forces: Coordinates,
}

/// Accelerations and contact wrench with the stance foot held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstrainedDynamics {
    /// q̈ (its first three entries are zero: the stance foot does not move).
    pub acceleration: Coordinates,
    /// The ground's force and moment on the stance foot.
    pub wrench: ContactWrench,
}

/// The result of a swing-foot impact, before and after relabelling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impact {
    /// Velocity just after impact in the old labelling (swing foot at rest).
    pub velocity_after: Coordinates,
    /// The impulse (Λ_x, Λ_z, Λ_φ) the ground applies to the swing foot.
    pub impulse: Vector3<f64>,
    /// Configuration relabelled: the old swing foot is the new stance foot.
    pub q: Coordinates,
    /// Velocity relabelled.
    pub qd: Coordinates,
}

/// The planar biped: parameters turned into bodies and points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BipedModel {
    parameters: BipedParameters,
    bodies: [Body; LINKS],
    stance_heel: ChainPoint,
    stance_toe: ChainPoint,
    stance_knee: ChainPoint,
    hip: ChainPoint,
    swing_knee: ChainPoint,
    swing_ankle: ChainPoint,
    swing_heel: ChainPoint,
    swing_toe: ChainPoint,
}

impl BipedModel {
    /// All zero: the storage of a controller not yet set up (`WalkingController::UNSET`),
    /// never evaluated.
    pub(crate) const UNSET: Self = {
        let link = LegLink {
            mass: 0.0,
            length: 0.0,
            com_from_lower_joint: 0.0,
            inertia: 0.0,
        };
        let point = ChainPoint::ANKLE;
        let body = Body {
            mass: 0.0,
            inertia: 0.0,
            link: Link::StanceFoot,
            com: point,
        };
        Self {
            parameters: BipedParameters {
                foot: Foot {
                    mass: 0.0,
                    toe: 0.0,
                    heel: 0.0,
                    ankle_height: 0.0,
                    com_forward: 0.0,
                    com_below_ankle: 0.0,
                    inertia: 0.0,
                },
                calf: link,
                thigh: link,
                torso: Torso {
                    mass: 0.0,
                    com_above_hip: 0.0,
                    inertia: 0.0,
                },
                gravity: 0.0,
            },
            bodies: [body; LINKS],
            stance_heel: point,
            stance_toe: point,
            stance_knee: point,
            hip: point,
            swing_knee: point,
            swing_ankle: point,
            swing_heel: point,
            swing_toe: point,
        }
    };

    /// Validates `parameters` and builds the model.
    pub fn new(parameters: BipedParameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        let BipedParameters {
            foot,
            calf,
            thigh,
            torso,
            ..
        } = parameters;
        let (lc, lt) = (calf.length, thigh.length);
        let ankle = ChainPoint::ANKLE;
        let stance_knee = ankle.then(Link::StanceCalf, 0.0, lc);
        let hip = stance_knee.then(Link::StanceThigh, 0.0, lt);
        let swing_knee = hip.then(Link::SwingThigh, 0.0, -lt);
        let swing_ankle = swing_knee.then(Link::SwingCalf, 0.0, -lc);
        let sole = -foot.ankle_height;
        let body = |mass, inertia, link: Link, com| Body {
            mass,
            inertia,
            link,
            com,
        };
        let bodies = [
            body(
                foot.mass,
                foot.inertia,
                Link::StanceFoot,
                ankle.then(Link::StanceFoot, foot.com_forward, -foot.com_below_ankle),
            ),
            body(
                calf.mass,
                calf.inertia,
                Link::StanceCalf,
                ankle.then(Link::StanceCalf, 0.0, calf.com_from_lower_joint),
            ),
            body(
                thigh.mass,
                thigh.inertia,
                Link::StanceThigh,
                stance_knee.then(Link::StanceThigh, 0.0, thigh.com_from_lower_joint),
            ),
            body(
                torso.mass,
                torso.inertia,
                Link::Torso,
                hip.then(Link::Torso, 0.0, torso.com_above_hip),
            ),
            body(
                thigh.mass,
                thigh.inertia,
                Link::SwingThigh,
                hip.then(Link::SwingThigh, 0.0, -(lt - thigh.com_from_lower_joint)),
            ),
            body(
                calf.mass,
                calf.inertia,
                Link::SwingCalf,
                swing_knee.then(Link::SwingCalf, 0.0, -(lc - calf.com_from_lower_joint)),
            ),
            body(
                foot.mass,
                foot.inertia,
                Link::SwingFoot,
                swing_ankle.then(Link::SwingFoot, foot.com_forward, -foot.com_below_ankle),
            ),
        ];
        Ok(Self {
            parameters,
            bodies,
            stance_heel: ankle.then(Link::StanceFoot, -foot.heel, sole),
            stance_toe: ankle.then(Link::StanceFoot, foot.toe, sole),
            stance_knee,
            hip,
            swing_knee,
            swing_ankle,
            swing_heel: swing_ankle.then(Link::SwingFoot, -foot.heel, sole),
            swing_toe: swing_ankle.then(Link::SwingFoot, foot.toe, sole),
        })
    }

    /// The parameters the model was built from.
    #[must_use]
    pub fn parameters(&self) -> &BipedParameters {
        &self.parameters
    }

    /// Every joint and foot point.
    #[must_use]
    pub fn skeleton(&self, k: &Kinematics) -> Skeleton {
        let at = |point: &ChainPoint| point_position(k, point);
        let foot = |ankle: Vector2<f64>, heel, toe, link: Link| FootPoints {
            ankle,
            heel: at(heel),
            toe: at(toe),
            angle: k.link_angle(link),
        };
        Skeleton {
            stance_foot: foot(
                at(&ChainPoint::ANKLE),
                &self.stance_heel,
                &self.stance_toe,
                Link::StanceFoot,
            ),
            stance_knee: at(&self.stance_knee),
            hip: at(&self.hip),
            torso_com: at(&self.bodies[Link::Torso.index()].com),
            swing_knee: at(&self.swing_knee),
            swing_foot: foot(
                at(&self.swing_ankle),
                &self.swing_heel,
                &self.swing_toe,
                Link::SwingFoot,
            ),
            center_of_mass: self.center_of_mass(k),
        }
    }

    /// The whole robot's centre of mass.
    #[must_use]
    pub fn center_of_mass(&self, k: &Kinematics) -> Vector2<f64> {
        let weighted = self.bodies.iter().fold(Vector2::zeros(), |sum, b| {
            sum + point_position(k, &b.com) * b.mass
        });
        weighted / self.parameters.total_mass()
    }

    /// Position, Jacobian and J̇q̇ of the whole robot's centre of mass: the bodies' motions
    /// weighted by their masses.
    #[must_use]
    pub fn center_of_mass_motion(&self, k: &Kinematics) -> PointMotion {
        let total = self.parameters.total_mass();
        let mut com = PointMotion {
            position: Vector2::zeros(),
            jacobian: SMatrix::zeros(),
            bias: Vector2::zeros(),
        };
        for b in &self.bodies {
            let m = point_motion(k, &b.com);
            let w = b.mass / total;
            com.position += m.position * w;
            com.jacobian += m.jacobian * w;
            com.bias += m.bias * w;
        }
        com
    }

    /// Position, Jacobian and J̇q̇ of the hip.
    #[must_use]
    pub fn hip_motion(&self, k: &Kinematics) -> PointMotion {
        point_motion(k, &self.hip)
    }

    /// The swing sole's heel and toe, positions only (what the domain check needs, without
    /// the rest of the [`Skeleton`]).
    #[must_use]
    pub fn swing_sole(&self, k: &Kinematics) -> [Vector2<f64>; 2] {
        [
            point_position(k, &self.swing_heel),
            point_position(k, &self.swing_toe),
        ]
    }

    /// Position, Jacobian and J̇q̇ of the torso's centre of mass (where a push lands).
    #[must_use]
    pub fn torso_com_motion(&self, k: &Kinematics) -> PointMotion {
        point_motion(k, &self.bodies[Link::Torso.index()].com)
    }

    /// Position, Jacobian and J̇q̇ of the swing heel and toe.
    #[must_use]
    pub fn swing_heel_toe(&self, k: &Kinematics) -> [PointMotion; 2] {
        [
            point_motion(k, &self.swing_heel),
            point_motion(k, &self.swing_toe),
        ]
    }

    /// Swing ankle pose (x, z, φ_nsf), its Jacobian and J̇q̇.
    #[must_use]
    pub fn swing_foot(&self, k: &Kinematics) -> SwingFootMotion {
        let ankle = point_motion(k, &self.swing_ankle);
        let mut jacobian = SMatrix::<f64, 3, DOF>::zeros();
        jacobian.fixed_rows_mut::<2>(0).copy_from(&ankle.jacobian);
        for (j, a) in Link::SwingFoot.angle_map().into_iter().enumerate() {
            jacobian[(2, j)] = a;
        }
        SwingFootMotion {
            pose: Vector3::new(
                ankle.position.x,
                ankle.position.y,
                k.link_angle(Link::SwingFoot),
            ),
            jacobian,
            bias: Vector3::new(ankle.bias.x, ankle.bias.y, 0.0),
        }
    }

    /// D(q) and H(q, q̇) together, from one Jacobian and J̇q̇ per body.
    // Always inlined: the control tick then builds D and H in place (out of line, once the
    // impact is a second caller in the image, the copies cost the tick about 500 of its
    // 82,000 instructions on the Cortex-M7).
    #[inline(always)]
    #[must_use]
    pub fn equations_of_motion(&self, k: &Kinematics) -> EquationsOfMotion {
        let g = self.parameters.gravity;
        let mut d = SMatrix::<f64, DOF, DOF>::zeros();
        let mut h = Coordinates::zeros();
        for body in &self.bodies {
            let motion = point_motion(k, &body.com);
            let j = &motion.jacobian;
            // A body on link k depends on the first k + 3 coordinates only: accumulate that
            // block's upper triangle. (The bound is at most DOF by construction; `min` lets
            // the compiler see it, so no bounds check survives.)
            let used = body.link.coordinates_used().min(DOF);
            let angle_row = body.link.angle_map();
            for r in 0..used {
                for c in r..used {
                    let translational = j[(0, r)] * j[(0, c)] + j[(1, r)] * j[(1, c)];
                    d[(r, c)] +=
                        body.mass * translational + body.inertia * angle_row[r] * angle_row[c];
                }
            }
            let force = (motion.bias + Vector2::new(0.0, g)) * body.mass;
            h += j.transpose() * force;
        }
        d.fill_lower_triangle_with_upper_triangle();
        EquationsOfMotion {
            mass_matrix: d,
            bias_forces: h,
        }
    }

    /// The inertia matrix D(q).
    #[must_use]
    pub fn mass_matrix(&self, k: &Kinematics) -> SMatrix<f64, DOF, DOF> {
        self.equations_of_motion(k).mass_matrix
    }

    /// H(q, q̇): Coriolis, centrifugal and gravity terms of D q̈ + H = Bu + J_hᵀF.
    #[must_use]
    pub fn bias_forces(&self, k: &Kinematics) -> Coordinates {
        self.equations_of_motion(k).bias_forces
    }

    /// Kinetic energy ½q̇ᵀD(q)q̇.
    #[must_use]
    pub fn kinetic_energy(&self, k: &Kinematics) -> f64 {
        0.5 * k.qd.dot(&(self.mass_matrix(k) * k.qd))
    }

    /// Potential energy Σ m g z_c (zero at z = 0).
    #[must_use]
    pub fn potential_energy(&self, k: &Kinematics) -> f64 {
        self.parameters.total_mass() * self.parameters.gravity * self.center_of_mass(k).y
    }

    /// Unconstrained (flying) dynamics: q̈ = D⁻¹(Bu − H).
    pub fn free_dynamics(
        &self,
        k: &Kinematics,
        torques: &Torques,
    ) -> Result<Coordinates, DynamicsError> {
        check_finite(k, torques)?;
        let eom = self.equations_of_motion(k);
        let mut rhs = -eom.bias_forces;
        let mut joint_rows = rhs.fixed_rows_mut::<JOINTS>(index::JOINT_START);
        joint_rows += torques;
        let cholesky = Cholesky::new(eom.mass_matrix).ok_or(DynamicsError::SingularInertia)?;
        Ok(cholesky.solve(&rhs))
    }

    /// Dynamics with the stance foot held (h(q) = const, J_h = [I₃ 0], J̇_h = 0): the
    /// joints obey D₂₂θ̈ = u − H₂ and the ground supplies (F^fx, F^fz, F^my) = D₁₂θ̈ + H₁.
    pub fn constrained_dynamics(
        &self,
        k: &Kinematics,
        torques: &Torques,
    ) -> Result<ConstrainedDynamics, DynamicsError> {
        self.constrained_dynamics_pushed(k, torques, None)
    }

    /// [`Self::constrained_dynamics`] with an external generalised force τ_ext (e.g. Jᵀf of
    /// a push f on a point) on the right-hand side: D q̈ + H = B u + J_hᵀF + τ_ext, so H
    /// becomes H − τ_ext.
    pub fn constrained_dynamics_pushed(
        &self,
        k: &Kinematics,
        torques: &Torques,
        external: Option<&Coordinates>,
    ) -> Result<ConstrainedDynamics, DynamicsError> {
        check_finite(k, torques)?;
        let EquationsOfMotion {
            mass_matrix: d,
            bias_forces: mut h,
        } = self.equations_of_motion(k);
        if let Some(external) = external {
            if !external.iter().all(|v| v.is_finite()) {
                return Err(DynamicsError::NonFinite);
            }
            h -= external;
        }
        let d22 = d.fixed_view::<JOINTS, JOINTS>(index::JOINT_START, index::JOINT_START);
        let h2 = h.fixed_rows::<JOINTS>(index::JOINT_START);
        let cholesky = Cholesky::<f64, Const<JOINTS>>::new(d22.into_owned())
            .ok_or(DynamicsError::SingularInertia)?;
        let joint_acceleration = cholesky.solve(&(torques - h2));
        let d12 = d.fixed_view::<3, JOINTS>(0, index::JOINT_START);
        let wrench = ContactWrench::from_constraint_order(
            &(d12 * joint_acceleration + h.fixed_rows::<3>(0)),
        );
        let mut acceleration = Coordinates::zeros();
        acceleration
            .fixed_rows_mut::<JOINTS>(index::JOINT_START)
            .copy_from(&joint_acceleration);
        Ok(ConstrainedDynamics {
            acceleration,
            wrench,
        })
    }

    /// Plastic impact of the flat swing foot (3 constraints: ankle x, z and foot angle) on
    /// the extended inertia matrix, then the relabelling Δ of `docs/conventions.md`.
    pub fn impact(&self, k: &Kinematics) -> Result<Impact, DynamicsError> {
        check_finite(k, &Torques::zeros())?;
        let d = self.mass_matrix(k);
        let cholesky = Cholesky::new(d).ok_or(DynamicsError::SingularInertia)?;
        let foot = self.swing_foot(k);
        let jt = foot.jacobian.transpose();
        let d_inv_jt = cholesky.solve(&jt);
        Self::impact_through(k, &foot, &d_inv_jt)
    }

    /// [`Self::impact`] with D⁻¹ given (`inverse`, in `k`'s labelling) instead of built from
    /// `k`: D⁻¹J_swᵀ is one product, and no mass matrix is built or factored. With the D⁻¹
    /// of a nearby configuration (the last tick's) it is the impact map to first order in
    /// the difference.
    pub fn impact_with_inverse_inertia(
        &self,
        k: &Kinematics,
        inverse: &SMatrix<f64, DOF, DOF>,
    ) -> Result<Impact, DynamicsError> {
        check_finite(k, &Torques::zeros())?;
        if !inverse.iter().all(|v| v.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        let foot = self.swing_foot(k);
        let d_inv_jt = inverse * foot.jacobian.transpose();
        Self::impact_through(k, &foot, &d_inv_jt)
    }

    /// The impulse, the velocity after it and the relabelling, from D⁻¹J_swᵀ.
    fn impact_through(
        k: &Kinematics,
        foot: &SwingFootMotion,
        d_inv_jt: &SMatrix<f64, DOF, 3>,
    ) -> Result<Impact, DynamicsError> {
        let d_inv_jt = *d_inv_jt;
        let schur = foot.jacobian * d_inv_jt;
        let schur = Cholesky::new(schur).ok_or(DynamicsError::SingularInertia)?;
        let impulse = schur.solve(&(-(foot.jacobian * k.qd)));
        let velocity_after = k.qd + d_inv_jt * impulse;

        let relabel = |values: &Coordinates, pose: Vector3<f64>| {
            let mut out = relabel_joints(values);
            out[index::PX] = pose.x;
            out[index::PZ] = pose.y;
            out[index::SF] = pose.z;
            out
        };
        let foot_rate = foot.jacobian * velocity_after;
        Ok(Impact {
            velocity_after,
            impulse,
            q: relabel(&k.q, foot.pose),
            qd: relabel(&velocity_after, foot_rate),
        })
    }
}

/// B = [0₃ₓ₆; I₆]: the six motors drive the six joints directly.
#[must_use]
pub fn actuation_matrix() -> SMatrix<f64, DOF, JOINTS> {
    SMatrix::from_fn(|r, c| {
        if r == index::JOINT_START + c {
            1.0
        } else {
            0.0
        }
    })
}

/// J_h = [I₃ 0], the Jacobian of the stance-foot constraint h(q) = (p_x, p_z, θ_sf) − h₀.
/// It is constant, so J̇_h q̇ = 0.
#[must_use]
pub fn stance_constraint_jacobian() -> SMatrix<f64, 3, DOF> {
    SMatrix::from_fn(|r, c| if r == c { 1.0 } else { 0.0 })
}

/// (new index, old index) of the joint permutation at impact.
const RELABEL: [(usize, usize); JOINTS] = [
    (index::SA, index::NSA),
    (index::SK, index::NSK),
    (index::SH, index::NSH),
    (index::NSH, index::SH),
    (index::NSK, index::SK),
    (index::NSA, index::SA),
];

/// Applies the joint relabelling of `docs/conventions.md` to q (the stance-foot pose is left as
/// it is): an involution, so applying it twice is the identity.
#[must_use]
pub fn relabel_joints(q: &Coordinates) -> Coordinates {
    let mut out = *q;
    for (new, old) in RELABEL {
        out[new] = q[old];
    }
    out
}

/// The joint torques in the other labelling: the same motors, each torque moved to its
/// joint's index after an impact swaps the legs ([`relabel_joints`] on the joint entries, so
/// also an involution).
#[must_use]
pub fn relabel_torques(u: &Torques) -> Torques {
    let mut joints = Coordinates::zeros();
    joints
        .fixed_rows_mut::<JOINTS>(index::JOINT_START)
        .copy_from(u);
    relabel_joints(&joints)
        .fixed_rows::<JOINTS>(index::JOINT_START)
        .into_owned()
}

fn check_finite(k: &Kinematics, torques: &Torques) -> Result<(), DynamicsError> {
    if k.is_finite() && torques.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(DynamicsError::NonFinite)
    }
}
