"""Added masses of a hull from a triangulated surface (``hoverlta hull-mesh``).

The mesh's volume, centroid and 6x6 added-mass matrix (:mod:`hoverlta.core.mesh_panel`),
and what a vehicle file's ``[added_mass]`` takes from it for a hull whose axis
is the mesh's x axis: the axial and transverse added masses, the lateral
added-mass centres (from the sway-yaw and heave-pitch couplings) and the pitch
and yaw added inertias about them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hoverlta.analysis.rows import Row, rows_to_dict
from hoverlta.core.mesh_panel import MeshAddedMass, MeshError, mesh_added_mass
from hoverlta.model.errors import FieldProblem
from hoverlta.model.mesh_file import MeshFileError, read_mesh

__all__ = ["HullMeshResult", "hull_mesh"]

MODES = ("u", "v", "w", "p", "q", "r")


@dataclass(frozen=True)
class HullMeshResult:
    """A mesh hull's added masses at density ``rho`` (SI).

    Attributes
    ----------
    source : str
        The mesh file.
    rho : float
        Fluid density [kg/m^3].
    solution : MeshAddedMass
        Per unit density, about the volume centroid.
    """

    source: str
    rho: float
    solution: MeshAddedMass

    @property
    def matrix(self) -> np.ndarray:
        """The 6x6 added-mass matrix about the volume centroid [kg, kg m, kg m^2]."""
        return self.rho * self.solution.matrix

    def sections(self) -> dict[str, list[Row]]:
        """Titled rows: the body, and the ``[added_mass]`` values for a hull along x."""
        s, m = self.solution, self.matrix
        x_y = m[1, 5] / m[1, 1]  # yaw: the sway added mass's centre along x
        x_z = -m[2, 4] / m[2, 2]  # pitch: the heave added mass's centre along x
        return {
            "body": [
                Row("panels", "Triangles", float(s.panels)),
                Row("volume", "Volume", s.volume, "volume"),
                Row("centroid_x", "Volume centroid x (mesh axes)", float(s.centroid[0]), "length"),
                Row("centroid_y", "Volume centroid y", float(s.centroid[1]), "length"),
                Row("centroid_z", "Volume centroid z", float(s.centroid[2]), "length"),
                Row("rho", "Density", self.rho, "density"),
                Row(
                    "asymmetry", "Asymmetry of the computed matrix (discretisation)", s.asymmetry
                ),  # fmt: skip
            ],
            "added_mass": [
                Row("M_Ax", "M_Ax (along the mesh's x)", m[0, 0], "mass"),
                Row("M_Ay", "M_Ay", m[1, 1], "mass"),
                Row("M_Az", "M_Az", m[2, 2], "mass"),
                Row("I_roll", "Roll added inertia about the centroid", m[3, 3], "inertia"),
                Row("X_A_yaw", "Sway added-mass centre: x from the centroid", x_y, "length"),
                Row(
                    "X_A_pitch", "Heave added-mass centre: x from the centroid", x_z, "length"
                ),  # fmt: skip
                Row(
                    "I_A_yaw",
                    "Yaw added inertia about the sway centre",
                    m[5, 5] - m[1, 5] ** 2 / m[1, 1],
                    "inertia",
                ),  # fmt: skip
                Row(
                    "I_A_pitch",
                    "Pitch added inertia about the heave centre",
                    m[4, 4] - m[2, 4] ** 2 / m[2, 2],
                    "inertia",
                ),  # fmt: skip
            ],
        }

    def to_dict(self) -> dict:
        """JSON-ready: the rows, the matrix and its modes."""
        out: dict = {"mesh": self.source, "units": "SI"}
        for name, rows in self.sections().items():
            out[name] = rows_to_dict(rows)
        out["matrix"] = self.matrix.tolist()
        out["modes"] = list(MODES)
        out["frame"] = ("the mesh's axes, about its volume centroid; modes u, v, w (translation) "
                        "and p, q, r (rotation)")  # fmt: skip
        return out


def hull_mesh(path: str | Path, rho: float, scale: float = 1.0) -> HullMeshResult:
    """Read a mesh file and compute its added masses.

    Parameters
    ----------
    path : str or pathlib.Path
        An ``.stl`` or ``.obj`` file of a closed surface.
    rho : float
        Fluid density [kg/m^3].
    scale : float
        Metres per unit of the file's coordinates [m].

    Raises
    ------
    MeshFileError
        The file is not a readable closed, consistently oriented triangulated surface.
    """
    vertices, faces = read_mesh(path, scale)
    try:
        solution = mesh_added_mass(vertices, faces)
    except MeshError as exc:
        raise MeshFileError([FieldProblem("", str(exc))], str(path)) from None
    return HullMeshResult(source=str(path), rho=rho, solution=solution)
