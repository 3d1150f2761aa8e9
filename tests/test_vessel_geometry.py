"""Vessel geometry as data: the TOML case file, its validation, and the wedge mesh.

Tolerances (stated, not tuned):
  * geometry of the mesh is exact up to the flat-chord wedge, so meshed volume and
    top/bottom patch areas (x 360/wedge) must equal the axisymmetric values times
    sin(theta)/theta, and wall-band areas times sin(theta/2)/(theta/2), to 1e-9
    relative (round-off of 17-digit ascii points);
  * against the config (Table 1) areas the meshed port areas differ by the chord
    factor (-0.127 % / -0.032 % at 5 deg) plus Table 1's rounding of the areas
    (inlet 9.8e-2 vs pi 0.1766^2, inlet3 5.5e-2 vs its annulus): within 0.2 %;
  * the meshed volume is within 0.13 % of the analytic vessel volume (the chord
    factor, 0.127 %);
  * imposed velocity x meshed area equals Table 1's v A to 1e-9 relative.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import point_source_config, point_source_text, zoned_config

from foamgran.errors import UserError
from foamgran.vessel.config import (
    DEFAULT_CONFIG,
    load_vessel_config,
    parse_vessel_config,
    side_flow_warning,
    source_zone_text,
    with_inlet_solid_pressure,
)
from foamgran.vessel.mesh import allocate_cells, minimum_grid, source_rings, vessel_mesh_context
from foamgran.vessel.render import render_mesh_dicts

EXACT = 1e-9
TABLE_AREA_TOL = 2e-3
VOLUME_TOL = 1.3e-3
PATCHES = {
    "inlet": "patch",
    "outlet": "patch",
    "inlet3": "patch",
    "screen1": "patch",
    "screen2": "patch",
    "wall": "wall",
    "front": "wedge",
    "back": "wedge",
    "axis": "empty",
}


def default_data() -> dict[str, Any]:
    return tomllib.loads(DEFAULT_CONFIG.read_text())


def point_source_data() -> dict[str, Any]:
    """The default case file without inlets 1 and 2's source zones."""
    return tomllib.loads(point_source_text())


# --------------------------------------------------------------------------- config


def test_default_config_loads_with_table1_values():
    warnings: list[str] = []
    cfg = load_vessel_config(None, warn=warnings.append)
    assert cfg.height == 12.0 and cfg.wedge_angle == 5.0
    assert [(z.name, z.depth_top, z.depth_bottom, z.radius) for z in cfg.zones] == [
        ("impregnation", 0.0, 3.0, 0.1766),
        ("heating", 3.0, 5.0, 0.185),
        ("cooking", 5.0, 9.0, 0.195),
        ("washing", 9.0, 12.0, 0.205),
    ]
    p = cfg.ports
    assert (p.inlet.r_s, p.inlet.velocity, p.inlet.area, p.inlet.solid_pressure) == (0.42, 2.4e-3, 9.8e-2, 5000.0)
    assert (p.inlet1.depth, p.inlet1.velocity, p.inlet2.depth, p.inlet2.velocity) == (3.0, 1.27, 5.0, 0.95)
    assert (p.inlet3.r_inner, p.inlet3.r_outer, p.inlet3.velocity) == (0.1566, 0.205, 4.3e-3)
    assert (p.outlet.r_outer, p.outlet.pressure) == (0.0668, 0.0)
    assert (cfg.rho_s, cfg.rho_f, cfg.mu) == (1132.4, 1000.0, 1e-3)
    assert (cfg.drag.darcy, cfg.drag.forchheimer) == (4.6e3, 3.9e6)
    assert cfg.eos.C == pytest.approx(1.0199e5, rel=1e-4)
    assert cfg.eos.pressure(0.42) == pytest.approx(966, rel=2e-3)
    # Screen bands: heights from Table 1's areas (docs/design.md 3.4: ~0.163 m and ~0.090 m).
    d0, d1, r = cfg.screen_band(p.screen1)
    assert (d1, r) == (5.0, 0.185) and d1 - d0 == pytest.approx(0.19 / (2 * math.pi * 0.185), rel=1e-12)
    assert d1 - d0 == pytest.approx(0.1635, abs=1e-4)
    d0, d1, r = cfg.screen_band(p.screen2)
    assert (d1, r) == (9.0, 0.195) and d1 - d0 == pytest.approx(0.0898, abs=1e-4)
    # Side flows of docs/design.md 3.4: a warning with the numbers, not an error.
    f = cfg.side_flows()
    assert f.inflow == pytest.approx(7.915e-4, rel=1e-12) and f.outflow == pytest.approx(7.894e-4, rel=1e-12)
    assert len(warnings) == 1 and "\n" not in warnings[0]
    assert "7.915e-04" in warnings[0] and "7.894e-04" in warnings[0]


def test_default_warning_goes_to_stderr(capsys):
    load_vessel_config(None)
    err = capsys.readouterr().err
    assert err.startswith("warning: liquid side flows do not balance") and "7.915e-04" in err


def test_balanced_side_flows_give_no_warning():
    data = default_data()
    # Screen 2 carries what inlets 1-3 bring minus what screen 1 takes.
    data["ports"]["screen2"]["velocity"] = (7.915e-4 - 0.19 * 1.7e-3) / 0.11
    cfg = parse_vessel_config(data)
    assert cfg.side_flows().outflow == pytest.approx(7.915e-4, rel=1e-12)
    assert side_flow_warning(cfg) is None


def test_inlet_solid_pressure_modes():
    cfg = load_vessel_config(None, warn=lambda _: None)
    eos = with_inlet_solid_pressure(cfg, None)
    assert eos.ports.inlet.solid_pressure is None
    assert vessel_mesh_context(eos, 18, 41)["ports"]["inlet"]["solid_pressure_mode"] == "eos"
    data = default_data()
    data["ports"]["inlet"]["solid_pressure"] = "eos"
    data["ports"]["inlet"]["r_s"] = 0.3  # loose chips are fine when P comes from the EOS
    assert parse_vessel_config(data).ports.inlet.solid_pressure is None


def _set(data: dict, path: str, value: Any) -> None:
    """Set data at a dotted path with [i] list indices; value None deletes the key."""
    keys = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    node = data
    for k in keys[:-1]:
        node = node[int(k[1:-1])] if k.startswith("[") else node[k]
    last = keys[-1]
    if value is None:
        del node[last]
    elif last.startswith("["):
        node[int(last[1:-1])] = value
    else:
        node[last] = value


