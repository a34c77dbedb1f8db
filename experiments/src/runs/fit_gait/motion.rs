//! The perfect-tracking motion of a gait on the controller's model, and everything
//! physical that follows from it: torques, ground wrench, centre of pressure, friction,
//! swing heights, the guard, the impact, and the one-dimensional step-to-step map.
//!
//! Owns the motion and its physics; it owns no dynamics. With the stance foot flat
//! (θ_sf = 0) the six linear outputs of [`WalkingOutputs`] are linear in the six joints,
//! y = Y θ, in the order of [`output`]: (δp_hip, θ_sk, θ_nsk, δm_nsl, θ_tor, θ_nsf).
//! Perfect tracking of a [`Gait`] from the start hip position p₀ means δp_hip = p₀ + vτ
//! and y₂ = y_d(τ), so
//!
//! θ(τ) = Y⁻¹(p₀ + vτ, y_d(τ)),  dθ/dτ = Y⁻¹(v, y_d′(τ)),  d²θ/dτ² = Y⁻¹(0, y_d″(τ)),
//!
//! with y_d from the controller's [`CanonicalWalkingFunction`]s. The path in τ is that
//! of the hybrid zero dynamics; its timing τ(t) is that of the hip-velocity transient
//! after each impact ([`Timing`]: partial zero dynamics). The torques are the model's
//! inverse dynamics u = (D q̈ + H)_joints with D and H from
//! [`BipedModel::equations_of_motion`]; the ground wrench and the accelerations those
//! torques produce come from [`BipedModel::constrained_dynamics`] (the residual against
//! the demanded q̈ is kept as a self-check); the impact is [`BipedModel::impact`].
//!
//! [`CanonicalWalkingFunction`]: controller::walking::CanonicalWalkingFunction

use controller::biped::{
    BipedModel, ContactWrench, Coordinates, Impact, JOINTS, Kinematics, OutputVector, Torques,
    WalkingOutputs, index, output, relabel_torques,
};
use controller::nalgebra::SMatrix;
use controller::walking::Gait;
use controller::walking::desired::RELATIVE_DEGREE_TWO;

/// The joint block Y of the output matrix (6×6).
pub type OutputBlock = SMatrix<f64, JOINTS, JOINTS>;

/// The model with its outputs' joint block and foot geometry.
#[derive(Clone, Debug)]
pub struct Motion {
    /// The controller's model.
    pub model: BipedModel,
    /// The controller's outputs y = C q.
    pub outputs: WalkingOutputs,
    /// Y⁻¹, the inverse of C's joint columns.
    y_inverse: OutputBlock,
    /// Ankle above the sole, m.
    pub ankle_height: f64,
    /// Heel behind the ankle, m.
    pub heel: f64,
    /// Toe ahead of the ankle, m.
    pub toe: f64,
}

/// One instant of the perfect-tracking motion with its physics.
#[derive(Clone, Copy, Debug)]
pub struct Instant {
    /// Time since the step began, s.
    pub t: f64,
    /// τ at that time, s.
    pub tau: f64,
    /// q.
    pub q: Coordinates,
    /// q̇.
    pub qd: Coordinates,
    /// q̈.
    pub qdd: Coordinates,
    /// Inverse-dynamics torques (θ_sa … θ_nsa), N·m.
    pub torques: Torques,
    /// Ground wrench on the stance foot.
    pub wrench: ContactWrench,
    /// Centre of pressure ahead of the stance ankle, m (NaN without a normal force).
    pub cop: f64,
    /// Swing heel and toe heights above the ground, m.
    pub heel_height: f64,
    /// See `heel_height`.
    pub toe_height: f64,
    /// Swing heel and toe ahead of the stance ankle, m.
    pub heel_ahead: f64,
    /// See `heel_ahead`.
    pub toe_ahead: f64,
    /// h_R, m.
    pub h_r: f64,
    /// ḣ_R, m/s.
    pub h_r_rate: f64,
    /// x_foot, the swing ankle ahead of the stance ankle, m.
    pub x_foot: f64,
    /// Hip height above the ground, m.
    pub hip_height: f64,
    /// Height of the torso's centre of mass, m.
    pub torso_height: f64,
    /// max |q̈ of `constrained_dynamics(u)` − q̈ demanded| (a self-check, rad/s²).
    pub residual: f64,
}

