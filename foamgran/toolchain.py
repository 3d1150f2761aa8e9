"""The OpenFOAM toolchain: runtime, headers + wmake, and our solver build.

Debian ships OpenFOAM v1912 binaries (/usr/bin, /usr/lib) without headers or
wmake; both come from Debian's source package of the same version, unpacked
under the user cache. A user with a full OpenFOAM tree (headers + wmake)
names it with FOAMGRAN_OPENFOAM_DIR (or a sourced WM_PROJECT_DIR that holds
wmake/) and it is used instead.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from .errors import UserError
from .paths import SOLVER_SRC_DIR, cache_dir, data_dir

DEBIAN_RUNTIME_DIR = Path("/usr/share/openfoam")
DEBIAN_PACKAGE = "openfoam"
# Source directories whose headers our code includes
LNINCLUDE_DIRS = ("OpenFOAM", "OSspecific/POSIX", "finiteVolume", "meshTools")


def solver_names(src: Path) -> list[str]:
    """Applications that solver_src/Allwmake builds (`wmake <folder>` lines)."""
    names = re.findall(r"^\s*wmake\s+(?!libso)(\S+)\s*$", (src / "Allwmake").read_text(), re.M)
    return sorted(n for n in names if (src / n / "Make" / "files").is_file())

FIX_INSTALL = "run ./scripts/bootstrap.sh (or: apt-get install openfoam)"
FIX_PETSC = "run ./scripts/bootstrap.sh (or: apt-get install petsc-dev)"
# Debian's version-neutral PETSc alternative (include/, lib/ with petsc_real)
DEBIAN_PETSC_DIR = Path("/usr/lib/petsc")
PETSC_LIBRARY = "petsc_real"
FIX_SOURCE = (
    "run ./scripts/bootstrap.sh (adds a deb-src entry and runs "
    "`apt-get source openfoam`), then `foamgran build`"
)


@dataclass(frozen=True)
class Toolchain:
    """What builds and runs our solvers."""

    mode: str  # "debian" or "user-tree"
    runtime_dir: Path  # WM_PROJECT_DIR for running
    source_dir: Path  # tree with src/*/lnInclude and wmake/
    version: str


@dataclass(frozen=True)
class Build:
    """A finished build of solver_src."""

    root: Path
    appbin: Path
    libbin: Path
    digest: str

    def solver(self, name: str) -> Path:
        return self.appbin / name


@dataclass(frozen=True)
class Check:
    name: str
    ok: bool
    detail: str
    fix: str = ""


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def installed_debian_version() -> str | None:
    """Version of the installed `openfoam` Debian package, e.g. 1912.200626-1+b1."""
    if shutil.which("dpkg-query") is None:
        return None
    r = _run(["dpkg-query", "-W", "-f", "${Status} ${Version}", DEBIAN_PACKAGE])
    if r.returncode != 0 or "install ok installed" not in r.stdout:
        return None
    return r.stdout.split()[-1]


def source_version_of(binary_version: str) -> str:
    """The source version a binary was built from (binNMU suffix +bN dropped)."""
    return re.sub(r"\+b\d+$", "", binary_version)


def upstream_of(version: str) -> str:
    """1912.200626-1 -> 1912.200626."""
    v = version.split(":", 1)[-1]
    return v.rsplit("-", 1)[0] if "-" in v else v


def debian_source_dir(binary_version: str) -> Path:
    override = os.environ.get("FOAMGRAN_OPENFOAM_SRC")
    if override:
        return Path(override)
    return cache_dir() / "src" / f"openfoam-{upstream_of(binary_version)}"


def source_tree_version(src: Path) -> str | None:
    """Top version of debian/changelog in an unpacked Debian source tree."""
    changelog = src / "debian" / "changelog"
    if not changelog.is_file():
        return None
    m = re.match(r"\S+ \(([^)]+)\)", changelog.read_text(errors="replace"))
    return m.group(1) if m else None


def user_tree() -> Path | None:
    """A full OpenFOAM tree named by the user, if any."""
    for var in ("FOAMGRAN_OPENFOAM_DIR", "WM_PROJECT_DIR"):
        val = os.environ.get(var)
        if val and (Path(val) / "wmake" / "wmake").is_file() and (
            Path(val) / "src" / "OpenFOAM" / "Make"
        ).is_dir():
            return Path(val)
    return None


def require_runtime() -> None:
    """OpenFOAM's own utilities must be on PATH."""
    if shutil.which("blockMesh") is None:
        raise UserError(f"OpenFOAM: blockMesh not found on PATH; {FIX_INSTALL}")


