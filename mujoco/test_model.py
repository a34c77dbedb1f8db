"""The MuJoCo plant's tests: MuJoCo's model against the controller's, the harness's encoders
and wire codec against the Rust ones.

Run from the repository root (host-sim built first with `cargo build --release -p host-sim`):

    python3 mujoco/test_model.py
"""

import math
import re
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import coordinates  # noqa: E402
import hostsim  # noqa: E402
import plant  # noqa: E402
import wire  # noqa: E402

# What "the same" means for D and H: the 1e-10, absolute (D's entries are up to
# ~30 kg·m², H's ~500 N at these states; double round-off is ~1e-13).
TOLERANCE = 1e-10
STATES_PER_STANCE = 40


def random_state(rng):
    q = np.concatenate([rng.uniform(-1, 1, 2), rng.uniform(-0.6, 0.6, 1), rng.uniform(-1.2, 1.2, 6)])
    return q, rng.uniform(-4, 4, 9)


def mujoco_dynamics(robot, cmap, q, qd, stance):
    """MuJoCo's M and bias at the controller's state, mapped into its coordinates."""
    m, d = robot.model, robot.data
    qpos, qvel = cmap.state_to_mujoco(q, qd, stance)
    d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, 0.0
    mujoco.mj_forward(m, d)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, M, d.qM)
    J = cmap.jacobian(q, stance)
    D = J.T @ M @ J
    H = J.T @ (d.qfrc_bias + M @ cmap.jacobian_rate_times_rates(q, qd))
    return D, H


def largest_errors(mjcf_text, queries, seed):
    """The largest |D_mj − D| and |H_mj − H| over random states, either leg standing."""
    model, _ = plant.load(mjcf_text=mjcf_text)
    robot = plant.Robot(model)
    cmap = coordinates.CoordinateMap(*coordinates.lengths(model))
    rng = np.random.default_rng(seed)
    worst_d = worst_h = 0.0
    for stance in ("left", "right"):
        for _ in range(STATES_PER_STANCE):
            q, qd = random_state(rng)
            D_ours, H_ours = (np.array(v) for v in queries.dynamics(q, qd))
            D, H = mujoco_dynamics(robot, cmap, q, qd, stance)
            worst_d = max(worst_d, float(np.max(np.abs(D - D_ours))))
            worst_h = max(worst_h, float(np.max(np.abs(H - H_ours))))
    return worst_d, worst_h


class ModelTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.queries = hostsim.Queries()
        cls.model, cls.mjcf = plant.load()
        cls.robot = plant.Robot(cls.model)
        cls.cmap = coordinates.CoordinateMap(*coordinates.lengths(cls.model))

    @classmethod
    def tearDownClass(cls):
        cls.queries.close()

    def test_mass_matrix_and_bias_forces_match_the_controllers_model(self):
        worst_d, worst_h = largest_errors(self.mjcf, self.queries, seed=20)
        print(f"\nlargest |D_MuJoCo - D| = {worst_d:.3e}, |H_MuJoCo - H| = {worst_h:.3e} "
              f"({2 * STATES_PER_STANCE} random states, either leg standing)")
        self.assertLess(worst_d, TOLERANCE)
        self.assertLess(worst_h, TOLERANCE)

    def test_a_model_with_one_mass_changed_is_caught(self):
        # The comparison above can fail: the torso 1 % heavier in MuJoCo's model.
        torso = re.search(r'(<body name="torso">.*?mass=")([^"]+)"', self.mjcf, re.S)
        heavier = self.mjcf[:torso.start(2)] + repr(float(torso.group(2)) * 1.01) + self.mjcf[torso.end(2):]
        worst_d, worst_h = largest_errors(heavier, self.queries, seed=20)
        self.assertGreater(worst_d, 1e-3)
        self.assertGreater(worst_h, 1e-3)

    def test_the_motors_drive_the_controllers_joints(self):
        # Jᵀ τ_MuJoCo = B u: the motor torques are the generalised forces of the joints.
        rng = np.random.default_rng(7)
        for stance in ("left", "right"):
            q, qd = random_state(rng)
            u = rng.uniform(-50, 50, 6)
            qpos, qvel = self.cmap.state_to_mujoco(q, qd, stance)
            d = self.robot.data
            d.qpos[:], d.qvel[:] = qpos, qvel
            self.robot.apply(u)
            mujoco.mj_forward(self.model, d)
            generalised = self.cmap.jacobian(q, stance).T @ d.qfrc_actuator
            s = 0 if stance == "left" else 3
            n = 3 - s
            # (θ_sa, θ_sk, θ_sh, θ_nsh, θ_nsk, θ_nsa) from (hip, knee, ankle) per leg.
            expected = [0, 0, 0, u[s + 2], u[s + 1], u[s], u[n], u[n + 1], u[n + 2]]
            np.testing.assert_allclose(generalised, expected, rtol=0, atol=1e-12)

    def test_the_map_puts_the_stance_ankle_where_the_controller_has_it_and_inverts(self):
        rng = np.random.default_rng(3)
        for stance in ("left", "right"):
            q, qd = random_state(rng)
            qpos, qvel = self.cmap.state_to_mujoco(q, qd, stance)
            d = self.robot.data
            d.qpos[:], d.qvel[:] = qpos, qvel
            mujoco.mj_kinematics(self.model, d)
            ankle = d.xpos[self.robot.feet[stance]]
            self.assertAlmostEqual(ankle[0], q[0], delta=1e-12)
            self.assertAlmostEqual(ankle[2], q[1], delta=1e-12)
            # The foot's x axis is along the sole: its angle is θ_sf.
            x_axis = d.xmat[self.robot.feet[stance]].reshape(3, 3)[:, 0]
            self.assertAlmostEqual(math.atan2(x_axis[2], x_axis[0]), q[2], delta=1e-12)
            back_q, back_qd = self.cmap.from_mujoco(qpos, qvel, stance)
            np.testing.assert_allclose(back_q, q, atol=1e-12)
            np.testing.assert_allclose(back_qd, qd, atol=1e-9)

    def test_the_harness_counts_as_the_rust_encoders_do(self):
        walk = self.queries.walk()
        n = walk["counts_per_revolution"]
        quantum = math.tau / n[0]
        rng = np.random.default_rng(11)
        cases = [rng.uniform(-3, 3, 6) for _ in range(200)]
        # Exact ties and their neighbours, where round-half-even would differ.
        for k in (0.5, 1.5, -0.5, -2.5, 1000.5):
            cases.append([k * quantum, np.nextafter(k * quantum, 0), np.nextafter(k * quantum, 9),
                          -k * quantum, 0.0, -0.0])
        # Far past the i32 range: saturated, as Rust's `as` does.
        cases.append([1e12, -1e12, 1e300, -1e300, 4e6, -4e6])
        for angles in cases:
            self.assertEqual(
                plant.quantise(angles, n, walk["zero_offset"], walk["direction"]),
                self.queries.counts(angles), f"{list(angles)}")
        # With other encoders too: a zero offset and a reversed direction.
        self.assertEqual(plant.quantise([0.1] * 6, [1000] * 6, [7] * 6, [-1.0] * 6), [7 - 16] * 6)
        # Non-finite angles (a diverged state) count as Rust's `as i32` has them.
        self.assertEqual(plant.quantise([math.nan, math.inf, -math.inf, 0, 0, 0], n, [0] * 6, [1] * 6),
                         [0, 2**31 - 1, -(2**31), 0, 0, 0])

    def test_joint_torques_map_to_the_motors_by_the_jacobians_transpose(self):
        # The controller's generalised forces of motor torques τ_mj (on MuJoCo's joint dofs,
        # none on the root's) are Jᵀ τ_mj: torques_to_motors must invert that for the joints.
        rng = np.random.default_rng(5)
        for stance in ("left", "right"):
            for _ in range(20):
                q, _ = random_state(rng)
                u = rng.uniform(-30.0, 30.0, 6)
                tau_mj = np.zeros(coordinates.DOF)
                tau_mj[3:] = coordinates.torques_to_motors(u, stance)
                generalised = self.cmap.jacobian(q, stance).T @ tau_mj
                np.testing.assert_allclose(generalised[:3], 0.0, atol=1e-12)
                np.testing.assert_allclose(generalised[3:], u, rtol=0, atol=1e-12)

    def test_the_frames_are_the_rust_servers(self):
        walk = self.queries.walk()
        q, qd = np.array(walk["q"]), np.array(walk["qd"])
        qpos, _ = self.cmap.state_to_mujoco(q, qd, walk["stance"])
        angles = qpos[3:]
        counts = plant.quantise(angles, walk["counts_per_revolution"], walk["zero_offset"], walk["direction"])
        contact = [150.0, 130.0, 0.0, 0.0]
        with wire.ServeLink() as link:
            r = link.exchange(wire.sensor_frame(1, 0.0, counts, contact))
            self.assertEqual((r.answer, r.echo, r.status, r.tick), ("frame", 1, "walking", "solved"))
            self.assertEqual(r.stance, "left")
            self.assertTrue(all(math.isfinite(u) for u in r.torques))
            bad = bytearray(wire.sensor_frame(2, 0.001, counts, contact))
            bad[20] ^= 0x04
            r = link.exchange(bytes(bad))
            self.assertEqual((r.answer, r.last_rejection, r.rejected), ("rejected", "crc", 1))
            r = link.exchange(wire.sensor_frame(3, 0.002, counts, contact))
            self.assertEqual((r.answer, r.echo), ("frame", 3))
        for raw in (b"", b"\x00", b"\x11\x22\x00\x33", bytes(range(1, 255)) * 2):
            self.assertEqual(wire.cobs_decode(wire.cobs_encode(raw)), raw)
        self.assertEqual(wire.crc32(b"123456789"), 0xCBF43926)


if __name__ == "__main__":
    unittest.main(verbosity=2)
