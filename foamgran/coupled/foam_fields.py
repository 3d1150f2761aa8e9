"""A coupled solution written as an OpenFOAM time folder of the case's own mesh.

The coupled solver's MAC grid is the OpenFOAM mesh's cells (grid.py), so every
OpenFOAM cell is one (k, i) of the grid; the match is made by cell centre, read
from the polyMesh that blockMesh wrote (read, and the fields written, through
foamgran.foamfiles). Written (what granularTwoPhaseFoam
writes and post, foamToVTK and liquorPath read): alpha.solid, P, p_rgh, p,
U.solid and U.liquid at cell centres (face velocities averaged to the centre;
the imposed superficial liquid velocities at the screens and inlet 3 divided by
r_f first) and phi.liquid, the liquid's phase-velocity flux through every face,
which liquorPath transports. The cell fields' patch values are the adjacent
cells' (type calculated): the coupled unknowns live on the grid's faces, not on
OpenFOAM's boundary faces, and nothing downstream reads the patch values.
The whole state vector goes with it (uniform/coupled.npz) so that a run can go on.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..foamfiles import read_boundary, read_list, write_dictionary, write_field
from .equations import Equations, G, fields
from .grid import INLET3, SCREEN, Grid

STATE_FILE = "coupled.npz"
CONSTRAINT_TYPES = ("wedge", "empty")
# dimension sets [kg m s K mol A cd]
DIMLESS = (0, 0, 0, 0, 0, 0, 0)
PRESSURE = (1, -1, -2, 0, 0, 0, 0)
VELOCITY = (0, 1, -1, 0, 0, 0, 0)
FLUX = (0, 3, -1, 0, 0, 0, 0)


@dataclass(frozen=True)
class Patch:
    name: str
    kind: str  # the polyMesh boundary type: patch, wall, wedge, empty, ...
    start: int
    size: int


@dataclass(frozen=True)
class FoamMesh:
    """What is needed of an OpenFOAM mesh to write fields on it."""

    owner: np.ndarray  # (n_faces,)
    neighbour: np.ndarray  # (n_internal,)
    face_centres: np.ndarray  # (n_faces, 3)
    face_areas: np.ndarray  # (n_faces, 3) area vectors, owner -> neighbour (outward on patches)
    cell_centres: np.ndarray  # (n_cells, 3), the mean of the cell's face centres
    patches: tuple[Patch, ...]

    @property
    def n_cells(self) -> int:
        return len(self.cell_centres)


def read_mesh(case: Path) -> FoamMesh:
    poly = case / "constant" / "polyMesh"
    pts = np.asarray(read_list(poly / "points"), dtype=float)
    faces = [np.asarray(f, dtype=np.int64) for f in read_list(poly / "faces")]
    owner = np.asarray(read_list(poly / "owner"), dtype=np.int64)
    neighbour = np.asarray(read_list(poly / "neighbour"), dtype=np.int64)
    centres = np.empty((len(faces), 3))
    areas = np.empty((len(faces), 3))
    sizes = np.array([len(f) for f in faces])
    for size in np.unique(sizes):  # the faces of one vertex count at once
        js = np.nonzero(sizes == size)[0]
        v = pts[np.array([faces[j] for j in js])]  # (faces, vertices, 3)
        c = v.mean(axis=1)
        # area vector of the polygon by a fan of triangles about its vertex mean
        areas[js] = 0.5 * np.cross(v - c[:, None], np.roll(v, -1, axis=1) - c[:, None]).sum(axis=1)
        centres[js] = c
    n_cells = int(max(owner.max(), neighbour.max() if neighbour.size else 0)) + 1
    acc = np.zeros((n_cells, 3))
    cnt = np.zeros(n_cells)
    np.add.at(acc, owner, centres)
    np.add.at(cnt, owner, 1)
    np.add.at(acc, neighbour, centres[: len(neighbour)])
    np.add.at(cnt, neighbour, 1)
    patches = tuple(Patch(name, str(d["type"]), int(d["startFace"]), int(d["nFaces"]))
                    for name, d in read_boundary(poly / "boundary"))
    return FoamMesh(owner, neighbour, centres, areas, acc / cnt[:, None], patches)


@dataclass(frozen=True)
class GridMatch:
    """Where each OpenFOAM cell and face sits on the coupled grid (grid_match)."""

    k: np.ndarray  # (n_cells,) cell row of each OpenFOAM cell
    i: np.ndarray  # (n_cells,) cell column
    radial: np.ndarray  # (n_faces,) bool: faces normal to r
    radial_k: np.ndarray  # row of each radial face
    radial_i: np.ndarray  # radial face index (at r = rf[i])
    axial: np.ndarray  # (n_faces,) bool: faces normal to y
    axial_k: np.ndarray  # axial face index (at y = yf[k])
    axial_i: np.ndarray  # column of each axial face


def grid_match(mesh: FoamMesh, g: Grid) -> GridMatch:
    """Every OpenFOAM cell and face of the mesh on the coupled grid, by nearest
    centre (once per run: neither changes); ValueError if the two do not
    describe the same cells. The wedge and axis faces are neither radial nor axial."""
    c = mesh.cell_centres
    k = np.abs(c[:, 1][:, None] - g.yc[None, :]).argmin(axis=1)
    i = np.abs(c[:, 0][:, None] - g.rc[None, :]).argmin(axis=1)
    ok = (np.abs(c[:, 1] - g.yc[k]) < 0.25 * g.dy[k]) & (np.abs(c[:, 0] - g.rc[i]) < 0.5 * g.dr[i]) & g.cell[k, i]
    if not ok.all() or len(set(zip(k.tolist(), i.tolist(),
                                   strict=True))) != mesh.n_cells or mesh.n_cells != int(g.cell.sum()):
        raise ValueError("the case's mesh is not the coupled grid's (cell centres do not match one to one)")
    S, fc = mesh.face_areas, mesh.face_centres
    mag = np.linalg.norm(S, axis=1)
    radial = np.abs(S[:, 0]) > 0.9 * mag
    axial = np.abs(S[:, 1]) > 0.9 * mag
    r_face = np.hypot(fc[:, 0], fc[:, 2])
    return GridMatch(
        k, i,
        radial,
        np.abs(fc[radial, 1][:, None] - g.yc[None, :]).argmin(axis=1),  # row by height
        np.abs(r_face[radial][:, None] - g.rf[None, :]).argmin(axis=1),  # face by radius
        axial,
        np.abs(fc[axial, 1][:, None] - g.yf[None, :]).argmin(axis=1),
        np.abs(r_face[axial][:, None] - g.rc[None, :]).argmin(axis=1),
    )


def cell_velocities(g: Grid, f: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """(NZ, NR) radial and axial phase velocities of both phases at cell centres,
    from the state's fields f (equations.fields), and the liquid's on the faces."""
    a = f["a"]
    rf = 1 - a
    ufr = f["ufr"].copy()
    ufy = f["ufy"].copy()
    # the imposed liquid velocities are superficial: the phase's is u / r_f of the cell
    scr = g.rkind == SCREEN
    rows, cols = np.nonzero(scr)
    ufr[rows, cols] = ufr[rows, cols] / rf[rows, cols - 1]
    in3 = g.ykind == INLET3
    rows, cols = np.nonzero(in3)
    ufy[rows, cols] = ufy[rows, cols] / rf[rows - 1, cols]
    return {
        "us_r": 0.5 * (f["usr"][:, 1:] + f["usr"][:, :-1]),
        "us_y": 0.5 * (f["usy"][1:] + f["usy"][:-1]),
        "uf_r": 0.5 * (ufr[:, 1:] + ufr[:, :-1]),
        "uf_y": 0.5 * (ufy[1:] + ufy[:-1]),
        "ufr_faces": ufr,
        "ufy_faces": ufy,
    }


def liquid_face_flux(mesh: FoamMesh, gm: GridMatch, ufr: np.ndarray, ufy: np.ndarray) -> np.ndarray:
    """phi.liquid on every OpenFOAM face: the liquid phase velocity of the matching
    MAC face times the face's area vector component; 0 on the wedge and axis faces."""
    S = mesh.face_areas
    phi = np.zeros(len(S))
    phi[gm.radial] = ufr[gm.radial_k, gm.radial_i] * S[gm.radial, 0]
    phi[gm.axial] = ufy[gm.axial_k, gm.axial_i] * S[gm.axial, 1]
    return phi


