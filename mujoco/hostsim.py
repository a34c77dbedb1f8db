"""The project's own code as the harness reaches it: `host-sim` processes.

Owns starting them and talking to them: `Queries` (`host-sim model --query`, one JSON
request and answer per line: D(q) and H(q, q̇), encoder counts, what a walk needs),
`StateServer` (`host-sim serve-standing` and `serve-start`: a state in, torques out, a line
each),
`export_mjcf` (`host-sim model --export-mjcf`) and `write_figures` (`host-sim
mujoco-figures`, a run's figures from its walk.csv and summary.json). The robot loop's link (`host-sim serve`) is
`wire.ServeLink`. Does not own what the answers mean (experiments/src/mujoco.rs).

The binary is $HOST_SIM if set, else target/release/host-sim of this checkout (build it with
`cargo build --release -p host-sim`).
"""

import json
import os
import subprocess
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parent.parent


def binary():
    """The host-sim executable, checked to exist."""
    path = Path(os.environ.get("HOST_SIM", REPOSITORY / "target" / "release" / "host-sim"))
    if not path.is_file():
        raise FileNotFoundError(
            f"{path}: no host-sim binary; build it with `cargo build --release -p host-sim` "
            "or set HOST_SIM"
        )
    return str(path)


def config_args(config=None, urdf=None):
    """host-sim's --config/--urdf options for a configuration file and a URDF, if any."""
    args = []
    if config is not None:
        args += ["--config", str(config)]
    if urdf is not None:
        args += ["--urdf", str(urdf)]
    return args


def export_mjcf(path, config=None, urdf=None):
    """Writes the configuration's MJCF to `path` (host-sim model --export-mjcf)."""
    subprocess.run(
        [binary(), "model", "--export-mjcf", str(path), *config_args(config, urdf)],
        check=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )


def write_figures(run_dir, config=None, urdf=None):
    """Draws the run's figures into `run_dir` from its walk.csv and summary.json
    (host-sim mujoco-figures); returns the files' names. A failure raises RuntimeError with
    host-sim's message."""
    done = subprocess.run(
        [binary(), "mujoco-figures", "--run", str(run_dir), *config_args(config, urdf)],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        raise RuntimeError(f"host-sim mujoco-figures: {done.stderr.strip()}")
    # "wrote a.svg, b.svg in DIR"
    line = done.stdout.strip()
    return line.removeprefix("wrote ").rsplit(" in ", 1)[0].split(", ") if line.startswith("wrote ") else []


class QueryError(RuntimeError):
    """host-sim answered a request with an error."""


class Queries:
    """A running `host-sim model --query`: ask() sends one request and returns its answer."""

    def __init__(self, config=None, urdf=None):
        self.process = subprocess.Popen(
            [binary(), "model", "--query", *config_args(config, urdf)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
        )

    def ask(self, request):
        self.process.stdin.write(json.dumps(request, allow_nan=False) + "\n")
        self.process.stdin.flush()
        line = self.process.stdout.readline()
        if not line:
            raise QueryError(f"host-sim model --query ended (code {self.process.poll()})")
        answer = json.loads(line)
        if "error" in answer:
            raise QueryError(answer["error"])
        return answer

    def dynamics(self, q, qd):
        """D(q) and H(q, q̇) of the controller's model, in its coordinates."""
        a = self.ask({"dynamics": {"q": [float(v) for v in q], "qd": [float(v) for v in qd]}})
        return a["mass_matrix"], a["bias_forces"]

    def counts(self, angles):
        """The configuration's encoders' counts at six joint angles (rad, per motor)."""
        return self.ask({"counts": [float(v) for v in angles]})["counts"]

    def walk(self):
        """The walk's start, control rate, steps and sensors' configuration."""
        return self.ask({"walk": {}})

    def close(self):
        if self.process.poll() is None:
            self.process.stdin.close()
            self.process.wait(timeout=30)
        self.process.stdout.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def close_process(process):
    """Ends a host-sim child spoken to over its pipes: stdin closed (its end of input), waited
    for up to 30 s, its pipes closed."""
    if process.poll() is None:
        process.stdin.close()
        process.wait(timeout=30)
    process.stdout.close()
    process.stderr.close()


class StateServer:
    """A running host-sim server that answers states (`serve-standing`, `serve-start`): one
    JSON line `{"t", "q", "qd"}` in, one answer out. `first` is the line it writes before
    reading (serve-start's initial state), if `has_first`."""

    def __init__(self, args, has_first=False):
        self.name = " ".join(["host-sim"] + args[:1])
        self.process = subprocess.Popen(
            [binary()] + args,
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        self.first = json.loads(self._line()) if has_first else None

    def _line(self):
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"{self.name} ended ({self.process.poll()}): {self.process.stderr.read()}")
        return line

    def tick(self, t, q, qd):
        self.process.stdin.write(json.dumps({"t": t, "q": [float(v) for v in q],
                                             "qd": [float(v) for v in qd]}) + "\n")
        self.process.stdin.flush()
        answer = json.loads(self._line())
        if "error" in answer:
            raise RuntimeError(f"{self.name}: {answer['error']}")
        return answer

    def close(self):
        close_process(self.process)