BAD_INPUT = [
    # (what, {path: value}, field named in the message)
    ("zone gap", {"zones[1].depth": [3.1, 5.0]}, "zones[1].depth"),
    ("zone overlap", {"zones[1].depth": [2.9, 5.0]}, "zones[1].depth"),
    ("zones do not cover the height", {"zones[3].depth": [9.0, 11.0]}, "zones[3].depth"),
    ("zones not from the top", {"zones[0].depth": [0.5, 3.0]}, "zones[0].depth"),
    ("reversed zone", {"zones[2].depth": [5.0, 5.0]}, "zones[2].depth"),
    ("negative radius", {"zones[2].radius": -0.1}, "zones[2].radius"),
    ("duplicate zone name", {"zones[1].name": "impregnation"}, "zones[1].name"),
    ("height <= 0", {"vessel.height": 0.0}, "vessel.height"),
    ("wedge angle 0", {"vessel.wedge_angle": 0.0}, "vessel.wedge_angle"),
    ("wedge angle too big", {"vessel.wedge_angle": 45.0}, "vessel.wedge_angle"),
    ("inlet3 outside the bottom", {"ports.inlet3.r": [0.16, 0.3]}, "ports.inlet3.r"),
    ("inlet3 reversed", {"ports.inlet3.r": [0.2, 0.16]}, "ports.inlet3.r"),
    ("bottom ports overlap", {"ports.outlet.r": [0.0, 0.17], "ports.outlet.area": None}, "ports.inlet3.r"),
    ("outlet area vs disc", {"ports.outlet.area": 0.02}, "ports.outlet.area"),
    ("inlet area vs top", {"ports.inlet.area": 0.2}, "ports.inlet.area"),
    ("negative area", {"ports.inlet1.area": -2.5e-4}, "ports.inlet1.area"),
    ("negative screen area", {"ports.screen1.area": -0.19}, "ports.screen1.area"),
    ("axis source outside", {"ports.inlet1.depth": 12.5}, "ports.inlet1.depth"),
    ("axis source at the top", {"ports.inlet2.depth": 0.0}, "ports.inlet2.depth"),
    ("axis sources coincide", {"ports.inlet2.depth": 3.0}, "ports.inlet2.depth"),
    ("axis sources 0.5 mm apart", {"ports.inlet2.depth": 3.0005}, "ports.inlet2.depth"),
    ("pipe wider than vessel", {"ports.inlet1.area": 0.5}, "ports.inlet1.area"),
    ("source zone height 0", {"ports.inlet1.zone_height": 0.0}, "ports.inlet1.zone_height"),
    ("source zone below the bottom", {"ports.inlet2.zone_height": 7.5}, "ports.inlet2.zone_height"),
    ("source zones overlap", {"ports.inlet1.zone_height": 2.5}, "ports.inlet1.zone_height"),
    ("source zone radius < 0", {"ports.inlet2.zone_radius": -0.05}, "ports.inlet2.zone_radius"),
    ("source zone wider than vessel", {"ports.inlet1.zone_radius": 0.3}, "ports.inlet1.zone_radius"),
    # 2.5-3.5 m deep spans the step from 0.1766 m to 0.185 m: the narrower counts
    (
        "source zone wider than a zone it spans",
        {"ports.inlet1.depth": 2.5, "ports.inlet1.zone_height": 1.0, "ports.inlet1.zone_radius": 0.18},
        "ports.inlet1.zone_radius",
    ),
    ("screen band above its zone", {"ports.screen1.depth_bottom": 3.05}, "ports.screen1.area"),
    ("screen below its zone", {"ports.screen1.depth_bottom": 7.0}, "ports.screen1.depth_bottom"),
    ("screen on unknown zone", {"ports.screen2.zone": "drying"}, "ports.screen2.zone"),
    ("screens overlap", {"ports.screen2.zone": "heating", "ports.screen2.depth_bottom": 4.9},
     "ports.screen2.depth_bottom"),
    ("negative velocity", {"ports.screen1.velocity": -1.7e-3}, "ports.screen1.velocity"),
    ("r_s above 1", {"ports.inlet.r_s": 1.2}, "ports.inlet.r_s"),
    ("r_s zero", {"ports.inlet.r_s": 0.0}, "ports.inlet.r_s"),
    ("r_s loose with imposed P", {"ports.inlet.r_s": 0.356}, "ports.inlet.r_s"),
    ("bad solid_pressure word", {"ports.inlet.solid_pressure": "janssen"}, "ports.inlet.solid_pressure"),
    ("negative solid pressure", {"ports.inlet.solid_pressure": -5.0}, "ports.inlet.solid_pressure"),
    ("solid density 0", {"solid.density": 0.0}, "solid.density"),
    ("liquid density < 0", {"liquid.density": -1000.0}, "liquid.density"),
    ("viscosity 0", {"liquid.viscosity": 0.0}, "liquid.viscosity"),
    ("kappa where the EOS blows up", {"eos.kappa": 400.0}, "eos.kappa"),
    ("r_loose outside (0,1)", {"eos.r_loose": 1.5}, "eos.r_loose"),
    ("negative drag", {"drag.darcy": -4.6e3}, "drag.darcy"),
    ("unknown key", {"ports.inlet.velocty": 2.4e-3}, "ports.inlet.velocty"),
    ("unknown zone key", {"zones[0].colour": "red"}, "zones[0].colour"),
    ("unknown port", {"ports.screen3": {"zone": "washing", "area": 0.1, "velocity": 1e-3}}, "ports.screen3"),
    ("unknown table", {"gravity": {"g": 9.81}}, "gravity"),
    ("missing key", {"drag.darcy": None}, "drag.darcy"),
    ("missing port", {"ports.outlet": None}, "ports.outlet"),
    ("string for number", {"vessel.height": "12"}, "vessel.height"),
    ("boolean for number", {"ports.inlet3.velocity": True}, "ports.inlet3.velocity"),
    ("not finite", {"ports.inlet.velocity": math.inf}, "ports.inlet.velocity"),
    ("sliver ring", {"ports.inlet3.r": [0.1765, 0.205], "ports.inlet3.area": None}, "ports.inlet3.r"),
    ("sliver band", {"ports.screen2.depth_bottom": 8.9995}, "ports.screen2.depth_bottom"),
    ("pair of three", {"zones[0].depth": [0.0, 1.0, 3.0]}, "zones[0].depth"),
]