def _boundary(mesh: FoamMesh, face_values: Callable[[Patch], np.ndarray], surface: bool = False) -> dict:
    """boundaryField: constraint patches keep their type (a surface field's with its
    values, which OpenFOAM requires), every other patch is calculated."""
    out: dict[str, dict] = {}
    for p in mesh.patches:
        if p.kind in CONSTRAINT_TYPES:
            out[p.name] = {"type": p.kind, "value": face_values(p)} if surface else {"type": p.kind}
        else:
            out[p.name] = {"type": "calculated", "value": face_values(p)}
    return out


def write_time(case: Path, time_name: str, eq: Equations, x: np.ndarray, mesh: FoamMesh, gm: GridMatch,
               h_ref: float, state: dict[str, float | str]) -> Path:
    """Write the fields of state x into CASE/<time_name> (made afresh in a hidden
    sibling folder and renamed into place: a reader never sees half a time).
    gm: grid_match(mesh, eq.g); h_ref: the height of p_rgh's reference
    (p = p_rgh + rho_f g (h_ref - y)); `state` is saved with x in uniform/coupled.npz."""
    g, ph = eq.g, eq.ph
    k, i = gm.k, gm.i
    f = fields(x, eq.lay, ph)
    a = f["a"][k, i]
    p_rgh = f["p"][k, i]
    y = mesh.cell_centres[:, 1]
    p = p_rgh + ph.rho_f * G * (h_ref - y)
    v = cell_velocities(g, f)
    zero = np.zeros_like(a)
    # the wedge's cells: radial velocity along the cell centre's direction in x-z
    us = np.column_stack([v["us_r"][k, i], v["us_y"][k, i], zero])
    uf = np.column_stack([v["uf_r"][k, i], v["uf_y"][k, i], zero])
    owner = mesh.owner
    out = case / f".{time_name}.writing"
    if out.exists():
        shutil.rmtree(out)
    out.mkdir()
    scalars = {"alpha.solid": (a, DIMLESS), "P": (ph.P(a), PRESSURE), "p_rgh": (p_rgh, PRESSURE), "p": (p, PRESSURE)}
    for name, (vals, dims) in scalars.items():
        write_field(out / name, "volScalarField", dims, vals,
                    _boundary(mesh, lambda pt, vals=vals: vals[owner[pt.start : pt.start + pt.size]]), time_name)
    for name, vals in (("U.solid", us), ("U.liquid", uf)):
        write_field(out / name, "volVectorField", VELOCITY, vals,
                    _boundary(mesh, lambda pt, vals=vals: vals[owner[pt.start : pt.start + pt.size]]), time_name)
    phi = liquid_face_flux(mesh, gm, v["ufr_faces"], v["ufy_faces"])
    n_int = len(mesh.neighbour)
    # (empty patches hold no faces of the finite-volume mesh)
    write_field(out / "phi.liquid", "surfaceScalarField", FLUX, phi[:n_int],
                _boundary(mesh, lambda pt: phi[pt.start : pt.start + pt.size] if pt.kind != "empty" else phi[:0],
                          surface=True), time_name)
    (out / "uniform").mkdir()
    # the time's index (foamToVTK names its files by it), as OpenFOAM writes it
    write_dictionary(out / "uniform" / "time", {"value": int(time_name), "name": f'"{time_name}"',
                                                "index": int(time_name), "deltaT": 1, "deltaT0": 1},
                     location=f"{time_name}/uniform")
    np.savez(out / "uniform" / STATE_FILE, x=x, **{key: np.array(val) for key, val in state.items()})
    final = case / time_name
    if final.exists():
        shutil.rmtree(final)
    out.rename(final)
    return final


def read_state(folder: Path) -> dict | None:
    """The state saved with a written time (x and what write_time was given), or None."""
    f = folder / "uniform" / STATE_FILE
    if not f.is_file():
        return None
    with np.load(f) as z:
        return {key: (z[key] if key == "x" else z[key].item()) for key in z.files}

