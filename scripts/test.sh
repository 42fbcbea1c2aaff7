#!/usr/bin/env bash
# Every test of the project: style (Rust and Python), the Rust unit and
# integration tests (among them the packaged binaries' headers, the Windows
# builds under Wine and the aarch64 builds under qemu), the generated-XML
# check, and the fmpy suite against the packaged FMUs (with the check that the
# numbers in README.md and docs/ are those the scenario runs give,
# tests/test_docs.py).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== style"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
.venv/bin/ruff check --quiet .

echo "== package the FMUs, FMI 2.0 and FMI 3.0 (x86_64 and aarch64 Linux for glibc 2.17, x86_64 Windows)"
# The macOS libraries (headers only, never run here) are built by a plain
# `cargo xtask fmu` for a release, not here: two more dependency builds.
cargo xtask fmu --platform x86_64-linux,x86_64-windows,aarch64-linux
# The export layer's reference FMU, for the panic tests under Wine and qemu.
cargo xtask fmu --demo --platform x86_64-linux,x86_64-windows,aarch64-linux
cargo xtask check-xml

echo "== the test master for Windows and aarch64 Linux (run under Wine and qemu by the Rust tests)"
cargo xtask cross win64 build --release --quiet -p fmu-test-master
cargo xtask cross aarch64-linux build --release --quiet -p fmu-test-master

echo "== Rust tests"
# Release profile: shares the compiled dependencies with the FMU build above.
cargo test --workspace --release --quiet

echo "== fmpy tests (with Ecos and libcosim on the S3 .ssp: tests/test_interop.py)"
.venv/bin/python -m pytest -q tests

echo "== OMSimulator on the S3 .ssp (when installed, see scripts/interop.sh)"
bash scripts/interop.sh
