//! The stale-torque rows (the host's feature `stale-rows`): in the last part of a step, five
//! rows that keep the new stance foot's contact physical if this tick's torques are still on
//! the motors just after the impact, as they are under a delay or a motor lag the
//! controller cannot know of (`docs/robustness.md`, "Across the impact"), and optionally two
//! that keep the landing's impulse inside its cone ([`LandingImpulse`]): the first five move
//! the swing leg's last milliseconds, and with them the landing.
//!
//! Owns the setting ([`StaleRows`]), the post-impact contact wrench as an affine function of
//! this tick's torques ([`PostImpactContact`]), the landing's impulse as one of the tick's
//! inputs ([`LandingImpulse`]), their rows in the QP ([`rows`]) and what a tick
//! reports of them ([`StaleReading`], [`StaleCounters`]). Does not own the impact prediction
//! (the walking controller's, the one the told actuation delay uses), the sole's rows'
//! coefficients (`assemble::sole_rows`) nor the rows' indices ([`super::layout::row`]).
//!
//! At the predicted post-impact state x⁺ = Δ(x) (the impact map of this tick's state, in the
//! new labelling), the motors' torques u of this labelling act as P u (P the relabelling,
//! [`relabel_torques`]); with the new stance foot held the joints obey D₂₂θ̈ = Pu − H₂ and the
//! ground gives F⁺ = D₁₂θ̈ + H₁ (`BipedModel::constrained_dynamics`), so
//!
//! F⁺(u) = a + B u,  B = D₁₂D₂₂⁻¹P,  a = H₁ − D₁₂D₂₂⁻¹H₂  (D, H at x⁺),
//!
//! and the rows are F⁺z ≥ F_min, −l_h + m ≤ x_cop(F⁺) ≤ l_t − m and |F⁺x| ≤ μ_s F⁺z, linear
//! in u; the landing's, |Λx| ≤ μ_i Λz with Λ(ū) affine in ū = (u, F) through q̈(ū).

use super::WalkingController;
use nalgebra::{Cholesky, Const, SMatrix, Vector3};

use super::assemble::sole_rows;
use super::dynamics::{INPUTS, InputDynamics, InputRow};
use super::layout::{self, WalkingQp, row, variable};
use super::parameters::{ContactParameters, MAX_ACTUATION_DELAY};
use crate::ParameterError;
use crate::biped::{
    BipedModel, BipedState, DOF, DynamicsError, Foot, JOINTS, Kinematics, Torques, index,
    relabel_torques,
};

/// When the stale-torque rows are on, and how hard they press.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaleRows {
    /// The rows are on at a tick whose swing sole, at its present rate of descent, reaches
    /// the stance sole's level within this time, s (the prediction of the told actuation
    /// delay with this horizon); 0: never (off).
    pub horizon: f64,
    /// The least normal force on the new stance foot under the tick's torques, N.
    pub min_normal_force: f64,
    /// μ of those rows' |F⁺x| ≤ μ F⁺z (the QP's own μ_k, 0.8, is the plant's floor: rows
    /// met at their bound leave a contact on the edge of sliding).
    pub friction: f64,
    /// μ_i of |Λx| ≤ μ_i Λz on the landing's impulse Λ(ū), were this tick's accelerations
    /// to hold until the predicted touchdown ([`LandingImpulse`]); 0: no such rows.
    pub impact_friction: f64,
}

impl StaleRows {
    /// Off: the controller as it is without the feature.
    pub const OFF: Self = Self {
        horizon: 0.0,
        min_normal_force: 1.0,
        friction: 0.8,
        impact_friction: 0.0,
    };

    /// Whether a tick can turn the rows on.
    #[must_use]
    pub fn is_on(&self) -> bool {
        self.horizon > 0.0
    }

    /// The horizon in [0, 0.1] s (the impact prediction's range), the force and μ positive.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ParameterError::require(
            "stale_rows.horizon",
            self.horizon,
            self.horizon >= 0.0 && self.horizon <= MAX_ACTUATION_DELAY,
            "in [0, 0.1] s",
        )?;
        ParameterError::require_positive("stale_rows.min_normal_force", self.min_normal_force)?;
        ParameterError::require_positive("stale_rows.friction", self.friction)?;
        ParameterError::require_non_negative("stale_rows.impact_friction", self.impact_friction)
    }
}

