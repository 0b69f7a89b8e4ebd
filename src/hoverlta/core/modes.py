"""Modes of linear systems: eigen decomposition, modal properties, participation, names.

From a state matrix (or its eigenvalues and eigenvectors) to the modes an
engineer reads, for stacks of systems (leading batch dimensions):

- :func:`eigen_decomposition`: sorted eigenvalues and normalised right eigenvectors;
- :func:`modal_properties`, :func:`mode_mask`: frequency, damping ratio, period and
  time constant of each eigenvalue, and which eigenvalues represent a mode;
- :func:`participation_factors`: ``|V W|`` participation of the states in the modes;
- :func:`mode_names`, :func:`classify_modes`, :class:`Mode`: physical names such as
  ``"pitch oscillation"`` or ``"heave"`` from the participation (and, at the origin,
  the pure integrators of ``A``), and the named modes of one system.

The closed-form eigenvalue kernel is :mod:`hoverlta.core.eig4`; the modes of the
paper's 4-state models (Eqs. 8-9) for a batch are :mod:`hoverlta.core.paper_modes`;
what an oscillatory mode's eigenvector means as motion (instant centre, displacement
history) is :mod:`hoverlta.core.mode_motion`.

Conventions (``docs/modes.md`` sections 7-8): eigenvalues are ordered as in
:func:`hoverlta.core.eig4.sort_eigenvalues`; a conjugate pair is one oscillatory
mode represented by its member with ``Im > 0``; an eigenvalue with
``|lambda| <= origin_tol`` is *at the origin* (neutral: no damping ratio, no time
constant). Participation: ``|V W|`` normalised per mode, with the origin cluster
(repeated eigenvalues at 0, often a Jordan block) handled through the invariant
subspace ``null(A^k)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.eig4 import eigenvalue_order
from hoverlta.core.jit import python_seconds, run_kernel

__all__ = [
    "AXIS_STATES",
    "GROUPS",
    "OSCILLATION_NAMES",
    "TIE_TOL",
    "ModalProperties",
    "Mode",
    "classify_modes",
    "eigen_decomposition",
    "first_max",
    "modal_properties",
    "modal_scalars",
    "mode_mask",
    "mode_names",
    "participation_factors",
    "state_groups",
]


def eigen_decomposition(A: ArrayLike) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Eigenvalues and right eigenvectors of a stack of real matrices, sorted.

    Parameters
    ----------
    A : array_like, shape (..., n, n)
        Real, finite matrices [1/s].

    Returns
    -------
    eigenvalues : numpy.ndarray of complex, shape (..., n)
        In the order of :func:`hoverlta.core.eig4.sort_eigenvalues` [1/s].
    eigenvectors : numpy.ndarray of complex, shape (..., n, n)
        Column k belongs to eigenvalue k; unit 2-norm, phase such that the
        largest component (first of equals) is real and positive, so conjugate
        eigenvalues have exactly conjugate eigenvectors. Units: those of the
        states (a direction only).
    """
    A = np.asarray(A, dtype=float)
    if A.ndim < 2 or A.shape[-1] != A.shape[-2] or not np.isfinite(A).all():
        raise ValueError("expected finite square matrices of shape (..., n, n)")
    lam, vec = np.linalg.eig(A)
    lam = lam.astype(np.complex128)
    vec = vec.astype(np.complex128)
    order = eigenvalue_order(lam)
    lam = np.take_along_axis(lam, order, axis=-1)
    vec = np.take_along_axis(vec, order[..., None, :], axis=-1)
    big = np.argmax(np.abs(vec), axis=-2)[..., None, :]
    phase = np.take_along_axis(vec, big, axis=-2)
    vec = vec * (np.abs(phase) / phase) / np.linalg.norm(vec, axis=-2, keepdims=True)
    return lam, vec


