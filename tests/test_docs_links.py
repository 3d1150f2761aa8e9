"""The documents' relative links and images point at files that exist (quick, no solver)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# [text](target) and ![alt](target); the target ends at whitespace or ')'
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^(```|~~~)")


def documents() -> list[Path]:
    docs = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").rglob("*.md")),
            ROOT / "foamgran" / "vessel" / "README.md", ROOT / "templates" / "vessel" / "README.md"]
    return [d for d in docs if d.is_file()]


def relative_links(doc: Path) -> list[tuple[int, str]]:
    """(line number, target) of every relative link outside code blocks."""
    out, fenced = [], False
    for n, line in enumerate(doc.read_text().splitlines(), 1):
        if FENCE.match(line.strip()):
            fenced = not fenced
            continue
        if fenced:
            continue
        for target in LINK.findall(re.sub(r"`[^`]*`", "", line)):
            if re.match(r"[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                continue  # a URL or an anchor on the same page
            out.append((n, target.split("#", 1)[0]))
    return out


def test_documents_exist() -> None:
    for name in ("README.md", "CHANGELOG.md", "docs/cli.md", "docs/design.md", "docs/results.md",
                 "docs/notebook/README.md"):
        assert (ROOT / name).is_file(), name


@pytest.mark.parametrize("doc", documents(), ids=lambda d: str(d.relative_to(ROOT)))
def test_relative_links_resolve(doc: Path) -> None:
    missing = [f"{doc.relative_to(ROOT)}:{n}: {t}" for n, t in relative_links(doc)
               if not (doc.parent / t).exists()]
    assert not missing, "links to nothing:\n" + "\n".join(missing)


def test_readme_is_short_and_keeps_the_two_commands() -> None:
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 300
    assert "./scripts/demo.sh" in text and "./scripts/test.sh" in text


def test_readme_figures_are_in_docs_figures() -> None:
    images = [t for t in re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", (ROOT / "README.md").read_text())]
    assert images, "README shows no figure"
    for t in images:
        assert t.startswith("docs/figures/") and (ROOT / t).is_file(), t


def test_link_pattern_finds_links() -> None:
    """The check itself: it sees links and images, and skips URLs, anchors and code."""
    doc = ROOT / "tests" / "_links_probe.md"
    doc.write_text("[a](x.md) ![b](figs/y.png) [c](https://e.org) [d](#h) `[e](z.md)`\n```\n[f](w.md)\n```\n")
    try:
        assert relative_links(doc) == [(1, "x.md"), (1, "figs/y.png")]
    finally:
        doc.unlink()
