//! Both feet on the ground: the dynamics with the stance foot and the swing foot held (flat,
//! or at its heel or toe), and the plastic impacts that leave both feet down (a landing that
//! holds the trailing foot, a corner strike).
//!
//! Owns the two-foot mechanics only; when the robot is in double support, when it leaves it
//! and what is checked there are the hybrid simulator's ([`super::hybrid`]).
//!
//! # Why the plant needs it
//!
//! After a touchdown the old stance foot is still on the ground. If the impact would drive
//! it into the ground, or if the torques in force just after the impact (the last tick's,
//! when the motors lag or the link delays) press it down, the ground holds it: the robot
//! stands on both feet until that foot's normal force falls to zero, and then it lifts off.
//! A single-support model has to call that a failure; a robot does not fall from it. The
//! same holds for a swing foot that comes down pitched: it lands on one corner and turns
//! about it until flat.
//!
//! # Equations
//!
//! With the stance foot as the base (J_s = [I₃ 0], J̇_s = 0) and the swing foot's pose
//! (x, z, φ) held (J_w, J̇_w q̇ = b_w, [`BipedModel::swing_foot`]; on a corner, that
//! point's (x, z), two rows, and F_w the corner's force),
//!
//! D q̈ + H = B u + J_sᵀ F_s + J_wᵀ F_w,   J_s q̈ = 0,   J_w q̈ + b_w = 0.
//!
//! On the joint rows, with J_w = [J_w1 J_w2] split at the joints, θ̈ = D₂₂⁻¹(u − H₂ + J_w2ᵀF_w)
//! and J_w2 θ̈ = −b_w give F_w from the 3×3 (2×2) system (J_w2 D₂₂⁻¹ J_w2ᵀ) F_w =
//! −b_w − J_w2 D₂₂⁻¹(u − H₂); the base rows then give F_s = D₁₂ θ̈ + H₁ − J_w1ᵀ F_w. The
//! impact is the same with impulses: q̇⁺ = q̇⁻ + D⁻¹Jᵀ Λ with J = [J_sw; J_s] (the landing
//! foot and the old stance foot, flat or on a corner) and J q̇⁺ = 0; a corner strike holds
//! the stance foot and the struck corner.

use controller::biped::{
    BipedModel, ContactWrench, Coordinates, DOF, DynamicsError, EquationsOfMotion, JOINTS,
    Kinematics, Torques, index, relabel_joints,
};
use controller::nalgebra::{Cholesky, Const, SMatrix, SVector, Vector2, Vector3};

/// How the ground holds the foot that is not the stance foot (the swing foot of the
/// coordinates): a trailing foot still down after a landing, or a landing foot that struck
/// on one corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FootHold {
    /// Flat: its pose (x, z, φ) held, three constraints.
    Flat,
    /// On its heel: the heel point held, the foot free to turn about it, two constraints.
    Heel,
    /// On its toe: the toe point held, the foot free to roll about it (push-off), two
    /// constraints.
    Toe,
}

/// The accelerations and the two ground wrenches with both feet held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BothFeetDynamics {
    /// q̈, zero on the stance foot's rows.
    pub acceleration: Coordinates,
    /// The ground's wrench on the stance foot (at its ankle).
    pub stance: ContactWrench,
    /// The ground's wrench on the held foot (a trailing foot, or a landing foot turning
    /// about a corner), at its ankle as on the stance foot (on a corner: the corner's force
    /// and its moment about the ankle, so its centre of pressure is the corner).
    pub held: ContactWrench,
}

/// The held swing foot's constraint rows: Jacobian and J̇q̇.
struct Held<const M: usize> {
    jacobian: SMatrix<f64, M, DOF>,
    bias: SVector<f64, M>,
}

/// The flat swing foot's pose rows.
fn flat(model: &BipedModel, k: &Kinematics) -> Held<3> {
    let foot = model.swing_foot(k);
    Held {
        jacobian: foot.jacobian,
        bias: foot.bias,
    }
}

/// The point rows of the swing foot's heel (`toe` false) or toe, and the point's offset
/// from the ankle.
fn corner(model: &BipedModel, k: &Kinematics, toe: bool) -> (Held<2>, Vector2<f64>) {
    let [heel_point, toe_point] = model.swing_heel_toe(k);
    let point = if toe { toe_point } else { heel_point };
    let ankle = model.swing_foot(k).pose;
    let offset = point.position - Vector2::new(ankle.x, ankle.y);
    (
        Held {
            jacobian: point.jacobian,
            bias: point.bias,
        },
        offset,
    )
}