/// The impact at the guard and what it leads to.
#[derive(Clone, Copy, Debug)]
pub struct ImpactAnalysis {
    /// The model's impact (velocities, impulse, relabelled state).
    pub impact: Impact,
    /// Impulse (Λx, Λz, Λφ), N·s and N·m·s.
    pub impulse: [f64; 3],
    /// Impulsive centre of pressure ahead of the landing ankle, (Λφ − h_a Λx)/Λz, m.
    pub cop: f64,
    /// Vertical velocity of the old stance heel just after the impact, m/s.
    pub liftoff_heel_rate: f64,
    /// Vertical velocity of the old stance toe just after the impact, m/s.
    pub liftoff_toe_rate: f64,
    /// Vertical acceleration of the old stance heel just after the impact under the
    /// pre-impact torques relabelled (what the motors apply until the controller's first
    /// post-impact torques arrive: a tick late with one tick of delay), m/s².
    pub stale_heel_acceleration: f64,
    /// The same for the old stance toe, m/s².
    pub stale_toe_acceleration: f64,
    /// The ground wrench on the new stance foot just after the impact under those torques.
    pub stale_wrench: ContactWrench,
    /// Its centre of pressure ahead of the new stance ankle, m (NaN without a normal
    /// force).
    pub stale_cop: f64,
    /// y₂(q⁺) − y_d(0) in the order (sk, nsk, nsl, tor, nsf), rad.
    pub position_error: [f64; RELATIVE_DEGREE_TWO],
    /// ẏ₂(q⁺, q̇⁺) − y_d′(0) τ̇⁺ in the same order, rad/s (τ̇⁺ = δṗ_hip⁺/v_hip).
    pub rate_error: [f64; RELATIVE_DEGREE_TWO],
    /// δṗ_hip(q̇⁺)/v_hip.
    pub hip_rate_ratio: f64,
    /// δp_hip(q⁺), where the next step starts, m.
    pub next_start: f64,
}

/// A whole perfect-tracking step.
#[derive(Clone, Debug)]
pub struct StepAnalysis {
    /// Start hip position p₀ = δp_hip(q⁺), m.
    pub start: f64,
    /// Duration in time, s.
    pub duration: f64,
    /// Duration in τ (the length of the path), s.
    pub tau_duration: f64,
    /// The hip-velocity transient of the step.
    pub timing: Timing,
    /// Samples uniform in time, first at lift-off, last at the guard.
    pub samples: Vec<Instant>,
    /// The instant at the guard.
    pub touchdown: Instant,
    /// The impact there.
    pub impact: ImpactAnalysis,
    /// Step length (x_foot at touchdown), m.
    pub length: f64,
    /// dP/dp at `start` (P: start hip position ↦ the next step's).
    pub slope: f64,
    /// h_R at the first sample (0 when the start solves the initial-condition problem), m.
    pub start_height: f64,
}

