"""`foamgran run` for a vessel case set up with `--solver coupled`.

The coupled Newton solver runs in this process on the case's own grid. Viscous
chips: one Newton stage. Mohr-Coulomb: the stage at d0 = FIRST_D0 (it converges
from the slice balance's column), then, for a smaller d0, the steady branch
followed by its arclength down to the case's d0 (arclength.py), because no d0
continuation passes where the branch turns. Every converged state is written as
a time folder of the case (foam_fields.py), named by the Newton iterations so
far: the first stage's stays, each branch point replaces the one before. So a
run that is stopped keeps its last converged state, and the next `foamgran run`
goes on from it. The log (log.coupled) has the lines `foamgran post` reads from
granularTwoPhaseFoam's: per-iteration convergence, the stages, the port flows,
and the end marker; run.json is the OpenFOAM runs' (run_record.RunResult).
"""

from __future__ import annotations

import json
import math
import shutil
import time
import warnings
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TextIO

import numpy as np

from ..errors import UserError
from ..foamfiles import read_entry
from ..run_record import RUN_META, Progress, RunResult, keep_previous, write_run, written_times
from ..vessel.config import load_vessel_config, with_inlet_solid_pressure
from ..vessel.setup import CONFIG_COPY, COUPLED_FIRST_D0, PRESETS
from .arclength import BranchPoint, follow_branch
from .equations import Equations
from .foam_fields import FoamMesh, GridMatch, grid_match, read_mesh, read_state, write_time
from .grid import vessel_grid
from .newton import Controls, Monitor, StageResult, solve_stage
from .report import balance_of, continuity_errors, port_flows
from .sequencing import coarser_grid, prolong_r_s
from .start import initial_state, physics_for

SOLVER = "coupled"
LOG = f"log.{SOLVER}"
FIRST_D0 = COUPLED_FIRST_D0  # 1/s: the Mohr-Coulomb stage solved from the start
TOL = 1e-8  # rms of the scaled residual at which a state is converged
FIRST_STAGE_ITERATIONS = 200  # Newton iterations the first stage may take
# the first stage's Picard steps hand over to exact Newton below this residual
# (72x164, zones, without the slip: 47 iterations, 44 s, instead of 70, 67 s)
EXACT_BELOW = 1e-2
# Newton iterations the first stage may take from a coarser grid's r_s before it
# starts again from the column (sequencing.py: 72x164 from 36x82 takes 13, 36x82
# from 18x41 10-12, 54x123 from 27x61 12; where it did not converge, the Picard
# steps stopped after 18-44, at residuals of 0.95-3.8)
SEQUENCED_ITERATIONS = 30
# turning points the branch may pass before the run gives up on it (the iteration
# cap bounds it too): on 36x82 with --wall-cell-shear without-slip the branch
# snakes through four (two pairs, near d0 = 0.0105 and 0.0013) before it reaches 1e-5
MAX_FOLDS = 12
# the branch's points between the first stage and the case's d0 are converged to
# POINT_TOL (the last to TOL), and its steps (scaled unknowns) grow to DS_MAX. On
# 72x164 (zones, without the slip; CHORD_RATE 0.65): 1043 corrector iterations and
# 75 LUs instead of 1751 and 73 (1e-8, 3), to the same end state. At 1e-5, before
# the corrector refused far landings (arclength.JUMP_STEPS), the 36x82 default
# branch jumped to another one (P ~1e4 Pa). A larger cap (72x164, zones, without
# the slip: 902 corrector iterations at 12 against 1143 at 4.5) missed a turning
# point with the slip (72x164, zones: at 6 d0 rose past the second one without
# end; at 9 and 12 the corrector failed, at d0 = 3.2e-3 past the first and at
# 8.7e-4 by it), so it stays 4.5 (there: 1464 iterations, 280 s, four turning points)
POINT_TOL = 1e-6
DS_MAX = 4.5
# branch points are written at most this often (s), the first and the last always
WRITE_EVERY = 30.0
ETA_MEAN = {"linear": "arithmetic", "harmonic": "harmonic"}  # --eta-interpolation -> Physics.eta_mean


class _Log:
    """log.coupled, written line by line (flushed: a stopped run keeps it all)."""

    def __init__(self, fh: TextIO) -> None:
        self.fh = fh

    def __call__(self, line: str) -> None:
        self.fh.write(line + "\n")
        self.fh.flush()