/// The ankle wrench of a force `f` at `offset` from the ankle: the force, and its moment
/// about the ankle (counter-clockwise), which is the foot angle's generalised force.
fn at_ankle(f: &Vector2<f64>, offset: &Vector2<f64>) -> ContactWrench {
    ContactWrench {
        horizontal: f.x,
        vertical: f.y,
        moment: offset.x * f.y - offset.y * f.x,
    }
}

/// The dynamics of `model` at `k` with `torques` and the generalised force `external` (a
/// push), the stance foot held and the swing foot ([`BipedModel::swing_foot`]) held as `hold`
/// says.
pub fn both_feet_dynamics(
    model: &BipedModel,
    k: &Kinematics,
    torques: &Torques,
    external: Option<&Coordinates>,
    hold: FootHold,
) -> Result<BothFeetDynamics, DynamicsError> {
    if !k.is_finite() || !torques.iter().all(|v| v.is_finite()) {
        return Err(DynamicsError::NonFinite);
    }
    let EquationsOfMotion {
        mass_matrix: d,
        bias_forces: mut h,
    } = model.equations_of_motion(k);
    if let Some(external) = external {
        if !external.iter().all(|v| v.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        h -= external;
    }
    Ok(match hold {
        FootHold::Flat => {
            let (acceleration, stance, held) = held_dynamics(&d, &h, torques, &flat(model, k))?;
            BothFeetDynamics {
                acceleration,
                stance,
                held: ContactWrench::from_constraint_order(&held),
            }
        }
        FootHold::Heel | FootHold::Toe => {
            let (rows, offset) = corner(model, k, hold == FootHold::Toe);
            let (acceleration, stance, force) = held_dynamics(&d, &h, torques, &rows)?;
            BothFeetDynamics {
                acceleration,
                stance,
                held: at_ankle(&force, &offset),
            }
        }
    })
}

/// D q̈ + H = B u + J_sᵀF_s + J_wᵀF_w with J_s q̈ = 0 and J_w q̈ + b_w = 0, on the joint rows
/// (the module's equations): q̈, F_s and F_w.
fn held_dynamics<const M: usize>(
    d: &SMatrix<f64, DOF, DOF>,
    h: &Coordinates,
    torques: &Torques,
    held: &Held<M>,
) -> Result<(Coordinates, ContactWrench, SVector<f64, M>), DynamicsError> {
    let j_base = held.jacobian.fixed_columns::<3>(0);
    let j_joints = held.jacobian.fixed_columns::<JOINTS>(index::JOINT_START);
    let d22 = d.fixed_view::<JOINTS, JOINTS>(index::JOINT_START, index::JOINT_START);
    let h2 = h.fixed_rows::<JOINTS>(index::JOINT_START);
    let d22 = Cholesky::<f64, Const<JOINTS>>::new(d22.into_owned())
        .ok_or(DynamicsError::SingularInertia)?;
    let free = d22.solve(&(torques - h2));
    let response = d22.solve(&j_joints.transpose());
    let schur = Cholesky::new(j_joints * response).ok_or(DynamicsError::SingularInertia)?;
    let force = schur.solve(&(-held.bias - j_joints * free));
    let joint_acceleration = free + response * force;
    let d12 = d.fixed_view::<3, JOINTS>(0, index::JOINT_START);
    let stance = d12 * joint_acceleration + h.fixed_rows::<3>(0) - j_base.transpose() * force;
    let mut acceleration = Coordinates::zeros();
    acceleration
        .fixed_rows_mut::<JOINTS>(index::JOINT_START)
        .copy_from(&joint_acceleration);
    Ok((
        acceleration,
        ContactWrench::from_constraint_order(&stance),
        force,
    ))
}

/// The plastic impact q̇⁺ = q̇⁻ + D⁻¹JᵀΛ, J q̇⁺ = 0 of the constraints `j` at `k`: q̇⁺ and Λ.
fn plastic<const M: usize>(
    model: &BipedModel,
    k: &Kinematics,
    j: &SMatrix<f64, M, DOF>,
) -> Result<(Coordinates, SVector<f64, M>), DynamicsError> {
    if !k.is_finite() {
        return Err(DynamicsError::NonFinite);
    }
    let d = Cholesky::new(model.mass_matrix(k)).ok_or(DynamicsError::SingularInertia)?;
    let d_inv_jt = d.solve(&j.transpose());
    let schur = Cholesky::new(j * d_inv_jt).ok_or(DynamicsError::SingularInertia)?;
    let impulse = schur.solve(&(-(j * k.qd())));
    Ok((k.qd() + d_inv_jt * impulse, impulse))
}

/// A plastic impact of the swing foot that keeps the stance foot on the ground too.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BothFeetImpact {
    /// Velocity just after, old labelling (both feet at rest).
    pub velocity_after: Coordinates,
    /// The ground's impulse on the landing (swing) foot, (Λx, Λz, Λφ) at its ankle.
    pub landing: Vector3<f64>,
    /// The ground's impulse on the old stance foot, the trailing foot after relabelling, at
    /// its ankle (on a corner: the corner's impulse and its moment about the ankle).
    pub trailing: Vector3<f64>,
    /// Configuration relabelled: the landing foot is the new stance foot.
    pub q: Coordinates,
    /// Velocity relabelled (zero on both feet).
    pub qd: Coordinates,
}