@pytest.mark.parametrize("what,changes,field", BAD_INPUT, ids=[b[0] for b in BAD_INPUT])
def test_bad_input_names_the_field(what, changes, field):
    data = default_data()
    for path, value in changes.items():
        _set(data, path, value)
    with pytest.raises(UserError) as e:
        parse_vessel_config(data)
    msg = str(e.value)
    assert msg.startswith(field + ":") or msg.startswith(field + "["), msg
    assert "\n" not in msg and len(msg) < 400
    assert "; " in msg  # names the fix after the problem


def test_bad_file_is_a_config_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(DEFAULT_CONFIG.read_text().replace("height = 12.0", "height = = 12.0"))
    with pytest.raises(UserError, match=r"^--config: .*not valid TOML"):
        load_vessel_config(bad)
    with pytest.raises(UserError, match=r"^--config: .* does not exist"):
        load_vessel_config(tmp_path / "absent.toml")
    # A typo in a user file reads as an unknown key, not as a missing one.
    typo = tmp_path / "typo.toml"
    typo.write_text(DEFAULT_CONFIG.read_text().replace("viscosity = 1.0e-3", "viscosty = 1.0e-3"))
    with pytest.raises(UserError, match=r"^liquid\.viscosty: unknown key; use one of: density, viscosity$"):
        load_vessel_config(typo)


def test_optional_fields_default_to_geometry():
    data = default_data()
    for path in ("ports.inlet.area", "ports.outlet.area", "ports.inlet3.area", "ports.screen1.depth_bottom"):
        _set(data, path, None)
    cfg = parse_vessel_config(data)
    assert cfg.ports.outlet.area == pytest.approx(math.pi * 0.0668**2, rel=1e-12)
    assert cfg.ports.inlet.area == pytest.approx(math.pi * 0.1766**2, rel=1e-12)
    assert cfg.ports.screen1.depth_bottom == 5.0


# --------------------------------------------------------------------------- grid


def test_allocate_cells_is_proportional_with_one_per_block():
    assert allocate_cells([1.0, 1.0, 2.0], 8) == [2, 2, 4]
    assert allocate_cells([10.0, 0.01, 10.0], 5) == [2, 1, 2]
    for total in (6, 18, 36, 54, 72):
        lengths = [0.0668, 0.0898, 0.02, 0.0084, 0.01, 0.01]
        n = allocate_cells(lengths, total)
        assert sum(n) == total and min(n) >= 1


def test_default_block_layout():
    cfg = load_vessel_config(None, warn=lambda _: None)
    g = vessel_mesh_context(cfg, 18, 41)["mesh"]["grid"]
    assert g["radial_edges_m"] == [0.0, 0.0668, 0.1566, 0.1766, 0.185, 0.195, 0.205]
    assert g["radial_cells"] == [6, 7, 2, 1, 1, 1]
    assert g["axial_cells"] == [10, 6, 1, 13, 1, 10]  # screens get one thinner layer each
    assert g["n_cells"] == 10 * 15 + 6 * 16 + 1 * 16 + 13 * 17 + 1 * 17 + 10 * 18
    g = vessel_mesh_context(cfg, 72, 164)["mesh"]["grid"]
    assert sum(g["radial_cells"]) == 72 and sum(g["axial_cells"]) == 164
    assert g["axial_cells"][2] == 2 and g["axial_cells"][4] == 1  # 0.163 m and 0.090 m bands at dz = 0.073 m


def test_too_coarse_grid_names_grid_and_smallest_grid():
    cfg = load_vessel_config(None, warn=lambda _: None)
    assert minimum_grid(cfg) == (6, 6)
    vessel_mesh_context(cfg, 6, 6)  # the smallest grid works
    for nr, nz in ((5, 41), (18, 5), (1, 1)):
        with pytest.raises(UserError, match=r"^--grid: .* give at least --grid 6x6$"):
            vessel_mesh_context(cfg, nr, nz)
    # Axis sources 0.1 m apart in one row need enough layers to be in separate
    # cells (one-layer sources: a 0.3 m zone would reach the other source).
    data = point_source_data()
    data["ports"]["inlet2"]["depth"] = 3.1
    close = parse_vessel_config(data)
    nr, nz = minimum_grid(close)
    ctx = vessel_mesh_context(close, nr, nz)
    assert ctx["ports"]["inlet1"]["cell_depth_range_m"] != ctx["ports"]["inlet2"]["cell_depth_range_m"]
    with pytest.raises(UserError, match=rf"^--grid: {nr}x{nz - 1} .* --grid {nr}x{nz}$"):
        vessel_mesh_context(close, nr, nz - 1)


def test_port_velocities_give_table1_flow_rates():
    cfg = load_vessel_config(None, warn=lambda _: None)
    ports = vessel_mesh_context(cfg, 18, 41)["ports"]
    table = {"inlet": (2.4e-3, 9.8e-2), "inlet3": (4.3e-3, 5.5e-2), "screen1": (1.7e-3, 0.19),
             "screen2": (4.24e-3, 0.11)}
    for name, (v, a) in table.items():
        p = ports[name]
        assert p["flow_m3_s"] == pytest.approx(v * a, rel=EXACT)
        assert p["velocity_m_s"] * p["area_meshed_m2"] == pytest.approx(v * a, rel=EXACT)
        assert p["flow_wedge_m3_s"] == pytest.approx(v * a * 5 / 360, rel=EXACT)
    for name, v in (("inlet1", 1.27), ("inlet2", 0.95)):
        p = ports[name]
        assert p["flow_m3_s"] == pytest.approx(v * 2.5e-4, rel=EXACT)
        assert p["volume_source_1_s"] * p["zone_volume_wedge_m3"] == pytest.approx(v * 2.5e-4 * 5 / 360, rel=EXACT)
        assert p["mass_source_kg_m3_s"] * p["zone_volume_m3"] == pytest.approx(1000 * v * 2.5e-4, rel=EXACT)


@pytest.mark.parametrize("radius, grid, rings, layers", [
    (0.0089, (18, 41), 1, 1), (0.0089, (36, 82), 2, 2), (0.0089, (72, 164), 3, 4),  # the default's
    (0.05, (18, 41), 4, 1), (0.05, (36, 82), 9, 2), (0.05, (72, 164), 17, 4)])
