#!/usr/bin/env bash
# The main job: installs the jerkplan Python package (builds the Rust core
# with maturin; needs cargo and pip) and writes the thesis's figures with
# `jerkplan demo` into ./jerkplan-demo (or the directory given).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-jerkplan-demo}"
python3 -m pip install --quiet --upgrade pip >/dev/null 2>&1 || true
python3 -m pip install --quiet .
python3 -m jerkplan demo --out "$out"
