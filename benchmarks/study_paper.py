"""`foamgran study paper` end to end: wall time, cases converged, exit code.

    .venv/bin/python benchmarks/study_paper.py [--repeat 3] [--modes quick,full] [--jobs 2]
        > benchmarks/study_paper.txt

Produces docs/results.md#study ("The study, measured"): per mode (`--quick`
or the full study) the median [min-max] wall time of `foamgran study paper
OUT --jobs N` in a fresh OUT each time (every case set up, run and
post-processed; the solvers already built), how many cases converged and
the exit code, and the status of each statement of the paper from the last
run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from foamgran.provenance import header_line, load_now, provenance
from foamgran.study.study import study_paper


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--modes", default="quick,full", help="comma-separated: quick, full")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    print(header_line(provenance()), flush=True)
    for mode in a.modes.split(","):
        quick = mode == "quick"
        times, report = [], {}
        for i in range(a.repeat):
            with tempfile.TemporaryDirectory(prefix="foamgran-bench-study-") as tmp:
                t0 = time.perf_counter()
                report = study_paper(Path(tmp) / "out", jobs=a.jobs, quick=quick)
                times.append(time.perf_counter() - t0)
            converged = sum(bool(c["converged"]) for c in report["cases"])
            print(f"  {mode} run {i + 1}: {times[-1]:.1f} s, {converged}/{len(report['cases'])} converged",
                  file=sys.stderr, flush=True)
        cases = report["cases"]
        converged = sum(bool(c["converged"]) for c in cases)
        code = 0 if converged == len(cases) else 1
        print(f"\nstudy paper{' --quick' if quick else ''} --jobs {a.jobs}: median of {a.repeat} runs "
              f"(at the end: {load_now()})")
        print(f"wall time {statistics.median(times):.1f} s [{min(times):.1f}-{max(times):.1f}], "
              f"{converged}/{len(cases)} cases converged (last run), exit code {code}")
        print("| statement of the paper | ours | status |")
        print("|---|---|---|")
        for c in report["claims"]:
            print(f"| {c['statement']} | {c.get('ours')} | {c['status']} |")
        print("| case | grid | status | iterations |")
        print("|---|---|---|---|")
        for c in cases:
            print(f"| {c['name']} | {c.get('grid')} | {c['status']} | {c.get('iterations')} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
