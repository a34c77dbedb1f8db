"""The robot loop's serial protocol as the harness speaks it, and the link to `host-sim serve`.

Owns the harness's side of the wire: a sensor frame encoded (header, payload, CRC-32, COBS,
the 0x00 delimiter) and a reply decoded, exactly as firmware/control-tick/src/protocol/
lays them out (that module's documentation is the specification; the model test checks this
codec against the Rust one by sending frames to `host-sim serve` and reading its replies),
and `ServeLink`, which runs `host-sim serve` and exchanges one frame for one reply.

The same bytes go to the firmware's UART, so a link to QEMU's serial port in place of the
process's pipes would put the firmware in the loop with nothing else changed.
"""

import os
import shutil
import socket
import struct
import subprocess
import tempfile
import time
import zlib
from dataclasses import dataclass

from hostsim import binary, close_process, config_args

VERSION = 2
SENSOR_KIND, COMMAND_KIND, REPLY_KIND = 0x53, 0x43, 0x52
HEADER = struct.Struct("<BBHI")
SENSOR = struct.Struct("<Id6iB6d4d2d")  # 133 bytes
REPLY = struct.Struct(
    "<IB"  # echo, answer
    "6dB"  # torques, loop status
    "B3d5d3dIB"  # walking diagnostics: tick, wrench, barriers, relaxations, iterations, QP
    "BIdBBdBBBBB6d"  # loop: stance, step, τ, supervisor (state, cause, value), frame, touchdown, feet, limits, rates
    "IB8I"  # rejected, last rejection, cost
)
assert SENSOR.size == 133 and REPLY.size == 261

FLAG_RATES, FLAG_IMU = 1, 2
ANSWERS = {0: "frame", 1: "rejected", 2: "command", 3: "missing", 4: "refused"}
LOOP_STATUS = {0: "not_set_up", 1: "waiting", 2: "walking", 3: "held", 4: "safe_damping", 5: "motors_off",
               6: "standing"}
CONTROL_STATUS = {0: "solved", 1: "fallback", 2: "invalid_state", 3: "held", 4: "outside_domain",
                  5: "ungrounded_wrench", 255: "not_run"}
SUPERVISOR = {0: "starting", 1: "walking", 2: "safe_damping", 3: "motors_off", 4: "settling",
              5: "standing", 6: "initiating"}
COMMANDS = {"reset": 1, "stand": 2, "walk": 3}
CAUSE = {0: None, 1: "torso_pitch", 2: "hip_height", 3: "foot_roll", 4: "sustained_hold", 5: "watchdog"}
TOUCHDOWN = {0: None, 1: "contact", 2: "kinematic", 3: "weight_transfer"}
REJECTION = {0: None, 1: "encoding", 2: "short", 3: "oversized", 4: "crc", 5: "kind", 6: "length",
             7: "field", 8: "out_of_order", 9: "version"}


def crc32(data):
    """CRC-32/ISO-HDLC, the frame's check (zlib's CRC)."""
    return zlib.crc32(data) & 0xFFFFFFFF


def cobs_encode(raw):
    out = bytearray([0])
    code_at, code = 0, 1
    for b in raw:
        if b != 0:
            out.append(b)
            code += 1
        if b == 0 or code == 0xFF:
            out[code_at] = code
            code_at = len(out)
            out.append(0)
            code = 1
    out[code_at] = code
    return bytes(out)


def cobs_decode(encoded):
    out, i = bytearray(), 0
    while i < len(encoded):
        code = encoded[i]
        block = encoded[i + 1:i + code]
        if code == 0 or len(block) != code - 1 or 0 in block:
            raise ValueError("invalid COBS")
        out += block
        i += code
        if code != 0xFF and i < len(encoded):
            out.append(0)
    return bytes(out)


