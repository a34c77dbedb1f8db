"""The side-by-side table: MuJoCo walks (their summary.json, as walk.py writes it) beside our
plant's walk (host-sim walk's summary.json), as Markdown.

    python3 mujoco/table.py docs/figures/walk/refit/summary.json out/mujoco/*/summary.json

Means and extremes are over the steps each walk completed while its controller was still
solving every tick (a falling walk's last touchdowns are the fall's, not steps); the percentages
compare each MuJoCo walk's mean with our plant's.
"""

import json
import sys
from pathlib import Path


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def figures(summary):
    steps = summary["steps"]
    failed = summary.get("first_tick_not_solved")
    if failed is not None:
        steps = [s for s in steps if s["touchdown_s"] < failed["t_s"]]
    return {
        "steps": summary["steps_completed"],
        "regular": len(steps),
        "asked": summary["steps_requested"],
        "length": mean([s["length_m"] for s in steps]),
        "period": mean([s["duration_s"] for s in steps]),
        "speed": mean([s["speed_mps"] for s in steps]),
        "cop": (min((s["cop_min_m"] for s in steps if s["cop_min_m"] is not None), default=None),
                max((s["cop_max_m"] for s in steps if s["cop_max_m"] is not None), default=None)),
        "friction": max((s["max_friction_ratio"] for s in steps if s["max_friction_ratio"] is not None), default=None),
        "clearance": min((s["min_swing_clearance_m"] for s in steps if s["min_swing_clearance_m"] is not None), default=None),
    }


def fmt(v, digits=3, scale=1.0):
    return "—" if v is None else f"{v * scale:.{digits}f}"


def pct(v, ref):
    return "" if v is None or ref is None else f" ({100 * (v - ref) / ref:+.1f} %)"


def row(name, f, ref, extra):
    regular = "" if f["regular"] == f["steps"] else f" ({f['regular']} before the first tick not solved)"
    return (f"| {name} | {f['steps']} of {f['asked']}{regular} | {fmt(f['length'], 4)}{pct(f['length'], ref['length'])} | "
            f"{fmt(f['period'], 4)}{pct(f['period'], ref['period'])} | {fmt(f['speed'], 4)}{pct(f['speed'], ref['speed'])} | "
            f"{fmt(f['cop'][0], 4)} … {fmt(f['cop'][1], 4)} | {fmt(f['friction'], 2)} | {fmt(f['clearance'], 1, 1000)} | {extra} |")


def main(paths):
    ours = json.loads(Path(paths[0]).read_text())
    ref = figures(ours)
    print("| walk | steps | step length, m (mean) | period, s (mean) | speed, m/s (mean) | CoP, m | "
          "friction ratio, max | swing clearance, min, mm | slip max, mm; double support per landing, ms; how it ended |")
    print("|---|---|---|---|---|---|---|---|---|")
    print(row(f"our plant (`{paths[0]}`)", ref, ref, "rigid: no slip, instantaneous impacts"))
    for p in paths[1:]:
        s = json.loads(Path(p).read_text())
        f = figures(s)
        o = s["options"]
        kept = s["steps"][:f["regular"]]
        slips = [st["stance_foot_slip_m"] for st in kept if st["stance_foot_slip_m"] is not None]
        ds = [st["double_support_s"] for st in kept if st["double_support_s"] is not None]
        ended = s["ended"]
        failed = s.get("first_tick_not_solved")
        how = "walked" if s["walked"] else (
            (f"first tick not solved at {failed['t_s']:.3f} s ({failed['tick_status']}); " if failed else "")
            + f"{ended['reason']} at {ended['t_s']:.3f} s"
            + (f" ({ended.get('status')}, {ended.get('cause') or ended.get('tick')})" if ended.get("status") else ""))
        extra = (f"{fmt(max(slips) if slips else None, 1, 1000)}; "
                 f"{fmt(min(ds) if ds else None, 1, 1000)}–{fmt(max(ds) if ds else None, 1, 1000)}; {how}")
        extras = []
        if o.get("ground_step"):
            extras.append(f"ground {o['ground_step']['height_m'] * 100:+g} cm at step {o['ground_step']['at_step']}")
        if o.get("push"):
            extras.append(f"push {o['push']['impulse_ns']:g} N·s at mid-step {o['push']['at_step']}")
        if o.get("rates") == "measured":
            extras.append("rates measured (MuJoCo's, in every frame)")
        if s.get("firmware"):
            fw = s["firmware"]
            extras.append(f"the firmware in QEMU computing every tick ({fw['bit_identical_ticks']:,} of "
                          f"{fw['ticks']:,} bit-identical to the host's)")
        if not o.get("contact_interrupt", True):
            extras.append("no contact interrupt")
        name = (f"MuJoCo `{Path(p).parent.name}`: solref {o['solref'][0]:g} {o['solref'][1]:g}, μ {o['friction']:g}, "
                f"dt {o['timestep_s'] * 1000:g} ms" + "".join(f", {e}" for e in extras))
        print(row(name, f, ref, extra))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:])