def test_fixed_size_source_zones(radius, grid, rings, layers):
    # zone_radius (the default's 8.9 mm, the pipe's, or 0.05 m), zone_height
    # 0.3 m: the cells with centres within zone_radius of the axis and 3.0-3.3 m
    # (5.0-5.3 m) deep, the same liquor flow in each.
    data = default_data()
    assert all(data["ports"][n]["zone_radius"] == 0.0089 and data["ports"][n]["zone_height"] == 0.3
               for n in ("inlet1", "inlet2"))
    for n in ("inlet1", "inlet2"):
        data["ports"][n]["zone_radius"] = radius
    cfg = parse_vessel_config(data)
    ports = vessel_mesh_context(cfg, *grid)["ports"]
    for name, depth, v in (("inlet1", 3.0, 1.27), ("inlet2", 5.0, 0.95)):
        p = ports[name]
        assert (p["n_rings"], p["n_layers"], p["n_cells"]) == (rings, layers, rings * layers)
        c0, c1 = p["cell_depth_range_m"]
        dz = (c1 - c0) / layers
        assert c0 == pytest.approx(depth, abs=1e-9)  # starts at the pipe outlet
        assert c0 + (layers - 0.5) * dz <= depth + 0.3 < c1 + 0.5 * dz  # last centre in, next out
        dr = p["cell_radius_m"] / rings
        assert (rings - 0.5) * dr < radius <= (rings + 0.5) * dr or rings == 1
        assert p["volume_source_1_s"] * p["zone_volume_wedge_m3"] == pytest.approx(v * 2.5e-4 * 5 / 360, rel=EXACT)
    point = vessel_mesh_context(parse_vessel_config(point_source_data()), *grid)["ports"]
    assert point["inlet1"]["n_layers"] == 1 and point["inlet1"]["n_cells"] == point["inlet1"]["n_rings"]
    if radius == 0.0089:  # the pipe's radius: the same rings as without the zone
        assert point["inlet1"]["n_rings"] == rings and point["inlet2"]["n_rings"] == rings


def test_source_zone_text_sets_and_removes_the_zones():
    text = DEFAULT_CONFIG.read_text()
    assert parse_vessel_config(tomllib.loads(source_zone_text(text, (0.0089,
                                                                     0.3)))) == parse_vessel_config(default_data())
    wide = parse_vessel_config(tomllib.loads(source_zone_text(text, (0.1, 0.25))))
    point = parse_vessel_config(point_source_data())
    for n in ("inlet1", "inlet2"):
        assert (getattr(wide.ports, n).zone_radius, getattr(wide.ports, n).zone_height) == (0.1, 0.25)
        assert (getattr(point.ports, n).zone_radius, getattr(point.ports, n).zone_height) == (None, None)
    assert point.ports.inlet1.depth == 3.0 and point.ports.inlet2.velocity == 0.95  # the rest kept


@pytest.mark.parametrize("grid, rings", [((18, 41), 1), ((36, 82), 2), ((54, 123), 2), ((72, 164), 3)])
def test_axis_sources_cover_the_pipe_radius(grid, rings):
    # Without zone_radius and zone_height the source zone takes the cells from the
    # axis whose centres lie within the pipe radius sqrt(2.5e-4/pi) = 8.92 mm, at
    # least the axis cell, in one layer.
    cfg = parse_vessel_config(point_source_data())
    ports = vessel_mesh_context(cfg, *grid)["ports"]
    r_pipe = math.sqrt(2.5e-4 / math.pi)
    for name in ("inlet1", "inlet2"):
        p = ports[name]
        dr = p["cell_radius_m"] / p["n_rings"]
        assert p["n_cells"] == p["n_rings"] == rings
        assert (rings - 0.5) * dr < r_pipe or rings == 1  # last ring's centre inside the pipe
        assert (rings + 0.5) * dr >= r_pipe  # the next ring's centre outside
    assert source_rings(0.001, 0.01, 18) == 1 and source_rings(0.05, 0.01, 3) == 3


def test_templates_render_without_openfoam(tmp_path):
    cfg = load_vessel_config(None, warn=lambda _: None)
    files = render_mesh_dicts(vessel_mesh_context(cfg, 18, 41))
    assert set(files) == {"system/blockMeshDict", "system/topoSetDict"}
    bmd = files["system/blockMeshDict"]
    assert bmd.count("hex (") == 3 + 4 + 4 + 5 + 5 + 6  # columns per row, top to bottom
    for name in PATCHES:
        assert re.search(rf"^    {name}\n    {{\n        type {PATCHES[name]};", bmd, re.M), name
    assert files["system/topoSetDict"].count("setToCellZone") == 2


# --------------------------------------------------------------------------- OpenFOAM

HAVE_OPENFOAM = all(shutil.which(c) for c in ("blockMesh", "topoSet", "checkMesh"))
needs_openfoam = pytest.mark.skipif(not HAVE_OPENFOAM, reason="OpenFOAM (blockMesh, topoSet, checkMesh) not on PATH")

HEADER = "FoamFile {{ version 2.0; format ascii; class dictionary; object {}; }}\n"
CONTROL = HEADER.format("controlDict") + (
    "application blockMesh; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;\n"
    "writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 17;\n"
    "writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;\n"
)
SCHEMES = HEADER.format("fvSchemes") + (
    "ddtSchemes {} gradSchemes {} divSchemes {} laplacianSchemes {} interpolationSchemes {} snGradSchemes {}\n"
)


def _of_env() -> dict[str, str]:
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return env


def _run(cmd: str, case: Path) -> str:
    r = subprocess.run([cmd], cwd=case, env=_of_env(), capture_output=True, text=True, timeout=300)
    (case / f"log.{cmd}").write_text(r.stdout + r.stderr)
    assert r.returncode == 0, f"{cmd} failed:\n{(r.stdout + r.stderr)[-2000:]}"
    return r.stdout


def _foam_list(text: str) -> str:
    """Body of the first top-level list `N ( ... )` after the header."""
    body = text.split("// * * *", 1)[-1]
    m = re.search(r"^\s*(\d+)\s*\(", body, re.M)
    assert m, "no list found"
    return body[m.end() : body.rindex(")")]


def read_points(mesh: Path) -> np.ndarray:
    body = _foam_list((mesh / "points").read_text())
    return np.array([[float(c) for c in p.split()] for p in re.findall(r"\(([^()]+)\)", body)])


