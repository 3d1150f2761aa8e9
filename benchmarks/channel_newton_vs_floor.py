"""The Newton channel against the stock simpleFoam floor, side by side.

    .venv/bin/python benchmarks/channel_newton_vs_floor.py [--repeat 3]
        [--grids 24x72,48x144,96x288,192x576] [--algorithms newton,simple]
        [--json benchmarks/channel_newton_vs_floor.json]

On the same machine in one run: stock `simpleFoam` on the Newtonian version
of the paper's channel (2 x 12 m, nu = 1e-3 m^2/s, laminar, open top at
p = 0, 1 mm/s out of the bottom, no-slip walls, residualControl 1e-6), and
granularSimpleFoam's channel (phi = 30, the defaults) with `algorithm
Newton` and/or `SIMPLE`. Each timing is the whole process, blockMesh
included, the median of `--repeat` fresh runs; peak memory is the largest
resident set of the processes (/usr/bin/time -v), CPU their user + system
time. For the granular channel also the residual evaluations (Newton, all
solves), P at 9 m depth on the centre line and the centre speed at mid
height over the bulk velocity (`foamgran post`). The output starts with
the date, the commit and the load.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from foamgran import toolchain
from foamgran.channel.setup import setup_channel
from foamgran.channel.spec import channel_spec_from_args

HEADER = "FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"

FLOOR_FILES = {
    "system/blockMeshDict": ("dictionary", """scale 1;