@dataclass(frozen=True)
class ModalProperties:
    """Modal properties of eigenvalues, element by element (shape of the input).

    Attributes
    ----------
    eigenvalue : numpy.ndarray of complex
        The eigenvalues [1/s].
    natural_frequency : numpy.ndarray
        ``|lambda|`` [rad/s] (about 0 at the origin).
    damping_ratio : numpy.ndarray
        ``-Re(lambda) / |lambda|`` [-]: +1 stable real, -1 unstable real;
        NaN at the origin (never a silent value).
    period : numpy.ndarray
        ``2 pi / |Im(lambda)|`` [s]; NaN where not oscillatory.
    time_constant : numpy.ndarray
        ``-1 / Re(lambda)`` [s] for real eigenvalues, negative when unstable
        (then ``|time_constant|`` is the e-folding time of the divergence);
        NaN where oscillatory or at the origin.
    is_oscillatory : numpy.ndarray of bool
        ``|Im(lambda)| > origin_tol`` and not at the origin.
    at_origin : numpy.ndarray of bool
        ``|lambda| <= origin_tol``.
    """

    eigenvalue: NDArray[np.complex128]
    natural_frequency: NDArray[np.float64]
    damping_ratio: NDArray[np.float64]
    period: NDArray[np.float64]
    time_constant: NDArray[np.float64]
    is_oscillatory: NDArray[np.bool_]
    at_origin: NDArray[np.bool_]


def modal_scalars(
    re: float, im: float, wn: float, origin_tol: float
) -> tuple[float, float, float, bool, bool]:
    """Damping ratio, period, time constant and the two flags of one eigenvalue.

    The scalar form of :func:`modal_properties` (a loop-kernel helper,
    :mod:`hoverlta.core.jit`; ``wn = |lambda|`` is computed by the caller).

    Parameters
    ----------
    re, im : float
        The eigenvalue ``re + i im`` [1/s].
    wn : float
        ``|lambda|`` [rad/s].
    origin_tol : float
        As in :func:`modal_properties` [1/s], ``>= 0``.

    Returns
    -------
    tuple
        ``(damping_ratio [-], period [s], time_constant [s], is_oscillatory,
        at_origin)``, NaN where undefined.
    """
    origin = wn <= origin_tol
    osc = abs(im) > origin_tol and not origin
    zeta = math.nan if origin else -re / wn  # not at the origin: wn > 0 (or NaN)
    period = 2.0 * math.pi / abs(im) if osc else math.nan
    tau = math.nan
    if not osc and not origin:  # re == 0 only with a NaN |lambda|: IEEE -1/0
        tau = -1.0 / re if re != 0.0 else -math.copysign(math.inf, re)
    return zeta, period, tau, osc, origin


@python_seconds(1.1e-6)  # measured per eigenvalue in Python
def _modal_kernel(lam, wn, origin_tol, out, flags):
    """Loop kernel (:func:`hoverlta.core.jit.run_kernel`) of :func:`modal_properties`.

    ``lam`` ``(N, 2)``: real and imaginary parts [1/s]; ``wn`` ``(N,)``: their moduli
    [rad/s]. Writes ``out`` ``(3, N)``: damping ratio [-], period [s], time constant
    [s], and ``flags`` ``(2, N)``: oscillatory, at the origin.
    """
    for k in range(wn.shape[0]):
        zeta, period, tau, osc, origin = modal_scalars(lam[k, 0], lam[k, 1], wn[k], origin_tol)
        out[0, k] = zeta
        out[1, k] = period
        out[2, k] = tau
        flags[0, k] = osc
        flags[1, k] = origin


