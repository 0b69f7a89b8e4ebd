"""The explorer's web application (Starlette): the page, its views as JSON, load and download.

One reason: the HTTP face of :mod:`hoverlta.explore.views`. Routes:

``GET /``
    The page (``static/index.html``); its state is its query string.
``GET /static/explorer.js``, ``/static/explorer.css``, ``/static/plotly.min.js``
    The page's script and style, and plotly.js from the ``plotly`` package. Fixed
    names: no request names a file.
``GET /api/view?vehicle=trirotor&payload=5000 lbf&...``
    Every view of the edited vehicle (:func:`hoverlta.explore.views.explore_view`).
``GET /api/download?...``
    The edited vehicle as a vehicle file (TOML, SI units), as an attachment.
``POST /api/vehicles``
    A vehicle file's bytes in the body (its name in ``X-Filename``, URL-encoded):
    validated like ``hoverlta analyze FILE`` and kept in memory; answers its key.

Bad input answers HTTP 422 with ``{"error": {"message", "problems": [{"path",
"reason", "controls"}]}}``: the message is the command line's (``source: path:
reason``), the path the vehicle file's field (``rotors[1].diameter``) or the
control's name (``payload``), ``controls`` the page fields to show it beside. A
file too large answers 413, a Host header other than this server's 400 (no DNS
rebinding). State is per request (the page's URL) and the store holds immutable
files under content keys, so two tabs never share an edit.
"""

from __future__ import annotations

import json
import logging
import math
import re
from importlib import resources
from urllib.parse import unquote

from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.requests import Request
from starlette.responses import Response
from starlette.routing import Route

from hoverlta.explore.controls import (
    ExploreState,
    controls_of_path,
    edited_vehicle,
    parse_state,
)
from hoverlta.explore.store import MAX_FILE_BYTES, StoredVehicle, VehicleStore
from hoverlta.explore.views import base_controls, explore_view
from hoverlta.model.catalogue import BUNDLED
from hoverlta.model.errors import FieldProblem, InputError

__all__ = ["create_app"]

_log = logging.getLogger("hoverlta.explore")

_CSP = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
        "img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; "
        "base-uri 'none'; frame-ancestors 'none'; form-action 'self'")  # fmt: skip
_HEADERS = {"Content-Security-Policy": _CSP, "X-Content-Type-Options": "nosniff",
            "Referrer-Policy": "no-referrer", "Cache-Control": "no-store"}  # fmt: skip


def _static(name: str) -> bytes:
    return resources.files("hoverlta.explore").joinpath("static", name).read_bytes()


def _json(data: dict, status: int = 200) -> Response:
    """A JSON response without NaN or infinity (a non-finite number becomes null)."""
    try:
        body = json.dumps(data, allow_nan=False, separators=(",", ":"))
    except ValueError:  # rare: walk the data only then
        body = json.dumps(_finite(data), allow_nan=False, separators=(",", ":"))
    return Response(body, status_code=status, media_type="application/json", headers=_HEADERS)


