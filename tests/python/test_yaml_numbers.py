"""YAML numbers as people write them (YAML 1.2 core schema), and text that
only looks like a number still refused with the field's name."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from jerkplan.io import InputError, load_request

TEMPLATE = """\
limits: {{vmax: {vmax}, amax: 2540, jmax: 79760}}
waypoints:
  - {{p: {p0}}}
  - {{p: 300}}
"""


def load(tmp_path: Path, vmax: str = "444.5", p0: str = "0"):
    path = tmp_path / "in.yaml"
    path.write_text(TEMPLATE.format(vmax=vmax, p0=p0), encoding="utf-8")
    return load_request(path)


# (as written, the value it means). PyYAML alone (YAML 1.1) reads the first
# five as text; the others it already read as numbers and still must.
NUMBERS = [
    ("8e4", 8e4),
    ("1E-3", 1e-3),
    ("8.9e3", 8.9e3),
    ("1e+2", 100.0),
    ("5E2", 500.0),
    ("8.9e+3", 8.9e3),
    (".5", 0.5),
    ("+1", 1.0),
    ("444.5", 444.5),
    ("12", 12.0),
    ("1.", 1.0),
    ("0x1F", 31.0),
    ("0o17", 15.0),
    ("010", 10.0),  # YAML 1.2: ten (YAML 1.1 read eight)
]


@pytest.mark.parametrize(("text", "value"), NUMBERS)
def test_limit_numbers(tmp_path, text, value):
    req = load(tmp_path, vmax=text)
    assert req.limits.vmax == value


@pytest.mark.parametrize(
    ("text", "value"), [("-2.", -2.0), ("-1.5e-1", -0.15), ("+.25", 0.25), ("-.5E+1", -5.0)]
)
def test_signed_positions(tmp_path, text, value):
    req = load(tmp_path, p0=text)
    assert req.waypoints[0].p == (value,)


def test_the_issue_file_plans(tmp_path, cli):
    path = tmp_path / "in.yaml"
    path.write_text(
        "limits: {vmax: 4.445e2, amax: 2.54E3, jmax: 8e4}\nwaypoints: [{p: 0}, {p: 3e2}]\n",
        encoding="utf-8",
    )
    r = cli("plan", str(path), "--json", str(tmp_path / "out.json"))
    assert r.returncode == 0, r.stderr


# Text a number field must refuse (naming the field and the text), never
# read as some number.
NOT_NUMBERS = [
    "'8e4'",  # quoted: the author asked for text
    '"1.5"',
    "1_000",  # YAML 1.1 read 1000
    "1:30",  # YAML 1.1 read 90 (base 60)
    "8 e4",
    "e4",
    "8e",
    "1.2.3",
    "+.",
    "0b101",
    "fast",
]


@pytest.mark.parametrize("text", NOT_NUMBERS)
def test_text_is_not_a_number(tmp_path, text):
    with pytest.raises(InputError) as info:
        load(tmp_path, vmax=text)
    assert info.value.field == "limits.vmax"
    assert "must be a number" in info.value.problem
    assert "the text" in info.value.problem


@pytest.mark.parametrize("text", [".inf", "-.Inf", ".NaN", "1e400"])
def test_non_finite_numbers_refused(tmp_path, text):
    with pytest.raises(InputError) as info:
        load(tmp_path, p0=text)
    assert info.value.field == "waypoints[0].p"
    assert "finite" in info.value.problem


def test_explicit_tag_that_is_no_number(tmp_path):
    with pytest.raises(InputError, match="malformed YAML"):
        load(tmp_path, vmax="!!int abc")


def test_other_scalars_unchanged(tmp_path):
    # Shape names, booleans and null read as yaml.safe_load reads them.
    import yaml

    from jerkplan.io import _yaml_loader

    text = "a: sine\nb: yes\nc: ~\nd: [1, 2.5]\ne: '8e4'\n"
    ours = yaml.load(text, Loader=_yaml_loader())
    assert ours == {"a": "sine", "b": True, "c": None, "d": [1, 2.5], "e": "8e4"}
    assert ours == yaml.safe_load(text)
    # And the shared SafeLoader is not changed by ours.
    assert yaml.safe_load("x: 8e4") == {"x": "8e4"}
    assert math.isinf(yaml.load("x: .inf", Loader=_yaml_loader())["x"])
