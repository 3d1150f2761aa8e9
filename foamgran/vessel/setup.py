"""`foamgran setup vessel`: case file + preset + grid -> a meshed case, atomically.

Everything (config, preset, angles, grid against the ports) is validated before a
file is written; the case is built in a hidden sibling folder and renamed into
place (foamgran.casefiles.create_case).

Presets (docs/design.md 3.4):
  paper-case2  viscous chips (nu_s = 1e-3 m^2/s); inlet solid pressure from the EOS,
               whatever the file says; granularTwoPhaseFoam's Newton algorithm unless
               --algorithm simple;
  paper-case3  Mohr-Coulomb chips, phi = 45 deg unless --phi; inlet solid pressure
               as in the file (default file: Table 1's 5000 Pa).
"""

from __future__ import annotations

import re
import sys
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from .. import toolchain
from ..casefiles import check_settings, create_case, render_tree, run_utility
from ..errors import UserError
from ..params import (
    WALL_CELL_SHEARS,
    friction_angles,
    parse_choice,
    parse_count,
    parse_eta_interpolation,
    parse_float,
    parse_petsc_options,
    parse_regularisation,
    parse_wall_cell_shear,
    require_positive,
)
from ..paths import TEMPLATES_DIR
from .config import DEFAULT_CONFIG, load_vessel_config, read_config_text, with_inlet_solid_pressure
from .initial import MappedStart, continuation_start, map_fields, mapped_start
from .mesh import vessel_mesh_context
from .model import VesselConfig
from .solver_values import solver_template_values

SOLVER = "granularTwoPhaseFoam"
# --solver: OpenFOAM's solver (default) or foamgran.coupled's Newton solver, on the same case files
SOLVERS = (SOLVER, "coupled")
# granularTwoPhaseFoam's steady algorithm (system/fvSolution `algorithm`): the SIMPLE outer
# iteration, or Newton on PETSc (granularNewton's vesselNewtonSystem)
ALGORITHMS = ("simple", "newton")
ALGORITHM_WORDS = {"simple": "SIMPLE", "newton": "Newton"}
# Why each number below is what it is: docs/notebook/2026-12-23-vessel-setup-constants.md
COUPLED_MAX_ITERATIONS = 5000  # Newton iterations, all stages: ~20x what 18x41 case 3 takes (~230)
COUPLED_CONVERGED_GRID = (36, 82)  # finest coupled case 3 converged without source zones; finer: a note
# smallest d0 the Newton algorithm's continuation has converged at on case 3 (18x41, 2026-12-24)
NEWTON_MC_REACHED_D0 = 7.4e-3  # 1/s, on 18x41 (1.2e-3 on 36x82)
COUPLED_FIRST_D0 = 0.1  # 1/s: coupled case 3's first stage; a smaller d0 follows by arclength (folds)
DEFAULT_GRID = (36, 82)
NU_S = 1e-3  # case 2 solid kinematic viscosity [m^2/s] (paper)
D0 = 1e-5  # Mohr-Coulomb threshold rate [1/s], as for the channel
MAX_ITERATIONS = 20000  # default iteration cap
# Mohr-Coulomb below D0_CONTINUATION_FROM runs a continuation in d0: from the start only d0 >= 0.1 1/s
# converges (validation/vessel_case3_d0.txt)
D0_CONTINUATION_FROM = 0.1  # 1/s
D0_CONTINUATION_FACTOR = 100  # d0 / 100 per stage: 40 % fewer iterations than / 10 on 18x41
# the stages before the last are only a start for the next: unrelaxed (2.4x fewer iterations on 18x41);
# the last keeps the template's relaxation, without which it circles
D0_CONTINUATION_RELAX_U = 1.0
D0_CONTINUATION_RELAX_ALPHA = 1.0
MC_MAX_ITERATIONS = 200000  # cap for paper-case3: all the continuation stages
# finest grid on which the continuation below D0_CONTINUATION_FROM has met its criterion; finer: a note
MC_CONVERGED_GRID = (18, 41)
CONFIG_COPY = "vessel.toml"  # the case file, kept in the case for the record


@dataclass(frozen=True)
class Preset:
    rheology: str  # solver_src rheology name
    phi: float  # default angle of internal friction [deg]
    eos_inlet: bool  # True: inlet P from the EOS, overriding the file
    numerics: tuple[tuple[str, Any], ...] = ()  # template variables (templates/vessel/README.md)
    max_iterations: int = MAX_ITERATIONS  # default iteration cap
    algorithm: str = "simple"  # granularTwoPhaseFoam's default algorithm (ALGORITHMS), without --algorithm