/// The impact at `k` with both feet held after it, the old stance foot as `hold` says
/// (flat, or on its heel or toe), and the relabelling of `docs/conventions.md` (as
/// [`BipedModel::impact`]).
pub fn both_feet_impact(
    model: &BipedModel,
    k: &Kinematics,
    hold: FootHold,
) -> Result<BothFeetImpact, DynamicsError> {
    let foot = model.swing_foot(k);
    let (velocity_after, landing, trailing) = if hold == FootHold::Flat {
        let mut j = SMatrix::<f64, 6, DOF>::zeros();
        j.fixed_rows_mut::<3>(0).copy_from(&foot.jacobian);
        for (row, coordinate) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
            j[(3 + row, coordinate)] = 1.0;
        }
        let (velocity_after, impulse) = plastic(model, k, &j)?;
        (
            velocity_after,
            Vector3::new(impulse[0], impulse[1], impulse[2]),
            Vector3::new(impulse[3], impulse[4], impulse[5]),
        )
    } else {
        // The old stance foot's corner: the base's ankle plus r, turned with the base's angle
        // (∂(R v)/∂φ = (−r_z, r_x)).
        let skeleton = model.skeleton(k);
        let corner = if hold == FootHold::Toe {
            skeleton.stance_foot.toe
        } else {
            skeleton.stance_foot.heel
        };
        let r = Vector2::new(corner.x - k.q()[index::PX], corner.y - k.q()[index::PZ]);
        let mut j = SMatrix::<f64, 5, DOF>::zeros();
        j.fixed_rows_mut::<3>(0).copy_from(&foot.jacobian);
        j[(3, index::PX)] = 1.0;
        j[(3, index::SF)] = -r.y;
        j[(4, index::PZ)] = 1.0;
        j[(4, index::SF)] = r.x;
        let (velocity_after, impulse) = plastic(model, k, &j)?;
        let on_corner = at_ankle(&Vector2::new(impulse[3], impulse[4]), &r);
        (
            velocity_after,
            Vector3::new(impulse[0], impulse[1], impulse[2]),
            on_corner.constraint_order(),
        )
    };
    let mut q = relabel_joints(k.q());
    q[index::PX] = foot.pose.x;
    q[index::PZ] = foot.pose.y;
    q[index::SF] = foot.pose.z;
    let mut qd = relabel_joints(&velocity_after);
    for i in [index::PX, index::PZ, index::SF] {
        qd[i] = 0.0;
    }
    Ok(BothFeetImpact {
        velocity_after,
        landing,
        trailing,
        q,
        qd,
    })
}

/// The swing foot striking the ground on its heel (`toe` false) or toe in `k`, the stance
/// foot held: the velocity after (that corner and the stance foot at rest, the foot free to
/// turn about the corner) and the corner's impulse as an ankle wrench.
pub fn corner_strike(
    model: &BipedModel,
    k: &Kinematics,
    toe: bool,
) -> Result<(Coordinates, ContactWrench), DynamicsError> {
    let (rows, offset) = corner(model, k, toe);
    let mut j = SMatrix::<f64, 5, DOF>::zeros();
    for (row, coordinate) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
        j[(row, coordinate)] = 1.0;
    }
    j.fixed_rows_mut::<2>(3).copy_from(&rows.jacobian);
    let (velocity_after, impulse) = plastic(model, k, &j)?;
    let on_corner = Vector2::new(impulse[3], impulse[4]);
    Ok((velocity_after, at_ankle(&on_corner, &offset)))
}