def frame(kind, sequence, payload):
    """One frame on the wire: COBS(header ‖ payload ‖ CRC) ‖ 0x00."""
    body = HEADER.pack(kind, VERSION, len(payload), sequence) + payload
    return cobs_encode(body + struct.pack("<I", crc32(body))) + b"\x00"


def sensor_frame(sequence, time, counts, contact, rates=None, imu=None):
    """A sensor frame's bytes: `counts` six ints (per motor), `contact` the four loads (left
    heel, left toe, right heel, right toe, N), `rates` and `imu` (pitch, rate) optional."""
    flags = (FLAG_RATES if rates is not None else 0) | (FLAG_IMU if imu is not None else 0)
    payload = SENSOR.pack(
        sequence, time, *[int(c) for c in counts], flags,
        *(rates if rates is not None else [0.0] * 6),
        *[float(c) for c in contact],
        *(imu if imu is not None else (0.0, 0.0)),
    )
    return frame(SENSOR_KIND, sequence, payload)


def command_frame(sequence, command):
    """A command frame: `reset`, `stand` or `walk` (the robot loop's modes)."""
    return frame(COMMAND_KIND, sequence, bytes([COMMANDS[command]]))


def reset_frame(sequence):
    return command_frame(sequence, "reset")


@dataclass
class Reply:
    """The fields of a reply the harness uses (the rest are in `raw`)."""
    echo: int
    answer: str
    torques: tuple
    status: str
    tick: str
    wrench: tuple
    barriers: tuple
    relaxations: tuple
    qp_iterations: int
    stance: str
    step: int
    tau: float
    supervisor: str
    cause: object
    cause_value: float
    frame_check: int
    touchdown: object
    feet: int
    rates: tuple
    rejected: int
    last_rejection: object
    output_bytes: bytes  # the tick's output on the wire (torques, status, both diagnostics)


# The tick's output within a reply's payload: after echo (4) and answer (1), 219 bytes.
OUTPUT_BYTES = slice(5, 5 + 219)


def decode_reply(encoded):
    """A reply frame (COBS, without its delimiter) read, checked as the Rust decoder checks it."""
    raw = cobs_decode(encoded)
    if len(raw) < HEADER.size + 4:
        raise ValueError("short reply")
    body, crc = raw[:-4], struct.unpack("<I", raw[-4:])[0]
    if crc32(body) != crc:
        raise ValueError("reply CRC mismatch")
    kind, version, length, _sequence = HEADER.unpack_from(body)
    if version != VERSION or kind != REPLY_KIND or length != REPLY.size or len(body) != HEADER.size + length:
        raise ValueError(f"not a version-{VERSION} reply (kind {kind:#x}, version {version}, length {length})")
    v = REPLY.unpack_from(body, HEADER.size)
    return Reply(
        echo=v[0], answer=ANSWERS[v[1]], torques=v[2:8], status=LOOP_STATUS[v[8]],
        tick=CONTROL_STATUS[v[9]], wrench=v[10:13], barriers=v[13:18], relaxations=v[18:21],
        qp_iterations=v[21], stance="left" if v[23] == 0 else "right", step=v[24], tau=v[25],
        supervisor=SUPERVISOR[v[26]], cause=CAUSE[v[27]], cause_value=v[28], frame_check=v[29],
        touchdown=TOUCHDOWN[v[30]], feet=v[31], rates=v[34:40], rejected=v[40],
        last_rejection=REJECTION[v[41]],
        output_bytes=bytes(body[HEADER.size:][OUTPUT_BYTES]),
    )