def read_faces(mesh: Path) -> list[list[int]]:
    body = _foam_list((mesh / "faces").read_text())
    return [[int(i) for i in f.split()] for f in re.findall(r"\d+\(([^()]+)\)", body)]


def read_labels(path: Path) -> np.ndarray:
    return np.array(_foam_list(path.read_text()).split(), dtype=int)


def read_boundary(mesh: Path) -> dict[str, dict[str, Any]]:
    body = _foam_list((mesh / "boundary").read_text())
    out = {}
    for name, inner in re.findall(r"(\w+)\s*\{([^}]*)\}", body):
        d = dict(re.findall(r"(\w+)\s+([^;]+);", inner))
        out[name] = {"type": d["type"], "nFaces": int(d["nFaces"]), "startFace": int(d["startFace"])}
    return out


def read_cell_zones(mesh: Path) -> dict[str, list[int]]:
    text = (mesh / "cellZones").read_text()
    zones = {}
    for name, n, labels in re.findall(r"(\w+)\s*\{\s*type cellZone;\s*cellLabels\s+List<label>\s*(\d+)\s*\(([^)]*)\)",
                                      text):
        zones[name] = [int(i) for i in labels.split()]
        assert len(zones[name]) == int(n)
    return zones


class Mesh:
    """Just enough polyMesh to measure areas and volumes exactly (planar faces)."""

    def __init__(self, mesh: Path) -> None:
        self.points = read_points(mesh)
        self.faces = read_faces(mesh)
        self.owner = read_labels(mesh / "owner")
        self.neighbour = read_labels(mesh / "neighbour")
        self.boundary = read_boundary(mesh)
        self.zones = read_cell_zones(mesh)
        self.n_cells = int(self.owner.max()) + 1
        sf, cf = [], []
        for f in self.faces:
            p = self.points[f]
            c = p.mean(axis=0)
            s = 0.5 * sum(np.cross(p[k] - c, p[(k + 1) % len(p)] - c) for k in range(len(p)))
            sf.append(s)
            cf.append(c)
        self.Sf, self.Cf = np.array(sf), np.array(cf)
        # Divergence theorem per cell: V = 1/3 sum(x_f . S_f) over its faces, outward.
        t = np.einsum("ij,ij->i", self.Cf, self.Sf) / 3.0
        n_int = len(self.neighbour)
        self.V = np.bincount(self.owner, t, self.n_cells) - np.bincount(self.neighbour, t[:n_int], self.n_cells)

    def patch_faces(self, name: str) -> range:
        b = self.boundary[name]
        return range(b["startFace"], b["startFace"] + b["nFaces"])

    def patch_area(self, name: str) -> float:
        return float(sum(np.linalg.norm(self.Sf[i]) for i in self.patch_faces(name)))

    def cell_centres(self) -> np.ndarray:
        """Mean of each cell's face centres (inside the cell: cells are convex)."""
        n_int = len(self.neighbour)
        count = np.bincount(self.owner, None, self.n_cells) + np.bincount(self.neighbour, None, self.n_cells)
        out = np.empty((self.n_cells, 3))
        for k in range(3):
            c = self.Cf[:, k]
            out[:, k] = np.bincount(self.owner, c, self.n_cells) + np.bincount(self.neighbour, c[:n_int], self.n_cells)
        return out / count[:, None]

    def cell_points(self, cell: int) -> np.ndarray:
        idx = set()
        for i in np.where(self.owner == cell)[0]:
            idx.update(self.faces[i])
        for i in np.where(self.neighbour == cell)[0]:
            idx.update(self.faces[i])
        return self.points[sorted(idx)]


@pytest.fixture(scope="module", params=[(18, 41), (36, 82)], ids=["18x41", "36x82"])
def meshed(request, tmp_path_factory):
    if not HAVE_OPENFOAM:
        pytest.skip("OpenFOAM (blockMesh, topoSet, checkMesh) not on PATH")
    nr, nz = request.param
    cfg = load_vessel_config(None, warn=lambda _: None)
    return _mesh(cfg, nr, nz, tmp_path_factory.mktemp(f"vessel_{nr}x{nz}"))


def _mesh(cfg, nr: int, nz: int, case: Path):
    """blockMesh, topoSet and checkMesh of the vessel cfg at NR x NZ in case."""
    ctx = vessel_mesh_context(cfg, nr, nz)
    (case / "system").mkdir()
    for rel, text in render_mesh_dicts(ctx).items():
        (case / rel).write_text(text)
    (case / "system/controlDict").write_text(CONTROL)
    (case / "system/fvSchemes").write_text(SCHEMES)
    (case / "system/fvSolution").write_text(HEADER.format("fvSolution"))
    logs = {cmd: _run(cmd, case) for cmd in ("blockMesh", "topoSet", "checkMesh")}
    return cfg, ctx, Mesh(case / "constant/polyMesh"), logs


@needs_openfoam
def test_mesh_is_ok(meshed):
    cfg, ctx, mesh, logs = meshed
    assert "\nMesh OK." in logs["checkMesh"]
    assert "Failed" not in logs["checkMesh"] and "***" not in logs["checkMesh"]
    assert mesh.n_cells == ctx["mesh"]["grid"]["n_cells"]
    half = cfg.wedge_angle / 2
    for side in ("front", "back"):
        m = re.search(rf"Wedge {side} with angle ([\d.]+) degrees", logs["checkMesh"])
        assert m and float(m.group(1)) == pytest.approx(half, abs=1e-6)


@needs_openfoam
def test_patches_have_the_expected_names_and_types(meshed):
    _, ctx, mesh, _ = meshed
    assert {n: b["type"] for n, b in mesh.boundary.items()} == PATCHES
    assert mesh.boundary["axis"]["nFaces"] == 0
    assert mesh.boundary["front"]["nFaces"] == mesh.n_cells == mesh.boundary["back"]["nFaces"]
    for name in ("inlet", "outlet", "inlet3", "screen1", "screen2"):
        assert mesh.boundary[name]["nFaces"] == ctx["ports"][name]["n_faces"] > 0


