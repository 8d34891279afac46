"""Rough edges of generated Markdown: sections with nothing in them, and empty lists or
missing values rendered as words ("under none", "(none)", "nan", "point(s)")."""

import re

EMPTY_WORDS = {
    "an empty list after a preposition": re.compile(r"\b(?:under|at|in|of|for|from|by) none\b"),
    "an empty list in parentheses": re.compile(r"\(none\)"),
    "an empty list after a colon": re.compile(r":\s*none\b"),
    "a Python empty list or set": re.compile(r"\[\]|\bset\(\)"),
    "a missing value as a word": re.compile(r"\b(?:nan|NaN|None)\b"),
    "a plural left open": re.compile(r"\b[a-z]+\(s\)"),
}


def _lines(text: str) -> list[tuple[int, str, bool]]:
    """(line number, line, inside a fenced code block) of every line."""
    lines, fenced = [], False
    for number, line in enumerate(text.splitlines(), start=1):
        fence = line.lstrip().startswith("```")
        lines.append((number, line, fenced or fence))
        fenced ^= fence
    return lines


def rough_edges(text: str) -> list[str]:
    """Every empty section (a heading followed by no text or code before the next heading of
    the same or a higher level, or the end) and every empty list or missing value rendered as
    words outside code."""
    found = []
    lines = _lines(text)
    headings = [(i, number, len(m.group(1))) for i, (number, line, code) in enumerate(lines)
                if not code and (m := re.match(r"(#+) \S", line))]
    for k, (i, number, level) in enumerate(headings):
        end = next((j for j, _, other in headings[k + 1:] if other <= level), len(lines))
        if not any(line.strip() for _, line, _ in lines[i + 1:end]):
            found.append(f"line {number}: empty section {lines[i][1]!r}")
    for number, line, code in lines:
        for what, pattern in EMPTY_WORDS.items():
            if not code and (m := pattern.search(line)):
                found.append(f"line {number}: {what}: {m.group(0)!r}")
    return found
