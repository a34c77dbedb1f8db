"""`walk` in MuJoCo: the robot loop (`host-sim serve`, the firmware's frame server with the
host's build of the same tick) walking MuJoCo's model of the robot, a second plant that
shares no code with ours.

Owns the run: the start (the state `host-sim walk` starts from, mapped into MuJoCo's
coordinates), the clock (MuJoCo steps at its timestep; every control period the harness
reads the sensors, sends the frame, and holds the reply's six torques for the period), the
conditions (contact, friction, a ground step, a push), when a run ends, and what it writes:
summary.json (steps, step length, period, speed, each landing's double support, foot slip,
swing clearance, contact wrench and centre of pressure, the loop's statuses), walk.csv
(one row per tick) and the figures (mujoco_*.svg, drawn by `host-sim mujoco-figures` from
those two files). The physical figures are MuJoCo's own (its contact forces, its bodies'
positions), not our plant's checks.

    python3 mujoco/walk.py --out out/mujoco-walk            # the main job's gait, 20 steps
    python3 mujoco/walk.py --steps 3 --out out/mujoco-ci    # CI's short walk

Exit codes as host-sim's: 0 every step asked walked, 1 the run could not run, 2 a usage
error, 3 the run ended before its steps (summary.json's `ended` says why).
"""

import argparse
import csv
import json
import math
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import coordinates  # noqa: E402
import hostsim  # noqa: E402
import plant  # noqa: E402
import wire  # noqa: E402

SCHEMA = 1
# The run ends when the hip falls below this fraction of its starting height (a fall the
# loop's supervisor did not catch), or at 3 nominal steps per step asked and a second
# (`host-sim walk`'s limit).
FALLEN_HIP_FRACTION = 0.6


def positive(text):
    v = float(text)
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"must be a finite number > 0, not {text}")
    return v


def finite(text):
    v = float(text)
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be a finite number, not {text}")
    return v


class UsageError(Exception):
    """A value the run cannot take, found once the configuration is known (exit code 2)."""


