"""Stand, start, walk, stop and stand in MuJoCo through the robot loop alone, each mode
commanded over the wire: one `host-sim serve` (the firmware's frame server on the host's
robot loop, with its double-support modes) gets MuJoCo's encoder counts and heel and toe loads
every control period and answers motor torques, and the harness sends it only the stand and
walk commands. No state of MuJoCo's reaches the controller.

MuJoCo's robot is placed at rest in the balanced posture, both feet flat (the state
`host-sim serve-start` gives first). The loop is commanded to stand before its first frame
(it settles on its feet), to walk at --stand-before (gait initiation, then the walk), and to
stand again once it has counted STEPS − 1 landings (it stops at the next one and settles);
the run ends --stand-time after MuJoCo's hip has come to rest (the robot loop's rest: below
1 cm/s, as the encoders' quantisation keeps a standing robot in a limit cycle of a few mm/s,
`tests/tests/robot_modes.rs`; the plant-state controller's is 1 mm/s), or at a limit. What it measures is mujoco/day.py's: the start's feet (both feet's forces, centres of
pressure and friction ratios until the handover, the rear foot off the ground after it), the
landings, and the stop as stop.py measures it. Writes summary.json and robot.xml.

    python3 mujoco/robot_day.py --solref 0.002 1 --out out/mujoco/robot-day-stiff
    python3 mujoco/robot_day.py --out out/mujoco/robot-day-default
    python3 mujoco/robot_day.py --solref 0.002 1 --steps 51 \
        --speed-schedule 0.10@0,0.32@10,0.08@30 --out out/mujoco/robot-day-schedule

With --speed-schedule (host-sim serve's: SPEED@STEP,…, the steps from the walk's start) the
loop walks the shipped speed gaits (--speed-gaits, default gaits/) as `host-sim day` does,
switching at impacts one neighbour a step, its start into the first speed's gait (and MuJoCo's
robot placed in that gait's balanced posture).

Exit codes: 0 the robot stood, started, walked its steps, stopped and stood (the modes in
order, every double-support tick's QP solved (a walking tick's status is counted, as walk.py
leaves it to the loop's supervisor), the checks of day.py), 1 the run could not run, 2 a usage
error, 3 it did not.
"""

import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import coordinates  # noqa: E402
import day  # noqa: E402
import hostsim  # noqa: E402
import stop  # noqa: E402
import walk  # noqa: E402
import wire  # noqa: E402

SCHEMA = 1
# The robot loop's rest: MuJoCo's hip below this, m/s (stop.REST_SPEED is the plant-state
# controller's 1 mm/s; the loop's rates come from encoder counts).
LOOP_REST_SPEED = 0.01
MODES = ["settling", "standing", "initiating", "walking", "settling", "standing"]


