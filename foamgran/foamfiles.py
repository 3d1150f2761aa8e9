"""OpenFOAM files (dictionaries, polyMesh lists, fields), read and written through PyFoam.

The one place where foamgran reads or writes an OpenFOAM file other than by
rendering a template (casefiles.render_tree) or by running an OpenFOAM utility.
PyFoam, not foamlib: foamlib 1.7.10 reads a 72x164 vessel field 30x faster
(19 ms against 624 ms for P, 11044 cells), but it writes a nonuniform scalar
list of 3, 6 or 9 values (the boundary values of a patch of that many faces)
as one uniform tensor, which OpenFOAM cannot read (docs/notebook/).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from PyFoam.Basics.DataStructures import DictProxy, Dimension, Field, Vector
from PyFoam.RunDictionary.ParsedParameterFile import ParsedBoundaryDict, ParsedParameterFile, WriteParameterFile


def read_entry(path: Path, *keywords: str, default: Any = None) -> Any:
    """The value of one (possibly nested) entry of a dictionary file, or default."""
    value: Any = ParsedParameterFile(str(path), noVectorOrTensor=True).content
    for key in keywords:
        if not hasattr(value, "get") or key not in value:
            return default
        value = value[key]
    return value


def _foam(value: Any) -> Any:
    """Python values as PyFoam writes them: mappings as sub-dictionaries."""
    if isinstance(value, Mapping):
        d = DictProxy()
        for k, v in value.items():
            d[k] = _foam(v)
        return d
    return value


def write_dictionary(path: Path, entries: Mapping[str, Any], location: str | None = None) -> None:
    """A dictionary file holding `entries` (mappings are sub-dictionaries, lists
    are lists), with a FoamFile header; an existing file is replaced."""
    f = WriteParameterFile(str(path), className="dictionary")
    if location:
        f.header["location"] = f'"{location}"'
    for key, value in entries.items():
        f[key] = _foam(value)
    f.writeFile()


def update_dictionary(path: Path, entries: Mapping[str, Any]) -> None:
    """Set entries of an existing dictionary file, keeping the others: a
    mapping goes into the sub-dictionary of that name (made if missing), so
    {"Newton": {"maxIter": 4}} changes Newton's maxIter alone. PyFoam writes
    the file again: its values stay, its comments are moved or lost."""
    f = ParsedParameterFile(str(path))

    def merge(into: Any, new: Mapping[str, Any]) -> None:
        for k, v in new.items():
            if isinstance(v, Mapping):
                if k not in into or not hasattr(into[k], "get"):
                    into[k] = DictProxy()
                merge(into[k], v)
            else:
                into[k] = v

    merge(f.content, entries)
    f.writeFile()


def read_list(path: Path) -> list:
    """The list a headed list file holds (polyMesh points, faces, owner,
    neighbour): vectors as lists of their three components."""
    return ParsedParameterFile(str(path), listDictWithHeader=True, noVectorOrTensor=True).content


def write_points(path: Path, points: np.ndarray) -> None:
    """Replace a polyMesh points file (a headed vectorField) by `points` (n x 3),
    every digit written; the other polyMesh files are left as they are."""
    f = ParsedParameterFile(str(path), listDictWithHeader=True, noVectorOrTensor=True)
    f.content = [_Vector(*row) for row in np.asarray(points, dtype=float).tolist()]
    f.writeFile()


def read_boundary(path: Path) -> list[tuple[str, dict]]:
    """polyMesh/boundary: (patch name, its entries) in the file's order."""
    return list(ParsedBoundaryDict(str(path)).content.items())


class _Vector(Vector):
    """A vector written with every digit (PyFoam's own writes %g, six)."""

    def __str__(self) -> str:
        return "(" + " ".join(map(repr, self.vals)) + ")"


def _field(values: np.ndarray) -> Field:
    """A nonuniform List<scalar> or List<vector> (rows of 3), every digit written
    (float's repr: the shortest text that reads back as the same double)."""
    a = np.asarray(values, dtype=float)
    if a.ndim == 1:
        return Field(a.tolist(), name="List<scalar>")
    return Field([_Vector(*row) for row in a.tolist()], name="List<vector>")


def write_field(path: Path, class_: str, dimensions: Sequence[float], internal: np.ndarray,
                boundary: Mapping[str, Mapping[str, Any]], location: str) -> None:
    """A field file (vol*/surface*Field) in ascii, as the solvers write theirs;
    boundary: patch -> entries, arrays among them written as nonuniform lists."""
    f = WriteParameterFile(str(path), className=class_)
    f.header["location"] = f'"{location}"'
    f["dimensions"] = Dimension(*dimensions)
    f["internalField"] = _field(internal)
    f["boundaryField"] = _foam({name: {k: _field(v) if isinstance(v, np.ndarray) else v for k, v in entries.items()}
                                for name, entries in boundary.items()})
    f.writeFile()