class FramedLink:
    """A byte stream to the tick's server: exchange() sends one frame and returns its reply,
    read up to the frame's zero delimiter. A link supplies send() and read() (one chunk, or
    an error naming why nothing came) and close()."""

    def __init__(self):
        self.buffer = bytearray()

    def exchange(self, frame_bytes):
        self.send(frame_bytes)
        return self.receive()

    def receive(self):
        while True:
            end = self.buffer.find(0)
            if end >= 0:
                encoded = bytes(self.buffer[:end])
                del self.buffer[:end + 1]
                if encoded:
                    return decode_reply(encoded)
                continue
            self.buffer += self.read()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class ServeLink(FramedLink):
    """A running `host-sim serve` on stdin/stdout (`extra`: more of its options, e.g. a speed
    schedule)."""

    def __init__(self, config=None, urdf=None, extra=()):
        super().__init__()
        self.process = subprocess.Popen(
            [binary(), "serve", *config_args(config, urdf), *extra],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        )

    def send(self, frame_bytes):
        self.process.stdin.write(frame_bytes)
        self.process.stdin.flush()

    def read(self):
        chunk = self.process.stdout.read1(4096)
        if not chunk:
            err = self.process.stderr.read().decode(errors="replace")
            raise RuntimeError(f"host-sim serve ended (code {self.process.poll()}): {err}")
        return chunk

    def close(self):
        close_process(self.process)


class QemuLink(FramedLink):
    """The firmware image in QEMU (mps2-an500, Cortex-M7, -icount shift=0, as `host-sim hil`
    runs it), its UART on a Unix socket: exchange() as ServeLink's, the same frames."""

    def __init__(self, elf, qemu="qemu-system-arm", start_timeout=30.0, reply_timeout=10.0):
        super().__init__()
        if not os.path.isfile(elf):
            raise FileNotFoundError(f"{elf}: no firmware image; build it with "
                                    "(cd firmware && scripts/cargo build --release --locked)")
        self.scratch = tempfile.mkdtemp(prefix="mujoco-qemu-")
        path = os.path.join(self.scratch, "uart.sock")
        self.process = subprocess.Popen(
            [qemu, "-machine", "mps2-an500", "-cpu", "cortex-m7", "-nographic",
             "-chardev", f"socket,id=uart0,path={path},server=on,wait=on", "-serial", "chardev:uart0",
             "-monitor", "none", "-semihosting-config", "enable=on,target=native",
             "-icount", "shift=0", "-kernel", str(elf)],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
        )
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        deadline = time.monotonic() + start_timeout
        while True:
            try:
                self.sock.connect(path)
                break
            except (FileNotFoundError, ConnectionRefusedError):
                if self.process.poll() is not None or time.monotonic() > deadline:
                    self.close()
                    raise RuntimeError(f"QEMU did not open its UART (code {self.process.poll()})") from None
                time.sleep(0.05)
        self.sock.settimeout(reply_timeout)

    def send(self, frame_bytes):
        self.sock.sendall(frame_bytes)

    def read(self):
        try:
            chunk = self.sock.recv(4096)
        except socket.timeout:
            raise RuntimeError("the firmware did not reply in time") from None
        if not chunk:
            raise RuntimeError(f"QEMU closed the UART (code {self.process.poll()})")
        return chunk

    def close(self):
        self.sock.close()
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        if self.process.stderr:
            self.process.stderr.close()
        shutil.rmtree(self.scratch, ignore_errors=True)


class ComparedLink:
    """The firmware in QEMU driving the walk, `host-sim serve` answering the same frames beside
    it: exchange() returns the firmware's reply and counts the ticks whose outputs (torques,
    status, both diagnostics) are the host's bit for bit."""

    def __init__(self, firmware, host):
        self.firmware, self.host = firmware, host
        self.ticks = self.identical = 0
        self.max_torque_deviation = 0.0

    def exchange(self, frame_bytes):
        ours, theirs = self.firmware.exchange(frame_bytes), self.host.exchange(frame_bytes)
        self.ticks += 1
        self.identical += ours.output_bytes == theirs.output_bytes
        for a, b in zip(ours.torques, theirs.torques):
            deviation = abs(a - b) if a == a and b == b else (0.0 if (a != a) == (b != b) else float("inf"))
            self.max_torque_deviation = max(self.max_torque_deviation, deviation)
        return ours

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.firmware.close()
        self.host.close()