@needs_openfoam
def test_patch_areas_match_config(meshed):
    cfg, ctx, mesh, _ = meshed
    factor = 360.0 / cfg.wedge_angle
    theta = math.radians(cfg.wedge_angle)
    chord = {"inlet": math.sin(theta) / theta, "outlet": math.sin(theta) / theta, "inlet3": math.sin(theta) / theta}
    chord |= {"screen1": math.sin(theta / 2) / (theta / 2), "screen2": math.sin(theta / 2) / (theta / 2)}
    table = {"inlet": 9.8e-2, "outlet": 1.4e-2, "inlet3": 5.5e-2, "screen1": 0.19, "screen2": 0.11}
    geometric = {
        "inlet": math.pi * 0.1766**2,
        "outlet": math.pi * 0.0668**2,
        "inlet3": math.pi * (0.205**2 - 0.1566**2),
        "screen1": 0.19,  # band height = area / (2 pi r): exact by construction
        "screen2": 0.11,
    }
    for name in table:
        meshed_360 = mesh.patch_area(name) * factor
        port = ctx["ports"][name]
        assert meshed_360 == pytest.approx(geometric[name] * chord[name], rel=EXACT), name
        assert meshed_360 == pytest.approx(port["area_meshed_m2"], rel=EXACT), name
        assert abs(meshed_360 / table[name] - 1) < TABLE_AREA_TOL, (name, meshed_360, table[name])
        if name != "outlet":  # p = 0 there; the others impose Table 1's flow
            v = port["velocity_m_s"]
            assert v * meshed_360 == pytest.approx(port["flow_m3_s"], rel=EXACT)
    # The steps are walls: each step ring pi(R_below^2 - R_above^2) is in `wall`, horizontal.
    wall = list(mesh.patch_faces("wall"))
    horizontal = [i for i in wall if abs(mesh.Sf[i][1]) > 0.999 * np.linalg.norm(mesh.Sf[i])]
    steps = {}
    for i in horizontal:
        y = round(float(mesh.Cf[i][1]), 9)
        steps[y] = steps.get(y, 0.0) + float(np.linalg.norm(mesh.Sf[i])) * factor
    sc = math.sin(theta) / theta
    expected = {
        9.0: math.pi * (0.185**2 - 0.1766**2) * sc,
        7.0: math.pi * (0.195**2 - 0.185**2) * sc,
        3.0: math.pi * (0.205**2 - 0.195**2) * sc,
        0.0: math.pi * (0.1566**2 - 0.0668**2) * sc,  # bottom ring between outlet and inlet3
    }
    assert set(steps) == set(expected)
    for y, a in expected.items():
        assert steps[y] == pytest.approx(a, rel=EXACT), y


@needs_openfoam
def test_volume_matches_the_vessel(meshed):
    cfg, ctx, mesh, _ = meshed
    factor = 360.0 / cfg.wedge_angle
    theta = math.radians(cfg.wedge_angle)
    analytic = sum(math.pi * z.radius**2 * (z.depth_bottom - z.depth_top) for z in cfg.zones)
    assert analytic == pytest.approx(ctx["vessel"]["volume_m3"], rel=1e-15)
    v360 = float(mesh.V.sum()) * factor
    assert mesh.V.min() > 0
    assert v360 == pytest.approx(analytic * math.sin(theta) / theta, rel=EXACT)
    assert abs(v360 / analytic - 1) < VOLUME_TOL
    # Volume per zone too: the steps sit at the zone depths and radii.
    y = mesh.cell_centres()[:, 1]
    for z in cfg.zones:
        inside = (y < cfg.height - z.depth_top) & (y > cfg.height - z.depth_bottom)
        expect = math.pi * z.radius**2 * (z.depth_bottom - z.depth_top) * math.sin(theta) / theta
        assert float(mesh.V[inside].sum()) * factor == pytest.approx(expect, rel=EXACT), z.name


@needs_openfoam
def test_axis_source_zones(meshed):
    cfg, ctx, mesh, _ = meshed
    a = math.radians(cfg.wedge_angle) / 2
    assert set(mesh.zones) == {"inlet1", "inlet2"}
    # the default's source zones: 1 x 1 cells at 18x41, 2 x 2 at 36x82
    n_cells = {(18, 41): 1, (36, 82): 4}[(ctx["mesh"]["grid"]["nr"], ctx["mesh"]["grid"]["nz"])]
    for name, depth in (("inlet1", 3.0), ("inlet2", 5.0)):
        cells = mesh.zones[name]
        port = ctx["ports"][name]
        assert len(cells) == port["n_cells"] == n_cells
        pts = np.vstack([mesh.cell_points(c) for c in cells])
        shallow, deep = cfg.height - pts[:, 1].max(), cfg.height - pts[:, 1].min()
        # The cell next to the axis whose top face is at the port depth (pipe discharges down).
        assert shallow == pytest.approx(depth, abs=1e-9)
        assert [shallow, deep] == pytest.approx(port["cell_depth_range_m"], abs=1e-9)
        assert pts[:, 0].min() == pytest.approx(0.0, abs=1e-12)
        assert pts[:, 0].max() == pytest.approx(port["cell_radius_m"] * math.cos(a), rel=EXACT)
        assert float(mesh.V[cells].sum()) == pytest.approx(port["zone_volume_wedge_m3"], rel=EXACT)


@needs_openfoam
def test_point_source_zones_mesh(tmp_path):
    # Without the default's zone_ lines topoSet picks exactly the one-layer zone
    # within the pipe radius that the context describes (2 cells at 36x82).
    cfg = parse_vessel_config(point_source_data())
    _, ctx, mesh, _ = _mesh(cfg, 36, 82, tmp_path)
    a = math.radians(cfg.wedge_angle) / 2
    centres = mesh.cell_centres()
    for name in ("inlet1", "inlet2"):
        cells = mesh.zones[name]
        port = ctx["ports"][name]
        assert len(cells) == port["n_cells"] == 2 and port["n_layers"] == 1
        pts = np.vstack([mesh.cell_points(c) for c in cells])
        depths = [cfg.height - pts[:, 1].max(), cfg.height - pts[:, 1].min()]
        assert depths == pytest.approx(port["cell_depth_range_m"], abs=1e-9)
        assert pts[:, 0].max() == pytest.approx(port["cell_radius_m"] * math.cos(a), rel=EXACT)
        assert float(mesh.V[cells].sum()) == pytest.approx(port["zone_volume_wedge_m3"], rel=EXACT)
        # and no cell left out: every centroid in the zone's box is in the zone
        d = cfg.height - centres[:, 1]
        c0, c1 = port["cell_depth_range_m"]
        inside = (d > c0) & (d < c1) & (centres[:, 0] < port["cell_radius_m"] * math.cos(a))
        assert sorted(np.where(inside)[0]) == sorted(cells)