# Mohr-Coulomb: solid continuity as a bed-stress correction (the r_s transport packs the bed into a
# jam), with small r_s steps for the first iterations
MOHR_COULOMB_NUMERICS = (
    ("bed_stress_correction", "yes"),
    ("startup_iterations", 1000),
    ("startup_relax_alpha", 0.1),
    ("startup_max_delta_alpha", 0.01),
    ("relax_alpha", 0.3),
    ("max_delta_alpha", 0.05),
    ("solver_rel_tol", "1e-4"),
    # the inflow cells carry the imposed inlet load: else the level of P depends on the initial r_s
    ("inlet_load", "yes"),
    # a last stage caught in a two-iteration cycle gets a smaller momentum relaxation (phi = 20 deg;
    # docs/notebook/2026-12-18-two-iteration-cycle-300-krylov.md)
    ("damping", "cycleDamping"),
    ("cycle_damping_window", 200),
)

# Viscous: r_s relaxed 0.1, not the template's 0.3 (at 0.3 72x164 oscillates below inlet 1); Anderson
# mixing from iteration 100 with 10x tighter change tolerances (a third of the iterations on 72x164,
# nearer the fixed point: benchmarks/vessel_case2_grids.txt)
VISCOUS_NUMERICS = (
    # the level of P from the inflow's load after 100 iterations: else the answer depends on the start
    ("inlet_load", "yes"),
    ("startup_iterations", 100),
    ("relax_alpha", 0.1),
    ("accelerator", "anderson"),
    ("anderson_depth", 5),
    ("anderson_after", 100),
    ("tol_P", "1e-6"), ("tol_p", "1e-6"), ("tol_alpha", "1e-7"), ("tol_U", "1e-6"),
)

# paper-case2 runs on Newton: 8 / 8 / 10 Newton steps on 18x41 / 36x82 / 72x164, mid-radius P within
# -0.12 / -0.01 / -0.02 % of SIMPLE's, 1.0 / 2.6 / 12.7 s against SIMPLE's 1.4 / 4.2 / 51.4 s
# (benchmarks/vessel_case2_grids.txt, 2026-12-24 fifth). paper-case3 stays on SIMPLE: Newton's
# branch stops near d0 = 7.4e-3 1/s (NEWTON_MC_REACHED_D0)
PRESETS = {
    "paper-case2": Preset(rheology="viscous", phi=45.0, eos_inlet=True, numerics=VISCOUS_NUMERICS,
                          algorithm="newton"),
    "paper-case3": Preset(rheology="MohrCoulomb", phi=45.0, eos_inlet=False, numerics=MOHR_COULOMB_NUMERICS,
                          max_iterations=MC_MAX_ITERATIONS),
}


@dataclass(frozen=True)
class VesselSpec:
    preset: str
    rheology: str
    phi: float  # deg (used by Mohr-Coulomb)
    phi_wall: float  # deg
    nu_s: float  # m^2/s (used by viscous)
    d0: float  # 1/s
    max_iterations: int  # iteration cap of the run
    nr: int
    nz: int
    config: VesselConfig
    config_file: Path  # where the vessel was read from
    regularisation: str = "max"  # of the Mohr-Coulomb threshold: max (the paper's) | smooth
    map_from: MappedStart | None = None  # the fields it starts from (--map-from), else the uniform start
    eta_interpolation: str = "linear"  # of r_s eta to the faces in the solid Laplacian: linear | harmonic
    solver: str = SOLVER  # granularTwoPhaseFoam | coupled (SOLVERS)
    wall_cell_shear: str = WALL_CELL_SHEARS[0]  # coupled: with-slip | without-slip (params.WALL_CELL_SHEARS)
    algorithm: str = "simple"  # granularTwoPhaseFoam: simple | newton (ALGORITHMS)
    petsc: tuple[tuple[str, str], ...] = ()  # PETSc options of the Newton solve (--petsc), without the '-'

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["config_file"] = str(self.config_file)
        d["map_from"] = self.map_from.to_dict() if self.map_from else None
        return d


def parse_grid(text: str | None) -> tuple[int, int]:
    """'36x82' -> (36, 82); None = the default grid."""
    if text is None:
        return DEFAULT_GRID
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", str(text))
    if not m:
        raise UserError(f"--grid: '{text}' is not of the form NRxNZ; give radial x axial cells, e.g. --grid 36x82")
    return int(m.group(1)), int(m.group(2))


