"""Command line: a thin layer over the library (docs/design.md section 4)."""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import sys
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import RunError, UserError
from .params import parse_count
from .signals import stop_on_signals

if TYPE_CHECKING:  # (the setup modules are imported only by the commands that need them)
    from .channel.spec import ChannelSpec
    from .vessel.setup import VesselSpec

PETSC_HELP = ("a PETSc option of the Newton solve (--algorithm newton), without its '-', e.g. ksp_type=gmres "
              "(repeatable; checked at setup: an option PETSc does not know or use is an error)")
REG_HELP = ("Mohr-Coulomb threshold: max (default, the paper's Delta = max(rate, d0)) "
            "or smooth (Delta = sqrt(rate^2 + d0^2), no kink at d0)")


class _Parser(argparse.ArgumentParser):
    """argparse, but usage errors are one line and exit code 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        raise UserError(f"{self.prog}: {message}; see `{self.prog} --help`")


def _parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="foamgran", description="Dense granular flow (chips, alone or in liquor) on OpenFOAM.")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)

    setup = sub.add_parser("setup", help="create a case folder")
    kinds = setup.add_subparsers(dest="kind", required=True, parser_class=_Parser)
    ch = kinds.add_parser("channel", help="paper case 1: vertical channel")
    ch.add_argument("case", metavar="CASE", type=Path)
    ch.add_argument("--width", metavar="M", help="channel width D (default 2)")
    ch.add_argument("--height", metavar="M", help="channel height H (default 12)")
    ch.add_argument("--phi", metavar="DEG", help="angle of internal friction (default 30)")
    ch.add_argument("--phi-wall", metavar="DEG", help="wall friction angle, <= phi (default phi)")
    ch.add_argument("--cells", metavar="NXxNY", help="grid, cells across x along (default 48x144)")
    ch.add_argument("--outflow-velocity", metavar="M_S", help="bulk velocity at the bottom (default 0.001)")
    ch.add_argument("--d0", metavar="PER_S", help="Mohr-Coulomb threshold rate (default 1e-5)")
    ch.add_argument("--regularisation", metavar="FORM", help=REG_HELP)
    ch.add_argument("--algorithm", metavar="NAME",
                    help="simple (default: SIMPLE iterations) | newton (Newton on PETSc, continuation in d0)")
    ch.add_argument("--petsc", action="append", metavar="OPTION=VALUE", help=PETSC_HELP)
    ch.add_argument("--force", action="store_true", help="replace an existing case")

    ve = kinds.add_parser("vessel", help="paper cases 2/3: two-phase digester vessel")
    ve.add_argument("case", metavar="CASE", type=Path)
    ve.add_argument("--preset", default="paper-case3", help="paper-case2 | paper-case3 (default paper-case3)")
    ve.add_argument("--phi", metavar="DEG", help="angle of internal friction (Mohr-Coulomb preset)")
    ve.add_argument("--phi-wall", metavar="DEG", help="wall friction angle, <= phi (default phi)")
    ve.add_argument("--d0", metavar="PER_S", help="Mohr-Coulomb threshold rate (default 1e-5)")
    ve.add_argument("--regularisation", metavar="FORM", help=REG_HELP)
    ve.add_argument("--eta-interpolation", metavar="FORM",
                    help="face interpolation of the solid viscosity: linear (default) | harmonic (loose cells carry no "
                    "shear)")
    ve.add_argument("--max-iterations", metavar="N",
                    help="iteration cap of the run (default 20000; paper-case3 200000, its d0 continuation included; "
                    "--solver coupled: Newton iterations, default 5000)")
    ve.add_argument("--solver", metavar="NAME",
                    help="granularTwoPhaseFoam (default, OpenFOAM) | coupled (foamgran's coupled Newton "
                    "solver: case 3 to d0 = 1e-5 by arclength; defaults --regularisation smooth, --eta-interpolation "
                    "harmonic)")
    ve.add_argument("--wall-cell-shear", metavar="FORM",
                    help="--solver coupled: the wall cells' shear rate with-slip (default: the slip at the wall over "
                    "half a cell, as granularTwoPhaseFoam) | without-slip (their bulk deformation only; with it "
                    "case 3's first stage converges with Picard steps on 45x103 and, with fixed source zones, on "
                    "72x164; docs/notebook/2026-12-19-wall-cell-shear-coupled-first-stage.md)")
    ve.add_argument("--grid", metavar="NRxNZ", help="radial x axial cells (default 36x82)")
    ve.add_argument("--algorithm", metavar="NAME",
                    help="granularTwoPhaseFoam's algorithm (default newton for paper-case2, simple for "
                    "paper-case3): simple (the SIMPLE outer iteration) | newton "
                    "(Newton on PETSc: case 2 on every grid, 8-10 steps; case 3 by d0 steps and arclength gets to "
                    "7.4e-3 1/s on 18x41, 1.2e-3 on 36x82; defaults --regularisation smooth, --eta-interpolation "
                    "harmonic for case 3)")
    ve.add_argument("--petsc", action="append", metavar="OPTION=VALUE", help=PETSC_HELP)
    ve.add_argument("--config", metavar="FILE", type=Path, help="vessel case file (TOML)")
    ve.add_argument("--map-from", metavar="CASE", type=Path,
                    help="start from the fields of this vessel case (latest time, or CASE/TIME) on any grid")
    ve.add_argument("--force", action="store_true", help="replace an existing case")

    run = sub.add_parser("run", help="run a case's solver")
    run.add_argument("case", metavar="CASE", type=Path)
    run.add_argument("--np", metavar="N", default="1", help="MPI ranks (default 1)")
    run.add_argument("--quiet", action="store_true", help="no progress display")

    post = sub.add_parser("post", help="write CASE/post/summary.json and figures")
    post.add_argument("case", metavar="CASE", type=Path)

    st = sub.add_parser("study", help="run a whole study (the paper's cases) and write a report")
    st.add_argument("which", choices=["paper"], help="which study")
    st.add_argument("outdir", metavar="OUTDIR", type=Path)
    st.add_argument("--jobs", metavar="N", default="2", help="cases run at once (default 2)")
    st.add_argument("--quick", action="store_true", help="the same set on coarse grids")

    sw = sub.add_parser("sweep", help="run a case for every combination of parameter values")
    sw.add_argument("kind", metavar="KIND", help="channel | vessel")
    sw.add_argument("outdir", metavar="OUTDIR", type=Path)
    sw.add_argument("--vary", action="append", default=[], metavar="NAME=V1,V2", help="a setup flag and its values")
    sw.add_argument("--set", action="append", default=[], metavar="NAME=V", help="a setup flag held fixed")
    sw.add_argument("--output", action="append", default=[], metavar="NAME", help="a column of the table")
    sw.add_argument("--jobs", metavar="N", default="2", help="cases run at once (default 2)")

    b = sub.add_parser("build", help="build the solvers (only when solver_src changed)")
    b.add_argument("--force", action="store_true", help="rebuild even if up to date")
    sub.add_parser("doctor", help="list what is found and what is missing")
    return ap


def _setup_spec(a: argparse.Namespace) -> ChannelSpec | VesselSpec:
    """The validated spec of a `setup` command line; writes nothing (UserError names the flag)."""
    if a.kind == "channel":
        from .channel.spec import channel_spec_from_args

        return channel_spec_from_args(width=a.width, height=a.height, phi=a.phi, phi_wall=a.phi_wall, cells=a.cells,
                                      outflow_velocity=a.outflow_velocity, d0=a.d0, regularisation=a.regularisation,
                                      algorithm=a.algorithm, petsc=a.petsc)
    from .vessel.setup import vessel_spec_from_args

    return vessel_spec_from_args(a.preset, phi=a.phi, phi_wall=a.phi_wall, grid=a.grid, config=a.config, d0=a.d0,
                                 max_iterations=a.max_iterations, regularisation=a.regularisation, map_from=a.map_from,
                                 eta_interpolation=a.eta_interpolation, solver=a.solver,
                                 wall_cell_shear=a.wall_cell_shear, algorithm=a.algorithm, petsc=a.petsc)


def _cmd_setup(a: argparse.Namespace) -> int:
    spec = _setup_spec(a)
    if a.kind == "channel":
        from .channel.setup import setup_channel

        case = setup_channel(a.case, spec, force=a.force)
    else:
        from .vessel.setup import setup_vessel

        case = setup_vessel(a.case, spec, force=a.force)
    print(f"foamgran: case written to {case}; next: foamgran run {case}")
    return 0


def _cmd_run(a: argparse.Namespace) -> int:
    from .runner import run_case

    np_ = parse_count("--np", a.np, "the number of MPI ranks, e.g. --np 2")
    res = run_case(a.case, np=np_, show_progress=not a.quiet)
    print(f"foamgran: {res.message}")
    if res.status in ("diverged", "failed"):
        raise RunError(res.message)
    return 0 if res.converged else 1


def _cmd_post(a: argparse.Namespace) -> int:
    from .post.dispatch import post_case
    from .post.summary import status_label

    s = post_case(a.case)
    state = ("converged" if s["converged"]
             else f"{status_label(s['status'], s['iterations'], s['time'])}: NOT a converged solution")
    print(f"foamgran: wrote {a.case / 'post' / 'summary.json'} ({state}), figures: {', '.join(s.get('figures', []))}")
    if s.get("odd_even"):
        from .post.oddeven import odd_even_line

        print(f"foamgran: {odd_even_line(s['odd_even'])}")
    return 0


def _jobs(text: str) -> int:
    return parse_count("--jobs", text, "the number of cases to run at once, e.g. --jobs 2")


def _cmd_study(a: argparse.Namespace) -> int:
    from .study.study import study_paper

    s = study_paper(a.outdir, jobs=_jobs(a.jobs), quick=a.quick)
    bad = [c["name"] for c in s["cases"] if not c["converged"]]
    print(f"foamgran: wrote {a.outdir / 'report.html'} and {a.outdir / 'study.json'}; "
          f"{len(s['cases']) - len(bad)}/{len(s['cases'])} cases converged"
          + (f" (not: {', '.join(bad)})" if bad else ""))
    return 0 if not bad else 1


def _cmd_sweep(a: argparse.Namespace) -> int:
    from .study.study import sweep

    def check_setup(args: list[str]) -> None:
        """Parse and validate one case's setup flags; writes nothing."""
        argv = [*args[:2], "CASE", *args[2:]]
        try:
            ns = _parser().parse_args(argv)
            with contextlib.redirect_stderr(io.StringIO()):  # setup warns again when it runs
                _setup_spec(ns)
        except UserError as e:
            raise UserError(f"--vary/--set: `foamgran {' '.join(argv)}` fails: {e}") from None

    rows = sweep(a.kind, a.outdir, a.vary, a.set, a.output, jobs=_jobs(a.jobs), check_setup=check_setup)
    bad = [r["case"] for r in rows if r["status"] != "converged"]
    print(f"foamgran: wrote {a.outdir / 'sweep.csv'} and {a.outdir / 'sweep.json'}; "
          f"{len(rows) - len(bad)}/{len(rows)} cases converged" + (f" (not: {', '.join(bad)})" if bad else ""))
    return 0 if not bad else 1


