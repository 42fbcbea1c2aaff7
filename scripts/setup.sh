#!/usr/bin/env bash
# Installs what the build and the tests need, idempotently:
#  - libtbb12 (Ecos, the second SSP master of the tests),
#  - libclang (bindgen of the `fmi` crate used by the second-master test),
#  - a Python venv in .venv with the pinned packages of tests/requirements.txt.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup: cargo is required (install Rust with rustup)" >&2
    exit 1
fi

if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing libclang-dev"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
    else
        echo "setup: libclang is missing; install libclang-dev (needs root)" >&2
        exit 1
    fi
fi

# Ecos (ecospy, a second SSP reader in the tests) links Debian's libtbb12.
if ! ldconfig -p 2>/dev/null | grep -q 'libtbb\.so\.12'; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing libtbb12"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12 >/dev/null
    else
        echo "setup: libtbb12 is missing; install it (needs root)" >&2
        exit 1
    fi
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv"
    "$PY" -m venv .venv
fi
stamp=.venv/.requirements.sha256
want=$(sha256sum tests/requirements.txt | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "setup: installing tests/requirements.txt into .venv"
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
    echo "$want" > "$stamp"
fi
