"""Documentation that points into the repository: cited config keys and headings exist."""

import re
from pathlib import Path

from msgutil.config import schema

ROOT = Path(__file__).resolve().parents[1]
INTERPRETATIONS = ROOT / "docs" / "interpretations.md"


def _schema_keys(node: dict, prefix: str = "") -> set[str]:
    """Dotted path of every property of the schema, groups and leaves."""
    keys = set()
    for name, sub in node.get("properties", {}).items():
        keys.add(prefix + name)
        keys |= _schema_keys(sub, f"{prefix}{name}.")
    return keys


USER_DOCS = (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")),
             *(ROOT / d / "README.md" for d in ("config", "data", "tests")))


def _headings(path: Path = INTERPRETATIONS) -> dict[str, str]:
    """{GitHub anchor: heading text} of every heading of a markdown file."""
    headings = re.findall(r"^#+ (.+)$", path.read_text(), flags=re.M)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-"): h for h in headings}


def test_relative_links_of_the_user_docs_reach_a_file_and_heading():
    broken = []
    for doc in USER_DOCS:
        for target in re.findall(r"\]\(([^)\s]+)\)", doc.read_text()):
            if re.match(r"[a-z]+:", target):
                continue  # a web address
            file, _, anchor = target.partition("#")
            path = (doc.parent / file).resolve() if file else doc
            if not path.exists():
                broken.append(f"{doc.relative_to(ROOT)}: {target} (no such file)")
            elif anchor and anchor not in _headings(path):
                broken.append(f"{doc.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken


def test_every_config_key_the_interpretations_cite_exists():
    keys = _schema_keys(schema())
    groups = {k for k in keys if "." not in k}
    cited = {c for c in re.findall(r"`([a-z_]+(?:\.[a-z_]+)+)", INTERPRETATIONS.read_text())
             if c.split(".")[0] in groups}
    assert len(cited) > 30
    assert not sorted(cited - keys)


def test_links_to_the_interpretations_reach_a_heading():
    anchors = set(_headings())
    linked = {}
    for path in USER_DOCS:
        for anchor in re.findall(r"interpretations\.md#([\w-]+)", path.read_text()):
            linked[anchor] = str(path.relative_to(ROOT))
    for anchor in re.findall(r"\]\(#([\w-]+)\)", INTERPRETATIONS.read_text()):
        linked[anchor] = INTERPRETATIONS.name
    assert len(linked) > 10
    assert not {a: f for a, f in linked.items() if a not in anchors}


def test_docstrings_cite_headings_of_the_interpretations():
    """``docs/interpretations.md ("Heading", ...)`` in src/ names existing headings."""
    headings = {" ".join(h.split()) for h in _headings().values()}
    cited = {}
    for path in sorted((ROOT / "src" / "msgutil").rglob("*.py")):
        for group in re.findall(r'docs/interpretations\.md[,\s(]*((?:"[^"]+"[,\s]*)+)', path.read_text()):
            for name in re.findall(r'"([^"]+)"', group):
                cited[" ".join(name.split())] = path.name
    assert len(cited) >= 3
    assert not {h: f for h, f in cited.items() if h not in headings}


def test_code_and_user_docs_cite_no_issue_numbers():
    """Comments and docs say what and why; the history of the work is CHANGELOG.md's."""
    sources = [*USER_DOCS, *(ROOT / "src" / "msgutil").rglob("*.py"), *(ROOT / "src" / "msgutil").rglob("*.yaml"),
               *(ROOT / "workflow").rglob("*.smk"), *(ROOT / "workflow").rglob("*.py"),
               *(ROOT / "workflow").rglob("*.rst"), *(ROOT / "workflow").rglob("*.yaml"),
               ROOT / "workflow" / "Snakefile", ROOT / "Snakefile", ROOT / ".ci" / "run",
               *(ROOT / "tests").glob("*.py"), *(ROOT / "prototypes").rglob("*.md"),
               *(ROOT / "prototypes").rglob("*.py"), ROOT / "config" / "config.yaml"]
    cited = [f"{path.relative_to(ROOT)}: {m.group(0)}" for path in sources
             for m in re.finditer(r"\bissues? #?\d+", path.read_text(), flags=re.I)]
    assert len(sources) > 100 and not cited


def test_the_architecture_rule_table_lists_every_rule_of_the_workflow():
    rules = {name for smk in (ROOT / "workflow" / "rules").glob("*.smk")
             for name in re.findall(r"^rule (\w+):", smk.read_text(), flags=re.M)}
    tabled = set(re.findall(r"^\| `\w+\.smk` \| `(\w+)` \|", (ROOT / "docs" / "architecture.md").read_text(), flags=re.M))
    assert rules <= tabled, f"rules missing from docs/architecture.md's table: {sorted(rules - tabled)}"
    assert tabled - rules <= {"simulate_"}, f"docs/architecture.md tables rules that do not exist: {sorted(tabled - rules)}"


def test_the_docs_name_the_frontier_points_and_count_the_api_functions_as_the_code_does():
    import msgutil  # noqa: PLC0415
    from msgutil.config import DEFAULT_CONFIG, load  # noqa: PLC0415

    points = load(ROOT / DEFAULT_CONFIG)["frontier"]["points"]
    usage = (ROOT / "docs" / "usage.md").read_text()
    row = next(line for line in usage.splitlines() if line.startswith("| `results/study/<point>/tables/frontier.csv`"))
    assert re.search(r"\(([^)]*)\)", row.split("|")[2]).group(1) == ", ".join(f"`{p}`" for p in points)
    words = {4: "four", 5: "five", 6: "six", 7: "seven"}
    n = len([name for name in msgutil.__all__ if name != "__version__"])
    for doc, said in (("usage.md", f"with {words[n]} functions of `msgutil`"), ("api.md", f"{words[n]} functions in `msgutil`")):
        assert said in " ".join((ROOT / "docs" / doc).read_text().split()), f"docs/{doc}: not '{said}'"
