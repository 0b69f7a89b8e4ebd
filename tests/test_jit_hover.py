"""Loop kernels of the hover core: Python and compiled runs agree bit for bit, and the
kernels agree with independent methods (issue 13, speed).

The kernels: :func:`hoverlta.core.linear_model._paper_model_kernel` (the paper's
Eqs. 8-9 about the DCs), :func:`hoverlta.core.mass_properties._mass_properties_kernel`
(primed masses, DCs, springs).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hoverlta.core.dynamic_center import dynamic_center_transform
from hoverlta.core.linear_model import paper_model
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.core.rotor.state import RotorHoverState
from kernel_modes import in_mode, same_bits

N = 600  # the tests force each mode


def _fields(obj, prefix=""):
    """Every array of a (nested) result dataclass by name."""
    out = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if dataclasses.is_dataclass(v):
            out.update(_fields(v, prefix + f.name + "."))
        else:
            out[prefix + f.name] = v
    return out


# ---------------------------------------------------------------- the paper's models


def _random_model_inputs(n_rotors: int, nb: int, seed: int):
    """Random mass properties (B,), rotor states and hub positions (n, B), with hostile
    rows: zero and positive buoyancy margins ``Z_A``, a rotor at the CG, inactive rotors
    (all zero), negative springs, NaN inputs."""
    rng = np.random.default_rng(seed)

    def pos(*shape):
        return rng.uniform(0.5, 2.0, shape) * 10.0 ** rng.uniform(-1, 4, shape)

    props = {f.name: pos(nb) for f in dataclasses.fields(MassProperties) if f.name != "g"}
    for k in ("X_DC", "Z_DC", "X_DC_lateral", "Z_DC_lateral", "I_xz", "I_xz_DC",
              "pitch_stiffness", "roll_stiffness", "yaw_roll_stiffness"):  # fmt: skip
        props[k] = rng.normal(0.0, 3.0, nb) * 10.0 ** rng.uniform(-2, 3, nb)
    g = 9.80665
    props["buoyancy"] = props["mass"] * g * rng.uniform(0.0, 1.3, nb)
    props["buoyancy"][:5] = props["mass"][:5] * g  # Z_A = 0 to the last bit
    props["buoyancy"][5:10] = props["mass"][5:10] * g * 1.2  # buoyancy exceeds weight
    props["pitch_stiffness"][10:15] = -np.abs(props["pitch_stiffness"][10:15])
    props["mass"][20] = np.nan
    p = MassProperties(g=g, **props)
    names = [f.name for f in dataclasses.fields(RotorHoverState)]
    state = {k: rng.normal(0.0, 1.0, (n_rotors, nb)) * 10.0 ** rng.uniform(-2, 4, (n_rotors, nb))
             for k in names}  # fmt: skip
    x = rng.normal(0.0, 5.0, (n_rotors, nb))
    y = rng.normal(0.0, 5.0, (n_rotors, nb))
    z = rng.normal(0.0, 2.0, (n_rotors, nb))
    spin = rng.choice([-1.0, 1.0], (n_rotors, nb))
    x[0, 30:40] = y[0, 30:40] = 0.0  # a rotor at the CG
    x[:, 40:50] = -props["X_DC"][40:50]  # hubs on the DC station: xi = 0
    for k in names:  # inactive last rotor
        state[k][-1, 50:60] = 0.0
    x[-1, 50:60] = y[-1, 50:60] = 0.0
    state["T_w"][-1, 60] = np.nan
    x[0, 61] = np.inf
    return p, RotorHoverState(**state), x, y, z, spin


def _numpy_paper_model(d, h, x, y, z, spin) -> dict:
    """The whole-array numpy expressions the kernel replaced (the reference it must
    reproduce bit for bit)."""
    T_w, M_z, I_yy, I_xx, I_zz = h.T_w, d.M_z, d.I_yy_DC, d.I_xx_DC, d.I_zz_DC
    xi = x + d.X_DC
    Twx = T_w * xi
    inv_p, inv_q, inv_r = 1.0 / I_xx, 1.0 / I_yy, 1.0 / I_zz
    T, T_theta0 = h.thrust, h.T_theta0
    return {
        "controls.collective": np.stack(np.broadcast_arrays(
            -T_theta0 / M_z, -T_theta0 * y * inv_p, T_theta0 * xi * inv_q,
            spin * h.Q_theta0 * inv_r)),
        "controls.thrust": T,
        "controls.lon_q": T * (z + d.Z_DC) * inv_q,
        "controls.lon_r": -T * y * inv_r,
        "controls.lat_p": -T * (z + d.Z_DC_lateral) * inv_p,
        "controls.lat_r": T * (x + d.X_DC_lateral) * inv_r,
        "controls.inv_mx": 1.0 / d.M_x,
        "controls.inv_my": 1.0 / d.M_y,
        "X_theta": d.Z_A / d.M_x,
        "Z_w": -T_w.sum(axis=0) / M_z,
        "Z_q": Twx.sum(axis=0) / M_z,
        "M_w": Twx.sum(axis=0) / I_yy,
        "M_q": -(Twx * xi).sum(axis=0) / I_yy,
        "M_theta": -d.pitch_stiffness / I_yy,
        "Y_phi": -d.Z_A / d.M_y,
        "L_p": -(T_w * y * y).sum(axis=0) / I_xx,
        "L_r": (h.T_Omega * spin * y).sum(axis=0) / I_xx,
        "L_phi": -d.roll_stiffness / I_xx,
        "N_p": (spin * h.Q_w * y).sum(axis=0) / I_zz,
        "N_r": -(spin * spin * h.Q_Omega).sum(axis=0) / I_zz,
        "N_phi": -d.yaw_roll_stiffness / I_zz,
        "xi": xi,
    }  # fmt: skip


@pytest.mark.parametrize("n_rotors", [1, 3, 4, 6])
def test_paper_model_modes_agree_and_equal_the_numpy_expressions(monkeypatch, n_rotors):
    """Both modes bit for bit, and bit for bit the numpy expressions (fewer than 8 rotors,
    where ``numpy.sum`` adds in order), on random batches with hostile rows."""
    args = _random_model_inputs(n_rotors, N, seed=n_rotors)
    with np.errstate(all="ignore"):
        ref = _numpy_paper_model(*args)
        py = _fields(in_mode(monkeypatch, "never", lambda: paper_model(*args)))
        nb = _fields(in_mode(monkeypatch, "always", lambda: paper_model(*args)))
    assert py.keys() == nb.keys() == ref.keys()
    for k in ref:
        assert same_bits(py[k], nb[k]), k
        assert same_bits(py[k], ref[k]), k
    assert np.isnan(py["Z_w"][60]) and np.isnan(py["X_theta"][20])
    assert np.all(py["X_theta"][:5] == 0.0) and np.all(py["X_theta"][5:10] > 0)


def test_paper_model_broadcasts_one_vehicles_geometry_and_mass(monkeypatch):
    """Hub positions ``(n, 1)`` and mass properties ``(1,)`` with rotor states ``(n, B)``:
    the shapes and bits of the numpy broadcasting, in both modes."""
    p, h, x, y, z, spin = _random_model_inputs(4, 70, seed=9)
    p1 = MassProperties(**{k: (v if k == "g" else v[7:8]) for k, v in vars(p).items()})
    args = (p1, h, x[:, 3:4], y[:, 3:4], z[:, 3:4], spin[:, 3:4])
    ref = _numpy_paper_model(*args)
    for mode in ("never", "always"):
        out = _fields(in_mode(monkeypatch, mode, lambda: paper_model(*args)))  # noqa: B023
        for k in ref:
            assert same_bits(out[k], ref[k]), (mode, k)
    with pytest.raises(ValueError, match="broadcast"):
        paper_model(p, h, x[:, :7], y[:, :7], z[:, :7], spin[:, :7])


# ---------------------------------------------------------------- mass properties


def _random_mass_inputs(shape: tuple[int, ...], seed: int) -> dict:
    """Random inputs of batch ``shape`` (flat rows hostile: no added mass, buoyancy equal
    to and above the weight, CB at the CG, a NaN mass, a negative inertia)."""
    rng = np.random.default_rng(seed)
    n = int(np.prod(shape))

    def planar(lo, hi):
        r = rng.uniform(lo, hi, (n, 3))
        r[:, 1] = 0.0
        return r

    d = dict(
        mass=rng.uniform(1e3, 1e5, n), I_xx=rng.uniform(1e5, 1e7, n),
        I_yy=rng.uniform(1e6, 1e8, n), I_zz=rng.uniform(1e6, 1e8, n),
        I_xz=rng.uniform(-1e5, 1e5, n), r_B=planar(-10, 10), r_A=planar(-10, 10),
        hull_added_mass=rng.uniform(0, 3e4, (n, 3)),
        hull_added_inertia=rng.uniform(0, 1e7, (n, 3)), r_T=planar(-60, 0),
        tail_added_mass=rng.uniform(0, 3e3, (n, 3)),
        tail_added_inertia=rng.uniform(0, 1e6, (n, 3)),
    )  # fmt: skip
    d["empty_mass"] = d["mass"] * rng.uniform(0.3, 1.0, n)
    d["buoyancy"] = d["mass"] * 9.80665 * rng.uniform(0.0, 1.3, n)
    if n > 12:
        for k in ("hull_added_mass", "tail_added_mass", "hull_added_inertia"):
            d[k][:3] = 0.0
        d["buoyancy"][3:6] = d["mass"][3:6] * 9.80665  # Z_A = 0
        d["buoyancy"][6:8] = d["mass"][6:8] * 9.80665 * 1.5
        d["r_B"][8] = 0.0
        d["mass"][9] = np.nan
        d["I_xx"][10] = -1e5
    return {k: v.reshape(shape + v.shape[1:]) for k, v in d.items()}


def _numpy_mass_properties(inputs: dict, convention: str, g: float = 9.80665) -> dict:
    """The whole-array numpy expressions the kernel replaced (the bit-for-bit reference)."""
    v = {k: np.asarray(x, dtype=float) for k, x in inputs.items()}
    xb, zb = v["r_B"][..., 0], v["r_B"][..., 2]
    xt, zt = v["r_T"][..., 0], v["r_T"][..., 2]
    xa, za = v["r_A"][..., 0], v["r_A"][..., 2]
    hm = [v["hull_added_mass"][..., i] for i in range(3)]
    hj = [v["hull_added_inertia"][..., i] for i in range(3)]
    tm = [v["tail_added_mass"][..., i] for i in range(3)]
    tj = [v["tail_added_inertia"][..., i] for i in range(3)]
    M, FB = v["mass"], v["buoyancy"]
    add = (hm[0] + tm[0], hm[1] + tm[1], hm[2] + tm[2])
    Mx, My, Mz = M + add[0], M + add[1], M + add[2]
    C_uq = hm[0] * za + tm[0] * zt
    C_vp = -(hm[1] * za + tm[1] * zt)
    C_vr = hm[1] * xa + tm[1] * xt
    C_wq = -(hm[2] * xa + tm[2] * xt)
    Jp = v["I_xx"] + hj[0] + hm[1] * za * za + tj[0] + tm[1] * zt * zt
    Jq = (v["I_yy"] + hj[1] + hm[0] * za * za + hm[2] * xa * xa + tj[1] + tm[0] * zt * zt
          + tm[2] * xt * xt)  # fmt: skip
    Jr = v["I_zz"] + hj[2] + hm[1] * xa * xa + tj[2] + tm[1] * xt * xt
    Jpr = v["I_xz"] + hm[1] * xa * za + tm[1] * xt * zt
    if convention == "paper":
        Me = v["empty_mass"]
        Px, Py, Pz = Me + add[0], Me + add[1], Me + add[2]
    else:
        Px, Py, Pz = Mx, My, Mz
    T_uq, T_vp, T_vr, T_wq = C_uq / Px, C_vp / Py, C_vr / Py, C_wq / Pz
    Z_A = FB - M * g
    return dict(
        mass=M, buoyancy=FB, M_x=Mx, M_y=My, M_z=Mz, I_xx=Jp, I_yy=Jq, I_zz=Jr, I_xz=Jpr,
        X_DC=T_wq, Z_DC=-T_uq, X_DC_lateral=-T_vr, Z_DC_lateral=T_vp,
        I_xx_DC=Jp - 2.0 * T_vp * C_vp + T_vp * T_vp * My,
        I_yy_DC=Jq - 2.0 * (T_uq * C_uq + T_wq * C_wq) + T_uq * T_uq * Mx + T_wq * T_wq * Mz,
        I_zz_DC=Jr - 2.0 * T_vr * C_vr + T_vr * T_vr * My,
        I_xz_DC=Jpr + T_vp * C_vr + C_vp * T_vr - T_vp * T_vr * My,
        pitch_stiffness=-(FB * zb - Z_A * T_uq), roll_stiffness=-(FB * zb + Z_A * T_vp),
        yaw_roll_stiffness=-(-FB * xb + Z_A * T_vr),
    )  # fmt: skip


@pytest.mark.parametrize("convention", ["consistent", "paper"])
@pytest.mark.parametrize("shape", [(N,), (), (3, 7)])
def test_mass_properties_modes_agree_and_equal_the_numpy_expressions(
    monkeypatch, convention, shape
):
    """Both modes bit for bit, and bit for bit the numpy expressions, for a batch with
    hostile rows, one vehicle of scalars and a 2-D batch."""
    inputs = _random_mass_inputs(shape, seed=len(shape))
    with np.errstate(all="ignore"):
        ref = _numpy_mass_properties(inputs, convention)
        out = {
            mode: in_mode(monkeypatch, mode, lambda: mass_properties(  # noqa: B023
                **inputs, dc_convention=convention))  # noqa: B023
            for mode in ("never", "always")
        }  # fmt: skip
    for k in ref:
        assert same_bits(getattr(out["never"], k), getattr(out["always"], k)), k
        assert same_bits(getattr(out["never"], k), ref[k]), k
        assert type(getattr(out["never"], k)) is type(ref[k]), k  # np.float64 at one vehicle


def test_mass_properties_equal_the_general_6x6_in_both_modes(monkeypatch):
    """The independent method: the 6x6 mass matrix and its DC transform (linear solve)."""
    inputs = _random_mass_inputs((200,), seed=11)
    inputs["mass"][9] = 5e4  # no NaN here
    inputs["I_xx"][10] = 1e6
    m6 = mass_matrix(**{k: v for k, v in inputs.items()
                        if k not in ("r_B", "empty_mass", "buoyancy")})  # fmt: skip
    t, j = dynamic_center_transform(m6)
    for mode in ("never", "always"):
        p = in_mode(monkeypatch, mode, lambda: mass_properties(**inputs))
        np.testing.assert_allclose(p.I_yy_DC, j[:, 1, 1], rtol=1e-12)
        np.testing.assert_allclose(p.I_xx_DC, j[:, 0, 0], rtol=1e-12)
        np.testing.assert_allclose(p.M_z, m6[:, 2, 2], rtol=1e-15)
        np.testing.assert_allclose(p.dc_transform, t, rtol=1e-12, atol=1e-14 * np.abs(t).max())


@pytest.mark.parametrize("mode", ["never", "always"])
def test_mass_properties_refuse_centres_off_the_plane_in_both_modes(monkeypatch, mode):
    inputs = _random_mass_inputs((20,), seed=2)
    inputs["r_T"][13, 1] = 0.5
    with pytest.raises(ValueError, match="plane of symmetry"):
        in_mode(monkeypatch, mode, lambda: mass_properties(**inputs))
    inputs["r_T"][13, 1] = np.nan
    with pytest.raises(ValueError, match="plane of symmetry"):
        in_mode(monkeypatch, mode, lambda: mass_properties(**inputs))
