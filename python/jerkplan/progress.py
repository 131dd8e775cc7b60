"""Progress on stderr for work that can take more than a second or two:
tqdm bars for counted work (CSV rows, demo figures), and :class:`Steps`, a
one-line report of named steps for work that cannot be counted from the
inside (a plot: sampling, drawing, matplotlib's rendering). Silent when
stderr is not a terminal or when asked to be."""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import time
from collections.abc import Iterator
from typing import Any, TextIO

#: Below this many rows a CSV is written without a bar.
CSV_ROWS_WITHOUT_BAR = 200_000

#: A :class:`Steps` job shows its line once it has run this long (seconds),
#: even when it was not expected to be large: a slow machine still sees it.
STEPS_DELAY = 0.5

#: While a step runs, its line's clock is redrawn this often (seconds), so a
#: long opaque step (matplotlib rendering a PNG) still visibly moves.
STEPS_TICK = 0.2


@contextlib.contextmanager
def bar(total: int, desc: str, unit: str = "it", enable: bool = True) -> Iterator[Any]:
    """A tqdm bar, or a do-nothing stand-in when ``enable`` is false or the
    job is small. ``disable=None`` lets tqdm turn itself off off-terminal."""
    from tqdm import tqdm

    small = unit == "row" and total < CSV_ROWS_WITHOUT_BAR
    with tqdm(
        total=total,
        desc=desc,
        unit=unit,
        unit_scale=unit == "row",
        disable=None if enable and not small else True,
        leave=False,
        dynamic_ncols=True,
    ) as t:
        yield t


class Steps:
    """One line on stderr, ``desc: k/n what [elapsed]``, redrawn in place as
    a job moves through ``total`` named steps and every
    :data:`STEPS_TICK` seconds in between, then erased.

    Shown only when ``enable`` is true and the stream is a terminal; then
    from the start when ``large``, else once the job has run
    :data:`STEPS_DELAY` seconds. Otherwise every method does nothing (no
    thread is started).

    >>> with Steps("plot", 2, enable=False) as steps:
    ...     steps.step("sampling")
    ...     steps.step("drawing")
    """

    def __init__(
        self,
        desc: str,
        total: int,
        enable: bool = True,
        large: bool = False,
        stream: TextIO | None = None,
    ) -> None:
        self.desc = desc
        self.total = total
        self.stream = stream if stream is not None else sys.stderr
        self.active = enable and _is_terminal(self.stream)
        self.large = large
        self.done = 0
        self.what = ""
        self.shown = False
        self._start = time.monotonic()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._ticker: threading.Thread | None = None
        if self.active:
            self._ticker = threading.Thread(target=self._tick, name="jerkplan-steps", daemon=True)
            self._ticker.start()

    def step(self, what: str) -> None:
        """Starts the next step, ``what`` (the previous one is done)."""
        if not self.active:
            return
        with self._lock:
            self.done = min(self.done + 1, self.total)
            self.what = what
        self._draw()

    def close(self) -> None:
        """Stops the clock and erases the line (if it was shown)."""
        if not self.active:
            return
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join()
        with self._lock:
            if self.shown:
                self.stream.write("\r\x1b[K")
                self.stream.flush()
            self.active = False

    def __enter__(self) -> Steps:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _tick(self) -> None:
        while not self._stop.wait(STEPS_TICK):
            self._draw()

    def _draw(self) -> None:
        with self._lock:
            if not self.active:
                return
            elapsed = time.monotonic() - self._start
            if not (self.large or self.shown or elapsed >= STEPS_DELAY):
                return
            line = f"{self.desc}: {self.done}/{self.total} {self.what} [{elapsed:.1f} s]"
            width = _columns(self.stream) - 1
            self.stream.write("\r" + line[:width] + "\x1b[K")
            self.stream.flush()
            self.shown = True


def _is_terminal(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # no isatty, or closed
        return False


def _columns(stream: TextIO) -> int:
    """The terminal's width (80 when it does not say)."""
    try:
        cols = os.get_terminal_size(stream.fileno()).columns
    except (AttributeError, ValueError, OSError):
        cols = 0
    return cols if cols > 0 else 80