impl StepAnalysis {
    /// A step of `n` + 1 samples whose every value is NaN: the shape of a real one, for
    /// constraints that could not be evaluated.
    #[must_use]
    pub fn undefined(n: usize) -> Self {
        let nan = f64::NAN;
        let q = Coordinates::from_element(nan);
        let instant = Instant {
            t: nan,
            tau: nan,
            q,
            qd: q,
            qdd: q,
            torques: Torques::from_element(nan),
            wrench: ContactWrench {
                horizontal: nan,
                vertical: nan,
                moment: nan,
            },
            cop: nan,
            heel_height: nan,
            toe_height: nan,
            heel_ahead: nan,
            toe_ahead: nan,
            h_r: nan,
            h_r_rate: nan,
            x_foot: nan,
            hip_height: nan,
            torso_height: nan,
            residual: nan,
        };
        let impulse = controller::nalgebra::Vector3::from_element(nan);
        Self {
            start: nan,
            duration: nan,
            tau_duration: nan,
            timing: Timing::IDEAL,
            samples: vec![instant; n.max(2) + 1],
            touchdown: instant,
            impact: ImpactAnalysis {
                impact: Impact {
                    velocity_after: q,
                    impulse,
                    q,
                    qd: q,
                },
                impulse: [nan; 3],
                cop: nan,
                liftoff_heel_rate: nan,
                liftoff_toe_rate: nan,
                stale_heel_acceleration: nan,
                stale_toe_acceleration: nan,
                stale_wrench: instant.wrench,
                stale_cop: nan,
                position_error: [nan; RELATIVE_DEGREE_TWO],
                rate_error: [nan; RELATIVE_DEGREE_TWO],
                hip_rate_ratio: nan,
                next_start: nan,
            },
            length: nan,
            slope: nan,
            start_height: nan,
        }
    }
}

/// Why a step could not be formed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum StepError {
    /// The thesis's initial-condition procedure found no start.
    NoStart,
    /// The swing foot does not lift and come down again within the horizon.
    NoGuard,
    /// The model refused (singular inertia, or a state that is not finite).
    Dynamics,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoStart => write!(f, "the initial-condition procedure found no start"),
            Self::NoGuard => write!(f, "the swing foot does not come down within the horizon"),
            Self::Dynamics => write!(f, "the model's dynamics could not be evaluated"),
        }
    }
}

impl std::error::Error for StepError {}

/// The hip-velocity transient of a step: δṗ_hip(t) = v (1 + (r − 1) e^{−k t}), the
/// relative-degree-one output returning to v_hip at rate k after the impact left it at r v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    /// δṗ_hip⁺/v_hip at the start of the step.
    pub r: f64,
    /// Rate of return, 1/s (0: no transient).
    pub k: f64,
}

impl Timing {
    /// τ = t.
    pub const IDEAL: Self = Self { r: 1.0, k: 0.0 };

    /// (τ, τ̇, τ̈) at t: τ(t) = t + (r − 1)(1 − e^{−kt})/k.
    #[must_use]
    pub fn tau(&self, t: f64) -> (f64, f64, f64) {
        if self.k == 0.0 || self.r == 1.0 {
            return (t, 1.0, 0.0);
        }
        let e = (-self.k * t).exp();
        let d = self.r - 1.0;
        (t + d * (1.0 - e) / self.k, 1.0 + d * e, -self.k * d * e)
    }

    /// The time at which τ(t) = `tau` (Newton; τ̇ > 0 for r > 0).
    #[must_use]
    pub fn time_of(&self, tau: f64) -> f64 {
        let mut t = tau;
        for _ in 0..50 {
            let (x, xd, _) = self.tau(t);
            let step = (x - tau) / xd;
            t -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        t
    }
}

/// Guard search: scan step, s.
const GUARD_SCAN: f64 = 0.002;

/// Halves the interval from `inside` (a condition not yet reached) to `outside` (reached)
/// until its ends are within `tolerance` or after 60 halvings (a long trial step of the
/// search can put 1e-12 s below its times' resolution); returns the end where it is
/// reached.
pub fn bisect(
    mut inside: f64,
    mut outside: f64,
    tolerance: f64,
    reached: impl Fn(f64) -> bool,
) -> f64 {
    for _ in 0..60 {
        if (outside - inside).abs() <= tolerance {
            break;
        }
        let mid = 0.5 * (inside + outside);
        if reached(mid) {
            outside = mid;
        } else {
            inside = mid;
        }
    }
    outside
}

/// How far the swing sole may turn back from its extreme before a level search gives up, m.
const TURNED_BACK: f64 = 0.002;

/// The instant a level search found ([`Motion::level_crossing`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelCrossing {
    /// When h_R reaches the level, or (not reached) when it came nearest, s.
    pub t: f64,
    /// 0 when reached; otherwise by how much the sole missed the level, m.
    pub miss: f64,
}

