"""What the scripts in benchmarks/ and validation/ share: timed repeats of a
case, the columns every vessel table prints, the case-file edits a check
makes after `setup`, and how they write their JSON."""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from foamgran.post.dispatch import post_case
from foamgran.provenance import Provenance
from foamgran.run_record import RunResult
from foamgran.runner import run_case
from foamgran.study.study import mean_P_below
from foamgran.vessel.config import DEFAULT_CONFIG, source_zone_text

# m below the top of the 12 m vessel where the tables give P on mid-radius:
# under the inlet rows, at inlet 1, mid-height, and two depths above the bottom row
DEPTHS = (0.5, 3.0, 6.0, 9.0, 11.5)
# zone_radius, zone_height (m) of the "fixed source zones" for inlets 1 and 2:
# wider than the default case file's pipe radius (0.0089 m), the zones the
# coupled Jacobian's LU was measured with
WIDE_ZONES = (0.05, 0.3)


def timed_runs(setup: Callable[[], Path], repeat: int, label: str) -> tuple[dict, list[RunResult]]:
    """Set up a fresh case and run it `repeat` times (one progress line per
    run on stderr): the median iterations, the median, min and max solver
    wall time and the time per iteration, and the runs' results."""
    results = []
    for i in range(repeat):
        r = run_case(setup(), show_progress=False)
        results.append(r)
        print(f"  {label} run {i + 1}: {r.status}, {r.iterations} iterations, {r.wall_time_s:.2f} s",
              file=sys.stderr, flush=True)
    times = [r.wall_time_s for r in results]
    iters = [r.iterations for r in results]
    return {
        "iterations": int(statistics.median(iters)),
        "wall_time_s_median": statistics.median(times),
        "wall_time_s_min": min(times), "wall_time_s_max": max(times),
        "ms_per_iteration": 1e3 * statistics.median(times) / max(1, statistics.median(iters)),
    }, results


def time_cell(row: dict, digits: int = 1) -> str:
    """'median [min-max]' of the wall time from timed_runs' statistics."""
    return (f"{row['wall_time_s_median']:.{digits}f} "
            f"[{row['wall_time_s_min']:.{digits}f}-{row['wall_time_s_max']:.{digits}f}]")


def edit_case_file(path: Path, pattern: str, repl: str) -> None:
    """Replace the first match of the multi-line regex `pattern` in a case
    file; exit with a message when it does not match (the template changed)."""
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=1, flags=re.MULTILINE)
    if n != 1:
        raise SystemExit(f"could not edit {path} ({pattern!r}): the template no longer has it")
    path.write_text(new)


def last_continuity_error(case: Path) -> float:
    """The OpenFOAM solver's last local solid continuity error (NaN for a coupled
    case, which solves continuity exactly and logs no such line)."""
    log = case / "log.granularTwoPhaseFoam"
    if not log.is_file():
        return float("nan")
    lines = [ln for ln in log.read_text().splitlines() if ln.startswith("Convergence:")]
    if not lines:
        return float("nan")
    m = re.search(r"continuity solid = (\S+)", lines[-1])
    return float(m.group(1)) if m else float("nan")


def run_and_read(case: Path) -> tuple[dict, dict | None]:
    """Run a set-up case: the columns every case-3 table reports (end,
    iterations, wall time, last continuity error, last drift, stages) and the
    mid-radius profiles of its last iterate (None when it diverged or failed)."""
    t0 = time.perf_counter()
    res = run_case(case, show_progress=False)
    row = {"status": res.status, "iterations": res.iterations,
           "wall_time_s": time.perf_counter() - t0, "continuity_error": last_continuity_error(case),
           # max|P - P 1000 iterations before|/max P at the end (solver's drift report)
           "drift_P": res.drift[-1][2] if res.drift else None,
           "stages": res.stages}  # [d0, started after iteration] per continuation stage
    ax = post_case(case)["axial"] if res.status in ("converged", "not_converged") else None
    return row, ax


def mid_radius_P(ax: dict, depths: tuple[float, ...] = DEPTHS) -> list[float]:
    """P on mid-radius (summary.json `axial`) at `depths`, linear between cells."""
    return [float(np.interp(z, ax["depth_m"], ax["P_Pa"])) for z in depths]


def mid_radius_columns(ax: dict | None) -> dict:
    """P on mid-radius at DEPTHS and its mean below 0.5 m; {} without a profile."""
    if ax is None:
        return {}
    return {"P_mid_Pa": mid_radius_P(ax), "mean_P_below_0_5_m_Pa": mean_P_below(ax, 0.5)}


def case3_arguments(doc: str) -> argparse.ArgumentParser:
    """The options every case-3 script takes: grid, iteration cap, JSON output."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--grid", default="18x41")
    ap.add_argument("--cap", type=int, default=20000, help="iteration cap per run (the preset default)")
    ap.add_argument("--json", type=Path, help="also write the rows here")
    return ap


def wide_zones_config(out: Path) -> Path:
    """Write the default case file with source zones of WIDE_ZONES for inlets
    1 and 2 to `out` and return it."""
    out.write_text(source_zone_text(DEFAULT_CONFIG.read_text(), WIDE_ZONES))
    return out


def point_sources_config(out: Path) -> Path:
    """Write the default case file without source zones for inlets 1 and 2
    (each source the cells within the pipe radius, one layer) to `out`."""
    out.write_text(source_zone_text(DEFAULT_CONFIG.read_text(), None))
    return out


def write_json(path: Path, prov: Provenance, **parts: object) -> None:
    """A script's JSON output: {"provenance": prov, **parts} (NumPy scalars as floats)."""
    path.write_text(json.dumps({"provenance": prov, **parts}, indent=1, default=float) + "\n")
