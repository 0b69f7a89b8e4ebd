"""Vehicle files the explorer holds: the bundled vehicles, the one named on the command
line and uploads, each parsed from memory and never written anywhere.

One reason: give the page's ``vehicle=`` a vehicle. A bundled name is read from the
package; a file's text (the command line's file, read once at start, or an upload)
is validated by the vehicle file reader and kept under a key made from its
content's digest (``f-`` and 16 hex digits), so the key names the content, not a
place: the same file gives the same key, two files never share one, and nothing
in the store changes once put (the page's edits live in its own URL). The store
keeps the most recent :data:`MAX_FILES` files.
"""

from __future__ import annotations

import hashlib
import threading
from collections import OrderedDict
from dataclasses import dataclass
from functools import cached_property

from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.model.catalogue import BUNDLED, bundled_text, not_bundled
from hoverlta.model.errors import problem
from hoverlta.model.loader import read_vehicle_text
from hoverlta.model.vehicle import Vehicle

__all__ = ["MAX_FILE_BYTES", "MAX_FILES", "StoredVehicle", "VehicleStore"]

MAX_FILE_BYTES = 1_000_000
"""Largest vehicle file accepted [bytes] (the bundled ones are about 5 kB)."""

MAX_FILES = 64
"""Most uploaded files held at once [-]; the oldest is forgotten first."""


@dataclass(frozen=True)
class StoredVehicle:
    """A base vehicle the page can edit.

    Attributes
    ----------
    key : str
        The ``vehicle=`` value: a bundled name or ``f-<digest>``.
    label : str
        The bundled name or the file's name as given (text, never a path).
    vehicle : Vehicle
        As read from the file.
    """

    key: str
    label: str
    vehicle: Vehicle

    @cached_property
    def analysis(self) -> HoverAnalysis:
        """The base vehicle's hover analysis (once; raises ValueError if it cannot trim)."""
        return analyze(self.vehicle)


class VehicleStore:
    """The bundled vehicles and the files given to this server (thread-safe)."""

    def __init__(self) -> None:
        self._files: OrderedDict[str, StoredVehicle] = OrderedDict()
        self._bundled: dict[str, StoredVehicle] = {}
        self._lock = threading.Lock()

    def add_file(self, data: bytes, label: str) -> StoredVehicle:
        """Validate a vehicle file's bytes and keep it; the same content gives the same key.

        Parameters
        ----------
        data : bytes
            The file's content (UTF-8 TOML).
        label : str
            Its name for messages (text; the store never opens it).

        Returns
        -------
        StoredVehicle

        Raises
        ------
        VehicleError
            Too large, not UTF-8, or what reading the vehicle file says.
        """
        label = label.strip()[:120] or "uploaded file"
        if len(data) > MAX_FILE_BYTES:
            raise problem("", f"the file is larger than {MAX_FILE_BYTES} bytes; a vehicle "
                              "file has a few kB", label)  # fmt: skip
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            raise problem("", "not a UTF-8 text file", label) from None
        vehicle = read_vehicle_text(text, label)
        key = "f-" + hashlib.sha256(data).hexdigest()[:16]
        item = StoredVehicle(key, label, vehicle)
        with self._lock:
            self._files.pop(key, None)
            self._files[key] = item
            while len(self._files) > MAX_FILES:
                self._files.popitem(last=False)
        return item

    def get(self, key: str) -> StoredVehicle:
        """The vehicle of a ``vehicle=`` value.

        Raises
        ------
        VehicleError
            Neither a bundled name nor a file this server holds (path ``vehicle``).
        """
        if key in BUNDLED:
            with self._lock:
                item = self._bundled.get(key)
            if item is None:
                item = StoredVehicle(key, key, read_vehicle_text(bundled_text(key), key))
                with self._lock:
                    self._bundled[key] = item
            return item
        with self._lock:
            item = self._files.get(key)
        if item is None:
            if key.startswith("f-"):
                raise problem("vehicle", "this server does not hold that file (it was "
                                         "restarted, or many files were loaded since): load "
                                         "the file again")  # fmt: skip
            raise problem("vehicle", f"{key[:60]!r} is not a bundled vehicle"
                                     f"{not_bundled(key[:60])}")  # fmt: skip
        return item
