#!/usr/bin/env bash
# Every test of the project: style (Rust and Python), the Rust unit and
# integration tests (among them the packaged binaries' headers and the Windows
# builds under Wine), the generated-XML check, and the fmpy suite against the
# packaged FMUs (with the check that the numbers in README.md and docs/ are
# those the scenario runs give, tests/test_docs.py).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== style"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings
.venv/bin/ruff check --quiet .

echo "== package the FMUs (linux64 for glibc 2.17, win64)"
cargo xtask fmu
cargo xtask fmu --demo   # the export layer's reference FMU, for the panic test under Wine
cargo xtask check-xml

echo "== the test master for Windows (run under Wine by the Rust tests)"
cargo xtask cross win64 build --release --quiet -p fmu-test-master

echo "== Rust tests"
# Release profile: shares the compiled dependencies with the FMU build above.
cargo test --workspace --release --quiet

echo "== fmpy tests"
.venv/bin/python -m pytest -q tests