impl Default for StaleRows {
    fn default() -> Self {
        Self::OFF
    }
}

/// F⁺(u) = a + B u: the new stance foot's wrench (F^fx, F^fz, F^my) just after the impact, as
/// a function of the torques u in the labelling before it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PostImpactContact {
    /// B, one column per joint torque of the pre-impact labelling.
    pub gain: SMatrix<f64, 3, JOINTS>,
    /// a, the wrench at u = 0.
    pub drift: Vector3<f64>,
}

impl PostImpactContact {
    /// At the post-impact state `after` (in the new labelling, the new stance foot flat).
    pub fn new(model: &BipedModel, after: &BipedState) -> Result<Self, DynamicsError> {
        let k = Kinematics::new(&after.q, &after.qd);
        if !k.is_finite() {
            return Err(DynamicsError::NonFinite);
        }
        let eom = model.equations_of_motion(&k);
        let d = &eom.mass_matrix;
        let h = &eom.bias_forces;
        let d22 = d
            .fixed_view::<JOINTS, JOINTS>(index::JOINT_START, index::JOINT_START)
            .into_owned();
        let cholesky =
            Cholesky::<f64, Const<JOINTS>>::new(d22).ok_or(DynamicsError::SingularInertia)?;
        let d12 = d.fixed_view::<3, JOINTS>(0, index::JOINT_START);
        // D₁₂D₂₂⁻¹ = (D₂₂⁻¹D₂₁)ᵀ, D symmetric.
        let solved = cholesky.solve(&d12.transpose());
        let map = solved.transpose();
        let mut gain = SMatrix::<f64, 3, JOINTS>::zeros();
        for j in 0..JOINTS {
            let unit = Torques::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
            gain.set_column(j, &(map * relabel_torques(&unit)));
        }
        let drift = h.fixed_rows::<3>(0) - map * h.fixed_rows::<JOINTS>(index::JOINT_START);
        Ok(Self { gain, drift })
    }

    /// F⁺(u).
    #[must_use]
    pub fn wrench(&self, torques: &Torques) -> Vector3<f64> {
        self.gain * torques + self.drift
    }
}

/// Λ(ū) = c + Eū: the impulse (Λx, Λz, Λφ) of a landing `time` from now at this
/// configuration, were the tick's accelerations q̈(ū) to hold until it: q̇⁻ = q̇ + time·q̈(ū)
/// and Λ = −(J D⁻¹Jᵀ)⁻¹J q̇⁻ (`BipedModel::impact`, J the swing foot's Jacobian), D⁻¹ the
/// tick's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandingImpulse {
    /// E, one column per input of ū = (u, F).
    pub gain: SMatrix<f64, 3, INPUTS>,
    /// c, the impulse at ū = 0.
    pub drift: Vector3<f64>,
}

impl LandingImpulse {
    /// At the tick's kinematics `k` and dynamics, for a landing `time` s away.
    pub fn new(
        model: &BipedModel,
        k: &Kinematics,
        dynamics: &InputDynamics,
        time: f64,
    ) -> Result<Self, DynamicsError> {
        if !(k.is_finite() && time.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        let mut inverse = SMatrix::<f64, DOF, DOF>::zeros();
        dynamics.write_inverse_inertia(&mut inverse);
        let j = model.swing_foot(k).jacobian;
        let schur =
            Cholesky::new(j * inverse * j.transpose()).ok_or(DynamicsError::SingularInertia)?;
        let w = schur.solve(&j);
        Ok(Self {
            gain: -(w * dynamics.gain) * time,
            drift: -(w * (k.qd() + dynamics.drift * time)),
        })
    }

    /// Λ(ū).
    #[must_use]
    pub fn impulse(&self, inputs: &InputRow) -> Vector3<f64> {
        self.gain * inputs + self.drift
    }
}

/// What a tick did with the stale-torque rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaleReading {
    /// F⁺ (F^fx, F^fz, F^my) under the torques the QP returned, N and N·m.
    pub wrench: [f64; 3],
    /// The landing's impulse Λ(ū) at the QP's ū, N·s, when its rows were on.
    pub landing: Option<[f64; 3]>,
    /// Any of the rows active in the solution.
    pub binding: bool,
    /// The QP with them was not solved and the tick solved it again without them.
    pub dropped: bool,
}

