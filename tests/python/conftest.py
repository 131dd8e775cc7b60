"""Shared fixtures: the thesis §5.1 limits and a runner for the command line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

import jerkplan as jp

# Every hypothesis test meets the same examples on every run (CI's too), as
# the Rust proptests do with a fixed seed: each test's examples derive from
# its own name. A long local run draws new ones with
# ``JERKPLAN_HYPOTHESIS_PROFILE=random`` (and ``--hypothesis-seed=N`` to
# replay a draw).
settings.register_profile("fixed", derandomize=True, database=None)
settings.register_profile("random", derandomize=False)
settings.load_profile(os.environ.get("JERKPLAN_HYPOTHESIS_PROFILE", "fixed"))

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"


@pytest.fixture
def lim51() -> jp.Limits:
    """Thesis §5.1: vmax 444.5 mm/s, amax 2540 mm/s², jmax 79760 mm/s³."""
    return jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)


def run_cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """``python -m jerkplan ARGS`` as a subprocess (the console script is the
    same function; test_cli checks it once)."""
    return subprocess.run(
        [sys.executable, "-m", "jerkplan", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


@pytest.fixture
def cli():
    """The command-line runner, as a fixture (tests import nothing from here)."""
    return run_cli


@pytest.fixture
def examples() -> Path:
    return EXAMPLES
