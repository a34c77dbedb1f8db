"""`stop` in MuJoCo: the stop of `host-sim stop` judged by MuJoCo's soft contact.

The robot loop (`host-sim serve`, as walk.py) walks the shipped gait's steps; at the loop's
touchdown that ends the last of them (the first frame with the landing foot loaded, MuJoCo's
foot then a fraction of a millisecond into its landing) the harness hands the robot to the
stop's standing half (`host-sim serve-standing`: `host-sim stop`'s takeover, minimum-jerk
posture trajectory and standing CLF-QP), sent MuJoCo's own state in the controller's
coordinates each control period, the landing foot the stance foot (as after the plant's
stopping landing). MuJoCo then decides what our plant's rigid, plastic impact cannot: whether
the old stance foot stays on the ground through the landing.

Owns the stop's run and what it measures, from MuJoCo's own contact forces at every MuJoCo
step: each foot's normal force through every landing (the old stance foot's least, and when;
whether it reaches zero), the landing foot's transient (from its first contact to the peak
and to its settling within 10 % of its level 20-50 ms after contact), both centres of
pressure against their contacts' ends, the feet's pitch and lift, the hip's speed (at rest
below 1 mm/s, as `host-sim stop`) and the time stood after rest. Writes summary.json and
robot.xml (the MJCF it ran) and, with --forces, forces.csv (one row per MuJoCo step: both
feet's F_x, F_z, centre of pressure, contacts, heel and toe height, pitch, the hip's speed;
and which controller acted).

    python3 mujoco/stop.py --out out/mujoco/stop-default
    python3 mujoco/stop.py --solref 0.002 1 --out out/mujoco/stop-stiff

Exit codes: 0 the robot stopped and stood (the old stance foot loaded at every MuJoCo step
from the landing foot's first contact on, the landing foot from 50 ms after it, the hip at
rest and standing the standing time, every standing tick solved), 1 the run could not run, 2
a usage error, 3 it did not.
"""

import argparse
import csv
import json
import math
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import coordinates  # noqa: E402
import hostsim  # noqa: E402
import walk  # noqa: E402
import wire  # noqa: E402

SCHEMA = 1
REST_SPEED = 1e-3  # m/s, as host-sim stop (experiments/src/runs/stop.rs's REST_SPEED)
# The landing transient: the force's level is its mean over this window after first contact,
# and it has settled once it stays within SETTLE_BAND of that level.
LEVEL_WINDOW = (0.020, 0.050)
SETTLE_BAND = 0.10


def standing_link(settling_time):
    """A running `host-sim serve-standing` (hostsim.StateServer)."""
    return hostsim.StateServer(["serve-standing", "--settling-time", repr(settling_time)])


def arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, default=Path("out/mujoco/stop"), help="output directory")
    p.add_argument("--steps", type=walk.steps_count, default=3,
                   help="steps walked; the landing that ends the last is the stop (default 3, as host-sim stop)")
    p.add_argument("--settling-time", type=walk.positive, default=0.5, help="as host-sim stop's, s")
    p.add_argument("--stand-time", type=walk.positive, default=2.0, help="as host-sim stop's, s")
    p.add_argument("--timestep", type=walk.positive, default=None, help="MuJoCo's step, s (default 0.1 ms)")
    p.add_argument("--integrator", choices=["Euler", "implicitfast", "RK4"], default="Euler")
    p.add_argument("--solref", type=walk.finite, nargs=2, metavar=("TIMECONST", "DAMPRATIO"),
                   help="contact solref (default MuJoCo's 0.02 1)")
    p.add_argument("--solimp", type=walk.finite, nargs=3, metavar=("D0", "DWIDTH", "WIDTH"),
                   help="contact solimp (default MuJoCo's 0.9 0.95 0.001)")
    p.add_argument("--friction", type=walk.positive, help="ground friction coefficient (default 0.8)")
    p.add_argument("--forces", action="store_true",
                   help="also write forces.csv, one row per MuJoCo step (about 19 MB at 0.1 ms)")
    a = p.parse_args(argv)
    if a.solref is not None and a.solref[0] <= 0:
        p.error("--solref: the time constant must be > 0")
    # What walk.Run reads and this run does not change.
    a.config = a.urdf = a.firmware = a.ground_step = a.push = None
    a.contact_interrupt = True
    return a