/// Counts of the ticks that turned the rows on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StaleCounters {
    /// Ticks with the rows in the QP.
    pub ticks: u64,
    /// Of those, ticks with a row active in the solution.
    pub binding: u64,
    /// Of those, ticks whose QP with the rows was not solved, solved again without them.
    pub dropped: u64,
}

/// The seven rows for `contact` and `landing` (`None`: their inert rows): −F⁺z ≤ −F_min,
/// the stance sole's centre-of-pressure and friction rows of `assemble::sole_rows` on F⁺ in place of
/// the QP's wrench (`parameters`' centre-of-pressure margin, `setting`'s μ and F_min), and
/// ±Λx ≤ μ_i Λz.
pub fn rows(
    problem: &mut WalkingQp,
    contact: Option<&PostImpactContact>,
    landing: Option<&LandingImpulse>,
    parameters: &ContactParameters,
    setting: &StaleRows,
    foot: &Foot,
) {
    match landing {
        Some(landing) => {
            let mu = setting.impact_friction;
            for (r, sign) in [
                (row::STALE_IMPACT_FORWARD, 1.0),
                (row::STALE_IMPACT_BACKWARD, -1.0),
            ] {
                // sign·Λx − μΛz ≤ 0 with Λ = c + Eū.
                if let (Some(a), Some(b)) =
                    (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r))
                {
                    a.fill(0.0);
                    for (j, entry) in a.iter_mut().take(INPUTS).enumerate() {
                        let e = |i: usize| landing.gain.get((i, j)).copied().unwrap_or(0.0);
                        *entry = sign * e(0) - mu * e(1);
                    }
                    *b = -(sign * landing.drift.x - mu * landing.drift.y);
                }
            }
        }
        None => {
            layout::disable_row(problem, row::STALE_IMPACT_FORWARD);
            layout::disable_row(problem, row::STALE_IMPACT_BACKWARD);
        }
    }
    let Some(contact) = contact else {
        for r in row::STALE.start..row::STALE_IMPACT_FORWARD {
            layout::disable_row(problem, r);
        }
        return;
    };
    // Σ value_c F⁺_c ≤ bound, with F⁺ = a + Bu: (Σ value_c B_c) u ≤ bound − Σ value_c a_c.
    let mut put = |r: usize, entries: &[(usize, f64)], bound: f64| {
        if let (Some(a), Some(b)) = (problem.ineq_matrix.get_mut(r), problem.ineq_rhs.get_mut(r)) {
            a.fill(0.0);
            let mut rhs = bound;
            for &(c, value) in entries {
                for (entry, j) in a.iter_mut().zip(variable::TORQUES) {
                    *entry += value * contact.gain.get((c, j)).copied().unwrap_or(0.0);
                }
                rhs -= value * contact.drift.get(c).copied().unwrap_or(0.0);
            }
            *b = rhs;
        }
    };
    put(row::STALE_NORMAL, &[(1, -1.0)], -setting.min_normal_force);
    let limits = ContactParameters {
        friction: setting.friction,
        ..*parameters
    };
    let sole = sole_rows(
        &limits,
        foot,
        [
            row::STALE_COP_TOE,
            row::STALE_COP_HEEL,
            row::STALE_FRICTION_FORWARD,
            row::STALE_FRICTION_BACKWARD,
        ],
        [0, 1, 2],
    );
    for (r, entries) in sole {
        put(r, &entries, 0.0);
    }
}

/// The rows' setting and their counts, on the walking controller.
impl WalkingController {
    /// Turns the stale-torque rows on (`rows.horizon` > 0) or off ([`StaleRows::OFF`], the
    /// default): in the last part of each step, five QP rows keep the new stance foot's
    /// contact physical should this tick's torques still drive the motors just after the
    /// impact, and with `rows.impact_friction` > 0 two more keep the landing's impulse in its
    /// cone ([`super::stale`]). Host only (feature `stale-rows`): a robustness experiment, not the
    /// firmware's. On an invalid setting nothing changes.
    pub fn set_stale_rows(&mut self, rows: StaleRows) -> Result<(), crate::SetupError> {
        rows.validate()?;
        self.stale = rows;
        Ok(())
    }

