#!/usr/bin/env bash
# Runs the S3 .ssp of scenarios/make_ssp.py in OMSimulator, with its command
# line and with its Python API, and holds both to what tests/test_interop.py
# holds Ecos and libcosim to: the mode the file asks for read back from the
# running controller, S3's bands, no warning at the start.
#
# OMSimulator is on none of the package registries this project installs
# from: Debian has no package of it, and PyPI's `OMSimulator` is a source
# archive whose installation downloads OpenModelica's own binaries from
# OpenModelica's build server. So this script does not install it; it uses
# an installation prefix (with bin/OMSimulator, the library libOMSimulator.so
# and the Python package OMSimulator under lib/) found at, in this order:
#
#   $OMSIMULATOR_HOME
#   ${XDG_CACHE_HOME:-~/.cache}/omsimulator   (install or build it there once)
#   the prefix of an `OMSimulator` on PATH
#
# and says plainly that it skipped when there is none (exit 0), so that the
# test command runs it wherever OMSimulator is installed. How to get one:
# OpenModelica's installers include it, or build it from its sources as its
# BUILD.md describes (CMake and a C++17 compiler, about 6 minutes on 2
# cores), installing into the cache folder above.
set -euo pipefail
cd "$(dirname "$0")/.."

prefix_ok() {
    [ -x "$1/bin/OMSimulator" ] || return 1
    for lib in lib lib64 lib/x86_64-linux-gnu; do
        if [ -f "$1/$lib/OMSimulator/__init__.py" ]; then
            OMSIMULATOR_PYTHONPATH="$1/$lib"
            return 0
        fi
    done
    return 1
}

candidates=()
[ -n "${OMSIMULATOR_HOME:-}" ] && candidates+=("$OMSIMULATOR_HOME")
candidates+=("${XDG_CACHE_HOME:-$HOME/.cache}/omsimulator")
if command -v OMSimulator >/dev/null 2>&1; then
    candidates+=("$(cd "$(dirname "$(command -v OMSimulator)")/.." && pwd)")
fi

home=""
for c in "${candidates[@]}"; do
    if prefix_ok "$c"; then
        home=$c
        break
    fi
done

if [ -z "$home" ]; then
    echo "interop: OMSimulator SKIPPED: no installation found (looked in: ${candidates[*]});"
    echo "interop:   OMSimulator is not on Debian or PyPI (PyPI's package downloads OpenModelica's binaries at install);"
    echo "interop:   install it there or set OMSIMULATOR_HOME to its prefix (see scripts/interop.sh)"
    exit 0
fi

if [ ! -x .venv/bin/python ]; then
    echo "interop: .venv is missing: run scripts/setup.sh first" >&2
    exit 1
fi
for fmu in CableRobotController CableRobotPlant; do
    if [ ! -f "target/fmu/$fmu.fmu" ]; then
        echo "interop: target/fmu/$fmu.fmu is missing: build it with 'cargo xtask fmu'" >&2
        exit 1
    fi
done

echo "interop: OMSimulator at $home ($("$home/bin/OMSimulator" --version 2>&1 | head -n 1))"
export OMSIMULATOR_HOME=$home OMSIMULATOR_PYTHONPATH
.venv/bin/python -m pytest -q -rs tests/test_interop.py -k omsimulator
