"""Triangulated hull surfaces from STL (binary or ASCII) and Wavefront OBJ files.

A small reader of its own (no mesh library needed): vertices and triangles,
coincident vertices merged (STL repeats them per triangle), polygons of an OBJ
file split into fans. The surface is then checked and solved by
:func:`hoverlta.core.mesh_panel.mesh_added_mass`. Problems are
:class:`MeshFileError` with the file and, where there is one, the line.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from hoverlta.model.errors import FieldProblem, InputError

__all__ = ["MAX_TRIANGLES", "MeshFileError", "read_mesh"]

MAX_TRIANGLES = 20_000
"""Most triangles accepted [-]: the dense panel method needs ``n^2`` memory and ``n^3`` time."""


class MeshFileError(InputError):
    """A mesh file that cannot be read as a triangulated surface."""


def _fail(source: str, where: str, reason: str) -> MeshFileError:
    return MeshFileError([FieldProblem(where, reason)], source)


def _binary_stl(data: bytes, source: str) -> NDArray[np.float64] | None:
    """Triangle corners (n, 3, 3) of a binary STL, or None when ``data`` is not one."""
    if len(data) < 84:
        return None
    (count,) = struct.unpack_from("<I", data, 80)
    if len(data) != 84 + 50 * count:
        return None
    if count > MAX_TRIANGLES:
        raise _fail(source, "", f"{count} triangles; at most {MAX_TRIANGLES}")
    rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                              ("a", "<u2")]), count=count, offset=84)  # fmt: skip
    return rec["v"].astype(float)


def _ascii_stl(text: str, source: str) -> NDArray[np.float64]:
    corners = []
    for number, line in enumerate(text.splitlines(), start=1):
        words = line.split()
        if words[:1] == ["vertex"]:
            try:
                corners.append([float(w) for w in words[1:4]])
            except ValueError:
                raise _fail(source, f"line {number}", "a vertex needs three numbers") from None
            if len(words) != 4:
                raise _fail(source, f"line {number}", "a vertex needs three numbers")
    if not corners or len(corners) % 3:
        raise _fail(source, "", "no triangles (an STL facet has three vertices)")
    if len(corners) // 3 > MAX_TRIANGLES:
        raise _fail(source, "", f"{len(corners) // 3} triangles; at most {MAX_TRIANGLES}")
    return np.array(corners).reshape(-1, 3, 3)


def _obj(text: str, source: str) -> tuple[NDArray, NDArray]:
    vertices: list[list[float]] = []
    faces: list[list[int]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        words = line.split()
        if not words or words[0] not in ("v", "f"):
            continue
        if words[0] == "v":
            try:
                vertices.append([float(w) for w in words[1:4]])
            except ValueError:
                raise _fail(source, f"line {number}", "a vertex needs three numbers") from None
            if len(words) < 4:
                raise _fail(source, f"line {number}", "a vertex needs three numbers")
            continue
        try:
            idx = [int(w.split("/")[0]) for w in words[1:]]
        except ValueError:
            raise _fail(source, f"line {number}", "a face lists vertex numbers") from None
        if len(idx) < 3:
            raise _fail(source, f"line {number}", "a face needs at least three vertices")
        here = len(vertices)
        idx = [i - 1 if i > 0 else here + i for i in idx]  # 1-based, or relative (negative)
        if any(not 0 <= i < here for i in idx):
            raise _fail(source, f"line {number}", "a face refers to a vertex not defined before")
        faces += [[idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1)]
        if len(faces) > MAX_TRIANGLES:
            raise _fail(source, "", f"more than {MAX_TRIANGLES} triangles")
    if not faces:
        raise _fail(source, "", "no faces ('f' lines)")
    return np.array(vertices, dtype=float), np.array(faces, dtype=np.intp)


def _merge(corners: NDArray) -> tuple[NDArray, NDArray]:
    """Shared vertices of triangle corners (n, 3, 3): coincident to 1e-9 of the size merged."""
    pts = corners.reshape(-1, 3)
    size = float(np.max(np.ptp(pts, axis=0))) or 1.0
    key = np.round(pts / (1e-9 * size)).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return pts[first], inverse.reshape(-1, 3)


def read_mesh(path: str | Path, scale: float = 1.0) -> tuple[NDArray, NDArray]:
    """Vertices and triangles of a mesh file (``.stl`` or ``.obj``).

    Parameters
    ----------
    path : str or pathlib.Path
        The file; its suffix says the format.
    scale : float
        Metres per unit of the file's coordinates [m] (e.g. 0.3048 for feet).

    Returns
    -------
    vertices : numpy.ndarray, shape (m, 3)
        [m].
    faces : numpy.ndarray of int, shape (n, 3)

    Raises
    ------
    MeshFileError
        Not an STL or OBJ file, no triangles, a malformed line, too many triangles
        or coordinates that are not finite.
    OSError
        The file cannot be read.
    """
    path = Path(path)
    source = str(path)
    suffix = path.suffix.lower()
    if suffix not in (".stl", ".obj"):
        raise _fail(source, "", "a mesh file must end in .stl or .obj")
    data = path.read_bytes()
    if suffix == ".stl":
        corners = _binary_stl(data, source)
        if corners is None:
            corners = _ascii_stl(data.decode("utf-8", errors="replace"), source)
        vertices, faces = _merge(corners)
    else:
        vertices, faces = _obj(data.decode("utf-8", errors="replace"), source)
    if not np.all(np.isfinite(vertices)):
        raise _fail(source, "", "a vertex coordinate is not a finite number")
    return vertices * scale, faces