class RobotDay(stop.StopRun):
    """The day through one robot loop, commanded over the wire."""

    def command(self, link, name):
        self.sequence += 1
        reply = link.exchange(wire.command_frame(self.sequence, name))
        if reply.answer != "command":
            raise RuntimeError(f"the loop answered the {name} command with {reply.answer}")

    def run_day(self):
        m, d = self.robot.model, self.robot.data
        first = hostsim.StateServer(["serve-start", "--stand-time", repr(self.args.stand_before)]
                                    + (["--gait", str(self.args.first_gait)] if self.args.first_gait else []),
                                    has_first=True)
        try:
            q0, qd0 = np.array(first.first["initial"]["q"]), np.array(first.first["initial"]["qd"])
        finally:
            first.close()
        self.stance = self.walk["stance"]
        qpos, qvel = self.cmap.state_to_mujoco(q0, qd0, self.stance)
        d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, 0.0
        mujoco.mj_forward(m, d)
        hip0 = float(d.qpos[coordinates.Z])
        threshold = self.walk["contact"]["load_cells"]["threshold"]
        rows, ticks, landings, modes = [], [], [], []
        t_walk = takeover = ended = rest_from = None
        limit = self.args.stand_before + 1.2 + self.steps * 3.0 * self.walk["step_time"] + 1.0 \
            + self.args.settling_time + self.args.stand_time + 1.5
        self.sequence = 0
        extra = [] if self.args.speed_schedule is None else [
            "--speed-schedule", self.args.speed_schedule, "--speed-gaits", str(self.args.speed_gaits),
            "--steps", str(self.steps)]
        link = wire.ServeLink(extra=extra)
        try:
            self.command(link, "stand")
            commanded = "stand"
            k = 0
            previous = {leg: 0.0 for leg in ("left", "right")}
            while True:
                t = k * self.period
                if t_walk is None and commanded == "stand" and t >= self.args.stand_before:
                    self.command(link, "walk")
                    commanded = "walk"
                reply = self.sample(link, t, ticks, landings, interrupt=False)
                if not modes or modes[-1]["mode"] != reply.supervisor:
                    modes.append({"mode": reply.supervisor, "t_s": t})
                if reply.supervisor == "walking" and t_walk is None:
                    t_walk = t
                if commanded == "walk" and t_walk is not None and reply.step + 1 >= self.steps:
                    self.command(link, "stand")
                    commanded = "stand"
                if t_walk is not None and takeover is None and reply.supervisor == "settling":
                    takeover = (t, reply.stance)
                # A held walking tick is the loop's to judge (its supervisor's sustained hold),
                # as in walk.py; the summary counts every tick's status by mode.
                if reply.supervisor in ("safe_damping", "motors_off"):
                    ended = {"reason": "the loop stopped controlling", "t_s": t,
                             "supervisor": reply.supervisor, "cause": reply.cause,
                             "cause_value": reply.cause_value}
                    break
                if d.qpos[coordinates.Z] < walk.FALLEN_HIP_FRACTION * hip0:
                    ended = {"reason": "fell: the hip below 60 % of its starting height", "t_s": t}
                    break
                if takeover is not None:
                    speed = float(np.hypot(d.qvel[coordinates.X], d.qvel[coordinates.Z]))
                    if speed >= LOOP_REST_SPEED:
                        rest_from = None
                    elif rest_from is None:
                        rest_from = t
                    if rest_from is not None and t - rest_from >= self.args.stand_time:
                        ended = {"reason": "time", "t_s": t}
                        break
                if t > limit:
                    ended = {"reason": "time limit", "t_s": t}
                    break
                controller = "walking" if reply.supervisor == "walking" else "standing"
                for i in range(self.substeps):
                    mujoco.mj_step(m, d)
                    self.record(rows, controller)
                    f = self.ground_forces()
                    edge = any(previous[leg] < threshold <= f[leg][1] for leg in previous)
                    previous = {leg: f[leg][1] for leg in previous}
                    # The contact interrupt, as walk.py's: a frame at a load's rising edge.
                    if edge and reply.supervisor == "walking" and i < self.substeps - 1:
                        r = self.sample(link, t + (i + 1) * m.opt.timestep, ticks, landings, interrupt=True)
                        if r.supervisor == "settling" and takeover is None:
                            takeover = (t + (i + 1) * m.opt.timestep, r.stance)
                k += 1
        finally:
            link.close()
            self.queries.close()
        return rows, ticks, landings, modes, ended, takeover, t_walk


def take(rest, name, default):
    """`name`'s value out of `rest` (removed), or `default`."""
    if name not in rest:
        return default
    i = rest.index(name)
    if i + 1 >= len(rest):
        raise walk.UsageError(f"{name} needs a value")
    value = rest[i + 1]
    del rest[i:i + 2]
    return value


