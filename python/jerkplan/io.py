"""File formats: the input file (YAML or JSON) and the CSV and JSON outputs.

Input (see ``jerkplan plan --help``)::

    limits: {vmax: 444.5, amax: 2540, jmax: 79760}   # required
    shape: sine                                       # optional, default sine
    tightness: 10                                     # optional, paths only
    waypoints:                                        # at least two
      - {p: 0, v: 0}     # 1-D: p a number, v an optional velocity
      - {p: 300}
    # n-D: p a list, all of one length; optional `speed` and `tightness`
    # at interior way points

Every problem raises :class:`InputError`, whose one-line message names the
file, the field (``limits.vmax``, ``waypoints[2].p[1]``) and what is wrong.

Outputs are written completely or not at all: to a temporary file in the
target's folder, then renamed over it (:func:`atomic_write`).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from jerkplan._jerkplan import SHAPES, Limits
from jerkplan.trajectory import Trajectory

INPUT_SUFFIXES = (".yaml", ".yml", ".json")
TOP_LEVEL_KEYS = ("limits", "shape", "tightness", "waypoints")
LIMIT_KEYS = ("vmax", "amax", "jmax")
WAYPOINT_KEYS = ("p", "v", "speed", "tightness")


class InputError(ValueError):
    """A bad input file: ``str(err)`` is ``"FILE: FIELD: what is wrong"``."""

    def __init__(self, source: str, field: str | None, problem: str) -> None:
        self.source = source
        self.field = field
        self.problem = problem
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {problem}")


@dataclass(frozen=True)
class Waypoint:
    """One way point: its position (one number per axis) and options."""

    p: tuple[float, ...]
    v: float | None = None
    speed: float | None = None
    tightness: float | None = None


@dataclass(frozen=True)
class Request:
    """A validated input file."""

    source: str
    limits: Limits
    shape: str
    waypoints: tuple[Waypoint, ...]
    tightness: float | None = None

    @property
    def dimension(self) -> int:
        return len(self.waypoints[0].p)


def load_request(path: str | os.PathLike[str]) -> Request:
    """Reads and validates an input file (``.yaml``, ``.yml`` or ``.json``)."""
    source = os.fspath(path)
    suffix = Path(source).suffix.lower()
    if suffix not in INPUT_SUFFIXES:
        raise InputError(
            source, None, f"unsupported file type '{suffix}' (use .yaml, .yml or .json)"
        )
    try:
        text = Path(source).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(source, None, "no such file") from None
    except IsADirectoryError:
        raise InputError(source, None, "is a folder, not a file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(source, None, f"cannot read: {_reason(e)}") from None
    return parse_request(_parse_text(text, suffix, source), source)


def _reason(e: BaseException) -> str:
    return e.strerror if isinstance(e, OSError) and e.strerror else str(e)


def _parse_text(text: str, suffix: str, source: str) -> Any:
    if suffix == ".json":
        try:
            return json.loads(text)
        except json.JSONDecodeError as e:
            raise InputError(
                source, f"line {e.lineno}, column {e.colno}", f"malformed JSON: {e.msg}"
            ) from None
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else None
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(source, where, f"malformed YAML: {problem}") from None


def parse_request(data: Any, source: str = "<input>") -> Request:
    """Validates an already parsed document (a mapping)."""
    if not isinstance(data, Mapping):
        raise InputError(
            source, None, f"expected a mapping with 'limits' and 'waypoints', got {_kind(data)}"
        )
    _check_keys(data, TOP_LEVEL_KEYS, source, None)
    limits = _parse_limits(data.get("limits"), source)
    shape = data.get("shape", "sine")
    if not isinstance(shape, str) or shape not in (*SHAPES, "constant_jerk"):
        names = ", ".join(repr(s) for s in SHAPES)
        raise InputError(source, "shape", f"must be one of {names}, got {shape!r}")
    tightness = None
    if "tightness" in data:
        tightness = _non_negative(data["tightness"], source, "tightness")
    waypoints = _parse_waypoints(data.get("waypoints"), source)
    return Request(source, limits, shape, waypoints, tightness)


def _kind(x: Any) -> str:
    if x is None:
        return "nothing"
    if isinstance(x, bool):
        return f"the boolean {x!r}"
    if isinstance(x, str):
        return f"the text {x!r}"
    if isinstance(x, Mapping):
        return "a mapping"
    if isinstance(x, list):
        return "a list"
    return repr(x)


def _check_keys(data: Mapping[Any, Any], allowed: Sequence[str], source: str, where: str | None):
    for key in data:
        if key not in allowed:
            field = f"{where}.{key}" if where else str(key)
            raise InputError(source, field, f"unknown key (expected one of {', '.join(allowed)})")


def _number(x: Any, source: str, field: str) -> float:
    """A finite number (not a boolean, not text)."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise InputError(source, field, f"must be a number, got {_kind(x)}")
    try:
        value = float(x)
    except OverflowError:
        raise InputError(source, field, f"must be a finite number, got {x}") from None
    if not math.isfinite(value):
        raise InputError(source, field, f"must be finite, got {value!r}")
    return value