impl Motion {
    /// The motion of `model`'s outputs. `None` if the outputs' joint block is singular
    /// (it is not for any valid model: the outputs are independent).
    #[must_use]
    pub fn new(model: BipedModel) -> Option<Self> {
        let outputs = WalkingOutputs::new(&model);
        let c = outputs.matrix();
        let y: OutputBlock = c
            .fixed_view::<JOINTS, JOINTS>(0, index::JOINT_START)
            .into_owned();
        let y_inverse = y.try_inverse()?;
        let foot = model.parameters().foot;
        Some(Self {
            model,
            outputs,
            y_inverse,
            ankle_height: foot.ankle_height,
            heel: foot.heel,
            toe: foot.toe,
        })
    }

    fn joints(&self, y: &OutputVector, flat: bool) -> Coordinates {
        let theta = self.y_inverse * y;
        let mut q = Coordinates::zeros();
        q.fixed_rows_mut::<JOINTS>(index::JOINT_START)
            .copy_from(&theta);
        if flat {
            q[index::PZ] = self.ankle_height;
        }
        q
    }

    /// (q, dq/dτ, d²q/dτ²) of perfect tracking at τ from start hip position `p0`, the stance
    /// foot flat at the origin.
    #[must_use]
    pub fn path(&self, gait: &Gait, p0: f64, tau: f64) -> (Coordinates, Coordinates, Coordinates) {
        let d = gait.desired(tau);
        let mut y = OutputVector::zeros();
        let mut dy = OutputVector::zeros();
        let mut ddy = OutputVector::zeros();
        y[output::HIP_POSITION] = p0 + gait.v_hip * tau;
        dy[output::HIP_POSITION] = gait.v_hip;
        for (i, row) in output::RELATIVE_DEGREE_TWO.enumerate() {
            y[row] = d.value[i];
            dy[row] = d.rate[i];
            ddy[row] = d.acceleration[i];
        }
        (
            self.joints(&y, true),
            self.joints(&dy, false),
            self.joints(&ddy, false),
        )
    }

    /// h_R of the perfect-tracking configuration at τ.
    #[must_use]
    pub fn swing_height(&self, gait: &Gait, p0: f64, tau: f64) -> f64 {
        let (q, _, _) = self.path(gait, p0, tau);
        self.model.swing_height(&Kinematics::at_rest(&q)).value
    }

    /// The start hip position by the thesis's initial-condition procedure (section 5,
    /// [`controller::walking::initial::initial_condition`]): δp_hip of its q₀.
    pub fn start_position(&self, gait: &Gait) -> Result<f64, StepError> {
        let ic = controller::walking::initial::initial_condition(&self.model, gait)
            .map_err(|_| StepError::NoStart)?;
        Ok(self.outputs.values(&ic.q)[output::HIP_POSITION])
    }

    /// First downward zero of h_R after the swing foot has risen above 0.1 mm, within
    /// `horizon` s of τ; scanned every 2 ms and bisected to 1e-13 s.
    pub fn guard(&self, gait: &Gait, p0: f64, horizon: f64) -> Result<f64, StepError> {
        let mut lifted = false;
        let mut previous = 0.0;
        let n = (horizon / GUARD_SCAN).ceil() as usize;
        for k in 1..=n {
            let tau = k as f64 * GUARD_SCAN;
            let h = self.swing_height(gait, p0, tau);
            if !lifted {
                lifted = h > 1e-4;
            } else if h < 0.0 {
                // Below the ground, or not a number: the guard's side.
                return Ok(bisect(previous, tau, 1e-13, |mid| {
                    let h = self.swing_height(gait, p0, mid);
                    h < 0.0 || h.is_nan()
                }));
            }
            previous = tau;
        }
        Err(StepError::NoGuard)
    }

