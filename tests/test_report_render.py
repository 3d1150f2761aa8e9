"""report.html as a browser shows it: Debian's Chromium (headless) renders the
quick study's report, every figure decodes, the grid-study and operator
numbers are tables with units and three significant figures."""

from __future__ import annotations

import base64
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from foamgran.study.numfmt import pct, sig

CHROMIUM = shutil.which("chromium")

# A page that loads the report, unchanged, in an iframe and, once the iframe
# has loaded (its images with it), writes what the browser made of it into
# its own DOM, which --dump-dom prints: base64 JSON between two markers
WRAPPER = """<!doctype html><html><head><meta charset="utf-8"><title>render check</title></head><body>
<pre id="result">pending</pre>
<iframe id="report" src="{src}" width="1200" height="900"></iframe>
<script>
const f = document.getElementById("report");
f.addEventListener("load", () => {{
  let out;
  try {{
    const doc = f.contentDocument;
    out = {{
      images: Array.from(doc.images).map(i => ({{alt: i.alt, complete: i.complete,
                                                  width: i.naturalWidth, height: i.naturalHeight}})),
      tables: Array.from(doc.querySelectorAll("table")).map(t => ({{
        name: t.className,
        headers: Array.from(t.querySelectorAll("th")).map(h => h.textContent),
        rows: Array.from(t.querySelectorAll("tr")).slice(1).map(
          r => Array.from(r.querySelectorAll("td")).map(c => c.textContent))}})),
      pre: doc.querySelectorAll("pre").length,
      text: doc.body.innerText,
    }};
  }} catch (e) {{ out = {{error: String(e)}}; }}
  const s = JSON.stringify(out);
  document.getElementById("result").textContent =
    "RENDER:" + btoa(unescape(encodeURIComponent(s))) + ":END";
}});
</script></body></html>
"""


def render(report: Path, tmp: Path) -> dict:
    """What headless Chromium shows of `report`: its images (loaded, natural
    size), its tables (class, headers, cells), <pre> count, the page's text."""
    wrapper = tmp / "render_check.html"
    wrapper.write_text(WRAPPER.format(src=report.resolve().as_uri()))
    r = subprocess.run(
        [CHROMIUM, "--headless", "--disable-gpu", "--no-sandbox", "--allow-file-access-from-files",
         f"--user-data-dir={tmp / 'profile'}", "--virtual-time-budget=20000", "--dump-dom", wrapper.as_uri()],
        capture_output=True, text=True, timeout=180)
    m = re.search(r"RENDER:([A-Za-z0-9+/=]+):END", r.stdout)
    assert m, f"chromium exit {r.returncode}, no result in its DOM; stderr ends: {r.stderr[-800:]}"
    out = json.loads(base64.b64decode(m.group(1)).decode())
    assert "error" not in out, out
    return out


# a decimal number in a cell: 0.00742, -115, 1.23e-5 (integers such as cell
# counts and iterations are not floats)
FLOAT = re.compile(r"-?(\d+\.\d+|\d+(\.\d+)?e-?\d+)")


def significant_digits(num: str) -> int:
    mantissa = num.lstrip("-").split("e")[0].replace(".", "")
    return len(mantissa.lstrip("0"))


def test_sig_three_significant_figures():
    assert [sig(x) for x in (0.0, 1.0, 0.1, 9.996, 1234.5, 12345.6, 0.00123, 0.000999, 1.23456e-5, -5.678)] == \
        ["0", "1.00", "0.100", "10.0", "1230", "1.23e4", "0.00123", "9.99e-4", "1.23e-5", "-5.68"]
    assert sig(738) == "738" and sig(None) == "-" and sig(float("nan"), missing="none") == "none"
    assert pct(0.11861640942626127) == "11.9" and pct(None) == "-"


@pytest.mark.solver
@pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (Debian: apt-get install chromium; "
                    "./scripts/bootstrap.sh installs it)")
def test_report_renders_in_chromium(study, tmp_path):
    out, _, s = study
    page = render(out / "report.html", tmp_path)

    # every figure the report references is an <img>, and the browser decoded it
    assert len(s["figures"]) > 0
    assert sorted(i["alt"] for i in page["images"]) == sorted(s["figures"])
    bad = [i for i in page["images"] if not (i["complete"] and i["width"] > 0 and i["height"] > 0)]
    assert not bad, bad

    # no raw JSON anywhere: no <pre> blocks, no {"key": ...} dumps
    assert page["pre"] == 0
    assert "{" not in page["text"]

    tables = {}
    for t in page["tables"]:
        tables.setdefault(t["name"], []).append(t)
    assert {"claims", "cases", "grid-study", "gci", "operator", "screens", "liquor-path", "ports"} <= set(tables)
    (grid,) = tables["grid-study"]
    assert grid["headers"][:4] == ["grid (NR x NZ)", "cells", "status", "Δp = p(top) - p(bottom) (kPa)"]
    assert [r[0] for r in grid["rows"]] == s["grid_study"]["grids"] == ["18x41", "36x82", "54x123"]
    (gci,) = tables["gci"]
    assert "observed order p (-)" in gci["headers"] and "GCI 54x123 (%)" in gci["headers"]
    assert gci["rows"][0][3] == sig(s["grid_study"]["gci_dp"]["order"])
    (op,) = tables["operator"]
    assert op["headers"][:4] == ["case", "wall P max (kPa)", "wall P mean (kPa)", "hang-up volume (% of vessel)"]
    rows = {r[0]: r for r in op["rows"]}
    vessel = [c for c in s["cases"] if c["kind"] == "vessel" and "_grid" not in c["name"]]
    assert set(rows) == {c["name"] for c in vessel}
    for c in vessel:
        if c["converged"]:
            hang = s["operator"][c["name"]]["hang_up"]["volume_fraction"]
            assert rows[c["name"]][3] == pct(hang)
        else:
            # an unconverged case says so, in one cell, with no numbers beside it
            assert rows[c["name"]][1:] == [f"not converged ({c['iterations']} iterations): no values"]
    assert all("(" in h for t in tables["screens"] + tables["liquor-path"] for h in t["headers"][1:])

    # a column of numbers names its unit; no float has more than 4 significant digits
    counts = {"cells", "iterations"}
    for t in page["tables"]:
        for j, h in enumerate(t["headers"]):
            col = [r[j] for r in t["rows"] if len(r) == len(t["headers"])]
            if h not in counts and any(FLOAT.fullmatch(v) for v in col):
                assert re.search(r"\(.+\)", h), (t["name"], h)
        for r in t["rows"]:
            for cell in r:
                for num in FLOAT.finditer(cell):
                    assert significant_digits(num.group()) <= 4, (t["name"], cell)
