"""The 3-D panel method for a triangulated hull (core/mesh_panel) and its mesh files."""

import json
import struct

import numpy as np
import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.core.hull import lamb_coefficients
from hoverlta.core.hull_panel import meridian_panels, panel_added_mass
from hoverlta.core.mesh_panel import MeshError, mesh_added_mass, mesh_volume_centroid
from hoverlta.model.mesh_file import MeshFileError, read_mesh

DOCS_PROFILE = ((0, 0), (0.05, 0.45), (0.2, 0.85), (0.4, 1.0), (0.7, 0.8), (0.95, 0.2), (1, 0))


def icosphere(level: int):
    """Unit sphere: an icosahedron subdivided ``level`` times, outward triangles."""
    t = (1 + 5**0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t],
         [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]  # fmt: skip
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]  # fmt: skip
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    index: dict = {}  # edge -> its midpoint's vertex (shared by every level)

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in index:
            m = verts[a] + verts[b]
            index[key] = len(verts)
            verts.append(m / np.linalg.norm(m))
        return index[key]

    for _ in range(level):
        f = [g for a, b, c in f for g in ([a, mid(a, b), mid(c, a)], [b, mid(b, c), mid(a, b)],
                                           [c, mid(c, a), mid(b, c)],
                                           [mid(a, b), mid(b, c), mid(c, a)])]  # fmt: skip
    return np.array(verts), np.array(f)


def revolved(profile, length, radius, around=24, panels=30):
    """A triangulated body of revolution about x of a profile (poles as single vertices)."""
    x, r = meridian_panels([p[0] * length for p in profile], [p[1] * radius for p in profile],
                           panels)  # fmt: skip
    th = 2 * np.pi * np.arange(around) / around
    rings = [(xi, ri) for xi, ri in zip(x[1:-1], r[1:-1], strict=True)]
    verts = [[x[0], 0, 0]] + [[xi, ri * np.cos(t), ri * np.sin(t)] for xi, ri in rings
                              for t in th] + [[x[-1], 0, 0]]  # fmt: skip
    n, last = len(rings), len(rings) * around + 1
    faces = []
    for k in range(around):
        k1 = (k + 1) % around
        faces.append([0, 1 + k1, 1 + k])
        for i in range(n - 1):
            a, b = 1 + i * around + k, 1 + i * around + k1
            faces += [[a, b, b + around], [a, b + around, a + around]]
        faces.append([last, 1 + (n - 1) * around + k, 1 + (n - 1) * around + k1])
    return np.array(verts, float), np.array(faces)


@pytest.fixture(scope="module")
def sphere():
    v, f = icosphere(3)  # 1280 triangles
    return v * 0.5, f, mesh_added_mass(v * 0.5, f)


def test_sphere_is_half_the_displaced_mass(sphere):
    _, f, m = sphere
    volume = 4 / 3 * np.pi * 0.125
    assert m.panels == f.shape[0] == 1280
    np.testing.assert_allclose(np.diag(m.matrix)[:3] / volume, 0.5, rtol=1e-2)
    assert np.max(np.abs(np.diag(m.matrix)[3:])) < 1e-5 * volume * 0.25  # no rotation inertia
    assert np.max(np.abs(m.matrix[:3, 3:])) < 1e-6 * volume * 0.5  # no coupling at the centre


def test_error_falls_with_refinement():
    err = []
    for level in (1, 2):
        v, f = icosphere(level)
        m = mesh_added_mass(v, f)
        err.append(abs(m.matrix[0, 0] / (4 / 3 * np.pi) / 0.5 - 1))
    err.append(abs(0.4967768 / 0.5 - 1))  # level 3: the fixture's value, 1280 triangles
    assert err[0] > 2.5 * err[1] > 2.5 * err[2], err  # about second order: 8.0, 2.2, 0.64 %


def test_spheroid_against_lamb():
    v, f = icosphere(3)
    m = mesh_added_mass(v * np.array([2.0, 0.5, 0.5]), f)  # L/D = 4
    k = lamb_coefficients(4.0)
    volume = 4 / 3 * np.pi * 2.0 * 0.25
    assert m.matrix[0, 0] / volume == pytest.approx(float(k.k1), rel=0.02)
    assert m.matrix[1, 1] / volume == pytest.approx(float(k.k2), rel=0.02)
    assert m.matrix[2, 2] == pytest.approx(m.matrix[1, 1], rel=1e-3)
    inertia = volume * (4.0 + 0.25) / 5
    assert m.matrix[5, 5] / inertia == pytest.approx(float(k.k_prime), rel=0.03)


def test_revolved_profile_against_the_axisymmetric_method():
    v, f = revolved(DOCS_PROFILE, 120.0, 15.0, around=20, panels=26)  # 960 triangles
    m = mesh_added_mass(v, f)
    x, r = meridian_panels([p[0] * 120 for p in DOCS_PROFILE], [p[1] * 15 for p in DOCS_PROFILE])
    a = panel_added_mass(x, r)
    assert m.matrix[0, 0] == pytest.approx(a.axial, rel=0.03)
    assert m.matrix[1, 1] == pytest.approx(a.lateral, rel=0.03)
    assert m.matrix[5, 5] == pytest.approx(a.rotation_centroid, rel=0.04)
    # the lateral added-mass centre aft of the centroid (+x aft in the profile): both methods
    assert m.matrix[1, 5] / m.matrix[1, 1] == pytest.approx(a.centre - a.centroid, rel=0.05)
    # a regular polygon's area is the same fraction of the circle's at every station
    assert m.centroid[0] == pytest.approx(a.centroid, rel=1e-12)