# A vessel unlike the default: widest in the middle (a step out and a step in), an
# annular outlet with wall at the centre, inlet 3 short of the wall, a screen above
# its zone's bottom and one at the very bottom corner.
CUSTOM = """
[vessel]
height = 6.0
wedge_angle = 4.0

[[zones]]
name = "top"
depth = [0.0, 2.0]
radius = 0.3

[[zones]]
name = "middle"
depth = [2.0, 4.0]
radius = 0.5

[[zones]]
name = "bottom"
depth = [4.0, 6.0]
radius = 0.4

[ports.inlet]
velocity = 1e-3
r_s = 0.5
solid_pressure = "eos"

[ports.inlet1]
depth = 1.0
area = 1e-3
velocity = 0.5

[ports.inlet2]
depth = 2.5
area = 1e-3
velocity = 0.5

[ports.inlet3]
r = [0.2, 0.35]
velocity = 1e-3

[ports.screen1]
zone = "middle"
depth_bottom = 3.5
area = 0.5
velocity = 1e-3

[ports.screen2]
zone = "bottom"
area = 0.3
velocity = 1e-3

[ports.outlet]
r = [0.05, 0.15]
pressure = 0.0

[solid]
density = 1132.4

[liquid]
density = 1000.0
viscosity = 1e-3

[eos]
A = 1e4
exponent = 1.695
kappa = 195.0
r_loose = 0.356

[drag]
darcy = 4.6e3
forchheimer = 3.9e6
"""


@needs_openfoam
def test_custom_vessel_meshes_exactly(tmp_path):
    f = tmp_path / "custom.toml"
    f.write_text(CUSTOM)
    warnings: list[str] = []
    cfg = load_vessel_config(f, warn=warnings.append)
    assert len(warnings) == 1  # these side flows do not balance
    ctx = vessel_mesh_context(cfg, 20, 40)
    case = tmp_path / "case"
    (case / "system").mkdir(parents=True)
    for rel, text in render_mesh_dicts(ctx).items():
        (case / rel).write_text(text)
    (case / "system/controlDict").write_text(CONTROL)
    (case / "system/fvSchemes").write_text(SCHEMES)
    (case / "system/fvSolution").write_text(HEADER.format("fvSolution"))
    logs = {cmd: _run(cmd, case) for cmd in ("blockMesh", "topoSet", "checkMesh")}
    assert "\nMesh OK." in logs["checkMesh"]
    mesh = Mesh(case / "constant/polyMesh")
    assert {n: b["type"] for n, b in mesh.boundary.items()} == PATCHES
    theta = math.radians(4.0)
    factor = 360.0 / 4.0
    sc, sw = math.sin(theta) / theta, math.sin(theta / 2) / (theta / 2)
    expected = {
        "inlet": math.pi * 0.3**2 * sc,
        "outlet": math.pi * (0.15**2 - 0.05**2) * sc,
        "inlet3": math.pi * (0.35**2 - 0.2**2) * sc,
        "screen1": 0.5 * sw,
        "screen2": 0.3 * sw,
    }
    for name, area in expected.items():
        assert mesh.patch_area(name) * factor == pytest.approx(area, rel=EXACT), name
    # Horizontal walls: step out at depth 2, step in at depth 4, and three bottom rings.
    horizontal: dict[float, float] = {}
    for i in mesh.patch_faces("wall"):
        if abs(mesh.Sf[i][1]) > 0.999 * np.linalg.norm(mesh.Sf[i]):
            y = round(float(mesh.Cf[i][1]), 9)
            horizontal[y] = horizontal.get(y, 0.0) + float(np.linalg.norm(mesh.Sf[i])) * factor
    rings = {
        4.0: math.pi * (0.5**2 - 0.3**2),
        2.0: math.pi * (0.5**2 - 0.4**2),
        0.0: math.pi * (0.05**2 + (0.2**2 - 0.15**2) + (0.4**2 - 0.35**2)),
    }
    assert set(horizontal) == set(rings)
    for y, a in rings.items():
        assert horizontal[y] == pytest.approx(a * sc, rel=EXACT), y
    analytic = math.pi * (0.3**2 + 0.5**2 + 0.4**2) * 2.0
    assert float(mesh.V.sum()) * factor == pytest.approx(analytic * sc, rel=EXACT)
    # Screen 1 ends 0.5 m above the middle zone's bottom; screen 2 sits in the corner.
    bands = {"screen1": (3.5 - 0.5 / (2 * math.pi * 0.5), 3.5), "screen2": (6.0 - 0.3 / (2 * math.pi * 0.4), 6.0)}
    for name, (d0, d1) in bands.items():
        ys = [float(mesh.Cf[i][1]) for i in mesh.patch_faces(name)]
        assert min(ys) > 6.0 - d1 and max(ys) < 6.0 - d0, name
    for name, depth in (("inlet1", 1.0), ("inlet2", 2.5)):
        (cell,) = mesh.zones[name]
        pts = mesh.cell_points(cell)
        assert 6.0 - pts[:, 1].max() <= depth + 1e-9 < 6.0 - pts[:, 1].min()
        assert pts[:, 0].min() == pytest.approx(0.0, abs=1e-12)


def test_solver_template_values_are_the_imposed_ones():
    from foamgran.vessel.solver_values import solver_template_values

    cfg = load_vessel_config(None, warn=lambda _: None)
    ctx = vessel_mesh_context(cfg, 18, 41)
    v = solver_template_values(cfg, ctx)
    theta = math.radians(5.0)
    chord_area, chord_wall = math.sin(theta) / theta, math.sin(theta / 2) / (theta / 2)
    # Table 1's v A over the meshed area (= exact area x chord factor).
    inlet_v = 2.4e-3 * 9.8e-2 / (math.pi * 0.1766**2 * chord_area)
    assert v["inlet_velocity"] == ctx["ports"]["inlet"]["velocity_m_s"] == pytest.approx(inlet_v, rel=EXACT)
    assert v["inlet_velocity"] == pytest.approx(2.40357e-3, rel=1e-5)
    assert v["screen1_velocity"] == pytest.approx(1.7e-3 / chord_wall, rel=EXACT)
    assert (v["inlet1_area"], v["inlet1_velocity"], v["inlet2_velocity"]) == (2.5e-4, 1.27, 0.95)
    assert (v["inlet_P_mode"], v["inlet_P"], v["outlet_pressure"], v["outlet_y"]) == ("fixed", 5000.0, 0.0, 0.0)
    cfg_eos = with_inlet_solid_pressure(cfg, None)
    eos = solver_template_values(cfg_eos, vessel_mesh_context(cfg_eos, 18, 41))
    assert eos["inlet_P_mode"] == "eos" and eos["inlet_P"] == pytest.approx(966, rel=2e-3)
    assert all(isinstance(x, (int, float, str)) for x in v.values())


