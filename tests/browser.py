"""Headless Chromium (Debian's ``chromium``) for the report tests: open a Snakemake report,
click through it as a reader would, and read what the page shows."""

import base64
import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image

FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1400,1000",
         "--virtual-time-budget=10000")
# Opens a category of the report's results menu, then the details (caption) of one file in it.
CLICKS = """<script>window.addEventListener("load", () => setTimeout(() => {{
  [...document.querySelectorAll("a")].find(a => a.textContent.trim() === {category}).click();
  setTimeout(() => {{
    const row = [...document.querySelectorAll("tbody tr")].find(r => r.textContent.includes({file}));
    const links = row.querySelectorAll("a");
    links[links.length - 1].click();
  }}, 500);
}}, 500));</script>"""


def chromium() -> str:
    """The browser's path (Debian's chromium, or Google Chrome as on hosted CI runners);
    skips the test where neither is installed, fails under CI."""
    path = shutil.which("chromium") or shutil.which("google-chrome")
    if path is None:
        message = "headless Chromium is needed (apt-get install chromium)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return path


def _render(report: Path, out: Path, script: str | None) -> tuple[str, Path]:
    """(the DOM Chromium renders for ``report`` with ``script`` injected before its
    ``</body>`` (none: the report as it is), the path of its screenshot ``out``.png)."""
    page = report
    if script is not None:
        text = report.read_text()
        end = text.rindex("</body>")
        page = out.with_suffix(".html")
        page.write_text(text[:end] + script + text[end:])
    shot = out.with_suffix(".png")
    run = {"check": True, "capture_output": True, "text": True, "timeout": 180}
    subprocess.run([chromium(), *FLAGS, f"--screenshot={shot}", page.as_uri()], **run)
    return subprocess.run([chromium(), *FLAGS, "--dump-dom", page.as_uri()], **run).stdout, shot


def view(report: Path, out: Path, category: str | None = None, file: str | None = None) -> tuple[str, np.ndarray]:
    """The text Chromium renders for ``report``, after opening ``category`` and the details of
    ``file`` in it, and a screenshot of the page, (rows, columns, channels) in [0, 1]
    (written to ``out``.png)."""
    script = None if category is None else CLICKS.format(category=json.dumps(category), file=json.dumps(file))
    dom, shot = _render(report, out, script)
    dom = re.sub(r"<(script|style)\b.*?</\1>", " ", dom, flags=re.S)
    shown = " ".join(html.unescape(re.sub(r"<[^>]+>", " ", dom)).split())
    return shown, image.imread(shot)


# Opens a category, then the result ``file`` in it (the row's first button, the eye).
OPEN = """<script>window.addEventListener("load", () => setTimeout(() => {{
  [...document.querySelectorAll("a")].find(a => a.textContent.trim() === {category}).click();
  setTimeout(() => {{
    const row = [...document.querySelectorAll("tbody tr")].find(r => r.textContent.includes({file}));
    const eye = row.querySelectorAll("a")[0];
    document.body.setAttribute("data-eye-download", eye.hasAttribute("download") ? "yes" : "no");
    eye.click();
  }}, 500);
}}, 500));</script>"""


def opened(report: Path, out: Path, category: str, file: str) -> tuple[str, bool, np.ndarray]:
    """The HTML of the page the report shows for result ``file`` of ``category`` (decoded from
    its iframe; '' when none is shown), whether its button is a download link instead, and a
    screenshot (``out``.png)."""
    dom, shot = _render(report, out, OPEN.format(category=json.dumps(category), file=json.dumps(file)))
    frame = re.search(r'<iframe src="data:text/html;[^"]*base64,([^"]+)"', dom)
    shown = base64.b64decode(html.unescape(frame.group(1))).decode() if frame else ""
    return shown, 'data-eye-download="yes"' in dom, image.imread(shot)


def blank(pixels: np.ndarray) -> bool:
    """Whether fewer than 2% of the pixels differ from the page's most common colour."""
    flat = (pixels[..., :3] * 255).round().astype(int).reshape(-1, 3)
    colours, counts = np.unique(flat, axis=0, return_counts=True)
    return bool((flat != colours[counts.argmax()]).any(axis=1).mean() < 0.02)
