#!/usr/bin/env bash
# Installs what the build, the scenarios and the tests need, idempotently.
#
#   scripts/setup.sh build   the Rust target x86_64-pc-windows-gnu and a Python
#                            venv .venv with python/requirements-build.txt (zig
#                            and cargo-zigbuild, which build the FMUs' binaries)
#   scripts/setup.sh run     the package cablerobot (editable) with the pinned
#                            packages of python/requirements.txt (fmpy, NumPy,
#                            SciPy, Matplotlib, Dask)
#   scripts/setup.sh         (or `test`) both, and what only the tests use:
#                            the pinned packages of tests/requirements.txt;
#                            Debian's libtbb12 (Ecos, a second SSP master),
#                            libclang (bindgen of the `fmi` crate of the
#                            second-master test), Wine (runs the Windows build
#                            of tests/test-master), qemu-user and the aarch64
#                            glibc (its aarch64 build); the Rust targets
#                            aarch64-unknown-linux-gnu, x86_64-apple-darwin and
#                            aarch64-apple-darwin.
#
# The quick start runs `build`, then `run` while the Linux binaries compile.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=${1:-test}
case "$stage" in
    build | run | test) ;;
    *)
        echo "setup: unknown stage '$stage' (build, run or test)" >&2
        exit 2
        ;;
esac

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

# rust_targets <target>...: adds the Rust standard libraries that are missing.
rust_targets() {
    local sysroot
    sysroot=$(rustc --print sysroot)
    for rust_target in "$@"; do
        if [ ! -d "$sysroot/lib/rustlib/$rust_target/lib" ]; then
            if command -v rustup >/dev/null 2>&1; then
                echo "setup: adding the Rust target $rust_target"
                rustup target add "$rust_target"
            else
                echo "setup: the Rust standard library for $rust_target is missing (rustup target add $rust_target)" >&2
                exit 1
            fi
        fi
    done
}

# pip_stage <name> <requirements file> [extra pip arguments]: installs the
# pinned packages of a file into .venv unless the same file (and
# pyproject.toml) was installed before.
pip_stage() {
    local name=$1 file=$2 stamp want
    shift 2
    stamp=.venv/.$name.sha256
    want=$(cat "$file" python/requirements*.txt pyproject.toml | sha256sum | cut -d' ' -f1)
    if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
        echo "setup: installing $file into .venv"
        .venv/bin/python -m pip install --quiet --disable-pip-version-check -r "$file" "$@"
        echo "$want" > "$stamp"
    fi
}

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv"
    "$PY" -m venv .venv
fi

if [ "$stage" = build ] || [ "$stage" = test ]; then
    rust_targets x86_64-pc-windows-gnu
    pip_stage build python/requirements-build.txt
fi

if [ "$stage" = run ] || [ "$stage" = test ]; then
    pip_stage run python/requirements.txt
    # This repository's package, in editable mode: its sources are used where
    # they are. Its dependencies are the pins above.
    if [ ! -f .venv/.cablerobot.installed ] || [ pyproject.toml -nt .venv/.cablerobot.installed ]; then
        echo "setup: installing the package cablerobot (editable)"
        .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
        touch .venv/.cablerobot.installed
    fi
fi

[ "$stage" = test ] || exit 0

if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
    apt_install libclang-dev "libclang"
fi
if ! command -v wine64 >/dev/null 2>&1 && ! command -v wine >/dev/null 2>&1 \
    && [ ! -x /usr/lib/wine/wine64 ]; then
    apt_install wine64 "Wine"
fi
if ! command -v qemu-aarch64 >/dev/null 2>&1 && ! command -v qemu-aarch64-static >/dev/null 2>&1; then
    apt_install qemu-user "qemu-user (qemu-aarch64)"
fi
if [ ! -f /usr/aarch64-linux-gnu/lib/ld-linux-aarch64.so.1 ]; then
    apt_install libc6-arm64-cross "the aarch64 glibc for qemu"
fi
# Ecos (ecospy, a second SSP reader in the tests) links Debian's libtbb12.
if ! ldconfig -p 2>/dev/null | grep -q 'libtbb\.so\.12'; then
    apt_install libtbb12 "libtbb12"
fi
rust_targets aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin
pip_stage test tests/requirements.txt
