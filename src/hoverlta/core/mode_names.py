"""Physical names of the modes, and the named modes of one system.

One reason: from participation factors (and, at the origin, the pure
integrators of ``A``: states whose column is zero) to motion-group names such
as ``"pitch oscillation"`` or ``"heave"``, batched (:func:`mode_names`) or as
:class:`Mode` records for one system (:func:`classify_modes`);
``docs/modes.md`` section 8.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hoverlta.core.modal_properties import modal_properties, mode_mask
from hoverlta.core.participation import participation_factors

__all__ = [
    "AXIS_STATES",
    "GROUPS",
    "OSCILLATION_NAMES",
    "Mode",
    "classify_modes",
    "first_max",
    "mode_names",
    "state_groups",
]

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