def case_physics(case: Path, params: dict):
    """The vessel and the model constants of a set-up case (its own vessel.toml
    and foamgran.json parameters), at d0 = FIRST_D0 for Mohr-Coulomb."""
    cfg = load_vessel_config(case / CONFIG_COPY, warn=lambda m: None)
    if PRESETS[params["preset"]].eos_inlet:
        cfg = with_inlet_solid_pressure(cfg, None)
    viscous = params["rheology"] == "viscous"
    d0 = params["d0"] if viscous else max(FIRST_D0, params["d0"])
    ph = physics_for(cfg, params["phi"], params["phi_wall"], d0, params["nu_s"] if viscous else None)
    ph = replace(ph, smooth=params.get("regularisation") == "smooth",
                 eta_mean=ETA_MEAN[params.get("eta_interpolation") or "harmonic"],
                 wall_slip_in_delta=params.get("wall_cell_shear", "with-slip") == "with-slip")
    return cfg, ph


def _h_ref(case: Path) -> float:
    """The height of p_rgh's reference point (constant/twoPhaseProperties hRef)."""
    h = read_entry(case / "constant" / "twoPhaseProperties", "hRef")
    return float(h[1]) if h is not None else 0.0


def _latest_state(case: Path) -> tuple[int, dict] | None:
    """(iteration, saved state) of the newest written time that holds one."""
    for t in sorted(written_times(case), key=float, reverse=True):
        st = read_state(case / t)
        if st is not None:
            return int(float(t)), st
    return None


class _Writer:
    """Writes converged states as time folders and logs their port flows. A
    72x164 branch has ~120 points, and writing every one cost 17.7 s of a 243 s
    run (cProfile): they are offered (`offer`), and written when WRITE_EVERY
    seconds have passed since the last write; `flush` writes the one held back
    (a stopped or failed run keeps its last converged state)."""

    def __init__(self, case: Path, mesh: FoamMesh, gm: GridMatch, log: _Log) -> None:
        self.case, self.mesh, self.gm, self.log = case, mesh, gm, log
        self.h_ref = _h_ref(case)
        self.replaceable: str | None = None  # the branch point written last (replaced by the next)
        self.last_write: float | None = None  # time.monotonic() of the last branch point written
        self.pending: tuple[int, Equations, np.ndarray, str] | None = None

    def offer(self, it: int, eq: Equations, x: np.ndarray, kind: str) -> None:
        """A replaceable state: written if it is the first offered or WRITE_EVERY s
        have passed since the last was written, else held back until then or flush."""
        now = time.monotonic()
        if self.last_write is None or now - self.last_write >= WRITE_EVERY:
            self.write(it, eq, x, kind, keep=False)
            self.last_write = now
        else:
            self.pending = (it, eq, x.copy(), kind)

    def flush(self) -> None:
        if self.pending is not None:
            self.write(*self.pending, keep=False)

    def write(self, it: int, eq: Equations, x: np.ndarray, kind: str, keep: bool) -> None:
        self.pending = None
        name = str(it)
        write_time(self.case, name, eq, x, self.mesh, self.gm, self.h_ref, {"d0": eq.ph.d0, "kind": kind})
        if self.replaceable and self.replaceable != name:
            shutil.rmtree(self.case / self.replaceable, ignore_errors=True)
        self.replaceable = None if keep else name
        flows = port_flows(eq, x)
        mb = balance_of(flows, eq.ph.rho_s, eq.ph.rho_f)
        self.log(f"Written time {name}: {kind} state at d0 = {eq.ph.d0:.6g}; mass imbalance solid "
                 f"{mb['solid_imbalance']:.3e} liquid {mb['liquid_imbalance']:.3e}")
        self.log("Port flows (whole vessel, kg/s, positive = out of the vessel):")
        for port, f in flows.items():
            if port != "sources":
                self.log(f"Port {port}: solid {f['solid_kg_s']:.10g} liquid {f['liquid_kg_s']:.10g}")
        self.log(f"Port sources: solid 0 liquid {flows['sources']['liquid_kg_s']:.10g}")
        cont = continuity_errors(eq, x)  # the line post/vessel.py reads, as granularTwoPhaseFoam logs it
        self.log(f"Continuity error (sum |div| V / inflow): solid = {cont['solid']:.6g} liquid = {cont['liquid']:.6g}")