    /// The swing heel's and toe's (x, z) from the stance ankle at time `t` of a step from
    /// `p0` timed by `timing` (kinematics only).
    #[must_use]
    pub fn swing_corners(&self, gait: &Gait, p0: f64, timing: &Timing, t: f64) -> [[f64; 2]; 2] {
        let (q, _, _) = self.path(gait, p0, timing.tau(t).0);
        self.model
            .swing_heel_toe(&Kinematics::at_rest(&q))
            .map(|c| [c.position.x, c.position.y])
    }

    /// Where h_R first reaches `level` going from time `from` of a step from `p0` (timed
    /// by `timing`) away from the guard: backwards (before it, the ground higher) for a
    /// level above 0, forwards (after it, past the nominal touchdown, the ground lower)
    /// for one below, at most `horizon` s; scanned every 2 ms and bisected to 1e-12 s (or
    /// 60 halvings).
    /// A sole that turns back before reaching the level (its apex lower, or it bottoms out
    /// above a lower ground) gives the instant of its extreme and by how much it missed.
    #[must_use]
    pub fn level_crossing(
        &self,
        gait: &Gait,
        p0: f64,
        timing: &Timing,
        from: f64,
        level: f64,
        horizon: f64,
    ) -> LevelCrossing {
        let direction = if level > 0.0 { -1.0 } else { 1.0 };
        // ≥ 0 once the level is reached, from either side.
        let beyond = |t: f64| (self.swing_height(gait, p0, timing.tau(t).0) - level) * -direction;
        let (mut previous, mut best) = (from, (from, beyond(from)));
        let n = (horizon / GUARD_SCAN).ceil() as usize;
        for k in 1..=n {
            let t = from + direction * k as f64 * GUARD_SCAN;
            let b = beyond(t);
            if b >= 0.0 {
                return LevelCrossing {
                    t: bisect(previous, t, 1e-12, |mid| beyond(mid) >= 0.0),
                    miss: 0.0,
                };
            }
            if b > best.1 {
                best = (t, b);
            } else if best.1 - b > TURNED_BACK {
                break;
            }
            previous = t;
        }
        LevelCrossing {
            t: best.0,
            miss: -best.1,
        }
    }

    /// Inverse dynamics and the physics at (q, q̇, q̈) with the stance foot held, at time
    /// `t` and path parameter `tau`.
    #[must_use]
    pub fn instant_at(
        &self,
        t: f64,
        tau: f64,
        q: Coordinates,
        qd: Coordinates,
        qdd: Coordinates,
    ) -> Instant {
        let k = Kinematics::new(&q, &qd);
        let eom = self.model.equations_of_motion(&k);
        let generalized = eom.mass_matrix * qdd + eom.bias_forces;
        let torques: Torques = generalized
            .fixed_rows::<JOINTS>(index::JOINT_START)
            .into_owned();
        let (wrench, residual) = match self.model.constrained_dynamics(&k, &torques) {
            Ok(cd) => (cd.wrench, (cd.acceleration - qdd).amax()),
            Err(_) => (
                ContactWrench {
                    horizontal: f64::NAN,
                    vertical: f64::NAN,
                    moment: f64::NAN,
                },
                f64::INFINITY,
            ),
        };
        let cop = wrench
            .center_of_pressure(self.ankle_height)
            .unwrap_or(f64::NAN);
        let [heel, toe] = self.model.swing_heel_toe(&k);
        let height = self.model.swing_height(&k);
        let skeleton = self.model.skeleton(&k);
        Instant {
            t,
            tau,
            q,
            qd,
            qdd,
            torques,
            wrench,
            cop,
            heel_height: heel.position.y,
            toe_height: toe.position.y,
            heel_ahead: heel.position.x,
            toe_ahead: toe.position.x,
            h_r: height.value,
            h_r_rate: height.rate(&qd),
            x_foot: self.model.swing_foot_ahead(&k).value,
            hip_height: skeleton.hip.y,
            torso_height: skeleton.torso_com.y,
            residual,
        }
    }

