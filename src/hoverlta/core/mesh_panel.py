"""Added-mass matrix of a closed triangulated body by a 3-D panel method.

The direct (Green) boundary-element formulation with a constant potential on
each flat triangle, collocated at the centroids ``c_i``:

    1/2 phi_i - sum_j D_ij phi_j = - sum_j S_ij dphi/dn_j,
    S_ij = int_j dS / (4 pi |c_i - q|),   D_ij = int_j d/dn_q (1 / (4 pi |c_i - q|)) dS,

for the potentials of the six rigid-body modes (u, v, w, p, q, r about the
volume centroid ``c``; ``dphi/dn = n`` and ``(x - c) x n``). The double layer
of a flat triangle is exactly minus its solid angle seen from ``c_i`` over
``4 pi`` (Van Oosterom and Strackee); the single layer uses the centroid for
far triangles, a 64-triangle subdivision for near ones, and on the triangle
itself the exact integral of ``1/R`` from a point in its plane. The added
masses are ``m_kl = -rho int_S phi_k dphi_l/dn dS``. Everything is per unit
fluid density (SI): masses m^3, couplings m^4, inertias m^5. Derivation and
convergence: docs/mass-properties.md section 2.5; for a body of revolution the
axisymmetric method (:mod:`hoverlta.core.hull_panel`) is far more accurate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["MeshAddedMass", "MeshError", "mesh_added_mass", "mesh_volume_centroid"]

_NEAR = 3.0  # panels within this many panel sizes of a centroid: subdivided
_LEVELS = 3  # subdivision levels of a near panel (4^3 = 64 sub-triangles)
_BLOCK = 256  # rows of the influence matrices built at a time


class MeshError(ValueError):
    """A mesh that is not a closed, consistently oriented triangulated surface."""


@dataclass(frozen=True)
class MeshAddedMass:
    """The added-mass matrix of a closed body per unit fluid density.

    Attributes
    ----------
    volume : float
        Enclosed volume [m^3].
    centroid : numpy.ndarray, shape (3,)
        Volume centroid in the mesh's coordinates [m]: the reference point of
        ``matrix`` (rotations about axes through it).
    matrix : numpy.ndarray, shape (6, 6)
        Added masses per density in modes u, v, w, p, q, r: symmetric part
        [m^3, m^4, m^5].
    asymmetry : float
        Largest ``|m_kl - m_lk|`` in units of the body's ``V``, ``V L``, ``V L^2``
        (``L = V^(1/3)``) [-]: the size of the discretisation error.
    panels : int
        Number of triangles.
    """

    volume: float
    centroid: NDArray[np.float64]
    matrix: NDArray[np.float64]
    asymmetry: float
    panels: int


def _check_closed(faces: NDArray[np.intp], n_vertices: int) -> None:
    """Every edge shared by exactly two triangles, traversed once each way."""
    if faces.ndim != 2 or faces.shape[1] != 3 or faces.shape[0] < 4:
        raise MeshError("a closed surface needs at least 4 triangles, given as (n, 3) indices")
    if faces.min() < 0 or faces.max() >= n_vertices:
        raise MeshError("a triangle refers to a vertex that does not exist")
    if np.any((faces[:, 0] == faces[:, 1]) | (faces[:, 1] == faces[:, 2])
              | (faces[:, 0] == faces[:, 2])):  # fmt: skip
        raise MeshError("a triangle repeats a vertex (degenerate)")
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    keys = directed[:, 0] * n_vertices + directed[:, 1]
    if np.unique(keys).size != keys.size:
        raise MeshError("an edge is used twice in the same direction: the triangles are not "
                        "consistently oriented (or the surface is not a manifold)")  # fmt: skip
    reverse = directed[:, 1] * n_vertices + directed[:, 0]
    if not np.all(np.isin(reverse, keys)):
        raise MeshError("the surface is not closed (an edge belongs to one triangle only)")


def mesh_volume_centroid(vertices: ArrayLike, faces: ArrayLike) -> tuple[float, NDArray]:
    """Signed volume and centroid of a closed triangulated surface (divergence theorem).

    Parameters
    ----------
    vertices : array_like, shape (m, 3)
        Vertex positions [m].
    faces : array_like of int, shape (n, 3)
        Triangles as vertex indices, counter-clockwise seen from outside for a
        positive volume.

    Returns
    -------
    volume : float
        [m^3] (negative for inward-facing triangles).
    centroid : numpy.ndarray, shape (3,)
        [m].
    """
    v = np.asarray(vertices, dtype=float)
    a, b, c = (v[np.asarray(faces)[:, k]] for k in range(3))
    tet = np.einsum("ij,ij->i", a, np.cross(b, c)) / 6.0  # tetrahedra with the origin
    volume = float(tet.sum())
    centroid = (tet[:, None] * (a + b + c)).sum(axis=0) / (4.0 * volume)
    return volume, centroid


def _in_plane_inverse_distance(p: NDArray, tri: NDArray) -> NDArray:
    """``int_T dS / |p - q|`` for points ``p`` (k, 3) in the planes of triangles ``tri`` (k, 3, 3).

    Sum over the edges of ``d_e ln((R_a + R_b + l) / (R_a + R_b - l))``, ``d_e`` the
    distance of ``p`` from the edge's line (positive inside) [m].
    """
    total = np.zeros(p.shape[0])
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    for k in range(3):
        a, b = tri[:, k], tri[:, (k + 1) % 3]
        edge = b - a
        length = np.linalg.norm(edge, axis=1)
        inward = np.cross(normal, edge) / length[:, None]
        d = np.einsum("ij,ij->i", p - a, inward)
        ra, rb = np.linalg.norm(p - a, axis=1), np.linalg.norm(p - b, axis=1)
        total += d * np.log((ra + rb + length) / (ra + rb - length))
    return total


def _subdivide(tri: NDArray, levels: int) -> tuple[NDArray, NDArray]:
    """Centroids (k, 4^levels, 3) and areas (k, 4^levels) of a regular subdivision."""
    t = tri[:, None]  # (k, 1, 3, 3)
    for _ in range(levels):
        a, b, c = t[:, :, 0], t[:, :, 1], t[:, :, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        parts = ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))
        t = np.concatenate([np.stack(s, axis=2) for s in parts], axis=1)
    centres = t.mean(axis=2)
    areas = 0.5 * np.linalg.norm(np.cross(t[:, :, 1] - t[:, :, 0], t[:, :, 2] - t[:, :, 0]),
                                 axis=-1)  # fmt: skip
    return centres, areas


def _solid_angle(p: NDArray, tri: NDArray) -> NDArray:
    """Signed solid angle of triangles ``tri`` (n, 3, 3) seen from points ``p`` (b, 3), (b, n):
    Van Oosterom and Strackee's formula, positive when the triangle's vertices run
    counter-clockwise seen from ``p`` [sr]."""
    a, b, c = (tri[None, :, k, :] - p[:, None, :] for k in range(3))
    la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
    num = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
    den = (la * lb * lc + np.einsum("ijk,ijk->ij", a, b) * lc
           + np.einsum("ijk,ijk->ij", a, c) * lb + np.einsum("ijk,ijk->ij", b, c) * la)  # fmt: skip
    return 2.0 * np.arctan2(num, den)


def mesh_added_mass(vertices: ArrayLike, faces: ArrayLike) -> MeshAddedMass:
    """The 6x6 added-mass matrix per unit density of a closed triangulated body.

    Parameters
    ----------
    vertices : array_like, shape (m, 3)
        Vertex positions [m].
    faces : array_like of int, shape (n, 3)
        Triangles as vertex indices; their orientation may be all inward or all
        outward (the outward one is used).

    Returns
    -------
    MeshAddedMass

    Raises
    ------
    MeshError
        An open, non-manifold or inconsistently oriented surface, a degenerate
        triangle, or no enclosed volume.
    """
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or not np.all(np.isfinite(v)):
        raise MeshError("vertices must be finite (m, 3) coordinates")
    if not np.issubdtype(f.dtype, np.integer):
        raise MeshError("faces must be integer vertex indices")
    _check_closed(f, v.shape[0])
    volume, centroid = mesh_volume_centroid(v, f)
    tri = v[f]
    area2 = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area = 0.5 * np.linalg.norm(area2, axis=1)
    if np.any(area <= 1e-12 * np.max(area)) or not volume or not np.isfinite(volume):
        raise MeshError("a triangle has no area, or the surface encloses no volume")
    if volume < 0:  # inward-facing: turn every triangle
        f, tri, area2, volume = f[:, ::-1], tri[:, ::-1], -area2, -volume
    normal = area2 / (2.0 * area[:, None])
    c = tri.mean(axis=1)
    n = f.shape[0]
    size = np.sqrt(area)
    # single layer S_ij = int_j G dS (G = 1/(4 pi R)) and double layer D_ij = int_j dG/dn_q dS
    # (minus the solid angle of triangle j seen from centroid i over 4 pi: exact), row blocks
    S = np.empty((n, n))
    D = np.empty((n, n))
    sub_centres, sub_areas = _subdivide(tri, _LEVELS)  # once per triangle, for near rows
    for start in range(0, n, _BLOCK):
        rows = slice(start, min(start + _BLOCK, n))
        d = c[rows, None, :] - c[None, :, :]  # (b, n, 3)
        r = np.sqrt(np.einsum("ijk,ijk->ij", d, d))
        np.fill_diagonal(r[:, start:], 1.0)  # the self terms are set below
        S[rows] = area / (4 * np.pi * r)
        D[rows] = -_solid_angle(c[rows], tri) / (4 * np.pi)
        near = np.argwhere(r < _NEAR * np.maximum(size[rows, None], size[None, :]))
        near = near[near[:, 0] + start != near[:, 1]]
        if near.size:
            i, j = near[:, 0] + start, near[:, 1]
            rr = np.linalg.norm(c[i][:, None, :] - sub_centres[j], axis=-1)
            S[i, j] = np.sum(sub_areas[j] / rr, axis=1) / (4 * np.pi)
    diag = np.arange(n)
    S[diag, diag] = _in_plane_inverse_distance(c, tri) / (4 * np.pi)
    D[diag, diag] = 0.0  # a flat triangle seen from a point in its plane
    arm = c - centroid
    b = np.concatenate([normal, np.cross(arm, normal)], axis=1)  # (n, 6) normal velocities
    # 1/2 phi - D phi = -S b, the free term 1/2 = -sum_j D_ij of the closed surface
    phi = np.linalg.solve(0.5 * np.eye(n) - D, -(S @ b))
    raw = -(phi * area[:, None]).T @ b  # m_kl = -int phi_k b_l dS
    sym = 0.5 * (raw + raw.T)
    # the asymmetry in units of the body's: V for masses, V L for couplings, V L^2 inertias
    scale = volume * (volume ** (1 / 3)) ** np.r_[0, 0, 0, 1, 1, 1]
    asym = float(np.max(np.abs(raw - raw.T) / np.sqrt(np.outer(scale, scale))))
    return MeshAddedMass(volume=float(volume), centroid=centroid, matrix=sym, asymmetry=asym,
                         panels=n)  # fmt: skip
