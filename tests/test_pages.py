"""The Markdown reports as pages of the HTML report (msgutil.reports.pages)."""

from pathlib import Path

from msgutil.reports.pages import html_page

ROOT = Path(__file__).resolve().parents[1]


def test_a_report_becomes_a_page_with_html_tables_and_its_figures_named():
    text = "# A report\n\nSome *text*.\n\n| a | b |\n|:---|---:|\n| 1 | 2 |\n\n![Claims map](figures/claims_map.png)\n"
    page = html_page(text, "ignored")
    assert "<title>A report</title>" in page and "<h1>A report</h1>" in page
    assert "<table>" in page and "<td>1</td>" in page.replace(' style="text-align: left;"', "")
    assert "<img" not in page and "Figure: Claims map (figures/claims_map.png)" in page


def test_a_report_without_a_heading_gets_its_title_as_one():
    table_one = (ROOT / "results" / "tables" / "comms.md").read_text()
    page = html_page(table_one, "Table I")
    assert "<h1>Table I</h1>" in page and "<title>Table I</title>" in page
    assert page.count("<tr>") == table_one.count("\n") - 1  # the header row and one per method
    assert html_page(table_one, "Table I") == page  # deterministic
