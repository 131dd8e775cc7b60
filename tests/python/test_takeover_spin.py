"""``Stream.take_over_angular_proof`` (design §11, "A rotating arm"): a
rotating take-over's angular brake is certified as the translation's stop
first is, and the set-points keep what it says (before, only the
translation's ``take_over_proof`` was reported: ``None`` here)."""

from __future__ import annotations

import numpy as np
import pytest

import jerkplan as jp


@pytest.mark.parametrize("shape", jp.SHAPES)
@pytest.mark.parametrize(
    ("w0", "dw0", "wmax"),
    [([0.0, 0.0, 0.1], [4.0, 0.0, 0.0], 0.1), ([0.0, 0.6, 0.0], [0.0, -2.0, 0.0], 1.0)],
)
def test_the_angular_brake_keeps_its_certificate(shape, w0, dw0, wmax):
    s = jp.Stream(
        jp.Limits(1.0, 5.0, 50.0),
        0.001,
        start=[0.0, 0.0],
        shape=shape,
        start_orientation=[1.0, 0.0, 0.0, 0.0],
        angular_limits=jp.Limits(wmax, 5.0, 50.0),
        start_angular_velocity=w0,
        start_angular_acceleration=dw0,
    )
    assert s.take_over_proof is None
    t_in, peak = s.take_over_angular_proof
    out = s.take(20_000, until_done=True)
    assert out.status[-1] == "done"
    tol = 1 + jp.LIMIT_RELATIVE
    norm = np.linalg.norm(out.w, axis=1)
    assert (norm[out.t >= t_in] <= wmax * tol).all()
    assert (norm <= peak).all()
    assert (np.linalg.norm(out.dw, axis=1) <= 5.0 * tol).all()
    assert (np.linalg.norm(out.ddw, axis=1) <= 50.0 * tol).all()
    # At the limit with 4 across it: a brake back inside, over it before.
    assert (t_in == 0.0) == (wmax == 1.0)
    if t_in > 0.0:
        assert norm[out.t < t_in].max() > 1.5 * wmax
