"""Help that reads cleanly: click's conventions on typer's rich help panels.

typer 0.29 prints a type after every flag (``--help <bool>``), wraps a required
argument in braces on the usage line (``{vehicle}``) and names Python types
(``<str>``, ``<list[str]>``). The command and group classes here keep typer's
panels and show what a command-line user expects instead::

    Usage: hoverlta analyze [OPTIONS] VEHICLE
      --payload  TEXT           ...
      --format   [table|json]   ...
      --in-plane                ...        (a flag: no value to give)

A ``metavar=`` given to an option or argument is shown as given.
"""

from __future__ import annotations

from typing import Any

import typer.core

_TYPE_NAMES = {"str": "TEXT", "int": "INTEGER", "float": "FLOAT", "path": "PATH", "bool": "BOOLEAN"}


def _type_name(label: str) -> str:
    """typer's ``<list[str]>`` -> ``TEXT``; ``<table|json>`` -> ``[table|json]``."""
    label = label.strip("<>")
    if label.startswith("list[") and label.endswith("]"):  # a repeatable option: one value
        label = label[len("list[") : -1]
    if "|" in label:
        return f"[{label}]"
    return _TYPE_NAMES.get(label, label.upper())


class _Option(typer.core.TyperOption):
    """An option whose help shows ``TEXT``, ``[a|b]`` or, for a flag, nothing."""

    def display_type_rich(self, ctx: Any) -> str | None:
        if self.metavar is not None:
            return self.metavar
        if self.is_flag or self.count:
            return None
        name = _type_name(self.display_type(ctx))
        return f"{name}..." if self.nargs != 1 else name


class _Argument(typer.core.TyperArgument):
    """An argument named in capitals (``VEHICLE``), ``[NAME]`` when optional."""

    @property
    def display_name_raw(self) -> str:
        return self.metavar if self.metavar is not None else self.name.upper()

    def display_type_rich(self, ctx: Any) -> str | None:
        return None  # the name says it: VEHICLE, SPEC, RESULTS

    def _usage_display_name(self) -> str:
        name = self.display_name_raw if self.required else f"[{self.display_name_raw}]"
        return f"{name}..." if self.nargs != 1 else name


def _retype(params: list[Any]) -> list[Any]:
    """Give typer's own parameters (and its ``--help``) the display of this module."""
    for p in params:
        if type(p) is typer.core.TyperOption:
            p.__class__ = _Option
        elif type(p) is typer.core.TyperArgument:
            p.__class__ = _Argument
    return params


class HelpCommand(typer.core.TyperCommand):
    """A command whose ``--help`` follows click's conventions (see the module)."""

    def get_params(self, ctx: Any) -> list[Any]:
        return _retype(super().get_params(ctx))


class HelpGroup(typer.core.TyperGroup):
    """A group of commands whose ``--help`` follows click's conventions."""

    def get_params(self, ctx: Any) -> list[Any]:
        return _retype(super().get_params(ctx))