def _positive(x: Any, source: str, field: str) -> float:
    value = _number(x, source, field)
    if not value > 0.0:
        raise InputError(source, field, f"must be positive, got {value!r}")
    return value


def _non_negative(x: Any, source: str, field: str) -> float:
    value = _number(x, source, field)
    if value < 0.0:
        raise InputError(source, field, f"must be zero or positive, got {value!r}")
    return value


def _parse_limits(x: Any, source: str) -> Limits:
    if x is None:
        raise InputError(source, "limits", "missing (give vmax, amax and jmax)")
    if not isinstance(x, Mapping):
        raise InputError(
            source, "limits", f"must be a mapping with vmax, amax and jmax, got {_kind(x)}"
        )
    _check_keys(x, LIMIT_KEYS, source, "limits")
    values = []
    for key in LIMIT_KEYS:
        if key not in x:
            raise InputError(source, f"limits.{key}", "missing")
        values.append(_positive(x[key], source, f"limits.{key}"))
    return Limits(*values)


def _parse_waypoints(x: Any, source: str) -> tuple[Waypoint, ...]:
    if x is None:
        raise InputError(source, "waypoints", "missing (give at least two way points)")
    if not isinstance(x, list):
        raise InputError(source, "waypoints", f"must be a list, got {_kind(x)}")
    if len(x) < 2:
        raise InputError(source, "waypoints", f"needs at least two way points, got {len(x)}")
    points: list[Waypoint] = []
    first_dim: int | None = None
    first_is_list = False
    last = len(x) - 1
    for i, w in enumerate(x):
        where = f"waypoints[{i}]"
        if not isinstance(w, Mapping):
            raise InputError(source, where, f"must be a mapping such as {{p: 0}}, got {_kind(w)}")
        _check_keys(w, WAYPOINT_KEYS, source, where)
        if "p" not in w:
            raise InputError(source, f"{where}.p", "missing")
        p, is_list = _parse_position(w["p"], source, f"{where}.p")
        if first_dim is None:
            first_dim, first_is_list = len(p), is_list
        elif is_list != first_is_list or len(p) != first_dim:
            raise InputError(
                source,
                f"{where}.p",
                f"mixed dimensions: {_describe(p, is_list)} here, "
                f"but {_describe_dim(first_dim, first_is_list)} in waypoints[0].p",
            )
        v = speed = tightness = None
        if "v" in w:
            if is_list and len(p) > 1:
                raise InputError(
                    source,
                    f"{where}.v",
                    "v is for 1-D way points; give the path speed as 'speed'",
                )
            v = _number(w["v"], source, f"{where}.v")
        for key in ("speed", "tightness"):
            if key in w and i in (0, last):
                raise InputError(
                    source,
                    f"{where}.{key}",
                    f"a path starts and ends at rest: {key} applies to interior way points only",
                )
        if "speed" in w:
            speed = _non_negative(w["speed"], source, f"{where}.speed")
        if "tightness" in w:
            tightness = _non_negative(w["tightness"], source, f"{where}.tightness")
        points.append(Waypoint(p, v, speed, tightness))
    return tuple(points)