def step_index(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 0, not {text}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0, not {text}")
    return v


def steps_count(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer in 1..=1000, not {text}") from None
    if not 1 <= v <= 1000:
        raise argparse.ArgumentTypeError(f"must be in 1..=1000, not {text}")
    return v


def arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, default=Path("out/mujoco-walk"), help="output directory")
    p.add_argument("--steps", type=steps_count, help="steps to walk (default: the configuration's)")
    p.add_argument("--config", type=Path, help="host-sim --config FILE")
    p.add_argument("--urdf", type=Path, help="host-sim --urdf FILE")
    p.add_argument("--timestep", type=positive, default=None,
                   help="MuJoCo's step, s (default: the MJCF's, 0.1 ms); the control period must be a whole number of them")
    p.add_argument("--no-contact-interrupt", dest="contact_interrupt", action="store_false",
                   help="sample only on the control clock, not also when a foot's load rises through the contact threshold")
    p.add_argument("--firmware", type=Path, metavar="ELF",
                   help="the firmware image in QEMU computes every tick instead of host-sim serve, which answers the same "
                        "frames beside it and is compared bit for bit (build the image with "
                        "(cd firmware && scripts/cargo build --release --locked)); only the compiled-in configuration")
    p.add_argument("--qemu", default="qemu-system-arm", help="the QEMU binary for --firmware")
    p.add_argument("--integrator", choices=["Euler", "implicitfast", "RK4"], default="Euler")
    p.add_argument("--solref", type=finite, nargs=2, metavar=("TIMECONST", "DAMPRATIO"),
                   help="contact solref (default MuJoCo's 0.02 1)")
    p.add_argument("--solimp", type=finite, nargs=3, metavar=("D0", "DWIDTH", "WIDTH"),
                   help="contact solimp (default MuJoCo's 0.9 0.95 0.001)")
    p.add_argument("--friction", type=positive, help="ground friction coefficient (default the configuration's, 0.8)")
    p.add_argument("--ground-step", type=finite, metavar="HEIGHT_M",
                   help="a step of the ground, m (±), under the landing that ends step --ground-step-at")
    p.add_argument("--ground-step-at", type=step_index, default=10, metavar="STEP")
    p.add_argument("--push", type=finite, metavar="IMPULSE_NS",
                   help="a forward push on the torso, N·s, over --push-duration at mid-step --push-at")
    p.add_argument("--push-at", type=step_index, default=10, metavar="STEP")
    p.add_argument("--push-duration", type=positive, default=0.1, metavar="S")
    a = p.parse_args(argv)
    if a.solref is not None and a.solref[0] <= 0:
        p.error("--solref: the time constant must be > 0")
    if a.firmware is not None and (a.config is not None or a.urdf is not None):
        p.error("--firmware: the image runs its compiled-in configuration; --config and --urdf cannot change it")
    if a.ground_step is not None and abs(a.ground_step) > 0.1:
        p.error("--ground-step: at most 0.1 m either way")
    return a


class Run:
    """One walk of MuJoCo's robot through the robot loop."""

    def __init__(self, args):
        self.args = args
        self.queries = hostsim.Queries(args.config, args.urdf)
        self.walk = self.queries.walk()
        if self.walk["contact"] == "switches":
            raise UsageError("--config: the harness reads load cells; sensors.contact = switches is not supported")
        model, self.mjcf = plant.load(args.config, args.urdf, ground_step=args.ground_step)
        self.robot = plant.Robot(model)
        if args.ground_step is not None:
            self.robot.set_ground_step(args.ground_step)
        if args.timestep is not None:
            model.opt.timestep = args.timestep
        model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{args.integrator.upper()}")
        self.robot.set_contact(solref=args.solref, solimp=args.solimp, friction=args.friction)
        self.period = 1.0 / self.walk["control_rate"]
        ratio = self.period / model.opt.timestep
        self.substeps = round(ratio)
        if self.substeps < 1 or abs(ratio - self.substeps) > 1e-9:
            raise UsageError(f"--timestep: the control period {self.period} s is not a whole number of "
                             f"{model.opt.timestep} s steps")
        self.cmap = coordinates.CoordinateMap(*coordinates.lengths(model))
        self.steps = args.steps or self.walk["steps"]

    def start(self):
        q, qd, stance = np.array(self.walk["q"]), np.array(self.walk["qd"]), self.walk["stance"]
        qpos, qvel = self.cmap.state_to_mujoco(q, qd, stance)
        d = self.robot.data
        d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, 0.0
        mujoco.mj_forward(self.robot.model, d)
        return q

    def foot(self, leg):
        """The ankle's (x, z), the foot's angle, and the sole's lowest end's height."""
        d, m = self.robot.data, self.robot.model
        b = self.robot.feet[leg]
        x_axis = d.xmat[b].reshape(3, 3)[:, 0]
        ends = [d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{leg}_{e}")][2]
                for e in ("heel", "toe")]
        return float(d.xpos[b][0]), float(d.xpos[b][2]), math.atan2(x_axis[2], x_axis[0]), float(min(ends))

    def sole_ends_x(self, leg):
        """The x of the sole's heel and toe ends (their touch sites' centres)."""
        d, m = self.robot.data, self.robot.model
        return [float(d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{leg}_{e}")][0])
                for e in ("heel", "toe")]

    def ground_forces(self):
        """Per foot: (F_x, F_z, Σ F_z·s, contacts) of the ground on its sole, s the contact's
        place along the sole ahead of the ankle."""
        m, d = self.robot.model, self.robot.data
        out = {leg: [0.0, 0.0, 0.0, 0] for leg in ("left", "right")}
        f6 = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            for leg, sole in self.robot.soles.items():
                if sole not in (c.geom1, c.geom2):
                    continue
                mujoco.mj_contactForce(m, d, i, f6)
                force = c.frame.reshape(3, 3).T @ f6[:3]
                if c.geom1 == sole:
                    force = -force
                b = self.robot.feet[leg]
                along = d.xmat[b].reshape(3, 3)[:, 0] @ (c.pos - d.xpos[b])
                acc = out[leg]
                acc[0] += float(force[0])
                acc[1] += float(force[2])
                acc[2] += float(force[2] * along)
                acc[3] += 1
        return out

    def sample(self, link, t, ticks, landings, interrupt):
        """One frame at time `t` from MuJoCo's sensors now: sent, answered, recorded."""
        m, d = self.robot.model, self.robot.data
        mujoco.mj_forward(m, d)
        angles = self.robot.joint_angles()
        counts = plant.quantise(angles, self.walk["counts_per_revolution"],
                                self.walk["zero_offset"], self.walk["direction"])
        loads = self.robot.loads()
        # Rates go in the frame only where the configuration's hardware measures them.
        rates = ([float(d.qvel[i]) for i in self.robot.joint_dof]
                 if self.walk["rates"] == "measured" else None)
        self.sequence += 1
        reply = link.exchange(wire.sensor_frame(self.sequence, t, counts, loads, rates=rates))
        if reply.answer != "frame":
            raise RuntimeError(f"t = {t} s: the loop answered {reply.answer} ({reply.last_rejection})")
        forces = self.ground_forces()
        feet = {leg: self.foot(leg) for leg in ("left", "right")}
        if reply.touchdown is not None:
            landings.append({"tick": len(ticks), "t_s": t, "leg": reply.stance, "source": reply.touchdown,
                             "step": reply.step, "interrupt": interrupt})
        stance = reply.stance
        swing = coordinates.other(stance)
        fs = forces[stance]
        ticks.append({
            "t": t, "interrupt": interrupt, "step": reply.step, "stance": stance, "status": reply.status,
            "tick": reply.tick, "supervisor": reply.supervisor, "cause": reply.cause,
            "cause_value": reply.cause_value, "frame_check": reply.frame_check,
            "tau": reply.tau, "touchdown": reply.touchdown or "",
            "torques": list(reply.torques), "loads": loads, "counts": counts,
            "qpos": [float(v) for v in d.qpos], "qvel": [float(v) for v in d.qvel],
            "stance_fx": fs[0], "stance_fz": fs[1],
            "stance_cop": fs[2] / fs[1] if fs[1] > 1e-9 else float("nan"),
            "swing_fz": forces[swing][1],
            "stance_ankle_x": feet[stance][0], "stance_foot_angle": feet[stance][2],
            "stance_ends_x": self.sole_ends_x(stance),
            "stance_ends_load": loads[0:2] if stance == "left" else loads[2:4],
            "swing_sole_z": feet[swing][3],
            "wrench_qp": list(reply.wrench),
            "rates_estimated": list(reply.rates),
            "rates_true": [float(d.qvel[i]) for i in self.robot.joint_dof],
        })
        self.robot.apply(reply.torques)
        return reply

    def run(self):
        m, d = self.robot.model, self.robot.data
        q0 = self.start()
        hip0 = float(d.qpos[coordinates.Z])
        ticks, substeps, landings = [], [], []
        ended = None
        self.sequence = 0
        step_time = self.walk["step_time"]
        limit = self.steps * 3.0 * step_time + 1.0
        threshold = self.walk["contact"]["load_cells"]["threshold"]
        push = None
        edges = {}
        started = time.monotonic()
        if self.args.firmware is not None:
            link_context = wire.ComparedLink(wire.QemuLink(self.args.firmware, self.args.qemu), wire.ServeLink())
        else:
            link_context = wire.ServeLink(self.args.config, self.args.urdf)
        self.link = link_context
        with link_context as link:
            k = 0
            previous = {leg: 0.0 for leg in ("left", "right")}
            while True:
                t = k * self.period
                reply = self.sample(link, t, ticks, landings, interrupt=False)
                if reply.step >= self.steps:
                    ended = {"reason": "steps", "t_s": t}
                    break
                if reply.status != "walking" or reply.supervisor in ("safe_damping", "motors_off"):
                    ended = {"reason": "the loop left walking", "t_s": t, "status": reply.status,
                             "supervisor": reply.supervisor, "cause": reply.cause,
                             "cause_value": reply.cause_value, "tick": reply.tick,
                             "frame_check": reply.frame_check}
                    break
                if d.qpos[coordinates.Z] < FALLEN_HIP_FRACTION * hip0:
                    ended = {"reason": "fell: the hip below 60 % of its starting height", "t_s": t}
                    break
                if t > limit:
                    ended = {"reason": "time limit", "t_s": t}
                    break
                # The ground step: as our plant's (plant::Ground::Step), the landing that ends
                # step `ground_step_at` is the first on the new height, and a swing foot is over
                # the new level once ahead of the middle of the stance sole. So at the start of
                # that step and of the next, the swing foot's lane gets its edge there.
                if self.args.ground_step is not None and reply.step in (self.args.ground_step_at,
                                                                        self.args.ground_step_at + 1) \
                        and reply.step not in edges:
                    edges[reply.step] = sum(self.sole_ends_x(reply.stance)) / 2
                    self.robot.set_ground_edge(coordinates.other(reply.stance), edges[reply.step])
                # The push: its impulse over its duration, from mid-step `push_at`.
                if self.args.push is not None and push is None and reply.step == self.args.push_at \
                        and reply.tau == reply.tau and reply.tau >= 0.5 * step_time:
                    push = (t, t + self.args.push_duration)
                force = (self.args.push / self.args.push_duration
                         if push is not None and push[0] <= t < push[1] else 0.0)
                d.xfrc_applied[self.robot.torso][0] = force
                for i in range(self.substeps):
                    mujoco.mj_step(m, d)
                    f = self.ground_forces()
                    substeps.append((float(d.time), f["left"][1], f["right"][1],
                                     f["left"][0], f["right"][0]))
                    # A foot's load rising through the contact threshold between two ticks: a
                    # frame at once, as a contact interrupt samples a robot's firmware (and as
                    # `host-sim walk` samples at each touchdown); the tick's clock runs on.
                    edge = any(previous[leg] < threshold <= f[leg][1] for leg in previous)
                    previous = {leg: f[leg][1] for leg in previous}
                    if edge and self.args.contact_interrupt and i < self.substeps - 1:
                        self.sample(link, t + (i + 1) * m.opt.timestep, ticks, landings, interrupt=True)
                k += 1
        self.queries.close()
        self.edges = {str(k): v for k, v in edges.items()}
        return ticks, substeps, landings, ended, q0, time.monotonic() - started


def summarise(run, ticks, substeps, landings, ended, wall):
    """summary.json's figures, from the run's own record."""
    threshold = run.walk["contact"]["load_cells"]["threshold"]
    steps = []
    sub = np.array(substeps) if substeps else np.zeros((0, 5))
    t_sub = sub[:, 0]
    force = {"left": sub[:, 1], "right": sub[:, 2]}
    # Landing j ends step j: the stance leg's ankle before and after, the time between.
    touchdowns = landings
    previous_t = 0.0
    previous_x = ticks[0]["stance_ankle_x"]
    previous_stance = ticks[0]["stance"]
    for j, landing in enumerate(touchdowns):
        k = landing["tick"]
        in_step = [r for r in ticks if previous_t <= r["t"] < landing["t_s"] and not r["interrupt"]]
        new_x = ticks[k]["stance_ankle_x"]
        duration = landing["t_s"] - previous_t
        length = new_x - previous_x
        # Double support: from the landing foot's first load after mid-step to the old stance
        # foot's last, at MuJoCo's step.
        leg, old = landing["leg"], previous_stance
        window = (t_sub > previous_t + 0.5 * duration) & (t_sub <= landing["t_s"] + 0.5)
        loaded = np.nonzero(window & (force[leg] > 0))[0]
        double_support = None
        first_contact = None
        if loaded.size:
            i0 = loaded[0]
            first_contact = float(t_sub[i0])
            released = np.nonzero((t_sub > t_sub[i0]) & (force[old] <= 0))[0]
            if released.size:
                double_support = float(t_sub[released[0]] - t_sub[i0])
        single = [r for r in in_step if r["swing_fz"] <= 0 and r["stance_fz"] > 0]
        mid = [r for r in in_step if previous_t + 0.1 * duration <= r["t"] <= previous_t + 0.9 * duration]
        # Slip: how far a loaded end of the stance sole (heel or toe, bearing more than the
        # contact threshold) moved along the ground from where it was at the step's start; a
        # foot rolling on its heel moves its toe, not its heel.
        slip = []
        if in_step:
            start_ends = in_step[0]["stance_ends_x"]
            for r in in_step:
                for e in (0, 1):
                    if r["stance_ends_load"][e] > threshold:
                        slip.append(abs(r["stance_ends_x"][e] - start_ends[e]))
        cops = [r["stance_cop"] for r in single if r["stance_cop"] == r["stance_cop"]]
        steps.append({
            "step": j,
            "duration_s": duration,
            "length_m": length,
            "speed_mps": length / duration if duration > 0 else None,
            "touchdown_s": landing["t_s"],
            "touchdown_source": landing["source"],
            "first_contact_s": first_contact,
            "double_support_s": double_support,
            "stance_foot_slip_m": max(slip) if slip else None,
            "stance_foot_angle_max_rad": max(abs(r["stance_foot_angle"]) for r in in_step) if in_step else None,
            "min_swing_clearance_m": min(r["swing_sole_z"] for r in mid) if mid else None,
            "cop_min_m": min(cops) if cops else None,
            "cop_max_m": max(cops) if cops else None,
            "min_normal_force_n": min(r["stance_fz"] for r in single) if single else None,
            "max_friction_ratio": max(abs(r["stance_fx"]) / r["stance_fz"] for r in single) if single else None,
            "peak_torque_nm": max(max(abs(u) for u in r["torques"]) for r in in_step) if in_step else None,
        })
        previous_t, previous_x, previous_stance = landing["t_s"], new_x, leg
    statuses, tick_statuses = {}, {}
    for r in ticks:
        if r["interrupt"]:
            continue
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
        tick_statuses[r["tick"]] = tick_statuses.get(r["tick"], 0) + 1
    peak_ratio_substep = None
    if sub.size:
        both = [(abs(fx) / fz) for (_, fzl, fzr, fxl, fxr) in substeps for fx, fz in ((fxl, fzl), (fxr, fzr)) if fz > 1.0]
        peak_ratio_substep = max(both) if both else None
    # The loop's rate estimate against MuJoCo's joint rates, over the ticks it walked, and in
    # the 50 ms after each detected touchdown (the rigid impact map meets a landing that lasts
    # milliseconds).
    # Until the first tick the controller did not solve: after it the run is falling.
    healthy = []
    for r in ticks:
        if r["tick"] != "solved":
            break
        healthy.append(r)
    errors = np.array([np.subtract(r["rates_estimated"], r["rates_true"]) for r in healthy])
    landing_times = [l["t_s"] for l in landings]
    near = np.array([any(0 <= r["t"] - tl < 0.05 for tl in landing_times) for r in healthy])
    rate_error = None
    if errors.size:
        away = errors[~near] if (~near).any() else errors[:0]
        rate_error = {
            "rms_all_rad_per_s": float(np.sqrt(np.mean(errors**2))),
            "max_all_rad_per_s": float(np.max(np.abs(errors))),
            "max_within_50ms_of_a_touchdown_rad_per_s": float(np.max(np.abs(errors[near]))) if near.any() else None,
            "max_elsewhere_rad_per_s": float(np.max(np.abs(away))) if away.size else None,
            "ticks_compared": len(healthy),
        }
    m = run.robot.model
    return {
        "schema": SCHEMA,
        "plant": "mujoco",
        "mujoco_version": mujoco.__version__,
        "walked": ended["reason"] == "steps",
        "steps_requested": run.steps,
        "steps_completed": len(steps),
        "duration_s": ticks[-1]["t"],
        "ended": ended,
        "left_walking": any(r["status"] != "walking" for r in ticks),
        "first_tick_not_solved": next(({"t_s": r["t"], "step": r["step"], "tick_status": r["tick"]}
                                       for r in ticks if r["tick"] != "solved"), None),
        "loop_statuses": statuses,
        "contact_interrupt_frames": sum(1 for r in ticks if r["interrupt"]),
        "tick_statuses": tick_statuses,
        "max_friction_ratio_any_contact": peak_ratio_substep,
        "rate_error": rate_error,
        "options": {
            "timestep_s": float(m.opt.timestep),
            "integrator": run.args.integrator,
            "substeps_per_tick": run.substeps,
            "contact_interrupt": run.args.contact_interrupt,
            "rates": run.walk["rates"],
            "solref": [float(v) for v in m.geom_solref[0]],
            "solimp": [float(v) for v in m.geom_solimp[0]],
            "friction": float(m.geom_friction[0][0]),
            "cone": "pyramidal" if m.opt.cone == 0 else "elliptic",
            "condim": int(m.geom_condim[0]),
            "noslip_iterations": int(m.opt.noslip_iterations),
            "ground_step": None if run.args.ground_step is None else
            {"height_m": run.args.ground_step, "at_step": run.args.ground_step_at,
             "edges_x_m": run.edges},
            "push": None if run.args.push is None else
            {"impulse_ns": run.args.push, "at_step": run.args.push_at, "duration_s": run.args.push_duration},
        },
        "firmware": None if run.args.firmware is None else {
            "elf": str(run.args.firmware),
            "ticks": run.link.ticks,
            "bit_identical_ticks": run.link.identical,
            "max_torque_deviation_vs_host_nm": run.link.max_torque_deviation,
        },
        "q0": run.walk["q"],
        "qdot0": run.walk["qd"],
        "steps": steps,
    }


def write_csv(path, ticks):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        joints = ["x_hip", "z_hip", "pitch"] + plant.MOTORS
        w.writerow(["t_s", "step", "stance", "loop_status", "tick_status", "supervisor", "touchdown", "tau_s"]
                   + [f"qpos_{j}" for j in joints] + [f"qvel_{j}" for j in joints]
                   + [f"torque_{j}" for j in plant.MOTORS] + [f"counts_{j}" for j in plant.MOTORS]
                   + [f"load_{s}_n" for s in plant.TOUCH]
                   + ["stance_fx_n", "stance_fz_n", "stance_cop_m", "swing_fz_n", "stance_ankle_x_m",
                      "stance_foot_angle_rad", "swing_sole_z_m", "qp_fx_n", "qp_fz_n", "qp_my_nm"]
                   + [f"rate_estimated_{j}" for j in plant.MOTORS] + [f"rate_true_{j}" for j in plant.MOTORS])
        for r in ticks:
            w.writerow([repr(r["t"]), r["step"], r["stance"], r["status"], r["tick"], r["supervisor"],
                        r["touchdown"], repr(r["tau"])] + [repr(v) for v in r["qpos"] + r["qvel"] + r["torques"]]
                       + r["counts"] + [repr(v) for v in r["loads"]]
                       + [repr(r[k]) for k in ("stance_fx", "stance_fz", "stance_cop", "swing_fz", "stance_ankle_x",
                                                "stance_foot_angle", "swing_sole_z")]
                       + [repr(v) for v in r["wrench_qp"] + r["rates_estimated"] + r["rates_true"]])


def main(argv=None):
    args = arguments(sys.argv[1:] if argv is None else argv)
    try:
        run = Run(args)
        ticks, substeps, landings, ended, _, wall = run.run()
    except UsageError as e:
        print(f"mujoco/walk.py: {e}", file=sys.stderr)
        return 2
    except (FileNotFoundError, RuntimeError, hostsim.QueryError) as e:
        print(f"mujoco/walk.py: {e}", file=sys.stderr)
        return 1
    summary = summarise(run, ticks, substeps, landings, ended, wall)
    args.out.mkdir(parents=True, exist_ok=True)
    tmp = args.out / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n")
    os.replace(tmp, args.out / "summary.json")
    write_csv(args.out / "walk.csv", ticks)
    (args.out / "robot.xml").write_text(run.mjcf)
    # The figures, drawn by host-sim from the two files just written (as `walk` draws its own).
    try:
        figures = hostsim.write_figures(args.out, args.config, args.urdf)
    except (FileNotFoundError, RuntimeError) as e:
        print(f"mujoco/walk.py: {e}", file=sys.stderr)
        return 1
    s = summary
    print(f"MuJoCo {mujoco.__version__}: {s['steps_completed']} of {s['steps_requested']} steps in "
          f"{s['duration_s']:.3f} s simulated ({wall:.1f} s wall); ended: {ended['reason']}")
    if not s["walked"]:
        print(f"  {json.dumps(ended)}")
    if s["firmware"] is not None:
        f = s["firmware"]
        print(f"  the firmware in QEMU computed {f['ticks']} ticks, {f['bit_identical_ticks']} bit-identical to "
              f"host-sim serve's; largest torque difference {f['max_torque_deviation_vs_host_nm']:g} N·m")
    print(f"wrote summary.json, walk.csv, robot.xml, {', '.join(figures)} in {args.out}")
    if s["firmware"] is not None and s["firmware"]["bit_identical_ticks"] != s["firmware"]["ticks"]:
        print("mujoco/walk.py: the firmware's replies differ from the host's", file=sys.stderr)
        return 1
    return 0 if s["walked"] else 3


if __name__ == "__main__":
    sys.exit(main())
