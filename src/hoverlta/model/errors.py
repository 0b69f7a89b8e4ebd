"""Errors raised at the vehicle-file boundary."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FieldProblem:
    """One problem in an input file: where, and why.

    Attributes
    ----------
    path : str
        Field path in the file, e.g. ``rotors[1].diameter`` (``""`` for the
        whole file).
    reason : str
        What is wrong, in words a user can act on.
    """

    path: str
    reason: str

    def __str__(self) -> str:
        return f"{self.path}: {self.reason}" if self.path else self.reason


class InputError(ValueError):
    """Bad input, refused before any computation.

    Parameters
    ----------
    problems : list of FieldProblem
        Every problem found (at least one).
    source : str, optional
        The file or bundled name the input came from.
    """

    def __init__(self, problems: list[FieldProblem], source: str | None = None):
        self.problems = list(problems)
        self.source = source
        super().__init__(self.message)

    @property
    def message(self) -> str:
        """All problems as one text, after ``"<source>: "``; several: a count, then one per line."""
        head = f"{self.source}: " if self.source else ""
        lines = [str(p) for p in self.problems]
        if len(lines) == 1:
            return head + lines[0]
        return head + f"{len(lines)} problems\n" + "\n".join(f"  {line}" for line in lines)


class VehicleError(InputError):
    """A vehicle file (or a command-line override of it) is invalid."""


def problem(path: str, reason: str, source: str | None = None) -> VehicleError:
    """Shorthand for a :class:`VehicleError` with one problem."""
    return VehicleError([FieldProblem(path, reason)], source)