vertices ((0 0 0) (2 0 0) (2 12 0) (0 12 0) (0 0 {t}) (2 0 {t}) (2 12 {t}) (0 12 {t}));
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1));
boundary
(
    top {{ type patch; faces ((3 7 6 2)); }}
    bottom {{ type patch; faces ((0 1 5 4)); }}
    walls {{ type wall; faces ((0 4 7 3) (1 2 6 5)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
"""),
    "system/controlDict": ("dictionary", """application simpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime 100000; deltaT 1;
writeControl timeStep; writeInterval 100000; purgeWrite 0; writeFormat ascii;
writePrecision 10; timeFormat general; runTimeModifiable false;
"""),
    "system/fvSchemes": ("dictionary", """ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) bounded Gauss upwind;
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""),
    "system/fvSolution": ("dictionary", """solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0.1; }
    U { solver smoothSolver; smoother GaussSeidel; tolerance 1e-8; relTol 0.1; }
}
SIMPLE { nNonOrthogonalCorrectors 0; consistent yes;
         residualControl { p 1e-6; U 1e-6; } }
relaxationFactors { equations { U 0.9; ".*" 0.9; } }
"""),
    "constant/transportProperties": ("dictionary", "transportModel Newtonian;\nnu 1e-3;\n"),
    "constant/turbulenceProperties": ("dictionary", "simulationType laminar;\n"),
    "0/U": ("volVectorField", """dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 -0.001 0);
boundaryField
{
    top { type zeroGradient; }
    bottom { type fixedValue; value uniform (0 -0.001 0); }
    walls { type noSlip; }
    frontAndBack { type empty; }
}
"""),
    "0/p": ("volScalarField", """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    top { type fixedValue; value uniform 0; }
    bottom { type zeroGradient; }
    walls { type zeroGradient; }
    frontAndBack { type empty; }
}
"""),
}


def write_floor_case(case: Path, nx: int, ny: int) -> None:
    """The Newtonian channel for stock simpleFoam."""
    shutil.rmtree(case, ignore_errors=True)
    for rel, (cls, body) in FLOOR_FILES.items():
        f = case / rel
        f.parent.mkdir(parents=True, exist_ok=True)
        if rel == "system/blockMeshDict":
            body = body.format(nx=nx, ny=ny, t=round(2.0 / nx, 12))
        f.write_text(HEADER.format(cls=cls, obj=f.name) + body)


@dataclass
class Timed:
    wall_s: float
    cpu_s: float
    peak_mb: float
    rc: int


_RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")
_CPU = re.compile(r"(?:User|System) time \(seconds\): ([0-9.]+)")


def timed(cmds: list[list[str]], case: Path, env: dict[str, str], log: str) -> Timed:
    """Run the commands one after the other in `case` (output to `log`):
    wall time of all, the largest resident set, the last exit code."""
    t0 = time.monotonic()
    peak, rc, cpu = 0, 0, 0.0
    with open(case / log, "w") as out:
        for cmd in cmds:
            tfile = case / f".time.{cmd[0]}"
            rc = subprocess.run(["/usr/bin/time", "-v", "-o", str(tfile), *cmd], cwd=case, env=env,
                                stdout=out, stderr=subprocess.STDOUT, check=False).returncode
            text = tfile.read_text() if tfile.is_file() else ""
            m = _RSS.search(text)
            peak = max(peak, int(m.group(1)) if m else 0)
            cpu += sum(float(x) for x in _CPU.findall(text))
            if rc != 0:
                break
    return Timed(time.monotonic() - t0, cpu, peak / 1024, rc)


def newton_counts(log: Path) -> tuple[int | None, int | None, int | None]:
    """Newton steps, linear iterations and residual evaluations (all solves,
    failed ones too) from a Newton log."""
    text = log.read_text(errors="replace")
    m = re.search(r"Newton continuation: \d+ solves, (\d+) Newton steps, (\d+) linear iterations", text) or \
        re.search(r"Newton steps (\d+), linear iterations (\d+)", text)
    evals = sum(int(e) for e in re.findall(r"^Newton: \w+ in \d+ steps .* (\d+) residual evaluations;", text,
                                           re.MULTILINE))
    return (int(m.group(1)), int(m.group(2)), evals) if m else (None, None, None)


def answers(case: Path) -> tuple[float | None, float | None]:
    """P at 9 m depth on the centre line [Pa], and the centre speed at mid
    height over the bulk (outflow) velocity, from `foamgran post`."""
    import numpy as np

    from foamgran.post.dispatch import post_case

    s = post_case(case)
    cl, cs = s["centerline"], s["cross_section"]
    p9 = float(np.interp(9.0, cl["depth_m"], cl["P_Pa"]))
    x, v = np.array(cs["x_m"]), np.array(cs["v_m_s"])
    centre = float(v[np.argmin(np.abs(x - 0.5 * (x.min() + x.max())))])
    return p9, centre / s["derived"]["outflow_bulk_velocity_m_s"]


def iterations(log: Path) -> int | None:
    """SIMPLE iterations: our CONVERGED marker, or simpleFoam's last Time."""
    text = log.read_text(errors="replace")
    m = re.search(r"^CONVERGED in (\d+) iterations", text, re.MULTILINE)
    if m:
        return int(m.group(1))
    times = re.findall(r"^Time = (\d+)", text, re.MULTILINE)
    return int(times[-1]) if times else None


def run_floor(root: Path, nx: int, ny: int, env: dict[str, str]) -> dict:
    case = root / f"floor{nx}x{ny}"
    write_floor_case(case, nx, ny)
    t = timed([["blockMesh"], ["simpleFoam"]], case, env, "log.run")
    text = (case / "log.run").read_text(errors="replace")
    ok = t.rc == 0 and "SIMPLE solution converged" in text
    return {"wall_s": t.wall_s, "cpu_s": t.cpu_s, "peak_mb": t.peak_mb, "converged": ok,
            "iterations": iterations(case / "log.run"), "newton_steps": None, "linear_iterations": None,
            "residual_evaluations": None, "P_9m_Pa": None, "plug_over_bulk": None}


def run_channel(root: Path, grid: str, algorithm: str, env: dict[str, str]) -> dict:
    case = root / f"{algorithm}{grid}"
    setup_channel(case, channel_spec_from_args(cells=grid, algorithm=algorithm), force=True)
    shutil.rmtree(case / "constant" / "polyMesh")  # blockMesh is part of the timing
    t = timed([["blockMesh"], ["granularSimpleFoam"]], case, env, "log.run")
    log = case / "log.run"
    ok = t.rc == 0 and re.search(r"^CONVERGED in", log.read_text(errors="replace"), re.MULTILINE) is not None
    steps, lits, evals = newton_counts(log) if algorithm == "newton" else (None, None, None)
    p9, plug = None, None
    if ok:
        # what `foamgran run` would have left, for `foamgran post`
        from foamgran.run_record import RunResult, write_run

        shutil.copy(log, case / "log.granularSimpleFoam")
        write_run(case, RunResult(status="converged", converged=True, iterations=iterations(log) or 0,
                                  wall_time_s=t.wall_s, solver="granularSimpleFoam", np=1,
                                  log="log.granularSimpleFoam", message="benchmark"))
        p9, plug = answers(case)
    return {"wall_s": t.wall_s, "cpu_s": t.cpu_s, "peak_mb": t.peak_mb, "converged": ok,
            "iterations": iterations(log), "newton_steps": steps, "linear_iterations": lits,
            "residual_evaluations": evals, "P_9m_Pa": p9, "plug_over_bulk": plug}


def median_row(runs: list[dict]) -> dict:
    def med(key: str):
        vals = [r[key] for r in runs if r[key] is not None]
        return statistics.median(vals) if vals else None
    return {"wall_s": med("wall_s"), "wall_min": min(r["wall_s"] for r in runs),
            "wall_max": max(r["wall_s"] for r in runs), "cpu_s": med("cpu_s"), "peak_mb": med("peak_mb"),
            "converged": all(r["converged"] for r in runs), "iterations": med("iterations"),
            "newton_steps": med("newton_steps"), "linear_iterations": med("linear_iterations"),
            "residual_evaluations": med("residual_evaluations"), "P_9m_Pa": med("P_9m_Pa"),
            "plug_over_bulk": med("plug_over_bulk")}


def commit() -> str:
    r = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).parent,
                       capture_output=True, text=True, check=False)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=Path(__file__).parent,
                           capture_output=True, text=True, check=False).stdout.strip()
    return (r.stdout.strip() or "unknown") + (" (with uncommitted changes)" if dirty else "")