    /// The instant at time `t` of a step from `p0` whose timing is `timing`.
    #[must_use]
    pub fn instant(&self, gait: &Gait, p0: f64, t: f64, timing: &Timing) -> Instant {
        let (tau, tau_rate, tau_acceleration) = timing.tau(t);
        let (q, q_tau, q_tau_tau) = self.path(gait, p0, tau);
        self.instant_at(
            t,
            tau,
            q,
            q_tau * tau_rate,
            q_tau_tau * (tau_rate * tau_rate) + q_tau * tau_acceleration,
        )
    }

    /// The impact at (q⁻, q̇⁻) with the torques `u` applied before it, and the next step's
    /// output errors for `gait`.
    pub fn impact(
        &self,
        gait: &Gait,
        q: &Coordinates,
        qd: &Coordinates,
        u: &Torques,
    ) -> Result<ImpactAnalysis, StepError> {
        let impact = self
            .model
            .impact(&Kinematics::new(q, qd))
            .map_err(|_| StepError::Dynamics)?;
        let l = impact.impulse;
        let cop = ContactWrench::from_constraint_order(&l)
            .center_of_pressure(self.ankle_height)
            .unwrap_or(f64::NAN);
        // The old stance foot is the new swing foot: its heel and toe after the impact.
        let after = Kinematics::new(&impact.q, &impact.qd);
        let [heel, toe] = self.model.swing_heel_toe(&after);
        // The same motors after the impact drive the other leg's joints.
        let stale = self
            .model
            .constrained_dynamics(&after, &relabel_torques(u))
            .ok();
        let stale_acceleration = |p: &controller::biped::PointMotion| {
            stale
                .as_ref()
                .map_or(f64::NAN, |cd| (p.jacobian * cd.acceleration + p.bias).y)
        };
        let stale_wrench = stale.as_ref().map_or(
            ContactWrench {
                horizontal: f64::NAN,
                vertical: f64::NAN,
                moment: f64::NAN,
            },
            |cd| cd.wrench,
        );
        let y = self.outputs.values(&impact.q);
        let yd = self.outputs.rates(&impact.qd);
        let d0 = gait.desired(0.0);
        let ratio = yd[output::HIP_POSITION] / gait.v_hip;
        let mut position_error = [0.0; RELATIVE_DEGREE_TWO];
        let mut rate_error = [0.0; RELATIVE_DEGREE_TWO];
        for (i, row) in output::RELATIVE_DEGREE_TWO.enumerate() {
            position_error[i] = y[row] - d0.value[i];
            rate_error[i] = yd[row] - d0.rate[i] * ratio;
        }
        Ok(ImpactAnalysis {
            impact,
            impulse: [l.x, l.y, l.z],
            cop,
            liftoff_heel_rate: heel.velocity(&impact.qd).y,
            liftoff_toe_rate: toe.velocity(&impact.qd).y,
            stale_heel_acceleration: stale_acceleration(&heel),
            stale_toe_acceleration: stale_acceleration(&toe),
            stale_wrench,
            stale_cop: stale_wrench
                .center_of_pressure(self.ankle_height)
                .unwrap_or(f64::NAN),
            position_error,
            rate_error,
            hip_rate_ratio: ratio,
            next_start: y[output::HIP_POSITION],
        })
    }

    /// δp_hip after the impact at path parameter τ of a step from `p`: G(τ, p).
    fn next_start(&self, gait: &Gait, p: f64, tau: f64) -> Result<f64, StepError> {
        let (q, qd, _) = self.path(gait, p, tau);
        let impact = self
            .model
            .impact(&Kinematics::new(&q, &qd))
            .map_err(|_| StepError::Dynamics)?;
        Ok(self.outputs.values(&impact.q)[output::HIP_POSITION])
    }

