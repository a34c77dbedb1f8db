"""MuJoCo's robot as the robot loop's hardware: the model, its sensors, its motors.

Owns loading the MJCF (written by `host-sim model --export-mjcf` from the configuration's
model, so a URDF given with --urdf arrives here too), setting the contact and the timestep a
run asks for, and reading the sensors the robot loop takes: the six encoders quantised as
the configuration's encoders count (`quantise`, checked against the Rust `SensorConfig::counts`
by the model test) and the normal load under each heel and toe (MuJoCo's touch sensors at
the sole's ends). Does not own the link to the loop (`wire`) or the run (`walk.py`).
"""

import math
import tempfile
from pathlib import Path

import mujoco
import numpy as np

import hostsim

MOTORS = ["left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"]
TOUCH = ["left_heel", "left_toe", "right_heel", "right_toe"]


def load(config=None, urdf=None, mjcf_text=None, ground_step=None):
    """MuJoCo's model of the configuration (or of `mjcf_text`, an MJCF document) and its
    MJCF text; with a ground step of `ground_step` m if given."""
    if mjcf_text is None:
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "robot.xml"
            hostsim.export_mjcf(path, config, urdf)
            mjcf_text = path.read_text()
    if ground_step is not None:
        mjcf_text = with_ground_step(mjcf_text, ground_step)
    return mujoco.MjModel.from_xml_string(mjcf_text), mjcf_text


LANE_BITS = {"left": 2, "right": 4}
# Lane boxes: 10 m, longer than any walk here (20 steps are 2.4 m) and short enough for
# MuJoCo's box-box test (at 1 km it misses contacts); thick enough that no foot reaches under.
LANE_HALF_LENGTH, LANE_HALF_THICKNESS = 5.0, 0.05


def with_ground_step(mjcf_text, height):
    """The MJCF with a ground step of `height` (m, ±): a lane box for each foot on a mocap body
    (`Robot.set_ground_edge` moves it), each sole colliding with the floor and its own lane,
    and for a step down the floor at the lower level. What collides is set here, before
    compiling: MuJoCo filters body pairs by the contact bits their geoms had then, and does not
    look again at a world geom moved after."""
    boxes = "".join(
        f'\n    <body name="lane_{leg}" mocap="true" pos="0 0 -10"><geom name="lane_{leg}" type="box" '
        f'size="{LANE_HALF_LENGTH} 0.1 {LANE_HALF_THICKNESS}" conaffinity="{bit}" rgba="0.5 0.7 0.5 1"/></body>'
        for leg, bit in LANE_BITS.items()
    )
    anchor = '<geom name="floor"'
    at = mjcf_text.index(anchor)
    end = mjcf_text.index("/>", at) + 2
    floor = mjcf_text[at:end]
    if height < 0:
        floor = floor.replace(anchor, f'{anchor} pos="0 0 {height!r}"')
    text = mjcf_text[:at] + floor + boxes + mjcf_text[end:]
    for leg, bit in LANE_BITS.items():
        sole = f'<geom name="{leg}_sole"'
        at = text.index(sole)
        end = text.index("/>", at)
        text = text[:at] + text[at:end].replace('contype="1"', f'contype="{1 | bit}"') + text[end:]
    return text


def round_half_away(x):
    """libm's round: to the nearest integer, halves away from zero."""
    t = math.trunc(x)
    if abs(x - t) >= 0.5:
        t += math.copysign(1.0, x)
    return t


def quantise(angles, counts_per_revolution, zero_offset, direction):
    """The counts each encoder reads at `angles` (rad, per motor): c₀ + round(d·θ·N/2π), as
    controller::robot::SensorConfig::counts computes it, operation for operation."""
    counts = []
    for angle, n, c0, d in zip(angles, counts_per_revolution, zero_offset, direction):
        x = float(d) * float(angle) * float(n) / math.tau
        c = float(c0) + (round_half_away(x) if math.isfinite(x) else x)
        # Rust's `as i32`: saturating, NaN to 0 (a diverged state still makes a frame, which
        # the loop rejects as out of range).
        counts.append(0 if c != c else int(max(min(c, 2**31 - 1), -(2**31))))
    return counts


class Robot:
    """MuJoCo's model and data with the ids the harness reads."""

    def __init__(self, model):
        self.model = model
        self.data = mujoco.MjData(model)
        ids = lambda kind, names: [mujoco.mj_name2id(model, kind, n) for n in names]
        self.touch = ids(mujoco.mjtObj.mjOBJ_SENSOR, TOUCH)
        self.touch_adr = [int(model.sensor_adr[i]) for i in self.touch]
        self.joint_qpos = [int(model.jnt_qposadr[j]) for j in ids(mujoco.mjtObj.mjOBJ_JOINT, MOTORS)]
        self.joint_dof = [int(model.jnt_dofadr[j]) for j in ids(mujoco.mjtObj.mjOBJ_JOINT, MOTORS)]
        self.actuators = ids(mujoco.mjtObj.mjOBJ_ACTUATOR, MOTORS)
        self.feet = dict(zip(["left", "right"], ids(mujoco.mjtObj.mjOBJ_BODY, ["left_foot", "right_foot"])))
        self.soles = dict(zip(["left", "right"], ids(mujoco.mjtObj.mjOBJ_GEOM, ["left_sole", "right_sole"])))
        self.torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        if -1 in self.touch + self.actuators or -1 in self.feet.values():
            raise ValueError("the MJCF is not host-sim's: a motor, touch sensor or foot is missing")

    def set_contact(self, solref=None, solimp=None, friction=None):
        """Every geom's contact parameters (only the soles and the floor collide)."""
        for g in range(self.model.ngeom):
            if solref is not None:
                self.model.geom_solref[g] = solref
            if solimp is not None:
                self.model.geom_solimp[g] = solimp
            if friction is not None:
                self.model.geom_friction[g][0] = friction

    def set_ground_step(self, height):
        """Each foot on its own lane (the feet overlap in the plane, so one lane's edge can lie
        under the other foot): the ground `height` higher from each lane's edge on (the model
        loaded with `with_ground_step` of the same height), the edges beyond reach until
        `set_ground_edge` places them."""
        m = mujoco
        self.lanes = {leg: m.mj_name2id(self.model, m.mjtObj.mjOBJ_GEOM, f"lane_{leg}") for leg in LANE_BITS}
        if -1 in self.lanes.values():
            raise ValueError("the MJCF has no lanes: load it through with_ground_step")
        self.ground_height = height
        for leg in LANE_BITS:
            self.set_ground_edge(leg, LANE_HALF_LENGTH if height < 0 else 1e3)

    def set_ground_edge(self, leg, x):
        """Where `leg`'s lane changes height, m along x."""
        body = self.model.geom_bodyid[self.lanes[leg]]
        mocap = self.model.body_mocapid[body]
        if self.ground_height >= 0:
            self.data.mocap_pos[mocap] = [x + LANE_HALF_LENGTH, 0.0, self.ground_height - LANE_HALF_THICKNESS]
        else:
            self.data.mocap_pos[mocap] = [x - LANE_HALF_LENGTH, 0.0, -LANE_HALF_THICKNESS]

    def joint_angles(self):
        return [float(self.data.qpos[i]) for i in self.joint_qpos]

    def loads(self):
        """Left heel, left toe, right heel, right toe, N (the touch sensors)."""
        return [float(self.data.sensordata[a]) for a in self.touch_adr]

    def apply(self, torques):
        for a, u in zip(self.actuators, torques):
            self.data.ctrl[a] = u
