"""The generated reports have no rough edges: no empty section, no empty list or missing
value rendered as words (the checker is tests/markdown_text.py)."""

from pathlib import Path

import pytest

from markdown_text import rough_edges

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = sorted((ROOT / "results").rglob("*.md"))


def test_a_heading_followed_by_a_sibling_heading_is_an_empty_section():
    text = "# Report\n\nIntro.\n\n## A (`a`)\n\n## A: table\n\n| x |\n\n## B\n"
    found = rough_edges(text)
    assert found == ["line 5: empty section '## A (`a`)'", "line 11: empty section '## B'"]


def test_a_section_whose_text_is_in_its_subsections_is_not_empty():
    assert rough_edges("# Report\n\n## A\n\n### A.1\n\ntext\n") == []


def test_headings_inside_code_fences_are_not_sections():
    assert rough_edges("# Report\n\n```python\n# a comment\n```\n") == []


@pytest.mark.parametrize("line", [
    "holds at every judged point under none",
    "supported (none) and contradicted (a)",
    "- holds (reproduced) at: none",
    "claims: [] here",
    "estimate nan [nan, nan]",
    "Over 18 study point(s)",
])
def test_empty_lists_and_missing_values_rendered_as_words_are_found(line):
    assert rough_edges(f"# Report\n\n{line}\n")


def test_words_that_merely_contain_none_are_not_flagged():
    assert rough_edges("# Report\n\nnone beyond δ is found; nonetheless; n/a.\n") == []


@pytest.mark.parametrize("path", COMMITTED, ids=[str(p.relative_to(ROOT)) for p in COMMITTED])
def test_committed_reports_have_no_rough_edges(path):
    assert not rough_edges(path.read_text())