def test_setup_arguments_are_checked_before_anything_is_written(tmp_path):
    from foamgran.vessel.setup import vessel_spec_from_args

    spec = vessel_spec_from_args("paper-case2", grid="18x41")
    assert (spec.rheology, spec.config.ports.inlet.solid_pressure, spec.nr, spec.nz) == ("viscous", None, 18, 41)
    spec = vessel_spec_from_args("paper-case3", phi="30")
    assert (spec.rheology, spec.phi, spec.phi_wall, spec.config.ports.inlet.solid_pressure) == (
        "MohrCoulomb", 30.0, 30.0, 5000.0)
    assert (spec.nr, spec.nz) == (36, 82)
    bad = [
        (dict(preset="paper-case4"), "--preset"),
        (dict(preset="paper-case2", phi="30"), "--phi"),
        (dict(phi="95"), "--phi"),
        (dict(phi="30", phi_wall="40"), "--phi-wall"),
        (dict(grid="36by82"), "--grid"),
        (dict(grid="5x82"), "--grid"),
        (dict(config=tmp_path / "absent.toml"), "--config"),
    ]
    for kwargs, flag in bad:
        with pytest.raises(UserError, match=rf"^{flag}: "):
            vessel_spec_from_args(**kwargs)
    assert list(tmp_path.iterdir()) == []


def test_each_preset_has_its_default_algorithm():
    """paper-case2 runs on Newton unless --algorithm simple, paper-case3 on
    SIMPLE; the coupled solver takes paper-case2 without --algorithm and keeps
    the spec's "simple", and refuses --algorithm newton."""
    from foamgran.vessel.setup import vessel_spec_from_args

    assert vessel_spec_from_args(preset="paper-case2").algorithm == "newton"
    assert vessel_spec_from_args(preset="paper-case2", algorithm="simple").algorithm == "simple"
    assert vessel_spec_from_args(preset="paper-case3").algorithm == "simple"
    assert vessel_spec_from_args().algorithm == "simple"  # paper-case3, the default preset
    coupled = vessel_spec_from_args(preset="paper-case2", solver="coupled")
    assert (coupled.solver, coupled.algorithm) == ("coupled", "simple")
    with pytest.raises(UserError, match=r"^--algorithm: "):
        vessel_spec_from_args(preset="paper-case2", solver="coupled", algorithm="newton")
    # PETSc options need no --algorithm on paper-case2, and are refused with SIMPLE
    assert vessel_spec_from_args(preset="paper-case2", petsc=["ksp_type=gmres"]).petsc == (("ksp_type", "gmres"),)
    with pytest.raises(UserError, match=r"^--petsc: "):
        vessel_spec_from_args(preset="paper-case2", algorithm="simple", petsc=["ksp_type=gmres"])


def test_newton_from_mapped_fields_gets_a_note():
    """A Newton case with --map-from gets one line: from a Newton run's fields
    mapped 18x41 onto 36x82 case 2 failed in its first step (residual 99,
    against 46 from the uniform start); SIMPLE and unmapped runs get none."""
    from foamgran.vessel.initial import MappedStart
    from foamgran.vessel.setup import mapped_newton_note

    start = MappedStart(Path("coarse"), "8", None)
    note = mapped_newton_note("newton", start)
    assert note is not None and note.startswith("note: ") and "\n" not in note and "--map-from" in note
    assert mapped_newton_note("simple", start) is None
    assert mapped_newton_note("newton", None) is None


def test_mohr_coulomb_setup_finer_than_18x41_gets_a_note(capsys):
    """The note says what docs/results.md, "Vessel case 3 speed", measured: no
    Mohr-Coulomb run below d0 = 0.1 has met its criterion on a grid finer than
    18x41."""
    from foamgran.vessel.setup import fine_grid_note, vessel_spec_from_args

    vessel_spec_from_args("paper-case3", grid="36x82")
    lines = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("note:")]
    assert len(lines) == 1
    assert "36x82" in lines[0] and "200000 iterations" in lines[0] and "18x41" in lines[0]
    for kwargs in (dict(preset="paper-case3", grid="18x41"), dict(preset="paper-case2", grid="72x164"),
                   dict(preset="paper-case3", grid="72x164", d0="0.1")):
        vessel_spec_from_args(**kwargs)
        assert "note:" not in capsys.readouterr().err, kwargs
    assert fine_grid_note("MohrCoulomb", 1e-5, 18, 42, 5000) is not None
    assert fine_grid_note("MohrCoulomb", 1e-5, 18, 41, 5000) is None


def test_coupled_setup_above_36x82_gets_a_note_unless_its_sources_are_zoned(capsys, tmp_path):
    """Above 36x82 the coupled first stage has converged (72x164, docs/results.md,
    "Vessel case 3 speed") only with fixed source zones for inlets 1 and 2, which
    the default case file has."""
    from foamgran.vessel.setup import coupled_grid_note, vessel_spec_from_args

    point = point_source_config(tmp_path / "point.toml")
    zoned = zoned_config(tmp_path / "zones.toml", 0.1, 0.3)
    for kwargs, noted in ((dict(grid="72x164", config=point), True),
                          (dict(grid="72x164", config=point, wall_cell_shear="without-slip"), True),
                          (dict(grid="72x164"), False), (dict(grid="72x164", config=zoned), False),
                          (dict(grid="72x164", wall_cell_shear="without-slip"), False),
                          (dict(grid="36x82", config=point), False)):
        vessel_spec_from_args("paper-case3", solver="coupled", **kwargs)
        err = capsys.readouterr().err
        assert ("note:" in err) == noted, (kwargs, err)
        if noted:
            assert "zone_radius = 0.0089" in err and "--config" in err and "72x164" in err
    assert coupled_grid_note("viscous", 72, 164) is None