def modal_properties(eigenvalues: ArrayLike, origin_tol: float = 1e-9) -> ModalProperties:
    """Natural frequency, damping ratio, period and time constant of eigenvalues.

    Parameters
    ----------
    eigenvalues : array_like of complex, any shape
        Eigenvalues [1/s].
    origin_tol : float
        Eigenvalues with ``|lambda| <= origin_tol`` are at the origin, and
        imaginary parts ``|Im| <= origin_tol`` count as real [1/s]; ``>= 0``.

    Returns
    -------
    ModalProperties
        Arrays of the input's shape.
    """
    if not origin_tol >= 0.0:
        raise ValueError(f"origin_tol must be >= 0, got {origin_tol!r}")
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    wn = np.abs(lam)
    flat = np.ascontiguousarray(lam).reshape(-1)
    out = np.empty((3, flat.size))
    flags = np.empty((2, flat.size), dtype=bool)
    with np.errstate(invalid="ignore"):  # inf / inf in Python (infinite eigenvalues): NaN
        run_kernel(_modal_kernel, flat.size, flat.view(np.float64).reshape(-1, 2),
                   wn.reshape(-1), float(origin_tol), out, flags)  # fmt: skip
    shape = lam.shape
    zeta, period, tau = (x.reshape(shape) for x in out)
    osc, origin = (x.reshape(shape) for x in flags)
    return ModalProperties(lam, wn, zeta, period, tau, osc, origin)


def mode_mask(eigenvalues: ArrayLike, origin_tol: float = 1e-9) -> NDArray[np.bool_]:
    """True for the eigenvalues that represent a mode: real ones and ``Im > 0`` of pairs.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        Eigenvalues of real matrices (complex ones in conjugate pairs) [1/s].
    origin_tol : float
        As in :func:`modal_properties` [1/s].
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    return ~((np.abs(lam.imag) > origin_tol) & (np.abs(lam) > origin_tol) & (lam.imag < 0.0))


def _origin_basis(A: NDArray[np.float64], k: NDArray[np.intp]) -> NDArray[np.complex128]:
    """Orthonormal basis of null(A^k) per system, as the last k columns (n, n)."""
    n = A.shape[-1]
    power = np.broadcast_to(np.eye(n), A.shape)
    Ak = power
    for j in range(1, n + 1):  # A^j for the systems whose origin cluster has size j
        power = power @ A
        Ak = np.where((k == j)[..., None, None], power, Ak)
    _, _, vh = np.linalg.svd(Ak)
    return np.swapaxes(vh, -1, -2).astype(np.complex128)


def participation_factors(
    eigenvalues: ArrayLike,
    eigenvectors: ArrayLike,
    A: ArrayLike | None = None,
    origin_tol: float = 1e-9,
    max_cond: float = 1e10,
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Normalised modal participation of each state in each mode.

    ``P[k, i] = |V[k, i] W[i, k]|`` with ``W = V^-1`` (rows: left eigenvectors),
    normalised so that each mode's column sums to 1; independent of the
    states' units. With ``A`` and two or more eigenvalues at the origin, the
    origin eigenvectors (often parallel: a Jordan block) are replaced by an
    orthonormal basis of ``null(A^k)``, the origin's invariant subspace, and
    every origin mode gets the participation of the whole origin cluster.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        Eigenvalues [1/s].
    eigenvectors : array_like of complex, shape (..., n, n)
        Right eigenvectors as columns.
    A : array_like, shape (..., n, n), optional
        State matrix [1/s].
    origin_tol : float
        As in :func:`modal_properties` [1/s].
    max_cond : float
        Above this condition number of the (modified) ``V`` the participation
        falls back to ``|V[k, i]|`` normalised [-] and ``reliable`` is False.

    Returns
    -------
    participation : numpy.ndarray, shape (..., n, n)
        ``[state, mode]`` [-].
    reliable : numpy.ndarray of bool, shape (...)
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    V = np.asarray(eigenvectors, dtype=np.complex128)
    n = V.shape[-1]
    origin = np.abs(lam) <= origin_tol
    cluster = origin & (origin.sum(axis=-1, keepdims=True) >= 2)
    if A is not None:
        k = origin.sum(axis=-1)
        basis = _origin_basis(np.asarray(A, dtype=float), k)
        col = np.clip(n - k[..., None] + np.cumsum(origin, axis=-1) - 1, 0, n - 1)
        sel = np.take_along_axis(basis, np.broadcast_to(col[..., None, :], V.shape), axis=-1)
        V = np.where(cluster[..., None, :], sel, V)
    sv = np.linalg.svd(V, compute_uv=False)
    reliable = sv[..., -1] * max_cond > sv[..., 0]
    Vs = np.where(reliable[..., None, None], V, np.eye(n))
    T = Vs * np.swapaxes(np.linalg.inv(Vs), -1, -2)
    if A is not None:  # the origin cluster's projector diagonal, for each origin mode
        Tc = np.sum(np.where(cluster[..., None, :], T, 0.0), axis=-1, keepdims=True)
        T = np.where(cluster[..., None, :], Tc, T)
    P = np.where(reliable[..., None, None], np.abs(T), np.abs(V))
    tot = P.sum(axis=-2, keepdims=True)
    return P / np.where(tot == 0.0, 1.0, tot), reliable


AXIS_STATES: dict[str, tuple[str, ...]] = {
    "longitudinal": ("u_DC", "w_DC", "q", "theta"),
    "lateral": ("v_DC", "p", "r", "phi"),
    "coupled": ("u", "v", "w", "p", "q", "r", "phi", "theta"),
}
"""Default state names per axis (paper Eqs. 8-9; the coupled model)."""

GROUPS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""Motion groups; a mode is named after the group with the largest participation."""

