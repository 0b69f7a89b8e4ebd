"""The validated sweep definition: its parameters and the variant count and chunks.

One reason: what a valid sweep *is* once read — :class:`Parameter` (one
parameter's values or distribution, in SI units; a grid as a :class:`Grid`,
its values computed by index, never all held), and :class:`SweepSpec` (base
vehicles, parameters, seed, samples; the grid shape, the number of variants
and their split into chunks). Made by
:func:`hoverlta.sweeps.parse.parse_sweep`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np

from hoverlta.model.parameters import ParameterInfo
from hoverlta.model.vehicle import Vehicle

__all__ = ["Grid", "Parameter", "SweepSpec"]


@dataclass(frozen=True)
class Grid(Sequence):
    """The values of a grid parameter, computed from their index (a sequence of floats).

    A grid of 10^9 values takes no memory: :meth:`take` gives the values of
    any indices, ``grid[i]`` one of them, exactly as :meth:`take` does.

    Attributes
    ----------
    start, stop : float
        First and last value [SI] (with ``step``, the last is at or below ``stop``).
    num : int
        Number of values [-].
    spacing : {"linear", "log"}
        Equal steps or equal ratios (``log``: ``start``, ``stop`` > 0).
    step : float or None
        The step [SI] of a grid given by ``step`` (then ``start + i * step``).
    """

    start: float
    stop: float
    num: int
    spacing: str = "linear"
    step: float | None = None

    def __len__(self) -> int:
        return self.num

    def take(self, index) -> np.ndarray:
        """The values at the indices ``index`` (``0 <= index < num``) [SI].

        Linear: ``start + (stop - start) * i / (num - 1)`` (or ``start + i * step``);
        logarithmic: ``exp(log start + (log stop - log start) i / (num - 1))`` with
        the ends exact (the ratio ``stop / start`` may overflow a float).
        """
        i = np.asarray(index, dtype=np.int64)
        if self.num == 1:
            return np.full(i.shape, self.start)
        f = i.astype(float)
        if self.step is not None:
            return self.start + f * self.step
        if self.spacing == "log":
            lo = math.log(self.start)
            out = np.exp(lo + (math.log(self.stop) - lo) * (f / (self.num - 1)))
            out[i == 0] = self.start
            out[i == self.num - 1] = self.stop
            return out
        return self.start + (self.stop - self.start) * f / (self.num - 1)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return tuple(self.take(np.arange(self.num)[index]))
        i = int(index)
        if i < 0:
            i += self.num
        if not 0 <= i < self.num:
            raise IndexError(f"grid index {index} out of range (0 to {self.num - 1})")
        return float(self.take(np.array([i]))[0])

    def __iter__(self) -> Iterator[float]:
        for start in range(0, self.num, 65536):
            yield from (float(x) for x in self.take(np.arange(start, min(start + 65536, self.num))))

    def describe(self) -> dict:
        """JSON-able: ``start``, ``stop``, ``num``, ``spacing`` (and ``step``)."""
        out = {"start": self.start, "stop": self.stop, "num": self.num, "spacing": self.spacing}
        if self.step is not None:
            out["step"] = self.step
        return out


@dataclass(frozen=True)
class Parameter:
    """One validated sweep parameter (values in SI units).

    Attributes
    ----------
    name : str
    info : ParameterInfo
    mode : str
        ``"grid"`` (values from start/stop), ``"list"`` or ``"random"``.
    values : Grid or tuple
        Grid values (a :class:`Grid`) or list values [SI] (vehicle names for
        ``vehicle``).
    distribution : str or None
        ``"uniform"`` (``low``, ``high``), ``"normal"`` (``mean``, ``std``,
        optional truncation ``low``/``high``) or ``"lognormal"`` (``median``,
        ``sigma`` of the log).
    args : dict
        Distribution arguments [SI].
    """

    name: str
    info: ParameterInfo
    mode: str
    values: Grid | tuple = ()
    distribution: str | None = None
    args: dict = field(default_factory=dict)

    @property
    def size(self) -> int:
        """Number of values of a grid or list parameter (1 for random)."""
        return len(self.values) if self.mode != "random" else 1

    def take(self, index) -> np.ndarray:
        """Values of a grid or list parameter (not ``vehicle``) at the indices ``index`` [SI]."""
        if isinstance(self.values, Grid):
            return self.values.take(index)
        return np.asarray(self.values, dtype=float)[np.asarray(index, dtype=np.int64)]


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep definition.

    Attributes
    ----------
    name, description : str
    source : str or None
        The sweep file (for messages).
    bases : tuple of Vehicle
        Base vehicles: one, or the values of the ``vehicle`` parameter.
    base_names : tuple of str
        How each base was named in the file.
    parameters : tuple of Parameter
    seed : int
    samples : int
        Random draws per grid point (1 without random parameters).
    chunk_size : int
        Variants per chunk [-].
    max_thrust : bool
        Compute the trimmed maximum thrusts.
    digest : str
        Hash of everything the results depend on (resume check).
    coupled : bool
        Also assemble the coupled 8-state model and compare its roots with
        the paper's (the ``coupled_*`` columns; about 10x slower per variant).
    """

    name: str
    description: str
    source: str | None
    bases: tuple[Vehicle, ...]
    base_names: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    seed: int
    samples: int
    chunk_size: int
    max_thrust: bool
    digest: str
    coupled: bool = False

    @property
    def grid_parameters(self) -> tuple[Parameter, ...]:
        """The grid and list parameters, in file order (the first varies slowest)."""
        return tuple(p for p in self.parameters if p.mode != "random")

    @property
    def random_parameters(self) -> tuple[Parameter, ...]:
        """The random parameters, in file order."""
        return tuple(p for p in self.parameters if p.mode == "random")

    @property
    def grid_shape(self) -> tuple[int, ...]:
        """Number of values of each grid or list parameter [-]."""
        return tuple(p.size for p in self.grid_parameters)

    @property
    def size(self) -> int:
        """Total number of variants."""
        return math.prod(self.grid_shape) * self.samples

    @property
    def n_chunks(self) -> int:
        """Number of chunks of :attr:`chunk_size` variants (the last may be shorter) [-]."""
        return -(-self.size // self.chunk_size)

    def chunk(self, index: int) -> tuple[int, int]:
        """Variant range ``[start, stop)`` of chunk ``index``.

        Parameters
        ----------
        index : int
            Chunk number, ``0 <= index < n_chunks`` [-].

        Returns
        -------
        tuple of int
            First variant and one past the last [-].
        """
        start = index * self.chunk_size
        return start, min(start + self.chunk_size, self.size)

    def describe(self) -> dict:
        """A JSON-able summary (stored in the results' metadata)."""
        return {
            "name": self.name,
            "description": self.description,
            "base": list(self.base_names),
            "variants": self.size,
            "seed": self.seed,
            "samples": self.samples,
            "parameters": [
                {
                    "name": p.name,
                    "mode": p.mode,
                    "unit": p.info.unit,
                    **(
                        p.values.describe()
                        if isinstance(p.values, Grid)
                        else {"values": list(p.values)}
                        if p.mode != "random"
                        else {"distribution": p.distribution, **p.args}
                    ),
                }
                for p in self.parameters
            ],
        }
