"""Docstrings, their examples, and the type stubs agree with the module."""

from __future__ import annotations

import ast
import doctest
from pathlib import Path

import pytest

import jerkplan as jp
from jerkplan import _jerkplan, plot, progress

STUB = Path(jp.__file__).with_name("_jerkplan.pyi")


@pytest.mark.parametrize(
    "module", [_jerkplan, jp, plot, progress], ids=["native", "package", "plot", "progress"]
)
def test_doctests(module):
    finder = doctest.DocTestFinder(exclude_empty=True)
    tests = finder.find(module, module.__name__)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    examples = 0
    for t in tests:
        runner.run(t)
        examples += len(t.examples)
    result = runner.summarize(verbose=False)
    assert result.failed == 0
    assert examples > 0


def test_property_doctests():
    """The native classes' properties are getset descriptors, which
    doctest's finder passes over: their examples are run here, each in a
    namespace of its own (so every example imports what it uses)."""
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    examples = 0
    for cls_name, cls in sorted(vars(_jerkplan).items()):
        if not isinstance(cls, type):
            continue
        for name, member in sorted(vars(cls).items()):
            doc = getattr(member, "__doc__", None)
            if type(member).__name__ != "getset_descriptor" or not doc or ">>>" not in doc:
                continue
            test = parser.get_doctest(doc, {}, f"{cls_name}.{name}", None, 0)
            runner.run(test)
            examples += len(test.examples)
    assert runner.summarize(verbose=False).failed == 0
    # Stream.take_over_proof's example among them.
    assert examples >= 5


def test_help_is_useful():
    doc = jp.plan_segment.__doc__
    assert "Example" in doc and ">>>" in doc and "a1" in doc
    assert jp.plan_segment.__text_signature__ == (
        '(p1, p2, v1=0.0, v2=0.0, limits=None, shape="sine", *, a1=0.0, j1=0.0, duration=None)'
    )
    for cls in (jp.Limits, jp.Segment, jp.Samples, jp.Piece, jp.InfeasibleError):
        assert cls.__doc__


def test_stub_names_exist_at_runtime():
    tree = ast.parse(STUB.read_text())
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            cls = getattr(_jerkplan, node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not item.name.startswith("__"):
                    assert hasattr(cls, item.name), f"{node.name}.{item.name}"
            members = {i.name for i in node.body if isinstance(i, ast.FunctionDef)}
            public = {n for n in dir(cls) if not n.startswith("_")}
            if not issubclass(cls, BaseException):
                assert public <= members, f"{node.name}: not in the stub: {public - members}"
        elif isinstance(node, ast.FunctionDef):
            assert callable(getattr(_jerkplan, node.name))
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            assert hasattr(_jerkplan, node.target.id), node.target.id


def test_py_typed_is_installed():
    assert STUB.exists()
    assert STUB.with_name("py.typed").exists()


def test_path_help_is_useful():
    doc = jp.plan_path.__doc__
    assert "Example" in doc and ">>>" in doc and "absolute" in doc and "index" in doc
    assert jp.plan_path.__text_signature__ == (
        '(points, limits, tightness=0.0, speeds=None, shape="sine", orientations=None, '
        "angular_limits=None, *, through=False, tolerance=None)"
    )
    assert "through=True" in doc and "tolerance" in doc
    for cls in (jp.Path, jp.PathPiece, jp.AxisLimits, jp.ThroughPath, jp.TubePath):
        assert cls.__doc__