def find_toolchain(fetch: bool = False) -> Toolchain:
    """Locate (and with fetch=True, download and prepare) the build toolchain."""
    tree = user_tree()
    if tree is not None:
        return Toolchain("user-tree", tree, tree, os.environ.get("WM_PROJECT_VERSION", "user"))
    require_runtime()
    binv = installed_debian_version()
    if binv is None:
        raise UserError(
            "OpenFOAM: the Debian package `openfoam` is not installed and no "
            f"full OpenFOAM tree is set (FOAMGRAN_OPENFOAM_DIR); {FIX_INSTALL}"
        )
    src = debian_source_dir(binv)
    if not src.is_dir() and fetch:
        fetch_debian_source(binv)
    if not src.is_dir():
        raise UserError(f"OpenFOAM headers/wmake: {src} missing; {FIX_SOURCE}")
    srcv = source_tree_version(src)
    if srcv != source_version_of(binv):
        raise UserError(
            f"OpenFOAM source {src} is version {srcv} but the installed "
            f"package is {binv}; delete {src} and {FIX_SOURCE}"
        )
    if fetch:
        prepare_source(src)
    return Toolchain("debian", DEBIAN_RUNTIME_DIR, src, binv)


def fetch_debian_source(binary_version: str) -> None:
    """`apt-get source openfoam=<version>` into the cache (needs a deb-src entry)."""
    if shutil.which("apt-get") is None or shutil.which("dpkg-source") is None:
        raise UserError(f"OpenFOAM source: apt-get/dpkg-source missing; {FIX_SOURCE}")
    dest = debian_source_dir(binary_version).parent
    dest.mkdir(parents=True, exist_ok=True)
    r = _run(["apt-get", "source", f"{DEBIAN_PACKAGE}={source_version_of(binary_version)}"], cwd=dest)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise UserError(f"OpenFOAM source: `apt-get source` failed ({last}); {FIX_SOURCE}")


@dataclass(frozen=True)
class Petsc:
    """Where PETSc's headers and library are, and the MPI headers it needs."""

    include: Path
    lib: Path
    mpi_include: Path | None
    version: str | None


def petsc_dir() -> Path:
    """PETSC_DIR if the user set one, else Debian's alternative link."""
    val = os.environ.get("FOAMGRAN_PETSC_DIR") or os.environ.get("PETSC_DIR")
    return Path(val) if val else DEBIAN_PETSC_DIR


def petsc_version(include: Path) -> str | None:
    """x.y.z from petscversion.h (None if the header is missing)."""
    try:
        text = (include / "petscversion.h").read_text(errors="replace")
    except OSError:
        return None
    parts = [re.search(rf"#define\s+PETSC_VERSION_{k}\s+(\d+)", text) for k in ("MAJOR", "MINOR", "SUBMINOR")]
    return ".".join(m.group(1) for m in parts) if all(parts) else None  # type: ignore[union-attr]


def mpi_include_dir() -> Path | None:
    """The folder with mpi.h (OpenMPI's wrapper compiler, else pkg-config)."""
    for cmd in (["mpicc", "--showme:incdirs"], ["pkg-config", "--cflags-only-I", "ompi-c"]):
        if shutil.which(cmd[0]) is None:
            continue
        r = _run(cmd)
        for word in r.stdout.split() if r.returncode == 0 else []:
            d = Path(word.removeprefix("-I"))
            if (d / "mpi.h").is_file():
                return d
    return None


def find_petsc() -> Petsc:
    """PETSc as wmake needs it; the fields are None/missing paths when absent."""
    root = petsc_dir()
    return Petsc(root / "include", root / "lib", mpi_include_dir(), petsc_version(root / "include"))


def require_petsc() -> Petsc:
    """PETSc and the MPI headers, or a UserError saying what is missing."""
    p = find_petsc()
    if p.version is None:
        raise UserError(f"PETSc: {p.include / 'petscversion.h'} not found; {FIX_PETSC}")
    if not list(p.lib.glob(f"lib{PETSC_LIBRARY}.so*")):
        raise UserError(f"PETSc: lib{PETSC_LIBRARY}.so not found in {p.lib}; {FIX_PETSC}")
    if p.mpi_include is None:
        raise UserError("MPI headers: mpi.h not found (mpicc --showme:incdirs); apt-get install libopenmpi-dev")
    return p