#[cfg(test)]
mod tests {
    use controller::biped::{BipedParameters, thesis_initial_configuration};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    fn model() -> BipedModel {
        BipedModel::new(BipedParameters::default()).unwrap()
    }

    /// A configuration near the thesis's start, both soles near the ground, and a random
    /// velocity with the stance foot at rest.
    fn random_state(rng: &mut ChaCha8Rng) -> (Coordinates, Coordinates) {
        let model = model();
        let mut q = thesis_initial_configuration(model.parameters().foot.ankle_height);
        for i in index::JOINT_START..DOF {
            q[i] += 0.1 * (rng.random::<f64>() - 0.5);
        }
        let mut qd = Coordinates::zeros();
        for i in index::JOINT_START..DOF {
            qd[i] = 2.0 * (rng.random::<f64>() - 0.5);
        }
        (q, qd)
    }

    /// Each hold (flat, heel, toe): the two-foot solution is the single-support dynamics with
    /// the held foot's wrench applied as an external force through the foot's Jacobian, the
    /// held foot or corner does not accelerate, and a corner's wrench is that corner's force
    /// (the same generalised force through the corner's Jacobian, its centre of pressure at
    /// the corner).
    #[test]
    fn both_feet_dynamics_is_single_support_with_the_held_wrench_applied() {
        let model = model();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let foot_size = model.parameters().foot;
        for n in 0..60 {
            let (q, qd) = random_state(&mut rng);
            let k = Kinematics::new(&q, &qd);
            let u = Torques::from_fn(|_, _| 20.0 * (rng.random::<f64>() - 0.5));
            let hold = [FootHold::Flat, FootHold::Heel, FootHold::Toe][n % 3];
            let both = both_feet_dynamics(&model, &k, &u, None, hold).unwrap();
            let foot = model.swing_foot(&k);
            let w = both.held;
            let applied =
                foot.jacobian.transpose() * Vector3::new(w.horizontal, w.vertical, w.moment);
            let single = model
                .constrained_dynamics_pushed(&k, &u, Some(&applied))
                .unwrap();
            let scale = 1.0 + single.acceleration.amax();
            assert!((single.acceleration - both.acceleration).amax() < 1e-10 * scale);
            assert!((single.wrench.vertical - both.stance.vertical).abs() < 1e-9);
            assert!((single.wrench.horizontal - both.stance.horizontal).abs() < 1e-9);
            assert!((single.wrench.moment - both.stance.moment).abs() < 1e-9);
            let [heel, toe] = model.swing_heel_toe(&k);
            let (held_acceleration, corner) = match hold {
                FootHold::Flat => ((foot.jacobian * both.acceleration + foot.bias).amax(), None),
                FootHold::Heel => (
                    (heel.jacobian * both.acceleration + heel.bias).amax(),
                    Some((heel, -foot_size.heel)),
                ),
                FootHold::Toe => (
                    (toe.jacobian * both.acceleration + toe.bias).amax(),
                    Some((toe, foot_size.toe)),
                ),
            };
            assert!(held_acceleration < 1e-9, "{hold:?}: {held_acceleration}");
            if let Some((point, at)) = corner {
                let on_point = point.jacobian.transpose() * Vector2::new(w.horizontal, w.vertical);
                assert!((on_point - applied).amax() < 1e-9);
                if let Some(cop) = w
                    .center_of_pressure(foot_size.ankle_height)
                    .filter(|_| w.vertical.abs() > 1e-6 && foot.pose.z.abs() < 1e-3)
                {
                    assert!((cop - at).abs() < 1e-3, "{cop}");
                }
            }
        }
    }

