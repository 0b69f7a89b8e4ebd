"""Modes of the linear hover models: modal properties, names, instant centers.

One reason: the stable public entry point. The implementation lives in
:mod:`~hoverlta.core.modal_properties`, :mod:`~hoverlta.core.eigen_decomposition`,
:mod:`~hoverlta.core.participation`, :mod:`~hoverlta.core.mode_names` and
:mod:`~hoverlta.core.instant_center`; every public name is re-exported here.

Conventions (``docs/modes.md``): eigenvalues are ordered as in
:func:`hoverlta.core.eig4.sort_eigenvalues`; a conjugate pair is one
oscillatory mode represented by its member with ``Im > 0``; an eigenvalue with
``|lambda| <= origin_tol`` is *at the origin* (neutral: no damping ratio, no
time constant). Names come from participation factors, and at the origin from
the pure integrators of ``A`` (states whose column is zero).
"""

from __future__ import annotations

from hoverlta.core.eigen_decomposition import eigen_decomposition
from hoverlta.core.instant_center import InstantCenter, instant_center_height
from hoverlta.core.modal_properties import ModalProperties, modal_properties, mode_mask
from hoverlta.core.mode_names import (
    AXIS_STATES,
    GROUPS,
    Mode,
    classify_modes,
    mode_names,
    state_groups,
)
from hoverlta.core.participation import participation_factors

__all__ = [
    "AXIS_STATES",
    "GROUPS",
    "InstantCenter",
    "ModalProperties",
    "Mode",
    "classify_modes",
    "eigen_decomposition",
    "instant_center_height",
    "modal_properties",
    "mode_mask",
    "mode_names",
    "participation_factors",
    "state_groups",
]
