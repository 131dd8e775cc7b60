#!/usr/bin/env bash
# Runs every test of jerkplan: formatting and lints, the Rust tests (unit,
# property, Ruckig reference checks in crates/jerkplan-reference), the C
# ABI tests, and the Python package's pytest suite. Installs what it needs
# first; Python packages go into the project's virtual environment (.venv,
# scripts/venv.sh), never into the system's Python.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== rustfmt, clippy"
rustup component list --installed 2>/dev/null | grep -q rustfmt || rustup component add rustfmt clippy
cargo fmt --all --check
cargo clippy --workspace --all-targets -- -D warnings
# The core without its optional `std` feature: no_std is real, not nominal;
# and with only `alloc` (heap storage for the bindings, still no_std).
cargo build -p jerkplan --no-default-features
cargo build -p jerkplan --no-default-features --features alloc

echo "== Rust tests (release: property tests, Ruckig reference, a simulated day of streaming)"
# The workspace's default members: the core, the C ABI and
# jerkplan-reference (the Ruckig comparison: tests/ruckig_reference.rs).
cargo test --release
cargo run --quiet --release -p jerkplan --example 01_segment >/dev/null

echo "== C ABI: header drift, C error test, C++ examples (CMake package and pkg-config)"
bash crates/jerkplan-c/run_c_tests.sh

if [ -f pyproject.toml ]; then
  echo "== Python package and CLI"
  . scripts/venv.sh
  jerkplan_venv
  python -m pip install --quiet --disable-pip-version-check ".[test]"
  python -m ruff check python tests/python
  python -m pytest -q tests/python
fi
