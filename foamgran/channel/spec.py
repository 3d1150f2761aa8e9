"""Channel case parameters: defaults are the paper's case 1 (D = 2 m, H = 12 m)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

from ..errors import UserError
from ..params import (
    friction_angles,
    parse_cells,
    parse_choice,
    parse_float,
    parse_petsc_options,
    parse_regularisation,
    require_positive,
)

# Coarsest grid that still has a plug core between the two wall cells and
# resolves the Janssen length D/(2 sin phi) along the height.
MIN_NX, MIN_NY = 4, 12
MAX_CELLS = 2_000_000
# The steady algorithm of granularSimpleFoam (system/fvSolution `algorithm`):
# SIMPLE iterations, or Newton on PETSc (with a continuation in d0)
ALGORITHMS = ("simple", "newton")
ALGORITHM_WORDS = {"simple": "SIMPLE", "newton": "Newton"}


@dataclass(frozen=True)
class ChannelSpec:
    width: float = 2.0  # D [m]
    height: float = 12.0  # H [m]
    phi: float = 30.0  # angle of internal friction [deg]
    phi_wall: float = 30.0  # wall friction angle [deg], <= phi
    nx: int = 48  # cells across
    ny: int = 144  # cells along the height
    outflow_velocity: float = 1e-3  # bulk velocity at the bottom [m/s]
    d0: float = 1e-5  # Mohr-Coulomb threshold rate [1/s]
    regularisation: str = "max"  # of the threshold: max (the paper's) | smooth
    algorithm: str = "simple"  # simple | newton
    # PETSc options of the Newton algorithm, (name without '-', value or "")
    petsc: tuple[tuple[str, str], ...] = ()
    rho: float = 1132.4  # bulk density [kg/m^3]
    # Numerics (not on the CLI): SIMPLE relaxation and stopping rule
    max_iterations: int = 20000
    tol_P: float = 1e-6  # max|dP|/max|P| per iteration
    tol_U: float = 1e-6  # max|dU|/U_outflow per iteration
    relax_P: float = 0.2
    relax_U: float = 0.8
    # eta = P sin(phi)/Delta is a stiff Picard fixed point: at 0.5 some grids
    # (8x48, 16x48) oscillate forever; 0.1 converged on every grid tried
    relax_eta: float = 0.1
    kind: str = field(default="channel", init=False)

    def to_dict(self) -> dict:
        return asdict(self)


def channel_spec_from_args(
    *,
    width: str | float | None = None,
    height: str | float | None = None,
    phi: str | float | None = None,
    phi_wall: str | float | None = None,
    cells: str | None = None,
    outflow_velocity: str | float | None = None,
    d0: str | float | None = None,
    regularisation: str | None = None,
    algorithm: str | None = None,
    petsc: list[str] | None = None,
    **numerics: float,
) -> ChannelSpec:
    """Validated spec from CLI strings (None = default); UserError names the flag."""
    base = ChannelSpec()
    w = base.width if width is None else parse_float("--width", width, "the channel width in metres, e.g. 2")
    h = base.height if height is None else parse_float("--height", height, "the channel height in metres, e.g. 12")
    require_positive("--width", w, "the channel width in metres, e.g. 2")
    require_positive("--height", h, "the channel height in metres, e.g. 12")
    ph, pw = friction_angles(phi, phi_wall, base.phi)
    nx, ny = (base.nx, base.ny) if cells is None else parse_cells("--cells", cells)
    if nx < MIN_NX or ny < MIN_NY:
        raise UserError(
            f"--cells: {nx}x{ny} is too coarse; give at least {MIN_NX}x{MIN_NY} "
            f"(e.g. --cells 24x72)"
        )
    if nx * ny > MAX_CELLS:
        raise UserError(f"--cells: {nx}x{ny} has more than {MAX_CELLS} cells; give a coarser grid")
    v = base.outflow_velocity if outflow_velocity is None else parse_float(
        "--outflow-velocity", outflow_velocity, "the bottom bulk velocity in m/s, e.g. 0.001")
    require_positive("--outflow-velocity", v, "the bottom bulk velocity in m/s, e.g. 0.001")
    dd = base.d0 if d0 is None else parse_float("--d0", d0, "the threshold rate in 1/s, e.g. 1e-5")
    require_positive("--d0", dd, "the threshold rate in 1/s, e.g. 1e-5")
    alg = parse_choice("--algorithm", algorithm, ALGORITHMS, "an algorithm",
                       "simple (SIMPLE iterations, the default) or newton (Newton on PETSc)")
    opts = parse_petsc_options("--petsc", petsc)
    if opts and alg != "newton":
        raise UserError("--petsc: PETSc options are for the Newton algorithm; add --algorithm newton")
    return ChannelSpec(
        width=w, height=h, phi=ph, phi_wall=pw, nx=nx, ny=ny,
        outflow_velocity=v, d0=dd, regularisation=parse_regularisation("--regularisation", regularisation),
        algorithm=alg,
        petsc=opts,
        **numerics,
    )


def template_context(spec: ChannelSpec) -> dict:
    """jinja2 variables for templates/channel."""
    ctx = spec.to_dict()
    # One cell thick in z; the thickness only scales the (unit-free) 2-D result
    ctx["thickness"] = round(spec.width / spec.nx, 12)
    ctx["rheology"] = "MohrCoulomb"
    ctx["nu"] = 1e-3
    ctx["write_interval"] = 500
    ctx["algorithm_word"] = ALGORITHM_WORDS[spec.algorithm]
    return ctx