class StopRun(walk.Run):
    """The walk of walk.Run to the stopping landing, then the standing half."""

    def __init__(self, args):
        super().__init__(args)
        m, d = self.robot.model, self.robot.data
        mujoco.mj_forward(m, d)
        # The sole's ends ahead of the ankle (the touch sites' centres), from the model.
        ends = [m.site_pos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"left_{e}")][0] for e in ("heel", "toe")]
        self.foot_heel, self.foot_toe = float(-ends[0]), float(ends[1])

    def ends(self, leg):
        """The heel's and toe's heights (their touch sites' centres), m."""
        d, m = self.robot.data, self.robot.model
        return [float(d.site_xpos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{leg}_{e}")][2])
                for e in ("heel", "toe")]

    def record(self, rows, controller):
        d = self.robot.data
        f = self.ground_forces()
        row = {"t": float(d.time), "controller": controller,
               "hip_speed": math.hypot(float(d.qvel[coordinates.X]), float(d.qvel[coordinates.Z]))}
        for leg in ("left", "right"):
            fx, fz, moment, n = f[leg]
            row[leg] = {"fx": fx, "fz": fz, "cop": moment / fz if fz > 1e-9 else float("nan"),
                        "contacts": n, "ends_z": self.ends(leg), "angle": self.foot(leg)[2]}
        rows.append(row)

    def walk_until(self, link, t0, rows, ticks, landings, limit):
        """The walk of walk.Run.run (the contact interrupt on) from MuJoCo's time `t0`, the loop's
        first frame then, until the loop's touchdown that ends the last step: (takeover, ended),
        takeover = (t, the landing leg) or None, and why it ended if it did not reach it."""
        m, d = self.robot.model, self.robot.data
        threshold = self.walk["contact"]["load_cells"]["threshold"]
        hip0 = float(d.qpos[coordinates.Z])
        k = 0
        previous = {leg: 0.0 for leg in ("left", "right")}
        while True:
            t = t0 + k * self.period
            reply = self.sample(link, t, ticks, landings, interrupt=False)
            if reply.step >= self.steps:
                return (t, reply.stance), None
            if reply.status != "walking" or reply.supervisor in ("safe_damping", "motors_off"):
                return None, {"reason": "the loop left walking", "t_s": t, "status": reply.status}
            if d.qpos[coordinates.Z] < walk.FALLEN_HIP_FRACTION * hip0:
                return None, {"reason": "fell: the hip below 60 % of its starting height", "t_s": t}
            if t > limit:
                return None, {"reason": "time limit walking", "t_s": t}
            for i in range(self.substeps):
                mujoco.mj_step(m, d)
                self.record(rows, "walking")
                f = self.ground_forces()
                edge = any(previous[leg] < threshold <= f[leg][1] for leg in previous)
                previous = {leg: f[leg][1] for leg in previous}
                if edge and i < self.substeps - 1:
                    r = self.sample(link, t + (i + 1) * m.opt.timestep, ticks, landings, interrupt=True)
                    if r.step >= self.steps:
                        # The rest of this period under the standing half, from now.
                        return (t + (i + 1) * m.opt.timestep, r.stance), None
            k += 1

    def stand(self, takeover, rows, standing_ticks, hip0):
        """The standing half from the takeover: MuJoCo's state in the controller's coordinates,
        the landing leg standing, every control period; returns why it ended."""
        m, d = self.robot.model, self.robot.data
        standing = standing_link(self.args.settling_time)
        t_land, stance = takeover
        limit = t_land + self.args.settling_time + self.args.stand_time + 1.5
        t = t_land
        try:
            while True:
                mujoco.mj_forward(m, d)
                q, qd = self.cmap.from_mujoco(d.qpos, d.qvel, stance)
                answer = standing.tick(t, q, qd)
                standing_ticks.append({"t": t, "status": answer["status"],
                                       "stance_wrench": answer["stance_wrench"],
                                       "held_wrench": answer["held_wrench"]})
                self.robot.apply(coordinates.torques_to_motors(answer["torques"], stance))
                if d.qpos[coordinates.Z] < walk.FALLEN_HIP_FRACTION * hip0:
                    return {"reason": "fell: the hip below 60 % of its starting height", "t_s": t}
                if t >= limit:
                    return {"reason": "time", "t_s": t}
                for _ in range(self.substeps):
                    mujoco.mj_step(m, d)
                    self.record(rows, "standing")
                t += self.period
        finally:
            standing.close()

    def run_stop(self):
        d = self.robot.data
        self.start()
        hip0 = float(d.qpos[coordinates.Z])
        ticks, landings, rows, standing_ticks = [], [], [], []
        self.sequence = 0
        link = wire.ServeLink()
        try:
            takeover, ended = self.walk_until(link, 0.0, rows, ticks, landings,
                                              self.steps * 3.0 * self.walk["step_time"] + 1.0)
            if takeover is not None:
                ended = self.stand(takeover, rows, standing_ticks, hip0)
        finally:
            link.close()
            self.queries.close()
        return rows, landings, standing_ticks, ended, takeover, hip0


def transient(t, fz, t_first):
    """The landing foot's force from its first contact at `t_first`: peak, when, its level (mean
    over LEVEL_WINDOW after contact) and when it settled (the last time it was outside
    SETTLE_BAND of that level, within the window's end)."""
    window = (t >= t_first) & (t <= t_first + LEVEL_WINDOW[1])
    tw, fw = t[window], fz[window]
    level_mask = (tw >= t_first + LEVEL_WINDOW[0])
    i_peak = int(np.argmax(fw))
    if not level_mask.any():
        # The run ended (a fall) before the level's window: no level, no settling.
        return {"first_contact_s": float(t_first), "peak_n": float(fw[i_peak]),
                "time_to_peak_s": float(tw[i_peak] - t_first), "level_n": None,
                "settling_time_s": None}
    level = float(np.mean(fw[level_mask]))
    outside = np.nonzero(np.abs(fw - level) > SETTLE_BAND * level)[0]
    settled = float(tw[outside[-1]] - t_first) if outside.size else 0.0
    return {"first_contact_s": float(t_first), "peak_n": float(fw[i_peak]),
            "time_to_peak_s": float(tw[i_peak] - t_first), "level_n": level,
            "settling_time_s": settled}


def settling_or_end(stop):
    """The landing foot's settling time, s: 0 without a stop; to the run's end when the run
    ended (a fall) before the force had a level to settle to."""
    if not stop:
        return 0.0
    settled = stop["landing_foot"]["settling_time_s"]
    return float("inf") if settled is None else settled


def summarise(run, rows, landings, standing_ticks, ended, takeover, t_walk=0.0):
    """The summary; `t_walk` is when the walk began (the first step's landing is looked for
    after the middle of [t_walk, its touchdown])."""
    t = np.array([r["t"] for r in rows])
    fz = {leg: np.array([r[leg]["fz"] for r in rows]) for leg in ("left", "right")}
    out = {"schema": SCHEMA, "plant": "mujoco", "mujoco_version": mujoco.__version__,
           "steps": run.steps, "ended": ended,
           "options": {"timestep_s": float(run.robot.model.opt.timestep), "integrator": run.args.integrator,
                       "solref": [float(v) for v in run.robot.model.geom_solref[0]],
                       "solimp": [float(v) for v in run.robot.model.geom_solimp[0]],
                       "friction": float(run.robot.model.geom_friction[0][0]),
                       "settling_time_s": run.args.settling_time, "stand_time_s": run.args.stand_time}}
    # Every landing: the landing foot's first contact (after mid-step) and its transient, and the
    # old stance foot's force through it.
    out_landings = []
    previous_t = t_walk
    for j, landing in enumerate(landings):
        leg = landing["leg"]
        old = coordinates.other(leg)
        half = previous_t + 0.5 * (landing["t_s"] - previous_t)
        mask = (t > half) & (fz[leg] > 0)
        idx = np.nonzero(mask)[0]
        if not idx.size:
            continue
        t_first = float(t[idx[0]])
        entry = {"landing": j, "leg": leg, "loop_touchdown_s": landing["t_s"],
                 "stop": j == run.steps - 1, "landing_foot": transient(t, fz[leg], t_first)}
        before = (t < t_first) & (t >= t_first - 0.002)
        entry["old_stance_fz_before_n"] = float(np.mean(fz[old][before])) if before.any() else None
        after = (t >= t_first) & (t <= t_first + 0.050)
        i_min = np.nonzero(after)[0][int(np.argmin(fz[old][after]))]
        entry["old_stance_fz_min_50ms_n"] = float(fz[old][i_min])
        entry["old_stance_fz_min_at_s_after_contact"] = float(t[i_min] - t_first)
        zero = np.nonzero(after & (fz[old] <= 0))[0]
        entry["old_stance_unloaded_at_s_after_contact"] = float(t[zero[0]] - t_first) if zero.size else None
        out_landings.append(entry)
        previous_t = landing["t_s"]
    out["landings"] = out_landings
    if takeover is not None:
        t_land, stance = takeover
        old = coordinates.other(stance)
        after = t >= t_land
        stop = next((l for l in out_landings if l["stop"]), None)
        t_contact = stop["landing_foot"]["first_contact_s"] if stop else t_land
        from_contact = t >= t_contact
        ends = np.array([r[old]["ends_z"] for r in rows])
        rest = [r for r in rows if r["t"] >= t_land]
        speeds = np.array([r["hip_speed"] for r in rest])
        above = np.nonzero(speeds >= REST_SPEED)[0]
        rest_i = int(above[-1]) + 1 if above.size else 0
        at_rest = rest_i < len(rest)
        cops = {}
        for name, leg in (("landing", stance), ("old_stance", old)):
            c = np.array([r[leg]["cop"] for r in rest])
            c = c[np.isfinite(c)]
            cops[name] = [float(c.min()), float(c.max())] if c.size else None
        sole = [-run.foot_heel, run.foot_toe]
        statuses = {}
        for s in standing_ticks:
            statuses[s["status"]] = statuses.get(s["status"], 0) + 1
        out["stop"] = {
            "takeover_s": t_land,
            "landing_leg": stance,
            "landing_first_contact_s": t_contact,
            "takeover_after_first_contact_s": t_land - t_contact,
            "old_stance_fz_min_after_contact_n": float(fz[old][from_contact].min()),
            # Through the landing's transient: from first contact until the landing foot's
            # force has settled.
            "old_stance_fz_min_transient_n": float(fz[old][from_contact & (
                t <= t_contact + settling_or_end(stop))].min()),
            "old_stance_fz_min_at_s": float(t[from_contact][int(np.argmin(fz[old][from_contact]))]),
            "landing_fz_min_after_settling_n": float(fz[stance][t >= t_contact + LEVEL_WINDOW[1]].min())
            if (t >= t_contact + LEVEL_WINDOW[1]).any() else None,
            "mujoco_steps_with_old_stance_unloaded": int(np.sum(fz[old][from_contact] <= 0)),
            "mujoco_steps_with_landing_foot_unloaded_after_settling": int(
                np.sum(fz[stance][t >= t_contact + LEVEL_WINDOW[1]] <= 0)),
            "old_stance_lowest_end_highest_after_contact_m": float(ends[from_contact].min(axis=1).max()),
            "old_stance_ends_highest_after_contact_m": [float(v) for v in ends[from_contact].max(axis=0)],
            "old_stance_ends_before_contact_m": [float(v) for v in ends[np.nonzero(t < t_contact)[0][-1]]],
            "feet_pitch_max_abs_rad": {
                name: float(max(abs(r[leg]["angle"]) for r in rest)) for name, leg in
                (("landing", stance), ("old_stance", old))},
            "cop_m": cops,
            "sole_m": sole,
            "friction_ratio_max": {
                name: float(max(abs(r[leg]["fx"]) / r[leg]["fz"] for r in rest if r[leg]["fz"] > 1.0))
                for name, leg in (("landing", stance), ("old_stance", old))},
            "time_to_rest_s": float(rest[rest_i]["t"] - t_land) if at_rest else None,
            "stood_at_rest_s": float(rest[-1]["t"] - rest[rest_i]["t"]) if at_rest else None,
            "hip_speed_after_rest_max_mps": float(speeds[rest_i:].max()) if at_rest else None,
            "standing_statuses": statuses,
        }
        st = out["stop"]
        st["stopped"] = (ended["reason"] == "time" and st["mujoco_steps_with_old_stance_unloaded"] == 0
                         and st["mujoco_steps_with_landing_foot_unloaded_after_settling"] == 0
                         and at_rest and st["stood_at_rest_s"] >= run.args.stand_time
                         and set(statuses) == {"solved"})
    return out


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        cols = ["fx_n", "fz_n", "cop_m", "contacts", "heel_z_m", "toe_z_m", "angle_rad"]
        w.writerow(["t_s", "controller", "hip_speed_mps"] + [f"{leg}_{c}" for leg in ("left", "right") for c in cols])
        for r in rows:
            line = [repr(r["t"]), r["controller"], repr(r["hip_speed"])]
            for leg in ("left", "right"):
                x = r[leg]
                line += [repr(x["fx"]), repr(x["fz"]), repr(x["cop"]), x["contacts"],
                         repr(x["ends_z"][0]), repr(x["ends_z"][1]), repr(x["angle"])]
            w.writerow(line)


def main(argv=None):
    args = arguments(sys.argv[1:] if argv is None else argv)
    try:
        run = StopRun(args)
        rows, landings, standing_ticks, ended, takeover, _ = run.run_stop()
    except walk.UsageError as e:
        print(f"mujoco/stop.py: {e}", file=sys.stderr)
        return 2
    except (FileNotFoundError, RuntimeError, hostsim.QueryError) as e:
        print(f"mujoco/stop.py: {e}", file=sys.stderr)
        return 1
    summary = summarise(run, rows, landings, standing_ticks, ended, takeover)
    args.out.mkdir(parents=True, exist_ok=True)
    tmp = args.out / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n")
    os.replace(tmp, args.out / "summary.json")
    if args.forces:
        write_csv(args.out / "forces.csv", rows)
    (args.out / "robot.xml").write_text(run.mjcf)
    s = summary.get("stop")
    if s is None:
        print(f"MuJoCo {mujoco.__version__}: no stopping landing; ended {json.dumps(ended)}")
        return 3
    print(f"MuJoCo {mujoco.__version__} (solref {summary['options']['solref']}): the stopping landing at "
          f"{s['landing_first_contact_s']:.4f} s; the old stance foot's least normal force after it "
          f"{s['old_stance_fz_min_after_contact_n']:.1f} N, unloaded at {s['mujoco_steps_with_old_stance_unloaded']} "
          f"MuJoCo steps; at rest {s['time_to_rest_s']} s after, stood {s['stood_at_rest_s']} s; "
          f"{'stopped' if s['stopped'] else 'did not stop'}")
    print(f"wrote summary.json, robot.xml{', forces.csv' if args.forces else ''} in {args.out}")
    return 0 if s["stopped"] else 3


if __name__ == "__main__":
    sys.exit(main())
