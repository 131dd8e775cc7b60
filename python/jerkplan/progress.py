"""Progress bars (tqdm, on stderr) for work that can take more than a second
or two; silent when stderr is not a terminal or when asked to be."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any

#: Below this many rows a CSV is written without a bar.
CSV_ROWS_WITHOUT_BAR = 200_000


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