def _cmd_build(a: argparse.Namespace) -> int:
    from . import toolchain

    b = toolchain.ensure_built(force=a.force)
    print(f"foamgran: solvers up to date in {b.root}")
    return 0


def _cmd_doctor(a: argparse.Namespace) -> int:
    from . import toolchain

    bad = 0
    for c in toolchain.doctor():
        mark = "ok  " if c.ok else "MISSING"
        print(f"{mark:8s} {c.name}: {c.detail}" + ("" if c.ok else f"\n         fix: {c.fix}"))
        bad += not c.ok
    return 0 if bad == 0 else 1


COMMANDS = {"setup": _cmd_setup, "run": _cmd_run, "post": _cmd_post, "study": _cmd_study, "sweep": _cmd_sweep,
            "build": _cmd_build, "doctor": _cmd_doctor}


def main(argv: list[str] | None = None) -> int:
    with stop_on_signals():  # restores the caller's handlers (tests call main in-process)
        return _main(argv)


def _main(argv: list[str] | None) -> int:
    try:
        a = _parser().parse_args(argv)
        return COMMANDS[a.command](a)
    except UserError as e:
        print(f"foamgran: error: {e}", file=sys.stderr)
        return 2
    except RunError as e:
        print(f"foamgran: run failed: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("foamgran: interrupted; logs and the last written results are kept", file=sys.stderr)
        return 130
    except Exception as e:  # an internal error still gets one line
        if os.environ.get("FOAMGRAN_DEBUG"):
            traceback.print_exc()
        print(f"foamgran: internal error: {type(e).__name__}: {e} (set FOAMGRAN_DEBUG=1 for details)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
