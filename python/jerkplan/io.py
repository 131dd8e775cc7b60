"""File formats: the input file (YAML or JSON) and the CSV and JSON outputs.

Input (see ``jerkplan plan --help``)::

    limits: {vmax: 444.5, amax: 2540, jmax: 79760}   # on the norms; or instead
    # axis_limits: {vmax: [..], amax: [..], jmax: [..]}  one value per axis
    shape: sine                                       # optional, default sine
    tightness: 10                                     # optional, paths only
    duration: 2.0                                     # optional, segments only
    through: true      # optional: hit every way point exactly (design §12)
    tolerance: 5       # optional: never farther than 5 from the polyline (§14)
    angular_limits: {vmax: 1, amax: 5, jmax: 50}      # with orientations q
    waypoints:                                        # at least two
      - {p: 0, v: 0}     # 1-D: p a number, v an optional velocity;
      - {p: 300}         # the first may carry a start acceleration `a`
    # n-D: p a list, all of one length; optional `speed` (absolute, units/s)
    # and `tightness` at interior way points; optional `q: [w, x, y, z]` at
    # every way point or none. A 1-D file with two way points (and no q) is
    # a segment, anything else a path. A segment's `duration` (s) makes it
    # end exactly then, or at the next duration its shape can end at
    # (design §9). ``through: true`` plans exactly through every way point,
    # free between them (design §12): ``limits`` (on the norms) or
    # ``axis_limits``, and no tightness, speed, v, a, q, angular_limits or
    # duration; repeated way points are merged as for paths. ``tolerance: δ``
    # (a positive number) plans a path that never leaves the tube of radius
    # δ around the polyline (design §14): ``limits`` or ``axis_limits``, and
    # no tightness, speed, v, a, q, angular_limits, duration or
    # ``through: true``.

YAML numbers follow YAML 1.2's core schema (``8e4``, ``1E-3``, ``.5``,
``-2.``, ``+1``; ``010`` is ten), not PyYAML's YAML 1.1; quoted numbers are
text and refused where a number is needed.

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
import re
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, ClassVar

import numpy as np

from jerkplan._jerkplan import SHAPES, AxisLimits, Limits
from jerkplan.trajectory import Trajectory

INPUT_SUFFIXES = (".yaml", ".yml", ".json")
TOP_LEVEL_KEYS = (
    "limits",
    "axis_limits",
    "angular_limits",
    "shape",
    "tightness",
    "duration",
    "through",
    "tolerance",
    "waypoints",
)
LIMIT_KEYS = ("vmax", "amax", "jmax")
WAYPOINT_KEYS = ("p", "v", "a", "speed", "tightness", "q")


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
    q: tuple[float, float, float, float] | None = None
    a: float | None = None


@dataclass(frozen=True)
class Request:
    """A validated input file."""

    source: str
    limits: Limits | AxisLimits
    shape: str
    waypoints: tuple[Waypoint, ...]
    tightness: float | None = None
    angular_limits: Limits | None = None
    duration: float | None = None
    through: bool = False
    tolerance: float | None = None

    @property
    def dimension(self) -> int:
        return len(self.waypoints[0].p)

    @property
    def oriented(self) -> bool:
        return self.waypoints[0].q is not None

    @property
    def limits_field(self) -> str:
        """The file's key the limits came from."""
        return "axis_limits" if isinstance(self.limits, AxisLimits) else "limits"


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
        # A SafeLoader subclass: no arbitrary objects, as with yaml.safe_load.
        return yaml.load(text, Loader=_yaml_loader())
    except ValueError as e:
        # An explicitly tagged scalar that is no number (`!!int abc`).
        raise InputError(source, None, f"malformed YAML: {e}") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else None
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(source, where, f"malformed YAML: {problem}") from None


