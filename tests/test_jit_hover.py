"""Loop kernels of the hover core: Python and compiled runs agree bit for bit, and the
kernels agree with independent methods (issue 13, speed).

The kernels: :func:`hoverlta.core.linear_model._paper_model_kernel` (the paper's
Eqs. 8-9 about the DCs), :func:`hoverlta.core.mass_properties._mass_properties_kernel`
(primed masses, DCs, springs), :func:`hoverlta.core.trim._thrust_kernel` (least-norm
thrust trim, a shared layout factored once). The input checks
(:func:`hoverlta.core.hover.validity`, grouped numpy checks through
:meth:`hoverlta.core.vehicle_arrays.VariantBlock.group`) against the per-field checks they
replaced.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hoverlta.core.dynamic_center import dynamic_center_transform
from hoverlta.core.hover import BAD_AIR, BAD_MASS, BAD_ROTOR, OVERLAP, validity
from hoverlta.core.linear_model import paper_model
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.core.rotor.state import RotorHoverState
from hoverlta.core.trim import thrust_distribution
from hoverlta.core.vehicle_arrays import ROTOR_FIELDS, VariantBlock, VehicleArrays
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


def test_paper_model_reads_mixed_lengths_strided_views_and_integer_spins(monkeypatch):
    """Inputs read where they are: within one group some arrays ``(n, B)`` and others
    ``(n, 1)`` (a sweep's varied and fixed hub coordinates), one mass property ``(1,)``
    among ``(B,)``, strided views, integer spins: the bits of the numpy broadcasting in
    both modes, and the inputs untouched."""
    p, h, x, y, z, spin = _random_model_inputs(3, 140, seed=11)
    p1 = dataclasses.replace(p, I_zz_DC=p.I_zz_DC[4:5], M_x=p.M_x[::2][:70].copy())
    p1 = dataclasses.replace(p1, **{k: getattr(p, k)[::2] for k in ("M_z", "mass", "I_yy_DC")})
    p1 = dataclasses.replace(p1, **{k: v[:70] for k, v in vars(p1).items()
                                    if k != "g" and np.shape(v) == (140,)})  # fmt: skip
    h1 = RotorHoverState(**{k: v[:, 1::2] for k, v in vars(h).items()})
    spin_int = spin[:, 5:6].astype(np.int64)
    args = (p1, h1, x[:, :70], y[:, ::2], z[:, 5:6], spin_int)
    before = [a.copy() for a in args[2:]]
    ref = _numpy_paper_model(*args)
    for mode in ("never", "always"):
        out = _fields(in_mode(monkeypatch, mode, lambda: paper_model(*args)))  # noqa: B023
        for k in ref:
            assert same_bits(np.ascontiguousarray(out[k]), np.ascontiguousarray(ref[k])), (mode, k)
    assert all(same_bits(np.ascontiguousarray(a), b) for a, b in zip(args[2:], before, strict=True))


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


# ---------------------------------------------------------------- thrust trim


def _numpy_thrust_distribution(x, y, load, moment, actf):
    """The whole-array Gram-Schmidt the kernel replaced (the bit-for-bit reference)."""
    batch = np.broadcast_shapes(x.shape[1:], y.shape[1:], actf.shape[1:], load.shape, moment.shape)
    span = np.maximum(np.maximum(np.abs(x).max(axis=0), np.abs(y).max(axis=0)), 1e-12)
    inv = 1.0 / span
    rows = [actf, x * inv, y * inv]
    rhs = [load, np.broadcast_to(moment * inv, batch), np.zeros(batch)]
    q, lmat, keep = [], [], []
    for i, r in enumerate(rows):
        v = np.array(np.broadcast_to(r, (x.shape[0],) + r.shape[1:]))
        coef = []
        for qj in q:
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef.append(c)
        for j, qj in enumerate(q):
            c = (v * qj).sum(axis=0)
            v -= c * qj
            coef[j] = coef[j] + c
        norm = np.sqrt((v * v).sum(axis=0))
        ref = np.sqrt((r * r).sum(axis=0))
        kept = norm > 1e-10 * np.maximum(ref, 1e-300) if i else norm > 0
        q.append(np.where(kept, v / np.where(kept, norm, 1.0), 0.0))
        lmat.append((coef, norm))
        keep.append(kept)
    ysol = []
    for i in range(3):
        coef, diag = lmat[i]
        acc = np.array(np.broadcast_to(rhs[i], batch), dtype=float)
        for j, c in enumerate(coef):
            acc -= c * ysol[j]
        ysol.append(np.where(keep[i], acc / np.where(keep[i], diag, 1.0), 0.0))
    t = ysol[0] * q[0] + ysol[1] * q[1] + ysol[2] * q[2]
    res = [np.abs((r * t).sum(axis=0) - b) for r, b in zip(rows, rhs, strict=True)]
    ref = np.maximum(np.maximum(np.abs(rhs[0]), np.abs(rhs[1])), 1e-300)
    return t, np.maximum(np.maximum(res[0], res[1]), res[2]) / ref


def _random_layouts(n: int, m: int, seed: int):
    """Random layouts with hostile columns: collinear rotors, a rotor at the CG, inactive
    rotors, zero load and moment, NaN and infinite inputs."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-60, 60, (n, m))
    y = rng.uniform(-40, 40, (n, m))
    y[:, :40] = 0.0  # on the centre line
    x[:, 40:80] = 0.0  # abeam the CG
    x[0, 80:100] = y[0, 80:100] = 0.0  # a rotor at the CG
    active = np.ones((n, m), dtype=bool)
    active[-1, 100:140] = False
    x, y = np.where(active, x, 0.0), np.where(active, y, 0.0)
    x[:, 140:150] = y[:, 140:150] = 0.0  # every rotor at the CG
    load = rng.uniform(-1e4, 5e4, m)
    load[150:160] = 0.0
    moment = np.where(rng.uniform(size=m) < 0.7, 0.0, rng.uniform(-1e5, 1e5, m))
    x[-1, 160], y[0, 161], load[162], moment[163] = np.nan, np.inf, np.nan, -np.inf
    return x, y, load, moment, active


@pytest.mark.parametrize("n", [1, 2, 3, 4, 6])
def test_thrust_trim_modes_agree_and_equal_the_numpy_gram_schmidt(monkeypatch, n):
    """A layout per vehicle: each factored on its own."""
    x, y, load, moment, active = _random_layouts(n, N, seed=n)
    with np.errstate(all="ignore"):
        t_ref, r_ref = _numpy_thrust_distribution(x, y, load, moment, active.astype(float))
        got = {mode: in_mode(monkeypatch, mode, lambda: thrust_distribution(  # noqa: B023
            x, y, load, moment, active=active))  # noqa: B023
            for mode in ("never", "always")}  # fmt: skip
    for mode, g in got.items():
        assert same_bits(g.thrust, t_ref), mode
        assert same_bits(g.residual, r_ref), mode
        assert same_bits(g.feasible, r_ref < 1e-9), mode
    assert np.all(got["never"].thrust[~active] == 0.0)
    assert not got["never"].feasible[160:164].any()  # NaN/inf inputs never trim


@pytest.mark.parametrize("column", [0, 45, 85, 110, 145, 160, 161])
def test_thrust_trim_of_one_layout_for_many_loads_in_both_modes(monkeypatch, column):
    """One layout ``(n, 1)`` (factored once) for many loads and moments, the sweep's case:
    bit for bit the numpy Gram-Schmidt on the broadcast layout, and the same as each
    vehicle with its own copy of the layout."""
    x, y, load, moment, active = _random_layouts(4, N, seed=11)
    col = slice(column, column + 1)
    lx, ly, la = x[:, col], y[:, col], active[:, col]
    with np.errstate(all="ignore"):
        t_ref, r_ref = _numpy_thrust_distribution(lx, ly, load, moment, la.astype(float))
        for mode in ("never", "always"):
            one = in_mode(monkeypatch, mode, lambda: thrust_distribution(  # noqa: B023
                lx, ly, load, moment, active=la))  # fmt: skip
            each = in_mode(monkeypatch, mode, lambda: thrust_distribution(  # noqa: B023
                np.repeat(lx, N, 1), np.repeat(ly, N, 1), load, moment,
                active=np.repeat(la, N, 1)))  # fmt: skip
            assert same_bits(one.thrust, t_ref) and same_bits(one.residual, r_ref), mode
            assert same_bits(each.thrust, t_ref) and same_bits(each.residual, r_ref), mode
            # one moment for every load: the right-hand sides broadcast too
            m0 = np.asarray(moment[7])
            t0, r0 = _numpy_thrust_distribution(lx, ly, load, m0, la.astype(float))
            got = in_mode(monkeypatch, mode, lambda: thrust_distribution(  # noqa: B023
                lx, ly, load, m0, active=la))  # noqa: B023  # fmt: skip
            assert same_bits(got.thrust, t0) and same_bits(got.residual, r0), mode


def test_thrust_trim_is_the_least_norm_solution_in_both_modes(monkeypatch):
    """The independent method: numpy.linalg.lstsq (SVD, least norm) per vehicle."""
    x, y, load, moment, active = _random_layouts(4, 300, seed=8)
    x, y, load, moment, active = (a[..., 164:] for a in (x, y, load, moment, active))
    for mode in ("never", "always"):
        got = in_mode(monkeypatch, mode, lambda: thrust_distribution(  # noqa: B023
            x, y, load, moment, active=active))  # fmt: skip
        for k in np.flatnonzero(got.feasible):
            span = max(np.abs(x[:, k]).max(), np.abs(y[:, k]).max(), 1e-12)
            a = np.stack([active[:, k].astype(float), x[:, k] / span, y[:, k] / span])
            want = np.linalg.lstsq(a, [load[k], moment[k] / span, 0.0], rcond=1e-10)[0]
            np.testing.assert_allclose(got.thrust[:, k], want, rtol=1e-9,
                                       atol=1e-9 * max(abs(load[k]), 1.0))  # fmt: skip
        assert got.feasible.sum() > 50


def test_thrust_trim_of_one_vehicle_without_a_batch_axis(monkeypatch):
    x = np.array([51.5, 51.5, -32.5, -32.5])
    y = np.array([-30.0, 30.0, -30.0, 30.0])
    ref_t, ref_r = _numpy_thrust_distribution(x, y, np.asarray(1e4), np.asarray(0.0),
                                              np.ones(4))  # fmt: skip
    for mode in ("never", "always"):
        got = in_mode(monkeypatch, mode, lambda: thrust_distribution(x, y, 1e4))
        assert same_bits(got.thrust, ref_t) and same_bits(got.residual, ref_r)
        assert type(got.residual) is type(ref_r) and type(got.feasible) is np.bool_


def test_thrust_trim_of_a_two_dimensional_batch(monkeypatch):
    """A batch ``(3, 7)`` whose layout varies along one axis only (broadcast per vehicle)."""
    x, y, load, moment, active = _random_layouts(3, 200, seed=5)
    lx, ly = x[:, 164:167, None], y[:, 164:167, None]  # (n, 3, 1)
    ld, mo = load[:21].reshape(3, 7), moment[:21].reshape(3, 7)
    t_ref, r_ref = _numpy_thrust_distribution(lx, ly, ld, mo, np.ones((3, 1, 1)))
    for mode in ("never", "always"):
        got = in_mode(monkeypatch, mode, lambda: thrust_distribution(lx, ly, ld, mo))
        assert same_bits(got.thrust, t_ref) and same_bits(got.residual, r_ref), mode


# ---------------------------------------------------------------- input checks


def _hostile_arrays(n: int, nb: int, seed: int, constant: tuple[str, ...] = ()) -> VehicleArrays:
    """Random vehicles with hostile values (zero, negative, NaN, infinite) in some fields;
    the fields ``constant`` are one vehicle's, broadcast over the batch (stride 0)."""
    rng = np.random.default_rng(seed)
    d: dict = {k: rng.uniform(0.5, 2.0, nb) for k in
               ("mass", "empty_mass", "I_xx", "I_yy", "I_zz", "I_xz", "buoyancy", "rho",
                "X_B")}  # fmt: skip
    for k in ("r_B", "r_T", "hull_added_mass", "hull_added_inertia", "tail_added_mass",
              "tail_added_inertia"):  # fmt: skip
        d[k] = rng.uniform(0.0, 2.0, (nb, 3))
    for k in ROTOR_FIELDS:
        d[k] = rng.uniform(0.1, 1.0, (nb, n))
    for k in ("x", "y", "z"):
        d[k] = rng.uniform(-6.0, 6.0, (nb, n))
    d["radius"] *= 3.0  # many overlapping disks
    hostile = [0.0, -1.0, np.nan, np.inf, 1.5, -1e-9, -0.0]
    for j, k in enumerate(d):
        if k in ("I_xz", "X_B", "r_B", "r_T", "spin"):
            continue  # not checked
        v = d[k]
        for c in rng.integers(0, nb, 3):
            idx = (c,) + tuple(int(rng.integers(0, s)) for s in v.shape[1:])
            v[idx] = hostile[(j + int(c)) % len(hostile)]
    d["solidity"][:3, 0] = 1.0  # the closed end of (0, 1]
    d["active"] = rng.uniform(size=(nb, n)) < 0.8  # inactive rotors are not checked
    for k in constant:
        d[k] = np.broadcast_to(d[k][:1], d[k].shape)
    return VehicleArrays(**d)


def _per_field_validity(f, act):
    """The per-field whole-array checks the grouped ones replaced (the reference)."""
    nb = act.shape[1]
    status = np.zeros(nb, dtype=np.int8)

    def flag(bad, code):
        status[(status == 0) & np.broadcast_to(bad, (nb,))] = code

    mass_bad = ~(f.s("mass") > 0) | ~(f.s("empty_mass") > 0)
    for name in ("I_xx", "I_yy", "I_zz"):
        mass_bad = mass_bad | ~(f.s(name) > 0)
    flag(mass_bad, BAD_MASS)
    air_bad = ~(f.s("buoyancy") >= 0) | ~(f.s("rho") > 0)
    for name in ("hull_added_mass", "hull_added_inertia", "tail_added_mass", "tail_added_inertia"):
        air_bad = air_bad | ~np.all(f.v3(name) >= 0, axis=0)
    flag(air_bad, BAD_AIR)

    def frac(v):
        return (v > 0) & (v <= 1)

    good = (f.r("radius") > 0) & (f.r("rotor_speed") > 0) & (f.r("lift_slope") > 0)
    good = good & frac(f.r("solidity")) & frac(f.r("figure_of_merit"))
    good = good & frac(f.r("transmission_efficiency")) & np.isfinite(f.r("twist"))
    good = good & (f.r("profile_drag_coefficient") >= 0) & (f.r("installed_power") >= 0)
    x, y, z, rad = f.r("x"), f.r("y"), f.r("z"), f.r("radius")
    good = good & np.isfinite(x) & np.isfinite(y) & np.isfinite(z)
    flag(np.any(act & ~good, axis=0), BAD_ROTOR)
    over = np.zeros(nb, dtype=bool)
    for i in range(f.n):
        for j in range(i + 1, f.n):
            gap = np.hypot(x[i] - x[j], y[i] - y[j])
            need = rad[i] + rad[j]
            over = over | (act[i] & act[j] & (gap < need) & (np.abs(z[i] - z[j]) < need))
    flag(over, OVERLAP)
    return status


@pytest.mark.parametrize("n", [1, 2, 3, 4, 6])
@pytest.mark.parametrize("constant", [(), ("empty_mass", "rho", "tail_added_mass", "radius",
                                           "solidity", "x", "y"),
                                      ("radius", "x", "y", "active")])  # fmt: skip
def test_validity_equals_the_per_field_checks(monkeypatch, n, constant):
    """Grouped checks (constant fields stacked, varying ones each; the check kernel in
    both modes) give the codes of the per-field checks, on hostile values, with some
    fields constant over the batch (the last: one layout in the plane, heights varying)."""
    a = _hostile_arrays(n, N, seed=n, constant=constant)
    with np.errstate(all="ignore"):
        act = VariantBlock(a, slice(0, N)).r("active", dtype=bool)
        act = np.broadcast_to(act, (n, N))  # (one column when the activity is constant)
        ref = _per_field_validity(VariantBlock(a, slice(0, N)), act)
        for mode in ("never", "always"):
            got = in_mode(monkeypatch, mode, lambda: validity(VariantBlock(a, slice(0, N)), act))
            assert same_bits(got, ref), mode
    seen = set(np.unique(ref))
    assert {0, BAD_MASS, BAD_AIR, BAD_ROTOR} <= seen
    assert n == 1 or "x" in constant or OVERLAP in seen  # (one layout may not overlap)


@pytest.mark.parametrize("seed", range(6))
def test_validity_of_one_vehicle_against_many_activities(monkeypatch, seed):
    """Every field one vehicle's ``(1,)``/``(n, 1)`` (all in the constant groups) against
    activity ``(n, B)``, in both modes; and the vehicle alone (a block of one)."""
    a = _hostile_arrays(4, 1, seed=seed)
    a = dataclasses.replace(a, radius=np.full((1, 4), 0.5))
    act = np.random.default_rng(seed).uniform(size=(4, 50)) < 0.6
    with np.errstate(all="ignore"):
        ref = _per_field_validity(VariantBlock(a, slice(0, 1)), act)
        ref1 = _per_field_validity(VariantBlock(a, slice(0, 1)), a.active.T)
        for mode in ("never", "always"):
            got = in_mode(monkeypatch, mode, lambda: validity(VariantBlock(a, slice(0, 1)), act))
            assert same_bits(got, ref), mode
            assert got.shape == (50,) and got.flags.writeable
            one = in_mode(monkeypatch, mode, lambda: validity(  # noqa: B023
                VariantBlock(a, slice(0, 1)), a.active.T))  # fmt: skip
            assert same_bits(one, ref1), mode


def test_block_groups_hold_the_fields():
    """VariantBlock.group: the constant fields stacked, the varying ones each, equal to the
    fields read one by one."""
    a = _hostile_arrays(3, 40, seed=2, constant=("radius", "x", "mass"))
    f, g = VariantBlock(a, slice(5, 25)), VariantBlock(a, slice(5, 25))
    groups = f.group("r", ("radius", "z", "x"))
    assert [names for names, _ in groups] == [("radius", "x"), ("z",)]
    assert groups[0][1].shape == (2, 3, 1) and groups[1][1].shape == (1, 3, 20)
    for names, v in groups:
        for i, k in enumerate(names):
            assert same_bits(v[i], g.r(k))
    assert same_bits(f.s("mass"), a.mass[:1]) and same_bits(f.s("rho"), a.rho[5:25])
    assert same_bits(f.v3("r_B"), a.r_B[5:25].T.copy())
    assert not f.r("x").flags.writeable and not f.s("rho").flags.writeable


def test_one_vehicle_block_equals_the_fields_read_one_by_one():
    """One vehicle (every field one float64 row: the stacked read of a kind at once) gives
    the fields, and the groups of the input checks, of the same vehicle with its fields
    as lists (read field by field), and validity the same codes."""
    a = _hostile_arrays(3, 1, seed=4)
    keep = ("active", "mass")  # (the batch size from mass)
    as_lists = {k.name: getattr(a, k.name).tolist() for k in dataclasses.fields(a)
                if isinstance(getattr(a, k.name), np.ndarray) and k.name not in keep}  # fmt: skip
    b = dataclasses.replace(a, **as_lists)
    f, g = VariantBlock(a, slice(0, 1)), VariantBlock(b, slice(0, 1))
    names = [("s", ("mass", "empty_mass", "I_xx")), ("v3", ("hull_added_mass", "r_T")),
             ("v3", ("hull_added_mass", "hull_added_inertia")), ("r", ("x", "y", "z", "radius")),
             ("r", ("radius", "x"))]  # fmt: skip
    for kind, some in names:
        ((got_names, got),) = f.group(kind, some)
        ((ref_names, ref),) = g.group(kind, some)
        assert got_names == ref_names == some and same_bits(got, ref)
    for k in ("mass", "rho", "X_B", "I_xz"):
        assert same_bits(f.s(k), g.s(k)) and f.s(k).shape == (1,)
    for k in ("r_B", "r_T", "hull_added_inertia", "hull_added_mass_centre"):
        assert same_bits(f.v3(k), g.v3(k)) and f.v3(k).shape == (3, 1)
    for k in ROTOR_FIELDS:
        assert same_bits(f.r(k), g.r(k)) and f.r(k).shape == (3, 1)
    act = f.r("active", dtype=bool)
    with np.errstate(all="ignore"):
        assert same_bits(validity(f, act), validity(g, g.r("active", dtype=bool)))


_WIDE = [(True, True, True, True), (False, True, False, True), (True, False, True, False),
         (False, True, False, False)]  # fmt: skip


@pytest.mark.parametrize("wide", _WIDE)
def test_trim_status_equals_the_array_rules(monkeypatch, wide):
    """The status after the thrust trim (NO_TRIM, POWER) and the rotors trimmed, from the
    kernel in both modes, equal the whole-array rules it replaced, with activity,
    feasibility, thrusts and limits each over the batch or one column."""
    from hoverlta.core.hover import NO_TRIM, OK, POWER, _trim_status_kernel
    from hoverlta.core.jit import run_kernel

    rng = np.random.default_rng(sum(wide))
    n, nb = 4, 300
    st0 = rng.choice(np.array([OK, OK, OK, BAD_MASS, OVERLAP], dtype=np.int8), nb)
    st0[-1] = OK
    w = [nb if x else 1 for x in wide]
    act = rng.uniform(size=(n, w[0])) < 0.8
    feasible = rng.uniform(size=w[1]) < 0.8
    T = rng.uniform(-2.0, 2.0, (n, w[2]))
    t_max = rng.uniform(1.0, 3.0, (n, w[3]))
    T[0, 0] = np.nan
    act[1, -1] = True  # and over its limit in the last variant
    if wide[2] or not wide[3]:
        T[1, -1] = 10.0
    else:
        t_max[1, -1] = 0.0
    st = st0.copy()
    st[(st == OK) & ~feasible] = NO_TRIM
    st[(st == OK) & (act & (np.abs(T) > t_max)).any(axis=0)] = POWER
    sel = act & ((st == OK) | (st == POWER))
    assert POWER in st and (NO_TRIM in st or not wide[1])
    assert OK in st or not (wide[0] or wide[2] or wide[3])  # (one column: all over the limit)
    for mode in ("never", "always"):
        got, got_sel = st0.copy(), np.empty((n, nb), dtype=bool)
        in_mode(monkeypatch, mode, lambda g=got, s=got_sel: run_kernel(
            _trim_status_kernel, n * nb, g, feasible, act, T, t_max, s))  # fmt: skip
        assert same_bits(got, st) and same_bits(got_sel, sel), mode