def petsc_build_env(p: Petsc) -> dict[str, str]:
    """The variables solver_src's Make/options read. (wmake runs Make/options
    through cpp, which turns the word `linux` in a multiarch path into 1, so
    the paths come in through the environment, never written there.)"""
    return {
        "FOAMGRAN_PETSC_INC": str(p.include),
        "FOAMGRAN_PETSC_LIB": str(p.lib),
        "FOAMGRAN_PETSC_LIBNAME": PETSC_LIBRARY,
        "FOAMGRAN_MPI_INC": str(p.mpi_include),
    }


def debian_build_env(src: Path) -> dict[str, str]:
    """wmake environment matching Debian's build (label 32, DP, system OpenMPI, Gcc Opt)."""
    env = dict(os.environ)
    env.update(
        WM_PROJECT="OpenFOAM",
        WM_PROJECT_VERSION="v1912",
        WM_PROJECT_DIR=str(src),
        WM_DIR=str(src / "wmake"),
        WM_ARCH="linux64",
        WM_COMPILER="Gcc",
        WM_COMPILER_TYPE="system",
        WM_COMPILER_LIB_ARCH="64",
        WM_COMPILE_OPTION="Opt",
        WM_LABEL_SIZE="32",
        WM_LABEL_OPTION="Int32",
        WM_PRECISION_OPTION="DP",
        WM_MPLIB="SYSTEMOPENMPI",
        WM_OPTIONS="linux64Gcc",
        FOAM_SRC=str(src / "src"),
        FOAM_LIBBIN="/usr/lib",
        FOAM_EXT_LIBBIN="/usr/lib",
        FOAM_MPI="openmpi-system",
        WM_NCOMPPROCS=str(min(2, os.cpu_count() or 1)),
    )
    env["PATH"] = f"{src / 'wmake'}:{env.get('PATH', '')}"
    return env


def prepare_source(src: Path) -> None:
    """Build wmake's helpers and the lnInclude folders we compile against."""
    env = debian_build_env(src)
    if not list((src / "platforms" / "tools").glob("*/wmkdepend")):
        r = _run(["make"], cwd=src / "wmake" / "src", env=env)
        if r.returncode != 0:
            raise UserError(f"wmake: building wmake/src failed: {r.stderr.strip()[-300:]}")
    for d in LNINCLUDE_DIRS:
        if not (src / "src" / d / "lnInclude").is_dir():
            r = _run([str(src / "wmake" / "wmakeLnInclude"), "-u", d], cwd=src / "src", env=env)
            if r.returncode != 0:
                raise UserError(f"wmakeLnInclude {d} failed: {r.stderr.strip()[-300:]}")


