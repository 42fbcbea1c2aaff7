#!/usr/bin/env bash
# Sets everything up, builds the FMUs into target/fmu/ and runs the paper's
# scenarios through fmpy, writing the figures into out/; then a small Pareto
# campaign on a local Dask cluster (the full campaigns take minutes: README,
# "Campaigns").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo xtask fmu
mkdir -p out
.venv/bin/python -m cablerobot.scenarios --out out
.venv/bin/python -m cablerobot.campaign pareto --points 8 --out out/campaign-pareto