    /// dP/dp at (p, τ_g) by the implicit function theorem on the guard: P(p) = G(τ_g(p), p)
    /// with H(τ_g(p), p) = h_R = 0, so dP/dp = G_p − G_τ H_p/H_τ; every partial by central
    /// differences at fixed τ (smooth in the gait: no guard search). The post-impact hip
    /// position depends on the configuration only, so the timing does not enter.
    pub fn map_slope(&self, gait: &Gait, p: f64, tau: f64) -> Result<f64, StepError> {
        let h = |t: f64, p: f64| self.swing_height(gait, p, t);
        let (dt, dp) = (1e-6, 1e-6);
        let gp = (self.next_start(gait, p + dp, tau)? - self.next_start(gait, p - dp, tau)?)
            / (2.0 * dp);
        let gt = (self.next_start(gait, p, tau + dt)? - self.next_start(gait, p, tau - dt)?)
            / (2.0 * dt);
        let hp = (h(tau, p + dp) - h(tau, p - dp)) / (2.0 * dp);
        let ht = (h(tau + dt, p) - h(tau - dt, p)) / (2.0 * dt);
        Ok(gp - gt * hp / ht)
    }

    /// The step from start hip position `p0` whose path ends (the guard) at τ = `tau_end`,
    /// sampled at `n` + 1 instants uniform in time. With `k_hip` > 0 the step's timing is
    /// the hip-velocity transient from its own impact's δṗ⁺/v (three passes make r
    /// self-consistent: the impact depends on the timing through q̇⁻); with 0, τ = t.
    ///
    /// Neither end is checked to be on the ground: the fit holds h_R(0) = h_R(τ_end) = 0
    /// as constraints ([`Self::step`] finds both by search instead).
    pub fn step_between(
        &self,
        gait: &Gait,
        p0: f64,
        tau_end: f64,
        n: usize,
        k_hip: f64,
    ) -> Result<StepAnalysis, StepError> {
        let mut timing = Timing::IDEAL;
        let mut touchdown = self.instant(gait, p0, tau_end, &timing);
        let mut impact = self.impact(gait, &touchdown.q, &touchdown.qd, &touchdown.torques)?;
        if k_hip > 0.0 {
            for _ in 0..3 {
                timing = Timing {
                    r: impact.hip_rate_ratio,
                    k: k_hip,
                };
                touchdown = self.instant(gait, p0, timing.time_of(tau_end), &timing);
                impact = self.impact(gait, &touchdown.q, &touchdown.qd, &touchdown.torques)?;
            }
        }
        let duration = touchdown.t;
        let n = n.max(2);
        let samples: Vec<Instant> = (0..=n)
            .map(|k| self.instant(gait, p0, duration * k as f64 / n as f64, &timing))
            .collect();
        let slope = self.map_slope(gait, p0, tau_end)?;
        let start_height = samples.first().map_or(f64::NAN, |s| s.h_r);
        Ok(StepAnalysis {
            start: p0,
            duration,
            tau_duration: tau_end,
            timing,
            length: touchdown.x_foot,
            samples,
            touchdown,
            impact,
            slope,
            start_height,
        })
    }

