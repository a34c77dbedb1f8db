#!/usr/bin/env bash
# Every MuJoCo walk docs/mujoco.md tabulates, into out/mujoco/NAME/, then the table (about 10
# minutes on 2 cores). Needs the requirements installed and host-sim built (see docs/mujoco.md).
set -uo pipefail
cd "$(dirname "$0")/.."
walk() { name=$1; shift; python3 mujoco/walk.py --out "out/mujoco/$name" "$@" || true; }
walk default
walk stiff --solref 0.002 1
walk soft-0.05 --solref 0.05 1
walk soft-0.1 --solref 0.1 1
walk mu-0.5 --friction 0.5
walk mu-0.3 --friction 0.3
walk ground-up --ground-step 0.01
walk ground-down --ground-step -0.01
walk push-4 --push 4
walk stiff-mu-0.5 --solref 0.002 1 --friction 0.5
walk stiff-ground-up --solref 0.002 1 --ground-step 0.01
walk stiff-ground-down --solref 0.002 1 --ground-step -0.01
walk stiff-push-4 --solref 0.002 1 --push 4
walk default-dt0.05ms --timestep 0.00005
walk default-dt0.25ms --timestep 0.00025
walk default-dt0.5ms --timestep 0.0005
walk default-no-interrupt --no-contact-interrupt
walk stiff-dt0.05ms --solref 0.002 1 --timestep 0.00005
walk default-measured-rates --config configs/measured_rates.toml
walk stiff-measured-rates --solref 0.002 1 --config configs/measured_rates.toml
# The firmware in QEMU driving MuJoCo, where its image is built (about 8 minutes more).
elf=firmware/target/thumbv7em-none-eabihf/release/firmware
firmware_runs=""
if [ -f "$elf" ]; then
  walk stiff-firmware --solref 0.002 1 --firmware "$elf"
  walk default-firmware --firmware "$elf"
  firmware_runs="stiff-firmware default-firmware"
fi
names="default stiff soft-0.05 soft-0.1 mu-0.5 mu-0.3 ground-up ground-down push-4 stiff-mu-0.5
  stiff-ground-up stiff-ground-down stiff-push-4 default-dt0.05ms default-dt0.25ms default-dt0.5ms
  default-no-interrupt stiff-dt0.05ms default-measured-rates stiff-measured-rates $firmware_runs"
python3 mujoco/table.py docs/figures/walk/refit/summary.json $(for n in $names; do echo "out/mujoco/$n/summary.json"; done)