def vessel_spec_from_args(
    preset: str = "paper-case3",
    *,
    phi: str | float | None = None,
    phi_wall: str | float | None = None,
    grid: str | None = None,
    config: Path | None = None,
    d0: str | float | None = None,
    max_iterations: str | int | None = None,
    regularisation: str | None = None,
    map_from: Path | None = None,
    eta_interpolation: str | None = None,
    solver: str | None = None,
    wall_cell_shear: str | None = None,
    algorithm: str | None = None,
    petsc: list[str] | None = None,
) -> VesselSpec:
    """Validated spec from CLI values (None = default); UserError names the flag or field.
    Without `algorithm` the preset's (Preset.algorithm: newton for paper-case2,
    simple for paper-case3), and simple with the coupled solver.
    For a Mohr-Coulomb case the coupled solver's and the Newton algorithm's defaults
    differ: the smooth regularisation (their arclength needs a Jacobian without the
    kink of max) and the harmonic mean of eta (with the linear one the branch folds
    sooner; docs/design.md 3.6, decision 13, and
    docs/notebook/2026-12-18-steady-branch-arclength.md,
    docs/notebook/2026-12-24-newton-arclength.md)."""
    if preset not in PRESETS:
        raise UserError(f"--preset: '{preset}' is not a preset; use one of: {', '.join(PRESETS)}")
    p = PRESETS[preset]
    given = {"--phi": phi, "--phi-wall": phi_wall, "--d0": d0, "--regularisation": regularisation,
             "--eta-interpolation": eta_interpolation, "--wall-cell-shear": wall_cell_shear}
    if p.rheology != "MohrCoulomb" and any(v is not None for v in given.values()):
        flag = next(k for k, v in given.items() if v is not None)
        raise UserError(f"{flag}: {preset} is viscous and takes no Mohr-Coulomb parameter; drop {flag} or use --preset "
                        "paper-case3")
    ph, pw = friction_angles(phi, phi_wall, p.phi)
    dd = D0 if d0 is None else parse_float("--d0", d0, "the threshold rate in 1/s, e.g. 1e-5")
    require_positive("--d0", dd, "the threshold rate in 1/s, e.g. 1e-5")
    slv = parse_choice("--solver", solver, SOLVERS, "a solver", " or ".join(SOLVERS))
    coupled = slv == "coupled"
    # without --algorithm the preset's; a coupled case keeps "simple" (the coupled solver ignores it)
    default_alg = "simple" if coupled else p.algorithm
    alg = parse_choice("--algorithm", default_alg if algorithm is None else algorithm, ALGORITHMS, "an algorithm",
                       " or ".join(ALGORITHMS))
    # the coupled solver and the Newton algorithm follow case 3's branch by arclength
    mc_branch = (coupled or alg == "newton") and p.rheology == "MohrCoulomb"
    reg = parse_regularisation("--regularisation",
                               "smooth" if mc_branch and regularisation is None else regularisation)
    eta_int = parse_eta_interpolation("--eta-interpolation",
                                      "harmonic" if mc_branch and eta_interpolation is None else eta_interpolation)
    shear = parse_wall_cell_shear("--wall-cell-shear", wall_cell_shear)
    opts = parse_petsc_options("--petsc", petsc)
    if opts and (alg != "newton" or coupled):
        raise UserError("--petsc: PETSc options are for granularTwoPhaseFoam's Newton algorithm; add --algorithm "
                        "newton (and drop --solver coupled)")
    if coupled and alg != "simple":
        raise UserError("--algorithm: the coupled solver has its own Newton method; drop --algorithm or use "
                        "--solver granularTwoPhaseFoam")
    if coupled:
        _check_coupled(p.rheology, dd, reg, map_from)
    elif wall_cell_shear is not None:
        raise UserError("--wall-cell-shear: only the coupled solver has this choice; add --solver coupled "
                        "or drop --wall-cell-shear")
    default_cap = COUPLED_MAX_ITERATIONS if coupled else p.max_iterations
    cap = (default_cap if max_iterations is None
           else parse_count("--max-iterations", max_iterations, "the iteration cap, e.g. 5000"))
    nr, nz = parse_grid(grid)
    # Warnings (e.g. side-flow imbalance) wait until the input is known good,
    # so that bad input still gets exactly one line
    warnings: list[str] = []
    cfg = load_vessel_config(config, warn=warnings.append)
    if coupled and cfg.azimuthal_cells > 1:
        raise UserError("vessel.azimuthal_cells: the coupled solver works on the axisymmetric wedge only; "
                        "set azimuthal_cells = 1 in the case file or use --solver granularTwoPhaseFoam")
    if p.eos_inlet:
        cfg = with_inlet_solid_pressure(cfg, None)
    vessel_mesh_context(cfg, nr, nz)  # refuses a grid too coarse for the ports
    start = mapped_start(map_from, cfg.to_dict()) if map_from is not None else None
    note = (coupled_grid_note(p.rheology, nr, nz, _zoned(cfg)) if coupled
            else newton_note(p.rheology, dd) if alg == "newton"
            else fine_grid_note(p.rheology, dd, nr, nz, cap))
    notes = [n for n in (note, mapped_newton_note(alg, start)) if n]
    for w in warnings + notes:
        print(w, file=sys.stderr)
    return VesselSpec(preset, p.rheology, ph, pw, NU_S, dd, cap, nr, nz, cfg, config or DEFAULT_CONFIG, reg, start,
                      eta_int,
                      slv, shear, alg, opts)


