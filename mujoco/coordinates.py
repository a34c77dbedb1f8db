"""The map between the controller's coordinates and MuJoCo's, both ways, with its Jacobian.

Owns the change of coordinates and nothing else. The controller's (docs/conventions.md) are
the stance foot's pose and the joints,

    q = (p_x, p_z, θ_sf, θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa),

the stance leg a label that changes at each step. MuJoCo's model (experiments/src/mjcf.rs)
has one fixed tree rooted at the torso,

    qpos = (x_hip, z_hip, φ_tor, left hip, knee, ankle, right hip, knee, ankle),

whose six joint angles are the motors' (each joint is the parent's absolute angle minus the
child's, which is the controller's joint angle for either leg in either role). So with the
absolute angles φ_sc = θ_sf + θ_sa, φ_st = φ_sc + θ_sk, φ_tor = φ_st + θ_sh,

    (x_hip, z_hip) = (p_x, p_z) + L_c(−sin φ_sc, cos φ_sc) + L_t(−sin φ_st, cos φ_st),

and the joints are a permutation: the stance leg's (hip, knee, ankle) = (θ_sh, θ_sk, θ_sa),
the swing leg's = (θ_nsh, θ_nsk, θ_nsa). q̇_mj = J(q) q̇ and q̈_mj = J q̈ + J̇q̇, with J̇q̇
non-zero only in the hip's rows (the centripetal terms). The model test checks D = JᵀMJ and
H = Jᵀ(bias + M J̇q̇) against the controller's.
"""

import math

import numpy as np

DOF = 9
# Positions of the controller's coordinates.
PX, PZ, SF, SA, SK, SH, NSH, NSK, NSA = range(DOF)
# MuJoCo's qpos (experiments/src/mjcf.rs's JOINTS).
X, Z, PITCH = 0, 1, 2
LEG_OFFSET = {"left": 3, "right": 6}
HIP, KNEE, ANKLE = 0, 1, 2


def other(leg):
    return "right" if leg == "left" else "left"


def lengths(model):
    """(L_t, L_c) as MuJoCo's model has them: the calf's and the foot's offsets below their
    parents."""
    import mujoco

    thigh = -model.body_pos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "left_calf")][2]
    calf = -model.body_pos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "left_foot")][2]
    return float(thigh), float(calf)


def joint_permutation(stance):
    """perm[i] = the controller's coordinate of MuJoCo's joint i (3..8)."""
    s, n = LEG_OFFSET[stance], LEG_OFFSET[other(stance)]
    perm = {s + HIP: SH, s + KNEE: SK, s + ANKLE: SA, n + HIP: NSH, n + KNEE: NSK, n + ANKLE: NSA}
    return perm


def torques_to_motors(u, stance):
    """The six motors' torques (MuJoCo's joint order, left hip, knee, ankle, right hip, knee,
    ankle) for the controller's joint torques u = (u_sa, u_sk, u_sh, u_nsh, u_nsk, u_nsa)
    with `stance` standing: the generalised forces map by Jᵀ, and J's joint rows are the
    permutation (the hip, knee and ankle joints are each a motor's coordinate)."""
    motors = [0.0] * 6
    for i, j in joint_permutation(stance).items():
        motors[i - LEG_OFFSET["left"]] = float(u[j - SA])
    return motors


class CoordinateMap:
    """The change of coordinates for a model with thigh `thigh` and calf `calf` long."""

    def __init__(self, thigh, calf):
        self.thigh, self.calf = thigh, calf

    def _angles(self, q):
        phi_sc = q[SF] + q[SA]
        phi_st = phi_sc + q[SK]
        return phi_sc, phi_st, phi_st + q[SH]

    def to_mujoco(self, q, stance):
        """qpos for the controller's q with `stance` standing."""
        q = np.asarray(q, dtype=float)
        phi_sc, phi_st, phi_tor = self._angles(q)
        qpos = np.zeros(DOF)
        qpos[X] = q[PX] - self.calf * math.sin(phi_sc) - self.thigh * math.sin(phi_st)
        qpos[Z] = q[PZ] + self.calf * math.cos(phi_sc) + self.thigh * math.cos(phi_st)
        qpos[PITCH] = phi_tor
        for i, j in joint_permutation(stance).items():
            qpos[i] = q[j]
        return qpos

    def jacobian(self, q, stance):
        """J = ∂qpos/∂q at q."""
        q = np.asarray(q, dtype=float)
        phi_sc, phi_st, _ = self._angles(q)
        J = np.zeros((DOF, DOF))
        J[X, PX] = 1.0
        J[Z, PZ] = 1.0
        cx = -self.calf * math.cos(phi_sc) - self.thigh * math.cos(phi_st)
        cz = -self.calf * math.sin(phi_sc) - self.thigh * math.sin(phi_st)
        J[X, SF] = J[X, SA] = cx
        J[Z, SF] = J[Z, SA] = cz
        J[X, SK] = -self.thigh * math.cos(phi_st)
        J[Z, SK] = -self.thigh * math.sin(phi_st)
        J[PITCH, [SF, SA, SK, SH]] = 1.0
        for i, j in joint_permutation(stance).items():
            J[i, j] = 1.0
        return J

    def jacobian_rate_times_rates(self, q, qd):
        """J̇q̇: the part of q̈_mj that q̈ does not give (the hip's centripetal terms)."""
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        phi_sc, phi_st, _ = self._angles(q)
        w_sc = qd[SF] + qd[SA]
        w_st = w_sc + qd[SK]
        out = np.zeros(DOF)
        out[X] = self.calf * math.sin(phi_sc) * w_sc**2 + self.thigh * math.sin(phi_st) * w_st**2
        out[Z] = -self.calf * math.cos(phi_sc) * w_sc**2 - self.thigh * math.cos(phi_st) * w_st**2
        return out

    def state_to_mujoco(self, q, qd, stance):
        """(qpos, qvel) for the controller's state."""
        return self.to_mujoco(q, stance), self.jacobian(q, stance) @ np.asarray(qd, dtype=float)

    def from_mujoco(self, qpos, qvel, stance):
        """The controller's (q, q̇) for MuJoCo's state with `stance` standing."""
        qpos = np.asarray(qpos, dtype=float)
        q = np.zeros(DOF)
        for i, j in joint_permutation(stance).items():
            q[j] = qpos[i]
        phi_st = qpos[PITCH] - q[SH]
        phi_sc = phi_st - q[SK]
        q[SF] = phi_sc - q[SA]
        q[PX] = qpos[X] + self.calf * math.sin(phi_sc) + self.thigh * math.sin(phi_st)
        q[PZ] = qpos[Z] - self.calf * math.cos(phi_sc) - self.thigh * math.cos(phi_st)
        qd = np.linalg.solve(self.jacobian(q, stance), np.asarray(qvel, dtype=float))
        return q, qd