    /// Counts of the ticks that turned the stale-torque rows on.
    #[must_use]
    pub fn stale_counters(&self) -> &StaleCounters {
        &self.stale_counters
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::biped::{BipedParameters, Coordinates};
    use crate::walking::WalkingParameters;
    use crate::walking::initial::initial_condition;

    fn model() -> BipedModel {
        BipedModel::new(BipedParameters::default()).unwrap()
    }

    /// A post-impact state: the impact map of the refit gait's pre-impact state (its
    /// initial condition is the post-impact state of the limit cycle's step).
    fn after_impact(model: &BipedModel) -> BipedState {
        let gait = WalkingParameters::refit().gait;
        let start = initial_condition(model, &gait).unwrap();
        BipedState {
            q: start.q,
            qd: start.qd,
        }
    }

    fn torques(seed: f64) -> Torques {
        Torques::from_fn(|j, _| 12.0 * libm::sin(seed * (j as f64 + 1.3) + 0.4))
    }

    /// F⁺(u) is the model's single-support wrench with the motors relabelled, at any u,
    /// to round-off: the relabelling, D₁₂D₂₂⁻¹ and a all enter.
    #[test]
    fn the_post_impact_wrench_is_the_constrained_dynamics_of_the_relabelled_torques() {
        let model = model();
        let after = after_impact(&model);
        let contact = PostImpactContact::new(&model, &after).unwrap();
        let k = Kinematics::new(&after.q, &after.qd);
        for seed in [0.0, 0.7, 1.9, 3.1] {
            let u = torques(seed);
            let direct = model
                .constrained_dynamics(&k, &relabel_torques(&u))
                .unwrap()
                .wrench
                .constraint_order();
            let affine = contact.wrench(&u);
            assert!(
                (direct - affine).abs().max() < 1e-9 * (1.0 + direct.abs().max()),
                "{direct} against {affine}"
            );
        }
        // Not the torques unrelabelled: the test can tell the two labellings apart.
        let u = torques(0.7);
        let unrelabelled = model.constrained_dynamics(&k, &u).unwrap().wrench;
        assert!(
            (unrelabelled.constraint_order() - contact.wrench(&u))
                .abs()
                .max()
                > 0.1
        );
    }

    /// B by central differences of the full equations of motion: with the stance foot held
    /// (q̈_foot = 0) D q̈ + H = [0; Pu] + J_hᵀF⁺ is three rows of the foot and six of the
    /// joints; the foot's rows give F⁺ = D₁₂θ̈ + H₁, θ̈ from the joints' rows solved with
    /// the whole 9×9 D (a different factorisation from the map's).
    #[test]
    fn the_post_impact_gain_matches_finite_differences_of_the_full_dynamics() {
        let model = model();
        let after = after_impact(&model);
        let contact = PostImpactContact::new(&model, &after).unwrap();
        let k = Kinematics::new(&after.q, &after.qd);
        let eom = model.equations_of_motion(&k);
        // F⁺(u) from the full system: unknowns (F, θ̈), 9 equations.
        let full = |u: &Torques| -> Vector3<f64> {
            let mut system = SMatrix::<f64, 9, 9>::zeros();
            let mut rhs = Coordinates::zeros();
            let pu = relabel_torques(u);
            for r in 0..9 {
                for c in 0..JOINTS {
                    system[(r, 3 + c)] = eom.mass_matrix[(r, index::JOINT_START + c)];
                }
                if r < 3 {
                    system[(r, r)] = -1.0;
                }
                rhs[r] = -eom.bias_forces[r] + if r >= 3 { pu[r - 3] } else { 0.0 };
            }
            let solution = system.lu().solve(&rhs).unwrap();
            Vector3::new(solution[0], solution[1], solution[2])
        };
        let u0 = torques(1.1);
        let step = 1e-3;
        for j in 0..JOINTS {
            let (mut up, mut down) = (u0, u0);
            up[j] += step;
            down[j] -= step;
            let column = (full(&up) - full(&down)) / (2.0 * step);
            let error = (column - contact.gain.column(j)).abs().max();
            assert!(
                error < 1e-7,
                "joint {j}: {column} against {}",
                contact.gain.column(j)
            );
        }
        assert!((full(&u0) - contact.wrench(&u0)).abs().max() < 1e-9);
    }

    /// Λ(ū) is the impact map's impulse at the rates q̇ + t·q̈(ū), for any ū and t.
    #[test]
    fn the_landing_impulse_is_the_impact_map_at_the_rates_the_accelerations_reach() {
        let model = model();
        let state = after_impact(&model);
        let k = Kinematics::new(&state.q, &state.qd);
        let dynamics = InputDynamics::new(&model, &k).unwrap();
        for time in [0.0, 0.002, 0.005] {
            let landing = LandingImpulse::new(&model, &k, &dynamics, time).unwrap();
            for seed in [0.3, 1.7, 2.9] {
                let inputs = InputRow::from_fn(|i, _| 40.0 * libm::sin(seed * (i as f64 + 1.0)));
                let qd = state.qd + (dynamics.gain * inputs + dynamics.drift) * time;
                let direct = model
                    .impact(&Kinematics::new(&state.q, &qd))
                    .unwrap()
                    .impulse;
                let affine = landing.impulse(&inputs);
                assert!(
                    (direct - affine).abs().max() < 1e-9 * (1.0 + direct.abs().max()),
                    "t {time}: {direct} against {affine}"
                );
            }
        }
        // The accelerations matter: 5 ms of them move the impulse.
        let landing = LandingImpulse::new(&model, &k, &dynamics, 0.005).unwrap();
        assert!(landing.gain.abs().max() > 1e-4);
    }

    /// The rows hold exactly when the wrench F⁺(u) is inside the sole's limits.
    #[test]
    fn the_rows_are_the_contact_limits_of_the_post_impact_wrench() {
        let model = model();
        let after = after_impact(&model);
        let contact = PostImpactContact::new(&model, &after).unwrap();
        let p = WalkingParameters::refit();
        let foot = model.parameters().foot;
        let mut problem = WalkingQp::zeroed();
        let setting = StaleRows {
            horizon: 0.01,
            min_normal_force: 2.0,
            friction: 0.6,
            impact_friction: 0.0,
        };
        let f_min = setting.min_normal_force;
        rows(
            &mut problem,
            Some(&contact),
            None,
            &p.contact,
            &setting,
            &foot,
        );
        for seed in 0..40 {
            let u = torques(0.37 * seed as f64) * (0.2 * (seed % 7) as f64);
            let f = contact.wrench(&u);
            let cop = (f.z - foot.ankle_height * f.x) / f.y;
            let m = p.contact.cop_margin;
            let mu = setting.friction;
            let expected = [
                f.y >= f_min,
                f.y > 0.0 && cop <= foot.toe - m,
                f.y > 0.0 && cop >= -(foot.heel - m),
                f.x <= mu * f.y,
                -f.x <= mu * f.y,
            ];
            for (r, expected) in row::STALE.zip(expected) {
                let value: f64 = problem.ineq_matrix[r]
                    .iter()
                    .take(JOINTS)
                    .zip(u.iter())
                    .map(|(a, u)| a * u)
                    .sum();
                let holds = value <= problem.ineq_rhs[r];
                // The CoP rows alone allow F⁺z ≤ 0 with the moment in range; the test's
                // cases with F⁺z ≤ 0 are judged by the rows' own form.
                if (r == row::STALE_COP_TOE || r == row::STALE_COP_HEEL) && f.y <= 0.0 {
                    continue;
                }
                assert_eq!(holds, expected, "row {r}, seed {seed}, F⁺ {f}");
            }
        }
        rows(&mut problem, None, None, &p.contact, &setting, &foot);
        for r in row::STALE {
            assert_eq!(problem.ineq_matrix[r], [0.0; layout::VARIABLES]);
            assert_eq!(problem.ineq_rhs[r], 1.0);
        }
    }
}
