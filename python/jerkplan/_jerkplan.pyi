"""Type stubs of the native module ``jerkplan._jerkplan`` (Rust, PyO3)."""

from typing import Literal, final

import numpy as np
import numpy.typing as npt

ShapeName = Literal["sine", "smooth", "constant-jerk", "constant_jerk"]
CaseName = Literal[
    "empty",
    "linear",
    "reaches-amax-and-vmax",
    "reaches-vmax",
    "reaches-amax",
    "reaches-neither",
]
PieceKind = Literal[
    "acceleration-ramp-up",
    "acceleration-cruise",
    "acceleration-ramp-down",
    "velocity-cruise",
    "empty",
]
FloatArray = npt.NDArray[np.float64]

SHAPES: tuple[str, ...]
MAX_SAMPLES: int
MAX_CONTROL_POINTS: int
LIMIT_RELATIVE: float
__version__: str

class InfeasibleError(ValueError):
    """The request cannot be met within its distance (a ``ValueError``)."""

    reachable_end_speed: float
    needed_distance: float
    distance: float

@final
class Limits:
    """Velocity, acceleration and jerk limits, all finite and > 0."""

    def __new__(cls, vmax: float, amax: float, jmax: float) -> Limits: ...
    @property
    def vmax(self) -> float: ...
    @property
    def amax(self) -> float: ...
    @property
    def jmax(self) -> float: ...
    def __eq__(self, other: object) -> bool: ...
    def __getnewargs__(self) -> tuple[float, float, float]: ...

@final
class Piece:
    """One quintic piece of a segment."""

    @property
    def kind(self) -> PieceKind: ...
    @property
    def start(self) -> float: ...
    @property
    def end(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def coefficients(self) -> list[float]: ...

@final
class Samples:
    """Fixed-period samples: equal-length arrays, ``t = k*dt`` then the final instant."""

    @property
    def dt(self) -> float: ...
    @property
    def t(self) -> FloatArray: ...
    @property
    def p(self) -> FloatArray: ...
    @property
    def v(self) -> FloatArray: ...
    @property
    def a(self) -> FloatArray: ...
    @property
    def j(self) -> FloatArray: ...
    def __len__(self) -> int: ...

@final
class Segment:
    """A planned one-dimensional segment: at most 7 quintics, 2 to 8 control points."""

    @property
    def duration(self) -> float: ...
    @property
    def control_points(self) -> FloatArray:
        """Shape ``(n, 4)``, columns ``t, p, v, a``."""
    @property
    def pieces(self) -> list[Piece]: ...
    @property
    def case(self) -> CaseName: ...
    @property
    def peak_velocity(self) -> float: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def limits(self) -> Limits: ...
    def at(self, t: float) -> tuple[float, float, float, float]:
        """``(p, v, a, j)`` at time ``t``, clamped to ``[0, duration]``."""
    def sample(self, dt: float) -> Samples: ...
    def sample_count(self, dt: float) -> int: ...

def plan_segment(
    p1: float,
    p2: float,
    v1: float = 0.0,
    v2: float = 0.0,
    limits: Limits | None = None,
    shape: ShapeName | str = "sine",
) -> Segment:
    """Plans the fastest jerk-bounded segment from ``(p1, v1)`` to ``(p2, v2)``.

    ``limits`` is required (``None`` raises ``TypeError``).
    """
