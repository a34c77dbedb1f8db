"""The start, a walk and the stop in MuJoCo: `host-sim start`'s standing and initiation, the
robot loop's walk and `host-sim stop`'s standing half, judged by MuJoCo's soft contact.

MuJoCo's robot starts at rest in the balanced posture, both feet flat (the state
`host-sim serve-start` gives first, the front foot the walk's first stance foot). For the
standing time, then the ready posture and the initiation (the rear foot's load limit falling
to the handover load), `host-sim serve-start` is sent MuJoCo's own state in the controller's
coordinates each control period and its torques applied. On the tick it hands over, the
robot loop (`host-sim serve`, as walk.py: encoder counts and heel and toe loads in, motor
torques out, its rates started on the gait) takes the robot from the next control period, and
walks; the touchdown that ends the last step is the stop, and the robot goes to the stop's
standing half (`host-sim serve-standing`, as stop.py) and stands. This is the day of
`host-sim day` without its speed schedule: the robot loop's server walks one gait (the
shipped one).

Owns the start's run in MuJoCo and what it measures of it, from MuJoCo's contact forces at
every MuJoCo step: both feet's normal forces, centres of pressure and friction ratios while
both are down, the rear foot's load at the handover and how long after it MuJoCo's rear foot
leaves the ground; the walk and the stop as stop.py measures them. Writes summary.json and
robot.xml; with --forces, forces.csv.

    python3 mujoco/day.py --solref 0.002 1 --out out/mujoco/day-stiff
    python3 mujoco/day.py --out out/mujoco/day-default

Exit codes: 0 the robot started, walked its steps, stopped and stood (every start tick solved,
the rear foot loaded until the handover (from 10 ms on: MuJoCo's contact forms over its first
steps) and off the ground within 50 ms of it, both feet's friction ratios below MuJoCo's μ
until then, then as stop.py), 1 the run could not run, 2 a usage error, 3 it did not.
"""

import argparse
import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import coordinates  # noqa: E402
import hostsim  # noqa: E402
import stop  # noqa: E402
import walk  # noqa: E402
import wire  # noqa: E402

SCHEMA = 1
# The rear foot must be off MuJoCo's ground this soon after the handover: the walking
# torques pull it off within the tick in our plant; MuJoCo's soft contact takes a few ms.
LIFT_OFF_WITHIN = 0.050
# The robot is placed on the ground at rest; MuJoCo's contact takes its first steps to form.
SETTLE = 0.010


def start_link(stand_time, handover_load=None):
    """A running `host-sim serve-start` (hostsim.StateServer); its `first` line holds the state
    to start from."""
    extra = [] if handover_load is None else ["--handover-load", repr(handover_load)]
    return hostsim.StateServer(["serve-start", "--stand-time", repr(stand_time)] + extra,
                               has_first=True)


def arguments(argv):
    # stop.py's options, and the start's: the standing time before it and the handover load.
    rest = list(argv)
    own = {"--stand-before": 2.0, "--handover-load": None}
    for name in own:
        if name in rest:
            i = rest.index(name)
            if i + 1 >= len(rest):
                raise walk.UsageError(f"{name} needs a value")
            try:
                own[name] = walk.positive(rest[i + 1])
            except argparse.ArgumentTypeError as e:
                raise walk.UsageError(f"{name}: {e}") from None
            del rest[i:i + 2]
    if "--out" not in rest:
        rest += ["--out", "out/mujoco/day"]
    a = stop.arguments(rest)
    a.stand_before, a.handover_load = own["--stand-before"], own["--handover-load"]
    return a


class DayRun(stop.StopRun):
    """stop.StopRun's walk and standing half, after the start."""

    def run_start(self, rows, start_ticks):
        """Stands and starts MuJoCo's robot under `host-sim serve-start`; returns the handover's
        time (the first walking control period) and why it ended if it did not hand over."""
        m, d = self.robot.model, self.robot.data
        link = start_link(self.args.stand_before, self.args.handover_load)
        try:
            q0, qd0 = np.array(link.first["initial"]["q"]), np.array(link.first["initial"]["qd"])
            self.stance = self.walk["stance"]
            qpos, qvel = self.cmap.state_to_mujoco(q0, qd0, self.stance)
            d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, 0.0
            mujoco.mj_forward(m, d)
            hip0 = float(d.qpos[coordinates.Z])
            limit = self.args.stand_before + 0.5 + 0.7 + 1.0
            t = 0.0
            while True:
                mujoco.mj_forward(m, d)
                q, qd = self.cmap.from_mujoco(d.qpos, d.qvel, self.stance)
                answer = link.tick(t, q, qd)
                start_ticks.append({"t": t, "status": answer["status"],
                                    "held_wrench": answer["held_wrench"]})
                self.robot.apply(coordinates.torques_to_motors(answer["torques"], self.stance))
                if d.qpos[coordinates.Z] < walk.FALLEN_HIP_FRACTION * hip0:
                    return None, {"reason": "fell starting", "t_s": t}
                if t > limit:
                    return None, {"reason": "no handover", "t_s": t}
                for _ in range(self.substeps):
                    mujoco.mj_step(m, d)
                    self.record(rows, "starting")
                t += self.period
                if answer["handover"]:
                    return t, None
        finally:
            link.close()

    def run_day(self):
        d = self.robot.data
        rows, start_ticks, ticks, landings, standing_ticks = [], [], [], [], []
        takeover = None
        t_walk, ended = self.run_start(rows, start_ticks)
        hip0 = float(d.qpos[coordinates.Z])
        if t_walk is not None:
            self.sequence = 0
            link = wire.ServeLink()
            try:
                takeover, ended = self.walk_until(
                    link, t_walk, rows, ticks, landings,
                    t_walk + self.steps * 3.0 * self.walk["step_time"] + 1.0)
                if takeover is not None:
                    ended = self.stand(takeover, rows, standing_ticks, hip0)
            finally:
                link.close()
        self.queries.close()
        return rows, start_ticks, landings, standing_ticks, ended, takeover, t_walk