def _convergence(log: _Log, it: int, norm: float, d0: float) -> str:
    """The per-iteration lines (post/logs.py COUPLED_CONVERGENCE); the progress text."""
    log(f"Time = {it}")
    log(f"Convergence: residual = {norm:.4e} (d0 = {d0:.6g})")
    return f"d0 {d0:.3g}  |R| {norm:.2e}"


def run_coupled(case: Path, meta: dict, show_progress: bool = True):
    """Solve the case with the coupled solver; returns and records a run_record.RunResult."""
    params = meta["parameters"]
    cfg, ph = case_physics(case, params)
    target = float(params["d0"])
    mohr_coulomb = params["rheology"] == "MohrCoulomb"
    if mohr_coulomb and target < ph.d0 and not ph.smooth:
        raise UserError("foamgran.json: a coupled run below d0 = 0.1 needs the smooth regularisation; "
                        "set the case up again with --regularisation smooth")
    cap = int(params["max_iterations"])
    g = vessel_grid(cfg, int(params["nr"]), int(params["nz"]))
    eq = Equations(g, ph)
    poly = case / "constant" / "polyMesh"
    missing = [f for f in ("points", "faces", "owner", "neighbour", "boundary") if not (poly / f).is_file()]
    if missing:
        raise UserError(f"CASE: {poly} lacks {', '.join(missing)}; mesh it again with blockMesh, "
                        f"or set the case up again with `foamgran setup vessel ... --solver coupled --force`")
    mesh = read_mesh(case)
    try:
        gm = grid_match(mesh, g)
    except ValueError as e:
        raise UserError(f"CASE: {e}; set the case up again with `foamgran setup vessel ... --solver coupled`") from None
    logf = case / LOG
    keep_previous(logf)
    t0 = time.monotonic()
    resumed = _latest_state(case)
    start = resumed[0] if resumed else 0
    progress = Progress(f"{case.name} {SOLVER}", cap, start) if show_progress else None
    stages: list[list[float]] = []
    seen = {"it": start, "status": "", "detail": ""}
    with open(logf, "w") as fh, warnings.catch_warnings():
        # overflow in trial steps that the line search then refuses
        warnings.simplefilter("ignore", RuntimeWarning)
        log = _Log(fh)
        writer = _Writer(case, mesh, gm, log)
        log(f"foamgran coupled solver: grid {g.nr}x{g.nz}, {eq.lay.n} unknowns, {params['rheology']}, "
            f"d0 {target:g} 1/s, corner eta {ph.eta_mean} mean, tolerance {TOL:g} (rms of the scaled residual)")
        try:
            x, state_d0, first_it = _first_stage(eq, cfg, resumed, log, writer, progress, seen, cap)
            # a run that goes on keeps the first run's stages (the branch's start is
            # still the first stage's folder)
            stages += _previous_stages(case) if resumed else [[state_d0, 0]]
            if seen["status"] == "" and target < state_d0 * (1 - 1e-9):
                if not resumed:
                    stages.append([target, first_it])
                _branch(eq, x, state_d0, target, cfg.height, log, writer, progress, seen, cap)
            elif seen["status"] == "":
                seen["status"] = "converged"
        except KeyboardInterrupt:
            log(f"STOPPED at iteration {seen['it']}")
            for tmp in case.glob(".*.writing"):
                shutil.rmtree(tmp, ignore_errors=True)
            if progress:
                progress.done()
            res = RunResult("interrupted", False, seen["it"], time.monotonic() - t0, SOLVER, 1, LOG,
                            f"interrupted at iteration {seen['it']}; log {LOG} and last converged state "
                            f"{_latest_name(case)} kept", stages, [], start)
            write_run(case, res)
            raise
        if progress:
            progress.update(seen["it"], seen.get("conv", ""), force=True)
            progress.done()
        status, it = seen["status"], seen["it"]
        wall = time.monotonic() - t0
        since = f", from iteration {start}" if start else ""
        if status == "converged":
            log(f"CONVERGED in {it} iterations")
            msg = f"converged in {it} iterations ({wall:.1f} s{since})"
        else:
            log(f"NOT CONVERGED: {seen['detail']}")
            msg = (f"not converged after {it} iterations{since} ({seen['detail']}); last converged state "
                   f"{_latest_name(case)} kept")
    res = RunResult(status, status == "converged", it, wall, SOLVER, 1, LOG, msg, stages, [], start)
    write_run(case, res)
    return res