def test_moved_turned_and_inverted_meshes_give_the_same_body():
    v, f = icosphere(2)
    v = v * np.array([1.5, 0.5, 0.4])  # an ellipsoid, three different axes
    base = mesh_added_mass(v, f)
    moved = mesh_added_mass(v + np.array([10.0, -3.0, 2.0]), f)
    np.testing.assert_allclose(moved.matrix, base.matrix, atol=1e-9 * np.abs(base.matrix).max())
    np.testing.assert_allclose(moved.centroid, base.centroid + [10.0, -3.0, 2.0], atol=1e-12)
    inverted = mesh_added_mass(v, f[:, ::-1])  # inward triangles: turned round
    np.testing.assert_allclose(inverted.matrix, base.matrix, rtol=1e-12, atol=1e-15)
    c, s = np.cos(0.4), np.sin(0.4)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    turned = mesh_added_mass(v @ rot.T, f)
    big = np.zeros((6, 6))
    big[:3, :3] = big[3:, 3:] = rot
    np.testing.assert_allclose(turned.matrix, big @ base.matrix @ big.T,
                               atol=1e-9 * np.abs(base.matrix).max())  # fmt: skip


def test_volume_and_centroid_exact_for_a_polyhedron():
    v = np.array([[0, 0, 0], [2, 0, 0], [0, 3, 0], [0, 0, 4]], float) + 1.0
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    volume, centroid = mesh_volume_centroid(v, f)
    assert volume == pytest.approx(4.0)  # 2 * 3 * 4 / 6
    np.testing.assert_allclose(centroid, np.array([0.5, 0.75, 1.0]) + 1.0)


def test_bad_surfaces_refused():
    v, f = icosphere(1)
    with pytest.raises(MeshError, match="not closed"):
        mesh_added_mass(v, f[1:])
    g = f.copy()
    g[0] = g[0, ::-1]
    with pytest.raises(MeshError, match="consistently oriented"):
        mesh_added_mass(v, g)
    with pytest.raises(MeshError, match="does not exist"):
        mesh_added_mass(v, np.vstack([f, [[0, 1, 999]]]))


def _write_stl_binary(path, v, f):
    with open(path, "wb") as fh:
        fh.write(b"hoverlta test".ljust(80, b" ") + struct.pack("<I", len(f)))
        for tri in v[f]:
            fh.write(struct.pack("<12fH", 0, 0, 0, *tri.ravel(), 0))


def _write_stl_ascii(path, v, f):
    lines = ["solid s"]
    for tri in v[f]:
        lines += ["facet normal 0 0 0", " outer loop"]
        lines += [f"  vertex {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}" for p in tri]
        lines += [" endloop", "endfacet"]
    path.write_text("\n".join(lines + ["endsolid s"]) + "\n")


def _write_obj(path, v, f):
    path.write_text("".join(f"v {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n" for p in v)
                    + "".join(f"f {a + 1}/1 {b + 1} {c + 1}\n" for a, b, c in f))  # fmt: skip


@pytest.mark.parametrize("writer", [_write_stl_binary, _write_stl_ascii, _write_obj])
def test_mesh_files_read_back(tmp_path, writer):
    v, f = icosphere(1)
    path = tmp_path / ("hull.obj" if writer is _write_obj else "hull.stl")
    writer(path, v, f)
    rv, rf = read_mesh(path, scale=2.0)
    assert rv.shape == v.shape and rf.shape == f.shape  # the STL's corners merged again
    vol, _ = mesh_volume_centroid(rv, rf)
    assert vol == pytest.approx(8.0 * mesh_volume_centroid(v, f)[0], rel=1e-6)


def test_cli_hull_mesh(tmp_path):
    v, f = icosphere(2)
    path = tmp_path / "ball.stl"
    _write_stl_binary(path, v, f)
    result = CliRunner().invoke(app, ["hull-mesh", str(path), "--unit", "ft", "-f", "json"])
    assert result.exit_code == 0, result.output
    d = json.loads(result.output)
    volume = 4 / 3 * np.pi * 0.3048**3
    assert d["body"]["volume"] == pytest.approx(volume, rel=0.04)  # 320 flat triangles
    assert d["added_mass"]["M_Ax"] == pytest.approx(0.5 * 1.225 * volume, rel=0.03)
    assert np.array(d["matrix"]).shape == (6, 6)
    path.write_bytes(path.read_bytes()[:-50])  # a truncated binary file reads as ASCII: none
    result = CliRunner().invoke(app, ["hull-mesh", str(path)])
    assert result.exit_code == 2 and "no triangles" in result.output, result.output
    open_mesh = tmp_path / "open.obj"
    _write_obj(open_mesh, v, f[1:])
    result = CliRunner().invoke(app, ["hull-mesh", str(open_mesh)])
    assert result.exit_code == 2 and "not closed" in result.output, result.output
    assert "Traceback" not in result.output


def test_mesh_file_errors(tmp_path):
    bad = tmp_path / "x.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")
    with pytest.raises(MeshFileError, match="line 3"):
        read_mesh(bad)
    with pytest.raises(MeshFileError, match=r"\.stl or \.obj"):
        read_mesh(tmp_path / "x.ply")
