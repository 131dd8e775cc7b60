"""Progress of a large plot (issue 11, item 6): the command line as a
subprocess whose stderr is a terminal (a pseudo-terminal) shows one line of
named steps, redrawn in place and erased at the end; on a pipe, or with
``--no-progress``, nothing."""

from __future__ import annotations

import fcntl
import json
import os
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

from jerkplan.io import load_request
from jerkplan.plan import plan
from jerkplan.plot import PLOT_SAMPLES_WITH_PROGRESS, plot_sample_count

#: A 1-D zigzag of this many way points: 3,199 lines of 64 plot samples
#: each, just above PLOT_SAMPLES_WITH_PROGRESS (checked below), planned and
#: plotted in a second or two.
WAYPOINTS = 3200


@pytest.fixture(scope="module")
def large(tmp_path_factory) -> Path:
    doc = {
        "limits": {"vmax": 100, "amax": 1000, "jmax": 10000},
        "shape": "sine",
        "waypoints": [{"p": [float(10 * (i % 2) + i % 7)]} for i in range(WAYPOINTS)],
    }
    path = tmp_path_factory.mktemp("progress") / "zigzag.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def run_on_terminal(*args: str) -> tuple[subprocess.CompletedProcess[str], str]:
    """``python -m jerkplan ARGS`` with stderr on a pseudo-terminal of 160
    columns (stdout a pipe): the result, and everything the terminal got."""
    master, slave = os.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 160, 0, 0))
    proc = subprocess.Popen(
        [sys.executable, "-m", "jerkplan", *args],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=slave,
    )
    os.close(slave)
    got = bytearray()
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        got += chunk
    os.close(master)
    out = proc.stdout.read().decode() if proc.stdout else ""
    proc.wait(timeout=300)
    if proc.stdout:
        proc.stdout.close()
    result = subprocess.CompletedProcess(proc.args, proc.returncode, out, "")
    return result, got.decode()


def test_the_input_is_a_large_plot(large):
    n = plot_sample_count(plan(load_request(large)))
    assert PLOT_SAMPLES_WITH_PROGRESS <= n < 2 * PLOT_SAMPLES_WITH_PROGRESS


def test_a_large_plot_shows_its_steps_on_a_terminal(tmp_path, large):
    out = tmp_path / "zigzag.png"
    r, tty = run_on_terminal("plan", str(large), "--plot", str(out))
    assert r.returncode == 0, tty
    assert out.stat().st_size > 0
    assert f"wrote {out}" in r.stdout
    n = plot_sample_count(plan(load_request(large)))
    # Every step of the plot, in order, on one line redrawn with "\r".
    head = f"\rplot zigzag.png ({n:,} samples): "
    steps = ["1/6 sampling", "2/6 drawing p", "3/6 drawing v", "4/6 drawing a"]
    steps += ["5/6 drawing j", "6/6 rendering PNG"]
    at = [tty.find(head + s) for s in steps]
    assert -1 not in at and at == sorted(at), repr(tty)
    assert "\n" not in tty and "Traceback" not in tty
    # Erased at the end: the terminal's cursor is back on an empty line.
    assert tty.endswith("\r\x1b[K"), repr(tty[-200:])


def test_no_progress_off_a_terminal_or_when_asked(tmp_path, large, cli):
    out = tmp_path / "zigzag.png"
    r = cli("plan", str(large), "--plot", str(out))
    assert r.returncode == 0, r.stderr
    assert r.stderr == "" and out.stat().st_size > 0
    r, tty = run_on_terminal("plan", str(large), "--plot", str(out), "--no-progress")
    assert r.returncode == 0, tty
    assert tty == ""