def _previous_stages(case: Path) -> list[list[float]]:
    """The stages of the run.json a run goes on from ([] if unreadable)."""
    try:
        return [[float(d0), int(it)] for d0, it in json.loads((case / RUN_META).read_text()).get("stages", [])]
    except (OSError, ValueError, TypeError):
        return []


def _latest_name(case: Path) -> str:
    last = _latest_state(case)
    return f"{last[0]} (d0 = {last[1]['d0']:.4g})" if last else "(none: nothing had converged)"


def _first_stage(eq: Equations, cfg, resumed, log: _Log, writer: _Writer, progress, seen: dict,
                 cap: int) -> tuple[np.ndarray, float, int]:
    """The stage at eq.ph.d0 (solve_first_stage), written as a time folder, or the saved state a
    run goes on from. Returns the state, its d0 and the iteration it converged at."""
    if resumed is not None:
        it, st = resumed
        log(f"Going on from time {it}: the {st['kind']} state at d0 = {st['d0']:.6g}")
        return np.asarray(st["x"]), float(st["d0"]), it
    ph = eq.ph
    wall_deg = 0.0 if ph.viscous_nu is not None else math.degrees(ph.phi_wall)
    log(f"Threshold continuation: d0 = {ph.d0:g}" if ph.viscous_nu is None else "Viscous chips: one Newton stage")

    def monitor(it: int, norm: float) -> None:
        seen["it"] = it
        seen["conv"] = _convergence(log, it, norm, ph.d0)
        if progress:
            progress.update(it, seen["conv"])

    xs, res = solve_first_stage(eq, cfg, wall_deg, cap, monitor, log)
    seen["it"] = res.iterations
    if res.converged:
        writer.write(res.iterations, eq, xs, "first-stage", keep=True)
    else:
        seen["status"], seen["detail"] = "not_converged", (
            f"the stage at d0 = {ph.d0:g} did not converge: rms residual {res.residual:.2e} after {res.iterations} "
            "iterations")
    return xs, ph.d0, res.iterations


def solve_first_stage(eq: Equations, cfg, wall_deg: float, cap: int, monitor: Monitor = None,
                      log: Callable[[str], None] = lambda line: None) -> tuple[np.ndarray, StageResult]:
    """The first stage on eq's grid: Mohr-Coulomb from the r_s of the same stage on
    the grid half as fine (sequencing.py; solved so in turn), where that converges
    within SEQUENCED_ITERATIONS; otherwise, and for viscous chips, from the slice
    balance's column, each attempt within FIRST_STAGE_ITERATIONS and all within cap.
    monitor(it, norm) sees this grid's iterations (None on the coarse grids, whose
    iterations the log gives); res.iterations counts this grid's, all attempts'."""
    ph = eq.ph
    floor = ph.r_loose + 1e-3  # r_s held above the loose limit from this start (newton.solve_continuation)
    x = initial_state(eq, cfg, wall_deg)
    picard = Controls(TOL, True, floor, exact_below=EXACT_BELOW)
    exact = Controls(TOL, False, floor)
    coarse = coarser_grid(cfg, eq.g) if ph.viscous_nu is None else None
    done = 0

    def shifted(by: int):
        return None if monitor is None else (lambda it, norm: monitor(by + it, norm))

    if coarse is not None:
        ec = Equations(coarse, ph)
        t0 = time.monotonic()
        xc, rc = solve_first_stage(ec, cfg, wall_deg, 2 * FIRST_STAGE_ITERATIONS, None, log)
        outcome = "converged" if rc.converged else "did not converge"
        log(f"Grid sequencing: the stage on {coarse.nr}x{coarse.nz} {outcome} "
            f"in {rc.iterations} iterations ({time.monotonic() - t0:.1f} s)")
        if rc.converged:
            start = x.copy()
            start[eq.lay.offsets[1] : eq.lay.offsets[2]] = np.maximum(prolong_r_s(ec, xc, eq), floor)
            xs, res = solve_stage(eq, start, picard, max_iter=min(SEQUENCED_ITERATIONS, cap), monitor=monitor)
            if not res.converged and res.residual < EXACT_BELOW and res.iterations < cap:
                # in the exact-Newton tail: go on from there, not from the column
                # (72x164, the pipe-radius zones, with the slip: at 30 iterations
                # 1.1e-3, five after 1.1e-2; from the column Picard stalled and
                # exact Newton took 53 more)
                log(f"From the {coarse.nr}x{coarse.nz} stage's r_s: residual {res.residual:.3e} after "
                    f"{res.iterations} iterations; exact Newton on from there")
                xs, more = solve_stage(eq, xs, exact,
                                       max_iter=min(SEQUENCED_ITERATIONS, cap - res.iterations),
                                       monitor=shifted(res.iterations))
                more.iterations += res.iterations
                res = more
            if res.converged:
                return xs, res
            done = res.iterations
            log(f"From the {coarse.nr}x{coarse.nz} stage's r_s the stage did not converge (residual {res.residual:.3e} "
                f"after {done} iterations); from the column")
    if done and done >= cap:
        return xs, res

    # Picard in the rheology, as newton.solve_continuation's first stage; where that
    # stalls, exact Newton from the same start. Neither converges every case the
    # other does (measured: 72x164 with fixed source zones stalls with Picard and
    # takes 19 exact iterations, 36x82 with them and the wall cells' shear without
    # the slip 20; 18x41 without the zones converges with Picard and stalls exact)
    xs, res = solve_stage(eq, x, picard, max_iter=min(FIRST_STAGE_ITERATIONS, cap - done), monitor=shifted(done))
    done += res.iterations
    if not res.converged and done < cap:
        log(f"The Picard steps stalled at residual {res.residual:.3e} after {res.iterations} iterations; "
            f"exact Newton from the start")
        xs, res = solve_stage(eq, x, exact, max_iter=min(FIRST_STAGE_ITERATIONS, cap - done),
                              monitor=shifted(done))
        done += res.iterations
    res.iterations = done
    return xs, res


