//! Standing postures of the biped for tests and benchmarks.

use controller::biped::{BipedModel, Coordinates, JOINTS, Kinematics, index};

/// A one-legged standing posture: stance foot flat at the origin, stance knee bent 0.1 rad,
/// torso upright, swing leg lifted forward (hip −0.4, knee 0.8 rad) with its foot flat, and
/// the stance ankle angle found by bisection so that the centre of mass is `com_ahead` m in
/// front of the stance ankle.
#[must_use]
pub fn one_legged_stance(model: &BipedModel, com_ahead: f64) -> Coordinates {
    let ankle_height = model.parameters().foot.ankle_height;
    let posture = |theta_sa: f64| {
        let (sk, nsh, nsk) = (0.1, -0.4, 0.8);
        let sh = -(theta_sa + sk);
        // φ_nsf = φ_tor − θ_nsh − θ_nsk − θ_nsa = 0 with φ_tor = 0.
        let nsa = -nsh - nsk;
        Coordinates::from([0.0, ankle_height, 0.0, theta_sa, sk, sh, nsh, nsk, nsa])
    };
    let (mut lo, mut hi) = (-0.4, 0.4);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        // A larger θ_sa tips the leg back (−x), so the COM's x decreases with θ_sa.
        let com = model.center_of_mass(&Kinematics::at_rest(&posture(mid)));
        if com.x > com_ahead {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    posture(0.5 * (lo + hi))
}

/// The six joint angles of `q` (θ_sa … θ_nsa), e.g. as a joint-PD target.
#[must_use]
pub fn joint_angles(q: &Coordinates) -> [f64; JOINTS] {
    let mut joints = [0.0; JOINTS];
    for (j, value) in joints.iter_mut().zip(q.iter().skip(index::JOINT_START)) {
        *j = *value;
    }
    joints
}
