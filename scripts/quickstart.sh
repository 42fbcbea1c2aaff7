#!/usr/bin/env bash
# Sets everything up, builds the FMUs into target/fmu/ and runs the paper's
# scenarios through fmpy, writing the figures into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo xtask fmu
mkdir -p out
.venv/bin/python scenarios/run_all.py --out out
