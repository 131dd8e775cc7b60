#!/usr/bin/env bash
# The main job: installs the jerkplan Python package into the project's
# virtual environment (.venv, made on first use: scripts/venv.sh; the
# system's Python and pip are not touched), building the Rust core with
# maturin (needs cargo), and writes the thesis's figures with
# `jerkplan demo` into ./jerkplan-demo (or the directory given).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-jerkplan-demo}"
. scripts/venv.sh
jerkplan_venv
echo "== installing jerkplan into $VIRTUAL_ENV"
python -m pip install --quiet --disable-pip-version-check .
jerkplan demo --out "$out"
echo "== figures in $out; the command line is $VIRTUAL_ENV/bin/jerkplan"
