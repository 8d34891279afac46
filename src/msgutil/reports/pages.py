"""A Markdown report as an HTML page, the form in which the Snakemake report shows a result
inline: tables become HTML tables. Its figures are results of the report of their own, so
each image becomes a line naming it (embedding them would pass the browsers' 2 MB limit on
the data: address the report opens a page by)."""

from __future__ import annotations

import html
import re

import markdown

STYLE = """
body { font: 15px/1.5 system-ui, sans-serif; max-width: 72em; margin: 1.5em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; vertical-align: top; }
th { background: #f2f2f2; }
tr:nth-child(even) td { background: #fafafa; }
code { font-size: 90%; background: #f4f4f4; padding: 0 0.2em; }
.figure { font-style: italic; color: #555; }
"""
IMAGE = re.compile(r'<img alt="([^"]*)" src="([^"]+)"\s*/?>')


def html_page(text: str, title: str) -> str:
    """The HTML page of the Markdown ``text``; its title is the first heading, or ``title``
    (then also its heading) without one."""
    heading = next((line[2:].strip() for line in text.splitlines() if line.startswith("# ")), None)
    if heading is None:
        text = f"# {title}\n\n{text}"
    body = markdown.markdown(text, extensions=["tables"], output_format="html")
    body = IMAGE.sub(lambda m: f'<span class="figure">Figure: {m.group(1)} ({m.group(2)}), '
                               "a result of this report of its own.</span>", body)
    return (f'<!doctype html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
            f"<title>{html.escape(heading or title)}</title>\n<style>{STYLE}</style>\n</head>\n"
            f"<body>\n{body}\n</body>\n</html>\n")
