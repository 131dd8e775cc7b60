#!/usr/bin/env bash
# Runs every test of jerkplan: formatting and lints, the Rust tests (unit,
# property, Ruckig reference checks in crates/jerkplan-reference), the C
# ABI tests, and the Python package's pytest suite. Installs what it needs
# first; Python packages go into the project's virtual environment (.venv,
# scripts/venv.sh), never into the system's Python.
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian packages (valgrind): as root directly, else through sudo.
apt_install() {
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq "$@" >/dev/null
}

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

echo "== C ABI: header drift, C error test, C++ examples (CMake package and pkg-config), under valgrind memcheck"
command -v valgrind >/dev/null || apt_install valgrind
JERKPLAN_MEMCHECK=1 bash crates/jerkplan-c/run_c_tests.sh

# Five targets at 20 s each: the 100 s that four at 25 s took.
echo "== fuzzing: each target of fuzz/ for ${JERKPLAN_FUZZ_SECONDS:-20} s (docs/fuzzing.md)"
# libFuzzer needs a nightly toolchain and cargo-fuzz. A machine without
# them gets them (rustup, cargo install): skipping would let CI pass
# without fuzzing. JERKPLAN_SKIP_FUZZ=1 skips on purpose (an offline
# machine), and says so.
if [ "${JERKPLAN_SKIP_FUZZ:-0}" = 1 ]; then
  echo "SKIPPED: fuzzing (JERKPLAN_SKIP_FUZZ=1)"
else
  rustup run nightly rustc --version >/dev/null 2>&1 ||
    rustup toolchain install nightly --profile minimal
  command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
  cargo fmt --manifest-path fuzz/Cargo.toml --all --check
  CARGO_TARGET_DIR="${JERKPLAN_FUZZ_TARGET_DIR:-$PWD/fuzz/target}" \
    cargo +nightly clippy --manifest-path fuzz/Cargo.toml --all-targets -- -D warnings
  # All five targets, each after replaying its fuzz/regressions/ (the
  # segment target with start accelerations: the any-state planner).
  bash scripts/fuzz.sh "${JERKPLAN_FUZZ_SECONDS:-20}"
fi

if [ -f pyproject.toml ]; then
  echo "== Python package and CLI"
  . scripts/venv.sh
  jerkplan_venv
  python -m pip install --quiet --disable-pip-version-check ".[test]"
  python -m ruff check python tests/python
  # The formatter too, over every Python file and (this ruff formats
  # Markdown's Python blocks) the README's snippets.
  python -m ruff format --check .
  python -m pytest -q tests/python
fi
