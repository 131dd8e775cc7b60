#!/usr/bin/env bash
# Runs every test of jerkplan: formatting and lints, the Rust tests (unit,
# property, Ruckig reference checks), and, when the Python package is
# present, its pytest suite. Installs what it needs first.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== rustfmt, clippy"
rustup component list --installed 2>/dev/null | grep -q rustfmt || rustup component add rustfmt clippy
cargo fmt --all --check
cargo clippy --workspace --all-targets -- -D warnings

echo "== Rust tests (release: the property tests run 100,000+ cases per shape)"
cargo test --release

if [ -f pyproject.toml ]; then
  echo "== Python package and CLI"
  python3 -m pip install --quiet --upgrade pip >/dev/null 2>&1 || true
  python3 -m pip install --quiet ".[test]"
  ruff check python tests/python
  python3 -m pytest -q tests/python
fi
