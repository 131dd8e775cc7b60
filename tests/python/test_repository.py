"""The repository stands on its own: its design citations resolve to
docs/design.md, no path points outside it, and the packaging metadata of
Cargo and Python agree (licence, licence files, canonical address)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
TEXT_SUFFIXES = {".rs", ".md", ".py", ".pyi", ".toml", ".sh", ".h", ".c", ".cpp", ".txt", ".yaml"}
SKIP_DIRS = {".git", "target", ".venv", "jerkplan-demo", "__pycache__", ".pytest_cache"}


def repo_text_files() -> list[Path]:
    files = []
    for path in REPO.rglob("*"):
        rel = path.relative_to(REPO)
        if any(part in SKIP_DIRS or part.startswith(".venv") for part in rel.parts):
            continue
        if path.is_file() and path.suffix in TEXT_SUFFIXES:
            files.append(path)
    return files


def test_no_reference_outside_the_repository():
    # This file names the patterns it looks for; it is the one exception.
    me = Path(__file__).resolve()
    offenders = [
        f"{p.relative_to(REPO)}: {m.group(0)}"
        for p in repo_text_files()
        if p.resolve() != me
        for m in re.finditer(r"shared/(?:SPEC|seed)\S*|SPEC §\d", p.read_text(errors="replace"))
    ]
    assert offenders == []


def test_design_citations_resolve():
    design = (REPO / "docs" / "design.md").read_text()
    sections = set(re.findall(r"^## §(\d+) ", design, flags=re.MULTILINE))
    assert sections == {str(n) for n in range(1, 16)}
    cited = {
        (m.group(1), str(p.relative_to(REPO)))
        for p in repo_text_files()
        for m in re.finditer(r"design §(\d+)", p.read_text(errors="replace"))
    }
    assert cited, "nothing cites docs/design.md"
    assert [c for c in cited if c[0] not in sections] == []


def field(text: str, key: str) -> str:
    m = re.search(rf'^{key}\s*=\s*"([^"]*)"', text, flags=re.MULTILINE)
    assert m, key
    return m.group(1)


def test_packaging_metadata_agrees():
    cargo = (REPO / "Cargo.toml").read_text()
    pyproject = (REPO / "pyproject.toml").read_text()
    assert field(cargo, "license") == field(pyproject, "license") == "MIT OR Apache-2.0"
    url = "https://github.com/jerkplan/jerkplan"
    assert field(cargo, "repository") == url
    assert field(pyproject, "Repository") == url
    assert "example.invalid" not in cargo + pyproject
    assert 'license-files = ["LICENSE-MIT", "LICENSE-APACHE"]' in pyproject


@pytest.mark.parametrize(
    ("name", "needle"),
    [("LICENSE-MIT", "Permission is hereby granted"), ("LICENSE-APACHE", "Version 2.0")],
)
def test_licence_files(name, needle):
    text = (REPO / name).read_text()
    assert needle in text
    if name == "LICENSE-MIT":
        assert "Copyright (c) the jerkplan developers" in text
    # The published crate carries them too (cargo package follows the links).
    assert (REPO / "crates" / "jerkplan" / name).read_text() == text


def test_every_crate_inherits_the_metadata():
    for manifest in sorted((REPO / "crates").glob("*/Cargo.toml")):
        text = manifest.read_text()
        assert "license.workspace = true" in text, manifest
        assert "repository.workspace = true" in text, manifest


def test_hypothesis_examples_are_the_same_every_run():
    """The conftest's ``fixed`` profile (unless a long run asks for
    ``JERKPLAN_HYPOTHESIS_PROFILE=random``): derandomized, so CI meets the
    same examples each run, as the Rust proptests' fixed seeds."""
    import os

    from hypothesis import settings

    if os.environ.get("JERKPLAN_HYPOTHESIS_PROFILE", "fixed") == "fixed":
        assert settings.default.derandomize and settings.default.database is None
