#!/usr/bin/env bash
# Installs what the build and the tests need, idempotently:
#  - libtbb12 (Ecos, the second SSP master of the tests),
#  - libclang (bindgen of the `fmi` crate used by the second-master test),
#  - the Rust target x86_64-pc-windows-gnu (the FMUs' win64 binaries),
#  - Wine (runs the Windows build of tests/test-master),
#  - a Python venv in .venv with the pinned packages of tests/requirements.txt,
#    among them zig (`ziglang`) and `cargo-zigbuild` for the cross builds, and
#    this repository's Python package `cablerobot` (editable).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null 2>&1; then
    echo "setup: cargo is required (install Rust with rustup)" >&2
    exit 1
fi

apt_updated=no
# apt_install <package> <why>: installs a Debian package (needs root).
apt_install() {
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing $1 ($2)"
        if [ "$apt_updated" = no ]; then
            apt-get update -qq
            apt_updated=yes
        fi
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$1" >/dev/null
    else
        echo "setup: $2 is missing; install $1 (needs root)" >&2
        exit 1
    fi
}

if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
    apt_install libclang-dev "libclang"
fi

if ! command -v wine64 >/dev/null 2>&1 && ! command -v wine >/dev/null 2>&1 \
    && [ ! -x /usr/lib/wine/wine64 ]; then
    apt_install wine64 "Wine"
fi

windows_target=x86_64-pc-windows-gnu
if [ ! -d "$(rustc --print sysroot)/lib/rustlib/$windows_target/lib" ]; then
    if command -v rustup >/dev/null 2>&1; then
        echo "setup: adding the Rust target $windows_target"
        rustup target add "$windows_target"
    else
        echo "setup: the Rust standard library for $windows_target is missing (rustup target add $windows_target)" >&2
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
# The pinned packages, then this repository's package `cablerobot` (python/,
# pyproject.toml) in editable mode: its sources are used where they are.
stamp=.venv/.requirements.sha256
want=$(cat tests/requirements.txt pyproject.toml | sha256sum | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "setup: installing tests/requirements.txt and the package cablerobot into .venv"
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/requirements.txt
    .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
    echo "$want" > "$stamp"
fi
