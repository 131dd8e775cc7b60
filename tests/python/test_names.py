"""One word per concept: every name the Python API returns is the core's
``name()`` of the value, exposed by the binding as a tuple built from the
core's ``ALL`` (``jp.PATH_PIECE_KINDS`` and friends), and the stub's
``Literal`` types list exactly those names. Nothing is listed by hand here:
the names come from the binding, the Literals from the stub file. (The C
header's constants are checked against the same ``name()``s by a Rust test,
``crates/jerkplan-c/src/conformance.rs``.)"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import jerkplan as jp

STUB = Path(jp.__file__).with_name("_jerkplan.pyi")

#: stub Literal alias → the binding's tuple of core names.
LITERALS = {
    "CaseName": "CASES",
    "PieceKind": "SEGMENT_PIECE_KINDS",
    "PathPieceKind": "PATH_PIECE_KINDS",
    "StatusName": "STATUSES",
    "PushOutcome": "PUSH_OUTCOMES",
    "SyncName": "SYNCS",
}


def stub_literals() -> dict[str, tuple[str, ...]]:
    """Every ``Name = Literal[...]`` of the stub, as its strings."""
    out = {}
    for node in ast.parse(STUB.read_text()).body:
        if not (isinstance(node, ast.Assign) and isinstance(node.value, ast.Subscript)):
            continue
        if getattr(node.value.value, "id", None) != "Literal":
            continue
        items = node.value.slice
        elts = items.elts if isinstance(items, ast.Tuple) else [items]
        out[node.targets[0].id] = tuple(e.value for e in elts)  # type: ignore[attr-defined]
    return out


@pytest.mark.parametrize("alias", LITERALS)
def test_stub_literals_are_the_core_names(alias):
    names = getattr(jp, LITERALS[alias])
    assert names and all(isinstance(n, str) for n in names)
    assert set(stub_literals()[alias]) == set(names)


def test_shape_literal_is_the_core_names_and_the_alias():
    # The stub also accepts the parser's alias constant_jerk.
    assert set(stub_literals()["ShapeName"]) == {*jp.SHAPES, "constant_jerk"}


def test_names_are_stable_kebab_case():
    every = [n for t in LITERALS.values() for n in getattr(jp, t)] + list(jp.SHAPES)
    for name in every:
        assert name == name.lower() and " " not in name and "_" not in name and ":" not in name


def test_what_the_api_returns_is_a_core_name(lim51):
    seg = jp.plan_segment(0.0, 300.0, limits=lim51)
    assert seg.case in jp.CASES
    assert {p.kind for p in seg.pieces} <= set(jp.SEGMENT_PIECE_KINDS)
    assert jp.plan_segment(1.0, 1.0, limits=lim51).pieces[0].kind in jp.SEGMENT_PIECE_KINDS
    pts = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
    path = jp.plan_path(pts, jp.Limits(259.0, 890.0, 8900.0), tightness=10.0)
    assert {p.kind for p in path.pieces} == set(jp.PATH_PIECE_KINDS)
    s = jp.Stream(jp.Limits(259.0, 890.0, 8900.0), 0.001, start=pts[0], tightness=10.0)
    outcomes = {s.push(p) for p in pts[1:3]}
    assert outcomes <= set(jp.PUSH_OUTCOMES) and s.status in jp.STATUSES
    out = s.take(100_000, until_done=True)
    assert set(out.status.tolist()) <= set(jp.STATUSES)
    assert s.next().piece is None and s.status == "done"
    late = jp.Stream(jp.Limits(259.0, 890.0, 8900.0), 0.001, start=pts[0], tightness=10.0)
    late.push(pts[1])
    late.take(int(0.99 * late.time_to_end / 0.001))
    assert late.push(pts[2]) in jp.PUSH_OUTCOMES