_STATE_GROUP = {
    "u": 0, "x": 0, "v": 1, "y": 1, "w": 2, "z": 2, "h": 2,
    "p": 3, "phi": 3, "q": 4, "theta": 4, "r": 5, "psi": 5,
}  # fmt: skip
OSCILLATION_NAMES = np.array(
    [f"{g} oscillation" for g in GROUPS[:3]]
    + ["roll-sway oscillation", "pitch oscillation", "yaw oscillation"]
)
_APERIODIC = np.array(GROUPS)
_NEUTRAL = (0, 1, 2, 5)  # surge, sway, heave, yaw: may be neutral at the origin


def state_groups(state_names: tuple[str, ...] | list[str]) -> NDArray[np.intp]:
    """Index into :data:`GROUPS` of each state (``u_DC`` -> surge, ``theta`` -> pitch, ...)."""
    out = []
    for s in state_names:
        key = s.removesuffix("_DC").removesuffix("_dc").lower()
        if key not in _STATE_GROUP:
            raise ValueError(f"unknown state name {s!r}; expected one of {sorted(_STATE_GROUP)}")
        out.append(_STATE_GROUP[key])
    return np.array(out, dtype=np.intp)


def _states(n: int, state_names: tuple[str, ...] | list[str] | None, axis: str) -> tuple[str, ...]:
    if axis not in AXIS_STATES:
        raise ValueError(f"axis must be one of {sorted(AXIS_STATES)}, got {axis!r}")
    names = tuple(AXIS_STATES[axis] if state_names is None else state_names)
    if len(names) != n:
        raise ValueError(f"{len(names)} state names for {n} states")
    return names