    /// The contact forces do no work: with the motors off, integrating the two-foot
    /// dynamics conserves the energy.
    #[test]
    fn both_feet_dynamics_conserve_the_unactuated_energy() {
        let model = model();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let (q, _) = random_state(&mut rng);
        // A velocity the trailing foot's constraint allows: project a random one.
        let k = Kinematics::at_rest(&q);
        let foot = model.swing_foot(&k);
        let j = foot
            .jacobian
            .fixed_columns::<JOINTS>(index::JOINT_START)
            .into_owned();
        let raw = Torques::from_fn(|_, _| rng.random::<f64>() - 0.5);
        let jjt = Cholesky::new(j * j.transpose()).unwrap();
        let allowed = raw - j.transpose() * jjt.solve(&(j * raw));
        let mut x = controller::biped::BipedState {
            q,
            qd: Coordinates::zeros(),
        };
        x.qd.fixed_rows_mut::<JOINTS>(index::JOINT_START)
            .copy_from(&allowed);
        let energy = |x: &controller::biped::BipedState| {
            let k = Kinematics::new(&x.q, &x.qd);
            model.kinetic_energy(&k) + model.potential_energy(&k)
        };
        let start = energy(&x);
        for _ in 0..2000 {
            x = controller::integrate::rk4_step(&x, 1e-4, |s| {
                let k = Kinematics::new(&s.q, &s.qd);
                Ok::<_, DynamicsError>(controller::biped::BipedState {
                    q: s.qd,
                    qd: both_feet_dynamics(&model, &k, &Torques::zeros(), None, FootHold::Flat)?
                        .acceleration,
                })
            })
            .unwrap();
        }
        assert!((energy(&x) - start).abs() < 1e-8, "{} {start}", energy(&x));
        let drift = model.swing_foot(&Kinematics::at_rest(&x.q)).pose - foot.pose;
        assert!(drift.amax() < 1e-8, "{drift}");
    }

    /// After the two-foot impact both feet are at rest, the impulses are the momentum
    /// change, and kinetic energy is lost, not gained.
    #[test]
    fn both_feet_impact_stops_both_feet_and_loses_energy() {
        let model = model();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for _ in 0..20 {
            let (q, qd) = random_state(&mut rng);
            let k = Kinematics::new(&q, &qd);
            let impact = both_feet_impact(&model, &k, FootHold::Flat).unwrap();
            let after = Kinematics::new(&q, &impact.velocity_after);
            let foot = model.swing_foot(&after);
            assert!((foot.jacobian * impact.velocity_after).amax() < 1e-12);
            for i in [index::PX, index::PZ, index::SF] {
                assert!(impact.velocity_after[i].abs() < 1e-12);
            }
            let mut applied = foot.jacobian.transpose() * impact.landing;
            for (row, i) in [index::PX, index::PZ, index::SF].into_iter().enumerate() {
                applied[i] += impact.trailing[row];
            }
            let momentum = model.mass_matrix(&k) * (impact.velocity_after - qd);
            assert!((momentum - applied).amax() < 1e-10);
            assert!(model.kinetic_energy(&after) <= model.kinetic_energy(&k) + 1e-12);
            // Relabelled: the landing foot is the base, the old stance foot is where the
            // swing foot now is.
            let relabelled = model.swing_foot(&Kinematics::at_rest(&impact.q)).pose;
            assert!(
                (relabelled - Vector3::new(q[index::PX], q[index::PZ], q[index::SF])).amax()
                    < 1e-12
            );
        }
    }

    /// A corner strike stops that corner and keeps the stance foot still; its impulse is the
    /// joints' momentum change; energy is lost.
    #[test]
    fn a_corner_strike_stops_the_corner() {
        let model = model();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for n in 0..40 {
            let (q, qd) = random_state(&mut rng);
            let k = Kinematics::new(&q, &qd);
            let toe = n % 2 == 0;
            let (after, impulse) = corner_strike(&model, &k, toe).unwrap();
            let [heel_point, toe_point] = model.swing_heel_toe(&Kinematics::new(&q, &after));
            let point = if toe { toe_point } else { heel_point };
            assert!(point.velocity(&after).amax() < 1e-12);
            for i in [index::PX, index::PZ, index::SF] {
                assert!(after[i].abs() < 1e-12);
            }
            let foot = model.swing_foot(&k);
            let generalised = foot.jacobian.transpose()
                * Vector3::new(impulse.horizontal, impulse.vertical, impulse.moment);
            let momentum = model.mass_matrix(&k) * (after - qd);
            let joints = |v: &Coordinates| v.fixed_rows::<JOINTS>(index::JOINT_START).into_owned();
            assert!((joints(&momentum) - joints(&generalised)).amax() < 1e-10);
            let after_energy = model.kinetic_energy(&Kinematics::new(&q, &after));
            assert!(after_energy <= model.kinetic_energy(&k) + 1e-12);
        }
    }
}