def main(argv=None):
    try:
        rest = list(sys.argv[1:] if argv is None else argv)
        schedule = take(rest, "--speed-schedule", None)
        gaits = Path(take(rest, "--speed-gaits", "gaits"))
        out_given = "--out" in rest
        args = day.arguments(rest)
        if not out_given:
            args.out = Path("out/mujoco/robot-day")
        args.speed_schedule, args.speed_gaits, args.first_gait = schedule, gaits, None
        if schedule is not None:
            try:
                first = float(schedule.split(",")[0].split("@")[0])
            except ValueError:
                raise walk.UsageError(f"--speed-schedule: not SPEED@STEP,…: {schedule!r}") from None
            args.first_gait = gaits / f"speed-{first:.2f}.toml"
            if not args.first_gait.is_file():
                raise walk.UsageError(f"--speed-schedule: no gait file {args.first_gait}")
    except walk.UsageError as e:
        print(f"mujoco/robot_day.py: {e}", file=sys.stderr)
        return 2
    try:
        run = RobotDay(args)
        rows, ticks, landings, modes, ended, takeover, t_walk = run.run_day()
    except walk.UsageError as e:
        print(f"mujoco/robot_day.py: {e}", file=sys.stderr)
        return 2
    except (FileNotFoundError, RuntimeError, hostsim.QueryError) as e:
        print(f"mujoco/robot_day.py: {e}", file=sys.stderr)
        return 1
    # Each standing tick's status is the standing QP's (the reply's controller status).
    start_ticks = [{"t": x["t"], "status": x["tick"]} for x in ticks if t_walk is None or x["t"] < t_walk]
    standing_ticks = [{"t": x["t"], "status": x["tick"]} for x in ticks
                      if takeover is not None and x["t"] >= takeover[0]]
    summary = stop.summarise(run, rows, landings, standing_ticks, ended, takeover,
                             t_walk=t_walk if t_walk is not None else 0.0)
    summary["schema"] = SCHEMA
    summary["options"]["stand_before_s"] = args.stand_before
    summary["options"]["loop_rest_speed_mps"] = LOOP_REST_SPEED
    summary["options"]["speed_schedule"] = args.speed_schedule
    summary["interface"] = "robot loop: encoder counts and heel and toe loads in, motor torques out"
    summary["modes"] = modes
    summary["ticks"] = len(ticks)
    by_mode = {}
    for x in ticks:
        counts = by_mode.setdefault(x["supervisor"], {})
        counts[x["tick"]] = counts.get(x["tick"], 0) + 1
    summary["tick_statuses_by_mode"] = by_mode
    summary["start"] = day.summarise_start(run, rows, start_ticks, t_walk)
    s, st = summary.get("stop"), summary["start"]
    if s is not None:
        # The loop's rest, not the plant-state controller's (see LOOP_REST_SPEED).
        rest = [r for r in rows if r["t"] >= takeover[0]]
        speeds = np.array([r["hip_speed"] for r in rest])
        above = np.nonzero(speeds >= LOOP_REST_SPEED)[0]
        i = int(above[-1]) + 1 if above.size else 0
        at_rest = i < len(rest)
        s["time_to_rest_s"] = float(rest[i]["t"] - takeover[0]) if at_rest else None
        s["stood_at_rest_s"] = float(rest[-1]["t"] - rest[i]["t"]) if at_rest else None
        s["hip_speed_after_rest_max_mps"] = float(speeds[i:].max()) if at_rest else None
        s["stopped"] = bool(ended["reason"] == "time" and s["mujoco_steps_with_old_stance_unloaded"] == 0
                            and s["mujoco_steps_with_landing_foot_unloaded_after_settling"] == 0
                            and at_rest and s["stood_at_rest_s"] >= args.stand_time - 2 * run.period
                            and set(s["standing_statuses"]) == {"solved"})
    summary["day"] = bool(st["started"] and s is not None and s["stopped"]
                          and [x["mode"] for x in modes] == MODES)
    args.out.mkdir(parents=True, exist_ok=True)
    tmp = args.out / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2, allow_nan=False) + "\n")
    os.replace(tmp, args.out / "summary.json")
    (args.out / "robot.xml").write_text(run.mjcf)
    print(f"MuJoCo {mujoco.__version__} (solref {summary['options']['solref']}), the robot loop alone: "
          f"modes {' → '.join(x['mode'] + '@' + format(x['t_s'], '.3f') for x in modes)}; "
          f"{len(summary['landings'])} landings; "
          + (f"at rest {s['time_to_rest_s']} s after the stop, {'stopped' if s['stopped'] else 'did not stop'}"
             if s else f"no stop: {json.dumps(ended)}"))
    print(f"wrote summary.json, robot.xml in {args.out}")
    return 0 if summary["day"] else 3


if __name__ == "__main__":
    sys.exit(main())
