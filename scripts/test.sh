#!/usr/bin/env bash
# Every test of the project: style, the Rust unit and integration tests, the
# generated-XML check, and the fmpy suite against the packaged FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== style"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --quiet -- -D warnings

echo "== package the FMUs"
cargo xtask fmu
cargo xtask check-xml

echo "== Rust tests"
# Release profile: shares the compiled dependencies with the FMU build above.
cargo test --workspace --release --quiet

echo "== fmpy tests"
.venv/bin/python -m pytest -q tests