def _zoned(cfg: VesselConfig) -> bool:
    """Inlets 1 and 2 both have a fixed source zone (zone_radius and zone_height)."""
    return all(s.zone_radius is not None and s.zone_height is not None for s in (cfg.ports.inlet1, cfg.ports.inlet2))


def _check_coupled(rheology: str, d0: float, regularisation: str, map_from: Path | None) -> None:
    """What the coupled solver cannot do (UserError names the flag)."""
    if map_from is not None:
        raise UserError("--map-from: the coupled solver starts from the slice balance's column; "
                        "drop --map-from or use --solver granularTwoPhaseFoam")
    if rheology == "MohrCoulomb" and d0 < COUPLED_FIRST_D0 and regularisation != "smooth":
        raise UserError(f"--regularisation: the coupled solver follows the branch below d0 = {COUPLED_FIRST_D0:g} 1/s "
                        "with the smooth form only (max has a kink where its Jacobian jumps); drop --regularisation "
                        "or give smooth")


def coupled_grid_note(rheology: str, nr: int, nz: int, zoned: bool = False) -> str | None:
    """One line for a coupled Mohr-Coulomb set-up finer than COUPLED_CONVERGED_GRID
    without fixed source zones for inlets 1 and 2, which its first stage has
    converged with on 72x164 (docs/results.md, "Vessel case 3 speed"); None otherwise."""
    gr, gz = COUPLED_CONVERGED_GRID
    if rheology != "MohrCoulomb" or nr * nz <= gr * gz or zoned:
        return None
    s = load_vessel_config(None, warn=lambda m: None).ports.inlet1  # the default file's zone
    return (f"note: above {gr}x{gz} the coupled solver's first stage (d0 = 0.1 1/s) has converged only with "
            f"fixed source zones for inlets 1 and 2 (the one-layer sources loosen the chips to the loose limit); "
            f"on {nr}x{nz} without them expect the run to end not converged; to fix it, add the default case "
            f"file's zone_radius = {s.zone_radius:g} and zone_height = {s.zone_height:g} under [ports.inlet1] "
            f"and [ports.inlet2] of the --config file (docs/results.md, \"Source loosening\")")


def fine_grid_note(rheology: str, d0: float, nr: int, nz: int, cap: int) -> str | None:
    """One line for a Mohr-Coulomb continuation on a grid finer than any on
    which it has been seen to converge; None otherwise."""
    gr, gz = MC_CONVERGED_GRID
    if rheology != "MohrCoulomb" or d0 >= D0_CONTINUATION_FROM or nr * nz <= gr * gz:
        return None
    return (f"note: a Mohr-Coulomb vessel below d0 = {D0_CONTINUATION_FROM:g} 1/s has met its criterion only on "
            f"grids up to {gr}x{gz}; on {nr}x{nz} expect the run to stop unconverged at its cap "
            f"of {cap} iterations, with each converged d0 stage kept (post: summary.json 'stages'); "
            f"--solver coupled reaches d0 = 1e-5 up to 72x164 (docs/results.md, \"Vessel case 3 speed\")")