    /// The step found from scratch: its start by the thesis's initial-condition procedure,
    /// its end by the guard search, `n` + 1 samples.
    pub fn step(
        &self,
        gait: &Gait,
        n: usize,
        horizon: f64,
        k_hip: f64,
    ) -> Result<StepAnalysis, StepError> {
        let p0 = self.start_position(gait)?;
        let tau_end = self.guard(gait, p0, horizon)?;
        self.step_between(gait, p0, tau_end, n, k_hip)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::biped::{BipedParameters, DOF};

    fn motion() -> Motion {
        Motion::new(BipedModel::new(BipedParameters::amber3_flat_foot()).unwrap()).unwrap()
    }

    /// The perfect-tracking motion is the model's: the inverse-dynamics torques, fed to
    /// `constrained_dynamics`, give back the demanded q̈ (the investigation checked this
    /// to 2e-13), and the path's rates match central differences of its positions.
    #[test]
    fn inverse_dynamics_reproduces_the_demanded_accelerations() {
        let m = motion();
        let gait = super::super::TEMPLATE;
        let p0 = m.start_position(&gait).unwrap();
        let timing = Timing { r: 0.9, k: 10.0 };
        for k in 0..=20 {
            let t = 0.6 * f64::from(k) / 20.0;
            let x = m.instant(&gait, p0, t, &timing);
            assert!(x.residual < 1e-11, "t = {t}: residual {:e}", x.residual);
            let h = 1e-6;
            let (a, b) = (
                m.instant(&gait, p0, t + h, &timing),
                m.instant(&gait, p0, t - h, &timing),
            );
            for i in 0..DOF {
                let fd = (a.q[i] - b.q[i]) / (2.0 * h);
                assert!((fd - x.qd[i]).abs() < 1e-7, "q̇[{i}] at t = {t}");
                let fdd = (a.qd[i] - b.qd[i]) / (2.0 * h);
                assert!((fdd - x.qdd[i]).abs() < 1e-5, "q̈[{i}] at t = {t}");
            }
        }
    }

    /// The start the initial-condition procedure finds is the perfect-tracking path's
    /// τ = 0 configuration with both feet on the ground.
    #[test]
    fn the_start_is_on_the_ground_and_on_the_path() {
        let m = motion();
        let gait = super::super::TEMPLATE;
        let ic = controller::walking::initial::initial_condition(&m.model, &gait).unwrap();
        let p0 = m.start_position(&gait).unwrap();
        let (q, _, _) = m.path(&gait, p0, 0.0);
        assert!((q - ic.q).amax() < 1e-10, "{q} vs {}", ic.q);
        assert!(m.swing_height(&gait, p0, 0.0).abs() < 1e-10);
    }

    /// On the shipped gait (`Gait::REFIT`), whose sole bottoms out 4.2 mm under the ground
    /// past the guard and turns back up: each level it reaches is found where h_R equals
    /// it, descending, on the right side of the guard; a level under the bottom is missed
    /// by the distance between them, at the bottom.
    #[test]
    fn level_crossings_lie_on_their_level_or_say_by_how_much_they_missed() {
        let m = motion();
        let gait = Gait::REFIT;
        let step = m.step(&gait, 40, 2.0, 15.0).unwrap();
        let (p0, timing, tg) = (step.start, step.timing, step.duration);
        let height = |t: f64| m.swing_height(&gait, p0, timing.tau(t).0);
        for level in [0.02, 0.01, 0.001, -0.001, -0.004] {
            let at = m.level_crossing(&gait, p0, &timing, tg, level, 0.3);
            assert_eq!(at.miss, 0.0, "level {level}");
            assert!((height(at.t) - level).abs() < 1e-9, "level {level}");
            assert!(
                height(at.t + 1e-4) < height(at.t - 1e-4),
                "level {level}: descending"
            );
            assert!(
                (at.t < tg) == (level > 0.0),
                "level {level}: t {} guard {tg}",
                at.t
            );
        }
        let below = m.level_crossing(&gait, p0, &timing, tg, -0.01, 0.3);
        let bottom = height(below.t);
        assert!((-0.0045..-0.004).contains(&bottom), "bottom {bottom}");
        assert!((below.miss - (bottom + 0.01)).abs() < 1e-12);
        assert!(height(below.t - 0.003) > bottom && height(below.t + 0.003) > bottom);
    }

    #[test]
    fn timing_inverts() {
        let timing = Timing { r: 0.85, k: 10.0 };
        for t in [0.0, 0.1, 0.5, 0.9] {
            let (tau, _, _) = timing.tau(t);
            assert!((timing.time_of(tau) - t).abs() < 1e-12);
        }
    }
}