# Numbers are read by YAML 1.2's core schema
# (https://yaml.org/spec/1.2.2/#1023-core-schema), not PyYAML's YAML 1.1:
# 1.1's float needs a "." and a signed exponent, so `8e4`, `1E-3` and
# `8.9e3` stayed text, and 1.1 reads `010` as octal 8, `1:30` as 90 and
# `1_000` as 1000. Only plain (unquoted) scalars are resolved: a quoted
# "8e4" is text, and refused where a number is needed.
_YAML12_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_YAML12_FLOAT = re.compile(
    r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_INT_TAG = "tag:yaml.org,2002:int"
_FLOAT_TAG = "tag:yaml.org,2002:float"
_LOADER: Any = None


def _yaml_loader() -> Any:
    """PyYAML's ``SafeLoader`` with YAML 1.2 core-schema numbers.

    Integers: ``12``, ``+1``, ``-3``, ``010`` (ten), ``0o17``, ``0x1F``.
    Floats: ``8e4``, ``1E-3``, ``8.9e+3``, ``.5``, ``-2.``, ``.inf``, ``.nan``
    (the last two are numbers, refused later as not finite). Anything else is
    text (``1_000``, ``1:30``, ``8 e4``), which a number field refuses.
    Everything else (strings, booleans, null, mappings) is read as by
    ``yaml.safe_load``; the loader constructs no arbitrary objects.
    """
    global _LOADER
    if _LOADER is None:
        import yaml

        class Loader(yaml.SafeLoader):
            # The 1.1 resolvers minus int and float (a per-class copy: the
            # shared SafeLoader is left as it is).
            yaml_implicit_resolvers: ClassVar[dict[Any, list[Any]]] = {
                first: [(tag, rx) for tag, rx in rules if tag not in (_INT_TAG, _FLOAT_TAG)]
                for first, rules in yaml.SafeLoader.yaml_implicit_resolvers.items()
            }

        Loader.add_implicit_resolver(_INT_TAG, _YAML12_INT, list("-+0123456789"))
        Loader.add_implicit_resolver(_FLOAT_TAG, _YAML12_FLOAT, list("-+.0123456789"))
        Loader.add_constructor(_INT_TAG, _construct_yaml12_int)
        Loader.add_constructor(_FLOAT_TAG, _construct_yaml12_float)
        _LOADER = Loader
    return _LOADER


def _construct_yaml12_int(loader: Any, node: Any) -> int:
    text = loader.construct_scalar(node)
    if text.startswith("0o"):
        return int(text[2:], 8)
    if text.startswith("0x"):
        return int(text[2:], 16)
    # Base 10 even with leading zeros (YAML 1.2; 1.1 read `010` as 8). An
    # explicit `!!int` tag on something else raises ValueError, reported as
    # malformed YAML by the caller.
    return int(text, 10)


def _construct_yaml12_float(loader: Any, node: Any) -> float:
    text = loader.construct_scalar(node)
    lowered = text.lower()
    if lowered.endswith(".inf"):
        return -math.inf if text.startswith("-") else math.inf
    if lowered == ".nan":
        return math.nan
    return float(text)


def parse_request(data: Any, source: str = "<input>") -> Request:
    """Validates an already parsed document (a mapping)."""
    if not isinstance(data, Mapping):
        raise InputError(
            source, None, f"expected a mapping with 'limits' and 'waypoints', got {_kind(data)}"
        )
    _check_keys(data, TOP_LEVEL_KEYS, source, None)
    if "limits" in data and "axis_limits" in data:
        raise InputError(
            source, "axis_limits", "give either limits (on the norms) or axis_limits, not both"
        )
    axis_values = None
    if "axis_limits" in data:
        axis_values = _parse_axis_limits(data["axis_limits"], source)
    else:
        limits = _parse_limits(data.get("limits"), source)
    shape = data.get("shape", "sine")
    if not isinstance(shape, str) or shape not in (*SHAPES, "constant_jerk"):
        names = ", ".join(repr(s) for s in SHAPES)
        raise InputError(source, "shape", f"must be one of {names}, got {shape!r}")
    tightness = None
    if "tightness" in data:
        tightness = _non_negative(data["tightness"], source, "tightness")
    waypoints = _parse_waypoints(data.get("waypoints"), source)
    dim = len(waypoints[0].p)
    tolerance = None
    if "tolerance" in data:
        # Its conflicts first, each named where it is (a q before the
        # angular_limits it needs), then its value.
        _check_tolerance(data, source)
        tolerance = _positive(data["tolerance"], source, "tolerance")
    duration = None
    if "duration" in data:
        duration = _number(data["duration"], source, "duration")
        if dim != 1 or len(waypoints) != 2 or waypoints[0].q is not None:
            raise InputError(source, "duration", "is for 1-D segments between two way points")
    if axis_values is not None:
        for key, values in zip(LIMIT_KEYS, axis_values):
            if len(values) != dim:
                raise InputError(
                    source,
                    f"axis_limits.{key}",
                    f"has {len(values)} value{'s' if len(values) != 1 else ''}, "
                    f"the way points have {dim} coordinate{'s' if dim != 1 else ''}",
                )
        limits = AxisLimits(*axis_values)
    oriented = waypoints[0].q is not None
    angular = None
    if "angular_limits" in data:
        if not oriented:
            raise InputError(
                source, "angular_limits", "given, but no way point has an orientation q"
            )
        angular = _parse_limits(data["angular_limits"], source, "angular_limits")
    elif oriented:
        raise InputError(
            source, "angular_limits", "missing (needed with orientations q; give vmax, amax, jmax)"
        )
    through = False
    if "through" in data:
        if not isinstance(data["through"], bool):
            raise InputError(
                source, "through", f"must be true or false, got {_kind(data['through'])}"
            )
        through = data["through"]
    if through:
        _check_through(data, source)
    return Request(
        source, limits, shape, waypoints, tightness, angular, duration, through, tolerance
    )


#: What a through file (``through: true``) cannot have, and why: every way
#: point is hit exactly, so nothing shapes a corner (design §12).
THROUGH_REFUSED = {
    "tightness": "is not used with through: true (every way point is hit exactly)",
    "duration": "is not used with through: true (the duration is the fastest found)",
    "angular_limits": "is not used with through: true (no orientations in through mode)",
}
THROUGH_REFUSED_AT_WAYPOINT = {
    "tightness": "is not used with through: true (every way point is hit exactly)",
    "speed": "is not used with through: true (the velocity through a way point is chosen for time)",
    "q": "is not used with through: true (no orientations in through mode)",
    "v": "is not used with through: true (the path starts and ends at rest)",
    "a": "is not used with through: true (the path starts and ends at rest)",
}


def _check_through(data: Mapping[Any, Any], source: str) -> None:
    """Refuses, naming the field, what ``through: true`` does not use (the
    way points' keys first: a ``q`` is named where it is, not through the
    ``angular_limits`` it needs)."""
    for i, w in enumerate(data["waypoints"]):
        for key, why in THROUGH_REFUSED_AT_WAYPOINT.items():
            if key in w:
                raise InputError(source, f"waypoints[{i}].{key}", why)
    for key, why in THROUGH_REFUSED.items():
        if key in data:
            raise InputError(source, key, why)


#: What a tolerance file (``tolerance: δ``) cannot have, and why: the tube's
#: radius sets every corner, and the path starts and ends at rest (design
#: §14).
TOLERANCE_REFUSED = {
    "tightness": "is not used with tolerance (the tube's radius sets every corner)",
    "duration": "is not used with tolerance (the duration is the fastest found)",
    "angular_limits": "is not used with tolerance (no orientations in tolerance mode)",
}
TOLERANCE_REFUSED_AT_WAYPOINT = {
    "tightness": "is not used with tolerance (the tube's radius sets every corner)",
    "speed": "is not used with tolerance (each corner's speeds are chosen for time)",
    "q": "is not used with tolerance (no orientations in tolerance mode)",
    "v": "is not used with tolerance (the path starts and ends at rest)",
    "a": "is not used with tolerance (the path starts and ends at rest)",
}


def _check_tolerance(data: Mapping[Any, Any], source: str) -> None:
    """Refuses, naming the field, what ``tolerance: δ`` does not use (the
    way points' keys first, as :func:`_check_through`); ``through: true``
    too: a path hits its way points exactly or cuts its corners, not both."""
    for i, w in enumerate(data["waypoints"]):
        for key, why in TOLERANCE_REFUSED_AT_WAYPOINT.items():
            if key in w:
                raise InputError(source, f"waypoints[{i}].{key}", why)
    if data.get("through") is True:
        raise InputError(
            source,
            "through",
            "is not used with tolerance (through: true hits every way point exactly; "
            "tolerance cuts the corners)",
        )
    for key, why in TOLERANCE_REFUSED.items():
        if key in data:
            raise InputError(source, key, why)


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


def _parse_limits(x: Any, source: str, name: str = "limits") -> Limits:
    if x is None:
        more = " or axis_limits" if name == "limits" else ""
        raise InputError(source, name, f"missing (give vmax, amax and jmax{more})")
    if not isinstance(x, Mapping):
        raise InputError(
            source, name, f"must be a mapping with vmax, amax and jmax, got {_kind(x)}"
        )
    _check_keys(x, LIMIT_KEYS, source, name)
    values = []
    for key in LIMIT_KEYS:
        if key not in x:
            raise InputError(source, f"{name}.{key}", "missing")
        values.append(_positive(x[key], source, f"{name}.{key}"))
    return Limits(*values)


def _parse_axis_limits(x: Any, source: str) -> list[list[float]]:
    """``axis_limits``: vmax, amax, jmax, each a list with one positive
    number per axis (lengths checked against the way points later)."""
    if not isinstance(x, Mapping):
        raise InputError(
            source,
            "axis_limits",
            f"must be a mapping with vmax, amax and jmax lists, got {_kind(x)}",
        )
    _check_keys(x, LIMIT_KEYS, source, "axis_limits")
    values = []
    for key in LIMIT_KEYS:
        field = f"axis_limits.{key}"
        if key not in x:
            raise InputError(source, field, "missing")
        v = x[key]
        if not isinstance(v, list) or not v:
            raise InputError(
                source, field, f"must be a list of numbers, one per axis, got {_kind(v)}"
            )
        values.append([_positive(c, source, f"{field}[{k}]") for k, c in enumerate(v)])
    return values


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
    first_has_q = False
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
        v = speed = tightness = q = a = None
        if i == 0:
            first_has_q = "q" in w
        elif ("q" in w) != first_has_q:
            missing = where if first_has_q else "waypoints[0]"
            raise InputError(
                source, f"{missing}.q", "missing (give q at every way point or at none)"
            )
        if "q" in w:
            q = _parse_quaternion(w["q"], source, f"{where}.q")
        if "v" in w:
            if (is_list and len(p) > 1) or len(x) > 2 or "q" in w:
                raise InputError(
                    source,
                    f"{where}.v",
                    "v is for 1-D segments between two way points; "
                    "give a path's speed as 'speed' at interior way points",
                )
            v = _number(w["v"], source, f"{where}.v")
        if "a" in w:
            if (is_list and len(p) > 1) or len(x) > 2 or "q" in w or i != 0:
                raise InputError(
                    source,
                    f"{where}.a",
                    "a is the start acceleration of a 1-D segment: "
                    "give it at the first of two way points only",
                )
            a = _number(w["a"], source, f"{where}.a")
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
        points.append(Waypoint(p, v, speed, tightness, q, a))
    return tuple(points)


def _parse_quaternion(x: Any, source: str, field: str) -> tuple[float, float, float, float]:
    if not isinstance(x, list) or len(x) != 4:
        raise InputError(source, field, f"must be a list [w, x, y, z], got {_kind(x)}")
    w, qx, qy, qz = (_number(c, source, f"{field}[{k}]") for k, c in enumerate(x))
    if w == qx == qy == qz == 0.0:
        raise InputError(source, field, "must not be the zero quaternion")
    return (w, qx, qy, qz)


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


def csv_header(dimension: int, oriented: bool = False) -> list[str]:
    """``t, p0..p{d-1}, v0.., a0.., j0..``, then ``q0..q3, w0..w2`` (the
    orientation ``w, x, y, z`` and the angular velocity) when oriented."""
    names = ["t"] + [f"{q}{k}" for q in "pvaj" for k in range(dimension)]
    if oriented:
        names += [f"q{k}" for k in range(4)] + [f"w{k}" for k in range(3)]
    return names


def write_csv(
    path: str | os.PathLike[str],
    trajectory: Trajectory,
    period: float,
    progress: bool = True,
    chunk: int = 20_000,
) -> int:
    """Writes the samples at ``period`` as CSV with full float precision
    (shortest round-trip form); returns the number of rows."""
    from jerkplan.progress import bar

    s = trajectory.sample(period)
    oriented = s.q is not None and s.w is not None
    columns = [s.t, s.p, s.v, s.a, s.j] + ([s.q, s.w] if oriented else [])
    # + 0.0 turns -0.0 into 0.0 and changes nothing else (IEEE 754): a CSV
    # shows no "-0.0" at rest.
    table = np.column_stack(columns) + 0.0
    n = table.shape[0]
    with (
        atomic_write(path) as f,
        bar(total=n, desc=f"writing {Path(path).name}", unit="row", enable=progress) as pb,
    ):
        f.write(",".join(csv_header(trajectory.dimension, oriented)) + "\n")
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
    """The JSON output as a plain dictionary. Paths add their way points,
    effective tightness and way-point speeds (through paths: way-point
    times, velocities and the stop-everywhere duration; tube paths: the
    tolerance, each corner's deviation, deviation bound, reach and entry
    and exit speeds, each segment's deviation, the stop-everywhere duration, the file's index of
    every planned way point and the file's merged ones), per-axis limits as
    ``axis_limits`` (lists), and ``angular_limits`` when oriented."""
    lim = trajectory.limits
    cp = trajectory.control_points
    doc: dict[str, Any] = {
        "format": "jerkplan-trajectory",
        "version": 1,
        "source": trajectory.source,
        "kind": trajectory.kind,
        "dimension": trajectory.dimension,
        "shape": trajectory.shape,
        "case": trajectory.case,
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
    key = "axis_limits" if isinstance(lim, AxisLimits) else "limits"
    doc[key] = _limits_document(lim)
    angular = getattr(trajectory, "angular_limits", None)
    if angular is not None:
        doc["angular_limits"] = _limits_document(angular)
    names = ("waypoints", "effective_tightness", "waypoint_speeds", "corner_deviations")
    tube = (
        "tolerance",
        "corner_deviation_bounds",
        "segment_deviations",
        "corner_reaches",
        "corner_exit_reaches",
        "corner_turn_accelerations",
        "corner_speeds",
        "source_indices",
        "merged_waypoints",
        "spline",
    )
    for name in (*names, *tube, "waypoint_times", "waypoint_velocities", "stop_duration"):
        value = getattr(trajectory, name, None)
        if value is not None:
            doc[name] = np.asarray(value).tolist()
    corners = getattr(trajectory, "corners", None)
    if corners is not None:
        doc["corners"] = list(corners)
    return doc


def unsigned_zeros(x: Any) -> Any:
    """``x`` (nested lists, dicts, floats) with every ``-0.0`` as ``0.0``."""
    if isinstance(x, float):
        return x + 0.0
    if isinstance(x, list):
        return [unsigned_zeros(v) for v in x]
    if isinstance(x, dict):
        return {k: unsigned_zeros(v) for k, v in x.items()}
    return x


def _limits_document(lim: Limits | AxisLimits) -> dict[str, Any]:
    if isinstance(lim, AxisLimits):
        return {k: getattr(lim, k).tolist() for k in LIMIT_KEYS}
    return {k: getattr(lim, k) for k in LIMIT_KEYS}


def write_json(path: str | os.PathLike[str], trajectory: Trajectory) -> None:
    """Writes :func:`trajectory_document` (floats in full precision)."""
    doc = unsigned_zeros(trajectory_document(trajectory))
    with atomic_write(path) as f:
        json.dump(doc, f, indent=2, allow_nan=False)
        f.write("\n")


def read_json(path: str | os.PathLike[str]) -> dict[str, Any]:
    with open(path, encoding="utf-8") as f:
        return json.load(f)
