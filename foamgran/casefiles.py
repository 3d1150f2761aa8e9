"""Writing case folders: render templates, mesh, check the solver's settings, and move into place atomically.

A case is built in a hidden sibling folder and renamed into place only when
everything succeeded, so a failed setup leaves nothing behind and an existing
case is replaced only with --force (and only after the new one is complete).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from pathlib import Path

import jinja2

from .errors import UserError

CASE_META = "foamgran.json"


def render_tree(template_dir: Path, dest: Path, context: dict) -> None:
    """Render every file of template_dir into dest (same relative paths)."""
    env = jinja2.Environment(undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
    for src in sorted(template_dir.rglob("*")):
        if src.is_dir() or src.name == "README.md":
            continue
        out = dest / src.relative_to(template_dir)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(env.from_string(src.read_text()).render(**context))
        if src.stat().st_mode & 0o111:
            out.chmod(0o755)


def check_destination(case: Path, force: bool) -> None:
    if case.exists() and not force:
        raise UserError(f"CASE: {case} already exists; choose another folder or add --force to replace it")
    if case.exists() and not case.is_dir():
        raise UserError(f"CASE: {case} exists and is not a folder; choose another path")
    parent = case.resolve().parent
    if not parent.is_dir():
        raise UserError(f"CASE: parent folder {parent} does not exist; create it first")


def run_logged(cmd: list[str], cwd: Path, env: dict[str, str], log_name: str) -> int:
    """Run an OpenFOAM program in cwd, its output to cwd/log_name; its exit code."""
    with open(cwd / log_name, "w") as log:
        return subprocess.run(cmd, cwd=cwd, env=env, stdout=log, stderr=subprocess.STDOUT).returncode


def run_utility(cmd: list[str], cwd: Path, env: dict[str, str], log_name: str) -> None:
    """Run an OpenFOAM utility, logging to cwd/log_name; UserError on failure."""
    if run_logged(cmd, cwd, env, log_name) != 0:
        tail = (cwd / log_name).read_text(errors="replace").strip().splitlines()[-3:]
        raise UserError(f"{cmd[0]} failed: {' '.join(t.strip() for t in tail)[:300]}; log in {cwd / log_name}")


def check_settings(case: Path, env: dict[str, str], solver: str) -> None:
    """`solver -checkSettings` on a case (Newton: PETSc builds its solver from the
    case's options and takes one step, writing nothing); logs to log.checkSettings.
    An option PETSc does not know or use, or an unknown solver name, is a
    UserError naming --petsc."""
    log = case / "log.checkSettings"
    rc = run_logged([solver, "-checkSettings"], case, env, log.name)
    if rc == 0:
        return
    lines = [ln.strip() for ln in log.read_text(errors="replace").splitlines()]
    fatal = next((i for i, ln in enumerate(lines) if "FOAM FATAL" in ln), None)
    detail = next((ln for ln in lines[fatal + 1:] if ln), "") if fatal is not None else ""
    if rc == 2 and detail.startswith("Newton.petsc: "):
        what = detail.removeprefix("Newton.petsc: ").split("; correct")[0]
        raise UserError(f"--petsc: {what}; correct or remove that --petsc option")
    # (the case is not written: its folder, and the log with it, go)
    raise UserError(f"{solver} -checkSettings failed (exit {rc}): {detail or 'no FOAM FATAL line in its log'}; "
                    "correct the --petsc options or the case file")


def create_case(case: Path, force: bool, fill: Callable[[Path], None], meta: dict) -> Path:
    """Build a case with fill(tmpdir), then move it to `case` in one step."""
    check_destination(case, force)
    case = case.resolve()
    tmp = Path(tempfile.mkdtemp(prefix=f".{case.name}.", dir=case.parent))
    try:
        fill(tmp)
        (tmp / "case.foam").touch()
        (tmp / CASE_META).write_text(json.dumps(meta, indent=2) + "\n")
        if case.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{case.name}.old.", dir=case.parent))
            case.rename(old / "case")
            tmp.rename(case)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(case)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return case


def read_meta(case: Path) -> dict:
    f = case / CASE_META
    if not f.is_file():
        raise UserError(f"CASE: {case} is not a foamgran case ({CASE_META} missing); create it with `foamgran setup`")
    return json.loads(f.read_text())