def _parse_position(x: Any, source: str, field: str) -> tuple[tuple[float, ...], bool]:
    if isinstance(x, list):
        if not x:
            raise InputError(source, field, "must have at least one coordinate, got []")
        return tuple(_number(c, source, f"{field}[{k}]") for k, c in enumerate(x)), True
    return (_number(x, source, field),), False


def _describe(p: tuple[float, ...], is_list: bool) -> str:
    return _describe_dim(len(p), is_list)


def _describe_dim(n: int, is_list: bool) -> str:
    if not is_list:
        return "a number"
    return f"a list of {n} coordinate{'s' if n != 1 else ''}"


# ---------------------------------------------------------------- outputs


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike[str], mode: str = "w") -> Iterator[IO[Any]]:
    """Opens a temporary file next to ``path``; on success renames it over
    ``path``, on any error removes it, so ``path`` is complete or untouched."""
    target = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        kwargs = {} if "b" in mode else {"encoding": "utf-8", "newline": ""}
        with os.fdopen(fd, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def csv_header(dimension: int) -> list[str]:
    """``t, p0..p{d-1}, v0.., a0.., j0..``."""
    return ["t"] + [f"{q}{k}" for q in "pvaj" for k in range(dimension)]


def write_csv(
    path: str | os.PathLike[str],
    trajectory: Trajectory,
    dt: float,
    progress: bool = True,
    chunk: int = 20_000,
) -> int:
    """Writes the samples at period ``dt`` as CSV with full float precision
    (shortest round-trip form); returns the number of rows."""
    from jerkplan.progress import bar

    s = trajectory.sample(dt)
    table = np.column_stack([s.t, s.p, s.v, s.a, s.j])
    n = table.shape[0]
    with (
        atomic_write(path) as f,
        bar(total=n, desc=f"writing {Path(path).name}", unit="row", enable=progress) as pb,
    ):
        f.write(",".join(csv_header(trajectory.dimension)) + "\n")
        for start in range(0, n, chunk):
            rows = table[start : start + chunk].tolist()
            f.write("\n".join(",".join(map(repr, row)) for row in rows))
            f.write("\n")
            pb.update(len(rows))
    return n


def read_csv(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """Reads a CSV written by :func:`write_csv` into one array per column."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def trajectory_document(trajectory: Trajectory) -> dict[str, Any]:
    """The JSON output as a plain dictionary."""
    lim = trajectory.limits
    cp = trajectory.control_points
    return {
        "format": "jerkplan-trajectory",
        "version": 1,
        "source": trajectory.source,
        "kind": trajectory.kind,
        "dimension": trajectory.dimension,
        "shape": trajectory.shape,
        "case": trajectory.case,
        "limits": {"vmax": lim.vmax, "amax": lim.amax, "jmax": lim.jmax},
        "duration": trajectory.duration,
        "pieces": [
            {"kind": p.kind, "start": p.start, "end": p.end, **p.extra} for p in trajectory.pieces
        ],
        "control_points": {
            "t": cp.t.tolist(),
            "p": cp.p.tolist(),
            "v": cp.v.tolist(),
            "a": cp.a.tolist(),
        },
    }


def write_json(path: str | os.PathLike[str], trajectory: Trajectory) -> None:
    """Writes :func:`trajectory_document` (floats in full precision)."""
    doc = trajectory_document(trajectory)
    with atomic_write(path) as f:
        json.dump(doc, f, indent=2, allow_nan=False)
        f.write("\n")


def read_json(path: str | os.PathLike[str]) -> dict[str, Any]:
    with open(path, encoding="utf-8") as f:
        return json.load(f)