def _dominant(
    lam: NDArray[np.complex128],
    vec: NDArray[np.complex128],
    names: tuple[str, ...],
    A: ArrayLike | None,
    origin_tol: float,
) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp], NDArray[np.float64]]:
    """Group and dominant state per eigenvalue, rule-assigned state (or -1), participation."""
    n = lam.shape[-1]
    groups = state_groups(names)
    P, _ = participation_factors(lam, vec, A, origin_tol)
    origin = np.abs(lam) <= origin_tol
    assigned = np.full(lam.shape, -1, dtype=np.intp)
    if A is not None:
        A = np.asarray(A, dtype=float)
        integ = np.all(A == 0.0, axis=-2)  # zero column: pure integrator
        undamped = (np.diagonal(A, axis1=-2, axis2=-1) == 0.0) & np.isin(groups, _NEUTRAL)
        key = np.where(integ, 0, np.where(undamped, 1, 2))
        order = np.argsort(key, axis=-1, kind="stable")  # candidates in state order
        rank = np.cumsum(origin, axis=-1) - 1
        cand = np.take_along_axis(order, np.clip(rank, 0, n - 1), axis=-1)
        use = origin & (rank < np.sum(key < 2, axis=-1, keepdims=True))
        assigned = np.where(use, cand, -1)
        # other origin modes: leave out the states the rule has already named
        taken = np.any(assigned[..., None, :] == np.arange(n)[:, None], axis=-1)
        P = np.where(origin[..., None, :] & ~use[..., None, :] & taken[..., :, None], 0.0, P)
    G = np.zeros(P.shape[:-2] + (len(GROUPS), n))
    for k in range(n):  # sum participation over the states of each group
        G[..., groups[k], :] += P[..., k, :]
    has = assigned >= 0
    group = np.where(has, groups[np.maximum(assigned, 0)], first_max(G))
    state = np.where(has, assigned, first_max(P))
    return group, state, assigned, P


TIE_TOL = 1e-12
"""Participations within this of the largest count as equal [-]: the first such state
(group) in order dominates, so that rounding does not decide an exact tie (a roll
oscillation shared equally by ``p`` and ``phi``)."""


def first_max(P: NDArray[np.float64]) -> NDArray[np.intp]:
    """Per column (axis -2), the first row within :data:`TIE_TOL` of the largest."""
    return np.argmax(P >= np.max(P, axis=-2, keepdims=True) - TIE_TOL, axis=-2)


def mode_names(
    eigenvalues: ArrayLike,
    eigenvectors: ArrayLike,
    state_names: tuple[str, ...] | list[str] | None = None,
    axis: str = "longitudinal",
    A: ArrayLike | None = None,
    origin_tol: float = 1e-9,
) -> NDArray[np.str_]:
    """Physical name of the mode of each eigenvalue, batched.

    Rule: sum the participation factors over the states of each motion group
    (:data:`GROUPS`); an oscillatory mode is ``"pitch oscillation"``,
    ``"roll-sway oscillation"`` or ``"<group> oscillation"``, a real mode is
    the group's name (``"heave"``, ``"yaw"``, ...). At the origin, where
    eigenvectors of a repeated eigenvalue are arbitrary or parallel, and if
    ``A`` is given, the k-th origin eigenvalue (in sorted order) is named
    after the k-th candidate state: first the pure integrators (zero column
    of ``A``: ``u_DC``, ``v_DC`` in the hover models), then the undamped
    translational or yaw states (zero diagonal entry, e.g. ``r`` when
    ``N_r = 0``), each in state order. Origin eigenvalues beyond the
    candidates use the participation of the origin cluster without the
    states already named.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (..., n)
        As from :func:`eigen_decomposition` [1/s].
    eigenvectors : array_like of complex, shape (..., n, n)
        Right eigenvectors as columns.
    state_names : sequence of str, optional
        State names; default ``AXIS_STATES[axis]``.
    axis : {"longitudinal", "lateral", "coupled"}
        Model axis (gives the default state names).
    A : array_like, shape (..., n, n), optional
        State matrix [1/s], for the integrator rule.
    origin_tol : float
        As in :func:`modal_properties` [1/s].

    Returns
    -------
    numpy.ndarray of str, shape (..., n)
        Conjugate eigenvalues carry the same name.
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    names = _states(lam.shape[-1], state_names, axis)
    group, _, _, _ = _dominant(lam, np.asarray(eigenvectors), names, A, origin_tol)
    osc = modal_properties(lam, origin_tol).is_oscillatory
    return np.where(osc, OSCILLATION_NAMES[group], _APERIODIC[group])


@dataclass(frozen=True)
class Mode:
    """One mode of one system (a conjugate pair counts once, ``Im > 0``).

    Attributes
    ----------
    name : str
        Physical name (see :func:`mode_names`).
    eigenvalue : complex
        [1/s], ``Im >= 0``.
    natural_frequency, damping_ratio, period, time_constant : float
        As in :class:`ModalProperties` [rad/s], [-], [s], [s]; NaN where undefined.
    is_oscillatory, at_origin : bool
        As in :class:`ModalProperties`.
    dominant_state : str
        State with the largest participation, or the state that named an
        origin mode by the rule of :func:`mode_names`.
    participation : dict of str to float
        Normalised participation of each state [-], summing to 1 (for
        repeated origin eigenvalues: that of the origin cluster).
    eigenvector : numpy.ndarray of complex, shape (n,)
        Normalised right eigenvector; for an origin mode named after a pure
        integrator, that state's unit vector (an exact eigenvector) [state units].
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    period: float
    time_constant: float
    is_oscillatory: bool
    at_origin: bool
    dominant_state: str
    participation: dict[str, float]
    eigenvector: NDArray[np.complex128]

    @classmethod
    def of_root(
        cls,
        properties,
        k: int,
        name: str,
        dominant_state: str,
        participation: dict[str, float],
        eigenvector: NDArray[np.complex128],
    ) -> Mode:
        """The mode of root ``k`` of one system's :class:`ModalProperties` ``properties``."""
        return cls(
            name=str(name),
            eigenvalue=complex(properties.eigenvalue[k]),
            natural_frequency=float(properties.natural_frequency[k]),
            damping_ratio=float(properties.damping_ratio[k]),
            period=float(properties.period[k]),
            time_constant=float(properties.time_constant[k]),
            is_oscillatory=bool(properties.is_oscillatory[k]),
            at_origin=bool(properties.at_origin[k]),
            dominant_state=dominant_state,
            participation=participation,
            eigenvector=eigenvector,
        )