def _finite(x):
    """JSON without NaN: non-finite floats become null (recursively)."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_finite(v) for v in x]
    return x


def _error(exc: Exception, state: ExploreState | None, item: StoredVehicle | None,
           units: str | None, status: int = 422) -> Response:  # fmt: skip
    """The JSON error of bad input (the command line's message and each problem's field)."""
    if isinstance(exc, InputError):
        problems, message = exc.problems, exc.message
    else:  # the analysis cannot trim the vehicle: the command line says the same
        problems, message = [FieldProblem("", str(exc))], str(exc)
    base = None if item is None else item.vehicle
    body: dict = {"error": {"message": message, "problems": [
        {"path": p.path, "reason": p.reason, "text": str(p),
         "controls": [] if base is None else controls_of_path(p.path, state, base)}
        for p in problems]}}  # fmt: skip
    body["bundled"] = list(BUNDLED)
    if item is not None:
        try:
            body["controls"] = base_controls(item, state, units)
            body["vehicle"] = {"key": item.key, "label": item.label, "name": base.name,
                               "rotors": list(base.rotor_names)}  # fmt: skip
        except (InputError, ValueError):
            pass
    return _json(body, status)


def _internal(exc: Exception) -> Response:
    """HTTP 500 for a bug, as the command line reports one; the traceback goes to the log."""
    _log.exception("internal error")
    return _json({"error": {"message": f"internal error: {type(exc).__name__}: {exc} (the "
                            "terminal running hoverlta explore has the traceback)",
                            "problems": []}}, 500)  # fmt: skip


def create_app(
    store: VehicleStore | None = None,
    default_vehicle: str = "trirotor",
    allowed_hosts: tuple[str, ...] = ("127.0.0.1", "localhost", "[::1]"),
) -> Starlette:
    """The explorer's application.

    Parameters
    ----------
    store : VehicleStore, optional
        The vehicles it serves (a new store: the bundled ones).
    default_vehicle : str
        The page's vehicle when its URL names none (a bundled name or a store key).
    allowed_hosts : tuple of str
        Host names the requests may carry (others: HTTP 400).

    Returns
    -------
    starlette.applications.Starlette
    """
    store = store or VehicleStore()
    page = _static("index.html")
    assets = {"explorer.js": (_static("explorer.js"), "text/javascript"),
              "explorer.css": (_static("explorer.css"), "text/css")}  # fmt: skip
    plotly_js: list[bytes] = []

    def index(request: Request) -> Response:
        return Response(page, media_type="text/html; charset=utf-8", headers=_HEADERS)

    def asset(name: str):
        def serve(request: Request) -> Response:
            body, media = assets[name]
            return Response(body, media_type=media, headers=_HEADERS)

        return serve

    def plotly(request: Request) -> Response:
        if not plotly_js:
            from plotly.offline import get_plotlyjs

            plotly_js.append(get_plotlyjs().encode("utf-8"))
        return Response(plotly_js[0], media_type="text/javascript",
                        headers={**_HEADERS, "Cache-Control": "max-age=86400"})  # fmt: skip

    def _item(request: Request) -> StoredVehicle:
        return store.get(request.query_params.get("vehicle", "").strip() or default_vehicle)

    def _state(request: Request, item: StoredVehicle) -> ExploreState:
        return parse_state(dict(request.query_params), item.vehicle, item.key)

    def view(request: Request) -> Response:
        item = state = None
        units = request.query_params.get("units")
        units = units if units in ("si", "us") else None
        try:
            item = _item(request)
            state = _state(request, item)
            data = explore_view(item, state)
        except (InputError, ValueError) as exc:
            return _error(exc, state, item, units)
        except Exception as exc:  # a bug: say so on the page, the traceback in the terminal
            return _internal(exc)
        data["bundled"] = list(BUNDLED)
        return _json(data)

    def download(request: Request) -> Response:
        item = state = None
        try:
            item = _item(request)
            state = _state(request, item)
            v, text = edited_vehicle(item.vehicle, state, item.label)
        except (InputError, ValueError) as exc:
            return _error(exc, state, item, None)
        stem = re.sub(r"[^A-Za-z0-9_-]", "_", v.name)[:60] or "vehicle"
        edited = "-edited" if state.edits or state.options else ""
        return Response(text.encode("utf-8"), media_type="application/toml",
                        headers={**_HEADERS, "Content-Disposition":
                                 f'attachment; filename="{stem}{edited}.toml"'})  # fmt: skip

    async def upload(request: Request) -> Response:
        label = unquote(request.headers.get("x-filename", ""))[:120]
        data = bytearray()
        async for chunk in request.stream():
            data += chunk
            if len(data) > MAX_FILE_BYTES:
                return _json({"error": {"message": f"{label}: the file is larger than "
                              f"{MAX_FILE_BYTES} bytes", "problems": []}}, 413)  # fmt: skip
        from starlette.concurrency import run_in_threadpool

        try:
            item = await run_in_threadpool(store.add_file, bytes(data), label)
        except InputError as exc:
            return _error(exc, None, None, None)
        return _json({"key": item.key, "label": item.label, "name": item.vehicle.name})

    routes = [
        Route("/", index),
        Route("/static/explorer.js", asset("explorer.js")),
        Route("/static/explorer.css", asset("explorer.css")),
        Route("/static/plotly.min.js", plotly),
        Route("/api/view", view),
        Route("/api/download", download),
        Route("/api/vehicles", upload, methods=["POST"]),
    ]
    middleware = [Middleware(TrustedHostMiddleware, allowed_hosts=list(allowed_hosts))]
    return Starlette(routes=routes, middleware=middleware)
