"""The vehicles that ship with hoverlta: their names, texts and a light catalogue.

Kept apart from :mod:`hoverlta.model.loader` (validation, pydantic, numpy) so that
``hoverlta vehicles`` lists them without importing the analysis stack.
"""

from __future__ import annotations

import difflib
import tomllib
from importlib import resources

from hoverlta.model.errors import problem

BUNDLED = ("birotor", "trirotor", "quadrotor")


def bundled_names() -> tuple[str, ...]:
    """Names of the vehicles that ship with hoverlta."""
    return BUNDLED


def suggest_bundled(name: str) -> str | None:
    """The bundled vehicle a mistyped name most likely meant, or ``None``.

    A name equal to one but for case (``"Quadrotor"``) first, then the closest by
    :func:`difflib.get_close_matches` (``"quadrotr"``); ``"trirotor.toml"`` is read as
    ``"trirotor"``. A name with a directory part is a path, never a vehicle's name.
    """
    if "/" in name or "\\" in name:
        return None
    word = name[: -len(".toml")] if name.lower().endswith(".toml") else name
    for known in BUNDLED:
        if word.casefold() == known.casefold():
            return known
    close = difflib.get_close_matches(word.casefold(), BUNDLED, n=1, cutoff=0.75)
    return close[0] if close else None


def not_bundled(name: str) -> str:
    """``"; did you mean 'quadrotor'? (bundled: ...)"`` for an unknown vehicle name."""
    guess = suggest_bundled(name)
    hint = f"; did you mean {guess!r}?" if guess is not None and guess != name else ""
    return f"{hint} (bundled: {', '.join(BUNDLED)})"


def bundled_text(name: str) -> str:
    """The TOML text of a bundled vehicle."""
    if name not in BUNDLED:
        raise problem("", f"no bundled vehicle {name!r}{not_bundled(name)}")
    return resources.files("hoverlta.model").joinpath(f"bundled/{name}.toml").read_text("utf-8")


def bundled_catalogue() -> list[dict[str, object]]:
    """Name, rotor count and description of each bundled vehicle, read from its TOML.

    Only these three fields are read (``[vehicle] name`` and ``description``, the
    number of ``[[rotors]]``); the files themselves are validated by
    :func:`hoverlta.model.loader.load_vehicle` (the tests check both agree).

    Returns
    -------
    list of dict
        ``{"name": str, "rotors": int, "description": str}`` per vehicle.
    """
    out = []
    for name in BUNDLED:
        raw = tomllib.loads(bundled_text(name))
        out.append(
            {
                "name": name,
                "rotors": len(raw.get("rotors", [])),
                "description": str(raw.get("vehicle", {}).get("description", "")),
            }
        )
    return out
