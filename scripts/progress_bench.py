"""What a terminal sees of a long ``jerkplan`` command (issue 11, item 6):
runs ``python -m jerkplan ARGS`` with stderr on a pseudo-terminal (stdout
discarded) and prints the wall time, how many writes reached the terminal,
when the first came, the longest silence (from the start, between
writes, or before the end) and the longest gap between two writes (the
progress line's clock while it is shown: the start, the interpreter's
imports, is not in it), also per step: the longest gap after a write
showing that step (``k/n what [elapsed]``), which shows where the clock
stood still (a native call holding the interpreter, or matplotlib's
rendering). The figures in docs/benchmarks.md come from this.

    python scripts/plot_bench.py 64000 --zigzag --json /tmp/zigzag.json
    python scripts/progress_bench.py plan /tmp/zigzag.json --plot /tmp/z.png
"""

from __future__ import annotations

import fcntl
import os
import re
import struct
import subprocess
import sys
import termios
import time

#: A step line's ``k/n what [`` part: the step's name, ``what``.
STEP = re.compile(r"\d+/\d+ (.*?) \[")


def main() -> None:
    master, slave = os.openpty()
    # 160 columns: the progress line is cut to the terminal's width.
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 160, 0, 0))
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "jerkplan", *sys.argv[1:]],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=slave,
    )
    os.close(slave)
    writes = []
    steps = []
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        writes.append(time.perf_counter() - t0)
        shown = STEP.findall(chunk.decode(errors="replace"))
        steps.append(shown[-1] if shown else "")
    status = proc.wait()
    total = time.perf_counter() - t0
    os.close(master)
    marks = [0.0, *writes, total]
    silence = max(b - a for a, b in zip(marks, marks[1:]))
    first = f"{writes[0]:.2f} s" if writes else "never"
    gaps = [b - a for a, b in zip(writes, writes[1:])]
    between = f"{max(gaps):.2f} s" if gaps else "none"
    print(
        f"exit {status}, total {total:.2f} s, {len(writes)} terminal writes, "
        f"first at {first}, longest silence {silence:.2f} s, "
        f"longest gap between writes {between}"
    )
    longest: dict[str, float] = {}
    for step, gap in zip(steps, gaps):
        if step:
            longest[step] = max(longest.get(step, 0.0), gap)
    for step, gap in longest.items():
        print(f"  longest gap after {step!r}: {gap:.2f} s")


if __name__ == "__main__":
    main()
