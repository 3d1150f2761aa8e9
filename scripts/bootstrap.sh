#!/usr/bin/env bash
# Idempotent set-up on Debian 12: everything foamgran needs, nothing twice.
#  1. Debian packages: openfoam (runtime, v1912), g++/make/dpkg-dev (build),
#     python3-venv, libmumps-seq-dev + python3-dev + libopenblas0-serial (the
#     coupled solver's MUMPS LU), petsc-dev (the Newton solver's SNES),
#     chromium (the test that renders the study's report.html headless); a
#     deb-src entry so `apt-get source openfoam` works.
#  2. OpenFOAM's source package of the installed version (headers, wmake),
#     unpacked under ~/.cache/foamgran/src (done by `foamgran build`).
#  3. The virtual environment .venv with foamgran (editable) and its tests.
#  4. `foamgran build`: our solvers, built once per solver_src version into
#     ~/.local/share/foamgran/build/<hash>.
# It prints a line per step it takes; apt's and pip's output goes to
# .venv/bootstrap.log (this run's), whose tail it shows if a step fails.
set -euo pipefail
cd "$(dirname "$0")/.."

mkdir -p .venv
LOG="$PWD/.venv/bootstrap.log"
: >"$LOG"

say() {
    echo "bootstrap: $*"
    echo "bootstrap: $*" >>"$LOG"
}

# step WHAT CMD...: run CMD with its output in the log; on failure show the
# log's last lines and where the whole of it is, and stop
step() {
    local what=$1
    shift
    echo "+ $*" >>"$LOG"
    if ! "$@" >>"$LOG" 2>&1; then
        echo "bootstrap: $what failed; the end of its output:" >&2
        tail -n 25 "$LOG" | sed 's/^/    /' >&2
        echo "bootstrap: the whole output is in $LOG" >&2
        exit 1
    fi
}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

need=()
command -v blockMesh >/dev/null 2>&1 || need+=(openfoam)
command -v g++ >/dev/null 2>&1 || need+=(g++)
command -v make >/dev/null 2>&1 || need+=(make)
command -v dpkg-source >/dev/null 2>&1 || need+=(dpkg-dev)
command -v mpirun >/dev/null 2>&1 || need+=(openmpi-bin)
python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
# python-mumps compiles against Debian's sequential MUMPS (and Python's headers);
# OpenBLAS makes MUMPS's dense kernels ~3x faster than the reference BLAS
[ -e /usr/include/dmumps_c.h ] && [ -e /usr/lib/x86_64-linux-gnu/libdmumps_seq.so ] || need+=(libmumps-seq-dev)
[ -e /usr/include/python3.11/Python.h ] || need+=(python3-dev)
[ -d /usr/lib/x86_64-linux-gnu/openblas-serial ] || need+=(libopenblas0-serial)
# the OpenFOAM Newton solver: PETSc 3.18 (MUMPS, hypre, SuperLU_dist) on the same OpenMPI
[ -e /usr/lib/petsc/include/petscversion.h ] || need+=(petsc-dev)
# headless Chromium: tests/test_report_render.py opens report.html as a browser would
command -v chromium >/dev/null 2>&1 || need+=(chromium)

# `apt-get source` needs a deb-src line for Debian's main archive
if ! grep -RqsE '^(deb-src|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    say "adding a deb-src entry (/etc/apt/sources.list.d/foamgran-src.sources) for apt-get source openfoam"
    $SUDO tee /etc/apt/sources.list.d/foamgran-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    fresh_src=1
fi

if [ ${#need[@]} -gt 0 ] || [ -n "${fresh_src:-}" ]; then
    say "apt-get update${need[*]:+; installing ${need[*]}}"
    step "apt-get update" $SUDO apt-get update -q
    if [ ${#need[@]} -gt 0 ]; then
        step "apt-get install" $SUDO apt-get install -y -q --no-install-recommends "${need[@]}"
    fi
fi

# Python environment: reinstall only when pyproject.toml changed
stamp=.venv/.foamgran-installed
if [ ! -x .venv/bin/python ]; then
    say "creating the virtual environment .venv"
    step "python3 -m venv" python3 -m venv .venv
fi
if [ ! -f "$stamp" ] || ! cmp -s pyproject.toml "$stamp"; then
    say "installing foamgran and its Python packages into .venv (a few minutes the first time)"
    step "pip install --upgrade pip" .venv/bin/python -m pip install --upgrade pip
    # the venv first on PATH: python-mumps's build runs a `#!/usr/bin/env python`
    # script, and a bare `python` may be missing or a pyenv shim that fails there
    step "pip install -e '.[test]'" env PATH="$PWD/.venv/bin:$PATH" .venv/bin/python -m pip install -e '.[test]'
    cp pyproject.toml "$stamp"
fi

# Headers + wmake from the source package, then our solvers (only if changed);
# foamgran build prints its own few lines and keeps the compiler's in build.log
.venv/bin/foamgran build 2>&1 | tee -a "$LOG"
say "ready; the set-up's output is in $LOG"