def solver_digest(tc_version: str) -> str:
    """Hash of solver_src and the toolchain version: rebuild only when it changes."""
    h = hashlib.sha256(tc_version.encode())
    h.update(str(find_petsc().version).encode())
    for f in sorted(SOLVER_SRC_DIR.rglob("*")):
        rel = f.relative_to(SOLVER_SRC_DIR)
        if f.is_file() and "lnInclude" not in rel.parts and not any(
            p.startswith("linux64") for p in rel.parts
        ):
            h.update(str(rel).encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def _build_for(digest: str) -> Build:
    root = data_dir() / "build" / digest
    return Build(root, root / "bin", root / "lib", digest)


def current_build() -> Build | None:
    """The build of the current solver_src, if it exists (no building)."""
    try:
        tc = find_toolchain(fetch=False)
    except UserError:
        return None
    b = _build_for(solver_digest(tc.version))
    return b if (b.root / "STAMP").is_file() else None


def ensure_built(force: bool = False, log=print) -> Build:
    """Build solver_src with wmake unless this exact source is already built.

    A lock file serialises concurrent callers (the cases of a study start
    together); whoever waits finds the finished build.
    """
    tc = find_toolchain(fetch=True)
    b = _build_for(solver_digest(tc.version))
    if (b.root / "STAMP").is_file() and not force:
        return b
    b.root.parent.mkdir(parents=True, exist_ok=True)
    with open(b.root.with_name(b.root.name + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if (b.root / "STAMP").is_file() and not force:
            return b
        return _build(tc, b, log)


def _build(tc: Toolchain, b: Build, log) -> Build:
    log(f"foamgran: building solvers ({tc.mode} toolchain, {tc.version}) into {b.root}")
    tmp = b.root.with_name(b.root.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(SOLVER_SRC_DIR, tmp / "src")
    env = debian_build_env(tc.source_dir) if tc.mode == "debian" else dict(os.environ)
    env.update(petsc_build_env(require_petsc()))
    # Build in tmp and rename only when complete: a failed build never looks
    # finished. (No rpath: the library is found through LD_LIBRARY_PATH.)
    env["FOAM_USER_LIBBIN"] = str(tmp / "lib")
    env["FOAM_USER_APPBIN"] = str(tmp / "bin")
    with open(tmp / "build.log", "w") as blog:
        r = subprocess.run(["sh", "./Allwmake"], cwd=tmp / "src", env=env, stdout=blog, stderr=subprocess.STDOUT)
    missing = [s for s in solver_names(tmp / "src") if not (tmp / "bin" / s).is_file()]
    if r.returncode != 0 or missing or not (tmp / "lib" / "libfoamgranModels.so").is_file():
        errs = [ln for ln in (tmp / "build.log").read_text(errors="replace").splitlines() if "error:" in ln]
        raise UserError(
            f"build: wmake failed ({errs[0].strip()[:200] if errs else 'see log'}); "
            f"full log in {tmp / 'build.log'}"
        )
    shutil.rmtree(b.root, ignore_errors=True)
    tmp.rename(b.root)
    (b.root / "STAMP").write_text(f"{b.digest}\n{tc.mode} {tc.version}\n")
    return b


def run_env(build: Build) -> dict[str, str]:
    """Environment for running OpenFOAM utilities and our solvers."""
    env = dict(os.environ)
    tree = user_tree()
    env["WM_PROJECT_DIR"] = str(tree) if tree else str(DEBIAN_RUNTIME_DIR)
    env["PATH"] = f"{build.appbin}:{env.get('PATH', '')}"
    old = env.get("LD_LIBRARY_PATH")
    env["LD_LIBRARY_PATH"] = f"{build.libbin}:{old}" if old else str(build.libbin)
    return env


def require_build() -> Build:
    """The current build, building it first if needed (UserError if impossible)."""
    return ensure_built(force=False, log=lambda m: print(m, flush=True))


def doctor() -> list[Check]:
    """What is found and what is missing, each with the command that fixes it."""
    checks: list[Check] = []
    bm = shutil.which("blockMesh")
    checks.append(Check("OpenFOAM runtime (blockMesh)", bm is not None, bm or "not on PATH", FIX_INSTALL))
    binv = installed_debian_version()
    tree = user_tree()
    if tree:
        checks.append(Check("full OpenFOAM tree", True, str(tree)))
    else:
        checks.append(Check("Debian package openfoam", binv is not None, binv or "not installed", FIX_INSTALL))
        if binv:
            src = debian_source_dir(binv)
            srcv = source_tree_version(src)
            checks.append(Check(
                "OpenFOAM source package (headers, wmake)",
                srcv == source_version_of(binv),
                f"{src} ({srcv or 'missing'})", FIX_SOURCE,
            ))
            wm = list((src / "platforms" / "tools").glob("*/wmkdepend"))
            checks.append(Check("wmake helpers built", bool(wm), str(wm[0]) if wm else "not built", "foamgran build"))
    for tool in ("g++", "make", "mpirun", "foamToVTK", "decomposePar"):
        p = shutil.which(tool)
        checks.append(Check(tool, p is not None, p or "not found",
                            FIX_INSTALL if tool != "g++" else "apt-get install g++ make"))
    pz = find_petsc()
    checks.append(Check(
        "PETSc (petsc-dev)", pz.version is not None,
        f"{pz.version} in {pz.include.parent}" if pz.version else f"{pz.include / 'petscversion.h'} missing",
        FIX_PETSC,
    ))
    libs = sorted(pz.lib.glob(f"lib{PETSC_LIBRARY}.so*"))
    checks.append(Check(
        f"PETSc library lib{PETSC_LIBRARY}", bool(libs), str(libs[0]) if libs else f"not in {pz.lib}", FIX_PETSC,
    ))
    checks.append(Check(
        "MPI headers (mpi.h)", pz.mpi_include is not None, str(pz.mpi_include or "not found"),
        "apt-get install libopenmpi-dev (petsc-dev brings it)",
    ))
    b = current_build()
    checks.append(Check(
        "foamgran solvers built for current solver_src",
        b is not None, str(b.root) if b else "not built", "foamgran build",
    ))
    return checks
