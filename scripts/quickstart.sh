#!/usr/bin/env bash
# Sets everything up, builds the FMUs into target/fmu/ and runs the paper's
# scenarios through fmpy, writing the figures into out/; then a small Pareto
# campaign on a local Dask cluster (the full campaigns take minutes: README,
# "Campaigns").
#
# Ordered for the first figures soon on two cores: the Linux binaries build
# while pip installs the scenarios' packages; the scenarios run on FMUs with
# the Linux binaries while the Windows binaries build in the background; the
# FMUs are then repacked with both (each .fmu is replaced whole, so a run
# that loads it meanwhile sees the old archive or the new one).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
elapsed() { echo "quickstart: $1 after $((SECONDS - start)) s"; }
await() { # await <pid> <log>: waits for a background step, shows its log
    if ! wait "$1"; then
        cat "$2" >&2
        echo "quickstart: failed, see $2" >&2
        exit 1
    fi
    cat "$2"
}

if ! command -v cargo >/dev/null 2>&1; then
    echo "quickstart: cargo is required (install Rust with rustup)" >&2
    exit 1
fi

# A failing step stops the background ones too.
trap 'jobs -p | xargs -r kill 2>/dev/null' EXIT
mkdir -p target out
# zig and cargo-zigbuild install while cargo compiles the build tool.
bash scripts/setup.sh build > target/setup-build.log 2>&1 &
setup_build=$!
cargo build --quiet --profile xtask --package xtask
await "$setup_build" target/setup-build.log
# The scenarios' packages install while the Linux binaries compile.
bash scripts/setup.sh run > target/setup-run.log 2>&1 &
setup_run=$!
cargo xtask fmu --platform x86_64-linux
await "$setup_run" target/setup-run.log
elapsed "FMUs with Linux binaries in target/fmu/"

# Linux and Windows binaries in every .fmu (FMI 2.0 and 3.0); a release adds
# aarch64 Linux and macOS with a plain `cargo xtask fmu` (README, Platforms).
cargo xtask fmu --platform x86_64-linux,x86_64-windows > target/build-windows.log 2>&1 &
windows=$!
.venv/bin/python -m cablerobot.scenarios --out out
elapsed "scenarios done"
.venv/bin/python -m cablerobot.campaign pareto --points 8 --out out/campaign-pareto
await "$windows" target/build-windows.log > /dev/null
elapsed "FMUs with Linux and Windows binaries in target/fmu/"