def fmt(v, spec: str = "g") -> str:
    return "-" if v is None else format(v, spec)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--grids", default="24x72,48x144,96x288,192x576")
    ap.add_argument("--algorithms", default="newton,simple", help="of the granular channel: newton,simple")
    ap.add_argument("--json", type=Path, help="also write the rows here as JSON")
    a = ap.parse_args()
    algorithms = [s for s in a.algorithms.split(",") if s]
    build = toolchain.require_build()
    env = toolchain.run_env(build)
    load0 = os.getloadavg()
    print(f"date {datetime.datetime.now(datetime.UTC).isoformat(timespec='seconds')}, commit {commit()}, "
          f"load at start {load0[0]:.1f} / {load0[1]:.1f} / {load0[2]:.1f} on {os.cpu_count()} cores", flush=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="foamgran-floor-") as tmp:
        root = Path(tmp)
        for grid in a.grids.split(","):
            nx, ny = (int(s) for s in grid.split("x"))
            floor = median_row([run_floor(root, nx, ny, env) for _ in range(a.repeat)])
            rows.append((grid, "simpleFoam (Newtonian floor)", floor, floor))
            print(f"  {grid} floor: {floor['wall_s']:.2f} s", file=sys.stderr, flush=True)
            for alg in algorithms:
                row = median_row([run_channel(root, grid, alg, env) for _ in range(a.repeat)])
                rows.append((grid, f"granularSimpleFoam {alg}", row, floor))
                print(f"  {grid} {alg}: {row['wall_s']:.2f} s", file=sys.stderr, flush=True)
    load = os.getloadavg()
    print(f"median of {a.repeat}; whole process incl. blockMesh; load at the end "
          f"{load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f}")
    print("| grid | solver | converged | wall time (s) median [min-max] | CPU (s) | ratio to floor | iterations "
          "| Newton steps | linear iterations | residual evaluations | P at 9 m (Pa) | plug/bulk "
          "| peak memory (MB) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for grid, name, r, floor in rows:
        print(f"| {grid} | {name} | {r['converged']} | {r['wall_s']:.2f} [{r['wall_min']:.2f}-{r['wall_max']:.2f}] "
              f"| {r['cpu_s']:.2f} | {r['wall_s'] / floor['wall_s']:.1f} | {fmt(r['iterations'])} "
              f"| {fmt(r['newton_steps'])} | {fmt(r['linear_iterations'])} | {fmt(r['residual_evaluations'])} "
              f"| {fmt(r['P_9m_Pa'], '.0f')} | {fmt(r['plug_over_bulk'], '.4f')} | {r['peak_mb']:.0f} |")
    if a.json:
        a.json.write_text(json.dumps({"commit": commit(), "repeat": a.repeat, "rows": [
            {"grid": g, "solver": n, **r, "ratio_to_floor": r["wall_s"] / f["wall_s"]} for g, n, r, f in rows]},
            indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