def classify_modes(
    eigenvalues: ArrayLike,
    eigenvectors: ArrayLike,
    state_names: tuple[str, ...] | list[str] | None = None,
    axis: str = "longitudinal",
    A: ArrayLike | None = None,
    origin_tol: float = 1e-9,
) -> list[Mode]:
    """Group the eigenvalues of one system into named modes.

    Parameters
    ----------
    eigenvalues : array_like of complex, shape (n,)
        Sorted as from :func:`eigen_decomposition` [1/s].
    eigenvectors : array_like of complex, shape (n, n)
        Right eigenvectors as columns.
    state_names, axis, A, origin_tol
        As in :func:`mode_names`. Pass ``A`` for repeated origin eigenvalues.

    Returns
    -------
    list of Mode
        In eigenvalue order, one per real eigenvalue and per conjugate pair,
        e.g. ``[pitch oscillation, heave, surge]`` for the hover longitudinal
        model. Use :func:`mode_names` for batches.
    """
    lam = np.asarray(eigenvalues, dtype=np.complex128)
    vec = np.asarray(eigenvectors, dtype=np.complex128)
    if lam.ndim != 1 or vec.shape != (lam.size, lam.size):
        raise ValueError("classify_modes takes one system: shapes (n,) and (n, n)")
    names = _states(lam.size, state_names, axis)
    group, state, assigned, P = _dominant(lam, vec, names, A, origin_tol)
    integ = np.zeros(lam.size, bool) if A is None else np.all(np.asarray(A) == 0.0, axis=0)
    pr = modal_properties(lam, origin_tol)
    modes = []
    for k in np.flatnonzero(mode_mask(lam, origin_tol)):  # the modes of one system
        j = assigned[k]
        v = np.eye(lam.size, dtype=complex)[:, j] if j >= 0 and integ[j] else vec[:, k]
        label = OSCILLATION_NAMES[group[k]] if pr.is_oscillatory[k] else _APERIODIC[group[k]]
        modes.append(
            Mode.of_root(
                pr, k, label, names[state[k]], {s: float(P[i, k]) for i, s in enumerate(names)}, v
            )
        )
    return modes