def newton_note(rheology: str, d0: float) -> str | None:
    """One line for a Mohr-Coulomb vessel on the Newton algorithm, whose d0
    continuation has not reached the paper's d0 (None for a viscous one)."""
    if rheology != "MohrCoulomb" or d0 >= NEWTON_MC_REACHED_D0:
        return None
    return (f"note: the Newton algorithm's continuation of a Mohr-Coulomb vessel has not reached "
            f"d0 = {d0:g} 1/s yet: its branch gets to {NEWTON_MC_REACHED_D0:g} 1/s on 18x41 and to 1.2e-3 on "
            f"36x82, and the run ends DIVERGED there, the last branch point kept; for this d0 use --solver "
            f"coupled (docs/results.md, \"Vessel on Newton\")")


def mapped_newton_note(algorithm: str, start: MappedStart | None) -> str | None:
    """One line for a Newton run from mapped fields (--map-from), which has
    failed in its first step where the uniform start converges; None otherwise."""
    if algorithm != "newton" or start is None:
        return None
    return ("note: Newton from fields mapped onto another grid starts far from its answer (case 2, 18x41 "
            "onto 36x82: a residual of 99, against 46 from the uniform start) and has failed in its first step "
            "(DIVERGED) from a Newton run's fields; from the uniform start case 2 converges in 8-10 steps on "
            "every grid: drop --map-from (docs/cli.md, --map-from)")


def template_context(spec: VesselSpec) -> dict[str, Any]:
    """jinja2 variables for the whole of templates/vessel (without the build paths)."""
    ctx = vessel_mesh_context(spec.config, spec.nr, spec.nz)
    physics = {"rheology": spec.rheology, "phi": spec.phi, "phi_wall": spec.phi_wall, "nu_s": spec.nu_s, "d0": spec.d0,
               "regularisation": spec.regularisation, "max_iterations": spec.max_iterations,
               "eta_interpolation": spec.eta_interpolation, "solver": spec.solver,
               "algorithm_word": ALGORITHM_WORDS[spec.algorithm], "petsc": spec.petsc}
    if spec.eta_interpolation == "harmonic":
        # the harmonic mean divides by eta, which is 0 in loose cells: a floor of
        # the liquor's viscosity (the loose chips are at least as viscous as it)
        physics["eta_min"] = spec.config.mu
    return (ctx | solver_template_values(spec.config, ctx) | physics | dict(PRESETS[spec.preset].numerics)
            | threshold_continuation(spec))


def threshold_continuation(spec: VesselSpec) -> dict[str, float]:
    """Template values of the d0 continuation: on for a Mohr-Coulomb d0 below
    D0_CONTINUATION_FROM, off (from = 0) otherwise; from a mapped state
    (--map-from) it starts at that state's stage."""
    on = spec.rheology == "MohrCoulomb" and spec.d0 < D0_CONTINUATION_FROM
    start = spec.map_from
    d0_from = continuation_start(D0_CONTINUATION_FROM if on else 0, spec.d0, start.d0 if start else None)
    return {"d0_continuation_from": d0_from,
            "d0_continuation_factor": D0_CONTINUATION_FACTOR,
            "d0_continuation_relax_U": D0_CONTINUATION_RELAX_U,
            "d0_continuation_relax_alpha": D0_CONTINUATION_RELAX_ALPHA}


def setup_vessel(case: Path, spec: VesselSpec, force: bool = False) -> Path:
    """Render, mesh (and with spec.map_from, map the start fields into) the case
    of `spec` (vessel_spec_from_args) at `case`; an existing case only with force."""
    start = spec.map_from
    toolchain.require_runtime()
    build = toolchain.require_build()
    env = toolchain.run_env(build)
    ctx = template_context(spec) | {"appbin": str(build.appbin), "libbin": str(build.libbin)}
    config_text = read_config_text(spec.config_file)

    def fill(tmp: Path) -> None:
        render_tree(TEMPLATES_DIR / "vessel", tmp, ctx)
        (tmp / CONFIG_COPY).write_text(config_text)
        run_utility(["blockMesh"], tmp, env, "log.blockMesh")
        run_utility(["topoSet"], tmp, env, "log.topoSet")
        if start is not None:
            map_fields(tmp, start, env)
        if spec.algorithm == "newton":
            check_settings(tmp, env, SOLVER)

    meta = {
        "kind": "vessel",
        "solver": spec.solver,
        "parameters": spec.to_dict() | {"ports": ctx["ports"], "grid": ctx["mesh"]["grid"],
                                        "d0_continuation_from": ctx["d0_continuation_from"]},
    }
    return create_case(case, force, fill, meta)
