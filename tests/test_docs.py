"""The documentation: the README stays short, and every relative link in the docs resolves."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
PAGES = sorted(p for p in DOCS.rglob("*.md") if "_build" not in p.parts)
# [text](target): inline Markdown links and images, outside code
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^(```|~~~).*?^\1", re.DOTALL | re.MULTILINE)
CODE = re.compile(r"`[^`\n]*`")


def relative_links(page: Path) -> list[str]:
    text = CODE.sub("", FENCE.sub("", page.read_text()))
    return [t for t in LINK.findall(text) if not re.match(r"[a-z][a-z0-9+.-]*:|#", t)]


def test_readme_is_at_most_200_lines() -> None:
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, f"README.md has {len(lines)} lines; move details to docs/"


def test_readme_starts_with_the_two_commands() -> None:
    head = (ROOT / "README.md").read_text().splitlines()[:6]
    assert any(line.startswith("pip install . && impedance-transfer ") for line in head)
    assert any(line.startswith('pip install ".[test]" && pytest ') for line in head)


def test_docs_has_pages() -> None:
    names = {p.relative_to(DOCS).as_posix() for p in PAGES}
    assert {"index.md", "models.md", "architecture.md", "adding-a-plant.md"} <= names
    assert {
        f"studies/{s}.md" for s in ("table1", "teleoperation", "human_hitting", "ranges")
    } <= names


@pytest.mark.parametrize(
    "page", [*PAGES, ROOT / "README.md"], ids=lambda p: p.relative_to(ROOT).as_posix()
)
def test_relative_links_resolve(page: Path) -> None:
    missing = []
    for target in relative_links(page):
        path = target.partition("#")[0]
        if path and not (page.parent / path).exists():
            missing.append(target)
    assert not missing, f"{page.relative_to(ROOT)}: links to missing files {missing}"


def test_no_reference_to_the_old_design_note() -> None:
    for page in [*PAGES, ROOT / "README.md", ROOT / "bench" / "README.md"]:
        assert "MODELS.md" not in page.read_text(), f"{page.relative_to(ROOT)} cites MODELS.md"


def test_python_files_cite_the_models_page() -> None:
    """The package and the tests cite docs/models.md, not the old design note."""
    files = [*(ROOT / "python").rglob("*.py"), *(ROOT / "tests").glob("*.py")]
    citing = [
        p.relative_to(ROOT).as_posix()
        for p in files
        if p != Path(__file__).resolve() and "MODELS.md" in p.read_text()
    ]
    assert citing == []
