"""The streams' clock rule (design §1, "The streams' clock"): a push is
refused by the clock only once the stream's clock is past its horizon (2^42
periods or more), never for how far its motion ends. Before, ``ThroughStream``
and ``TubeStream`` refused a push to 1e10 at vmax 1 and 1 ms (``ValueError: the
request's numbers overflow f64's range or resolution``) while ``Stream`` took
it; a controller may push a far target and ``stop()`` long before it."""

from __future__ import annotations

import numpy as np
import pytest

import jerkplan as jp

LIMITS = jp.AxisLimits(vmax=[1.0], amax=[2.0], jmax=[10.0])
PERIOD = 1e-3


def streams(shape):
    return {
        "Stream": jp.Stream(LIMITS, PERIOD, start=[0.0], shape=shape),
        "ThroughStream": jp.ThroughStream(LIMITS, PERIOD, start=[0.0], shape=shape),
        "TubeStream": jp.TubeStream(LIMITS, PERIOD, start=[0.0], tolerance=0.01, shape=shape),
    }


def check(out: jp.Samples, what: str) -> None:
    """Within the limits, and each set-point moved from the last by no more
    than the limit above it allows over a period."""
    tol = 1 + jp.LIMIT_RELATIVE
    for x, lim in [(out.v, 1.0), (out.a, 2.0), (out.j, 10.0)]:
        assert (np.abs(x) <= lim * tol).all(), what
    for x, lim in [(out.p, 1.0), (out.v, 2.0), (out.a, 10.0)]:
        assert (np.abs(np.diff(x[:, 0])) <= lim * PERIOD * tol + 1e-12).all(), what
    assert np.allclose(np.diff(out.t), PERIOD, rtol=0, atol=PERIOD / 1024), what


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_every_stream_takes_a_far_target_and_stops_short_of_it(shape):
    for what, s in streams(shape).items():
        s.push([1e10])
        assert s.time_to_end > 9.9e9, what
        out = s.take(3000)
        assert out.v[-1, 0] > 0.99 and out.p[-1, 0] > 1.0, what
        s.stop()
        rest = s.take(2000, until_done=True)
        assert rest.status[-1] == "done" and len(rest.t) < 2000, what
        check(out, what)
        check(rest, what)
        # The seam between the two: continuous too.
        tol = PERIOD * (1 + jp.LIMIT_RELATIVE)
        assert abs(rest.p[0, 0] - out.p[-1, 0]) <= tol, what
        assert abs(rest.v[0, 0] - out.v[-1, 0]) <= 2.0 * tol, what
        assert rest.v[-1, 0] == 0.0 and rest.a[-1, 0] == 0.0, what
        assert rest.p[-1, 0] < 5.0, what
