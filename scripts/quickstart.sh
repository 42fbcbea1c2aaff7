#!/usr/bin/env bash
# Sets everything up, builds the FMUs into target/fmu/ and runs the paper's
# scenarios through fmpy, writing the figures into out/; then a small Pareto
# campaign on a local Dask cluster (the full campaigns take minutes: README,
# "Campaigns").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Linux and Windows binaries in every .fmu (FMI 2.0 and 3.0); a release adds
# aarch64 Linux and macOS with a plain `cargo xtask fmu` (README, Platforms).
cargo xtask fmu --platform x86_64-linux,x86_64-windows
mkdir -p out
.venv/bin/python -m cablerobot.scenarios --out out
.venv/bin/python -m cablerobot.campaign pareto --points 8 --out out/campaign-pareto
