"""What a terminal sees of a long ``jerkplan`` command (issue 11, item 6):
runs ``python -m jerkplan ARGS`` with stderr on a pseudo-terminal (stdout
discarded) and prints the wall time, how many writes reached the terminal,
when the first came and the longest silence (from the start, between
writes, or before the end). The figures in docs/benchmarks.md come from
this.

    python scripts/plot_bench.py 64000 --zigzag --json /tmp/zigzag.json
    python scripts/progress_bench.py plan /tmp/zigzag.json --plot /tmp/z.png
"""

from __future__ import annotations

import fcntl
import os
import struct
import subprocess
import sys
import termios
import time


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
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        writes.append(time.perf_counter() - t0)
    status = proc.wait()
    total = time.perf_counter() - t0
    os.close(master)
    marks = [0.0, *writes, total]
    silence = max(b - a for a, b in zip(marks, marks[1:]))
    first = f"{writes[0]:.2f} s" if writes else "never"
    print(
        f"exit {status}, total {total:.2f} s, {len(writes)} terminal writes, "
        f"first at {first}, longest silence {silence:.2f} s"
    )


if __name__ == "__main__":
    main()
