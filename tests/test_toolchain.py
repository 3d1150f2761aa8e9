"""Toolchain checks that need no build: versions, source-tree detection, doctor."""

from __future__ import annotations

import re

import pytest
from conftest import HAVE_OPENFOAM

from foamgran import toolchain
from foamgran.errors import UserError


def test_version_mapping():
    assert toolchain.source_version_of("1912.200626-1+b1") == "1912.200626-1"
    assert toolchain.source_version_of("1912.200626-1") == "1912.200626-1"
    assert toolchain.upstream_of("1912.200626-1") == "1912.200626"


@pytest.mark.skipif(not HAVE_OPENFOAM or toolchain.installed_debian_version() is None,
                    reason="needs Debian's openfoam package")
def test_mismatched_source_tree_is_refused(tmp_path, monkeypatch):
    src = tmp_path / "openfoam-src"
    (src / "debian").mkdir(parents=True)
    (src / "debian" / "changelog").write_text("openfoam (2006.200710-1) unstable; urgency=medium\n")
    monkeypatch.setenv("FOAMGRAN_OPENFOAM_SRC", str(src))
    monkeypatch.delenv("FOAMGRAN_OPENFOAM_DIR", raising=False)
    monkeypatch.delenv("WM_PROJECT_DIR", raising=False)
    with pytest.raises(UserError) as e:
        toolchain.find_toolchain(fetch=False)
    assert "2006.200710-1" in str(e.value) and "installed" in str(e.value)


def test_user_tree_detection(tmp_path, monkeypatch):
    tree = tmp_path / "OpenFOAM-v1912"
    (tree / "wmake").mkdir(parents=True)
    (tree / "wmake" / "wmake").write_text("#!/bin/sh\n")
    (tree / "src" / "OpenFOAM" / "Make").mkdir(parents=True)
    monkeypatch.setenv("FOAMGRAN_OPENFOAM_DIR", str(tree))
    assert toolchain.user_tree() == tree
    tc = toolchain.find_toolchain(fetch=False)
    assert tc.mode == "user-tree" and tc.source_dir == tree


def test_doctor_names_fixes():
    checks = toolchain.doctor()
    assert any("blockMesh" in c.name for c in checks)
    assert all(c.ok or c.fix for c in checks)


def test_doctor_reports_petsc():
    petsc = [c for c in toolchain.doctor() if c.name.startswith("PETSc (")]
    assert len(petsc) == 1
    if petsc[0].ok:
        assert re.match(r"\d+\.\d+\.\d+ in ", petsc[0].detail)


def test_missing_petsc_is_named(tmp_path, monkeypatch):
    monkeypatch.setenv("FOAMGRAN_PETSC_DIR", str(tmp_path))
    petsc = [c for c in toolchain.doctor() if c.name.startswith("PETSc")]
    assert petsc and not any(c.ok for c in petsc)
    assert all("petsc-dev" in c.fix for c in petsc)
    with pytest.raises(UserError, match="PETSc"):
        toolchain.require_petsc()