def _branch(eq: Equations, x: np.ndarray, d0_from: float, target: float, height: float, log: _Log, writer: _Writer,
            progress, seen: dict, cap: int) -> None:
    """Follow the steady branch from the converged state x at d0_from to target."""
    e = eq.with_physics(replace(eq.ph, d0=d0_from))
    log(f"Threshold continuation: d0 = {target:g} (arclength along the steady branch from d0 = {d0_from:g})")
    count = {"it": seen["it"]}

    def on_point(p: BranchPoint, xs: np.ndarray) -> bool:
        count["it"] += max(p.iterations, 1)
        seen["it"] = count["it"]
        ep = e.with_physics(replace(e.ph, d0=p.d0))
        norm = float(np.linalg.norm(ep.residual(xs)) / math.sqrt(xs.size))
        seen["conv"] = _convergence(log, count["it"], norm, p.d0)
        log(f"Branch point: d0 = {p.d0:.6g} r_s min {p.r_s_min:.4f} loose cells {len(p.loose)}")
        landed = abs(p.d0 / target - 1) < 1e-9
        if landed:
            writer.write(count["it"], ep, xs, "converged", keep=True)
        else:
            writer.offer(count["it"], ep, xs, "branch-point")
        if progress:
            progress.update(count["it"], seen["conv"])
        return count["it"] < cap

    try:
        br = follow_branch(e, x, height, d0_stop=target, max_steps=cap, tol=TOL, point_tol=POINT_TOL, ds_max=DS_MAX,
                           on_point=on_point, max_folds=MAX_FOLDS)
    finally:  # stopped, failed or not: the last converged branch point is on disk
        writer.flush()
    restarts = f", {br.restarts} steps again from the tangent" if br.restarts else ""
    log(f"Branch: {len(br.points) - 1} points, {len(br.folds)} turning points, {br.factorizations} Jacobian "
        f"LUs{restarts}, "
        f"{br.seconds:.0f} s ({br.ended})")
    if br.ended == "d0 reached":
        seen["status"] = "converged"
    else:
        last = br.points[-1].d0
        why = {"stopped by the caller": f"the iteration cap {cap} was reached"}.get(br.ended, br.ended)
        seen["status"], seen["detail"] = "not_converged", f"the branch reached d0 = {last:.4g} of {target:g}: {why}"