def summarise_start(run, rows, start_ticks, t_walk):
    """Both feet through the start: the front foot (the walk's first stance foot) and the rear."""
    t = np.array([r["t"] for r in rows])
    front, rear = run.stance, coordinates.other(run.stance)
    # From SETTLE on: MuJoCo's contact forms over its first steps after the placement.
    before = (t >= SETTLE) & (t < (t_walk if t_walk is not None else np.inf))
    out = {"handover_s": t_walk, "front_leg": front,
           "stand_before_s": run.args.stand_before, "handover_load_n": run.args.handover_load}
    for name, leg in (("front", front), ("rear", rear)):
        fz = np.array([r[leg]["fz"] for r in rows])[before]
        fx = np.array([r[leg]["fx"] for r in rows])[before]
        cop = np.array([r[leg]["cop"] for r in rows])[before]
        loaded = fz > 1.0
        out[name] = {
            "fz_min_n": float(fz.min()) if fz.size else None,
            "mujoco_steps_unloaded": int(np.sum(fz <= 0)),
            "cop_m": [float(np.nanmin(cop[loaded])), float(np.nanmax(cop[loaded]))] if loaded.any() else None,
            "friction_ratio_max": float(np.max(np.abs(fx[loaded]) / fz[loaded])) if loaded.any() else None,
        }
    if t_walk is not None:
        rear_fz = np.array([r[rear]["fz"] for r in rows])
        at = np.nonzero(t >= t_walk)[0]
        out["rear_fz_at_handover_n"] = float(rear_fz[at[0] - 1]) if at.size else None
        off = np.nonzero((t >= t_walk) & (rear_fz <= 0))[0]
        out["rear_off_ground_after_handover_s"] = float(t[off[0]] - t_walk) if off.size else None
    statuses = {}
    for s in start_ticks:
        statuses[s["status"]] = statuses.get(s["status"], 0) + 1
    out["start_statuses"] = statuses
    out["sole_m"] = [-run.foot_heel, run.foot_toe]
    off_after = out.get("rear_off_ground_after_handover_s")
    mu = float(run.robot.model.geom_friction[0][0])
    ratios = [out[f]["friction_ratio_max"] for f in ("front", "rear")]
    # A ratio at MuJoCo's μ is a sliding contact.
    out["started"] = (t_walk is not None and set(statuses) == {"solved"}
                      and out["rear"]["mujoco_steps_unloaded"] == 0
                      and all(r is not None and r < mu * (1 - 1e-6) for r in ratios)
                      and off_after is not None and off_after <= LIFT_OFF_WITHIN)
    return out


def main(argv=None):
    try:
        args = arguments(sys.argv[1:] if argv is None else argv)
    except walk.UsageError as e:
        print(f"mujoco/day.py: {e}", file=sys.stderr)
        return 2
    try:
        run = DayRun(args)
        rows, start_ticks, landings, standing_ticks, ended, takeover, t_walk = run.run_day()
    except walk.UsageError as e:
        print(f"mujoco/day.py: {e}", file=sys.stderr)
        return 2
    except (FileNotFoundError, RuntimeError, hostsim.QueryError) as e:
        print(f"mujoco/day.py: {e}", file=sys.stderr)
        return 1
    summary = stop.summarise(run, rows, landings, standing_ticks, ended, takeover,
                             t_walk=t_walk if t_walk is not None else 0.0)
    summary["schema"] = SCHEMA
    summary["options"]["stand_before_s"] = args.stand_before
    summary["start"] = summarise_start(run, rows, start_ticks, t_walk)
    s, st = summary.get("stop"), summary["start"]
    summary["day"] = bool(st["started"] and s is not None and s["stopped"])
    args.out.mkdir(parents=True, exist_ok=True)
    tmp = args.out / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n")
    os.replace(tmp, args.out / "summary.json")
    if args.forces:
        stop.write_csv(args.out / "forces.csv", rows)
    (args.out / "robot.xml").write_text(run.mjcf)
    print(f"MuJoCo {mujoco.__version__} (solref {summary['options']['solref']}): handover at "
          f"{st['handover_s']} s, the rear foot's least force before it {st['rear']['fz_min_n']:.1f} N, "
          f"off the ground {st.get('rear_off_ground_after_handover_s')} s after; "
          f"{len(summary['landings'])} landings; "
          + (f"stopping landing at {s['landing_first_contact_s']:.4f} s, at rest {s['time_to_rest_s']} s after, "
             f"{'stopped' if s['stopped'] else 'did not stop'}" if s else f"no stop: {json.dumps(ended)}"))
    print(f"wrote summary.json, robot.xml{', forces.csv' if args.forces else ''} in {args.out}")
    return 0 if summary["day"] else 3


if __name__ == "__main__":
    sys.exit(main())
