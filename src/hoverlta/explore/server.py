"""Run the explorer: bind a socket on the loopback address and serve the app with uvicorn.

One reason: the process side of ``hoverlta explore`` (and of the tests, which run it
in a thread on a free port): :func:`bind` refuses a port in use with a clear
message before anything starts, :func:`make_server` gives a uvicorn server for the
app on that socket, quiet but for errors.
"""

from __future__ import annotations

import errno
import socket

import uvicorn

from hoverlta.explore.app import create_app
from hoverlta.explore.store import VehicleStore
from hoverlta.model.errors import problem

__all__ = ["bind", "make_server", "url_of"]


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on ``host:port`` (port 0: a free one).

    Raises
    ------
    VehicleError
        The port is in use or the address cannot be bound (path ``--port`` / ``--host``).
    """
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        if exc.errno == errno.EADDRINUSE:
            raise problem("--port", f"port {port} on {host} is in use: choose another "
                                    "(--port 0 takes a free one)") from None  # fmt: skip
        raise problem("--host", f"cannot listen on {host}:{port} ({exc.strerror})") from None
    sock.listen(64)
    sock.setblocking(False)
    return sock


def url_of(sock: socket.socket, vehicle: str | None = None) -> str:
    """The page's address on a bound socket (``?vehicle=...`` when given)."""
    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}/" + (f"?vehicle={vehicle}" if vehicle else "")


def make_server(store: VehicleStore, default_vehicle: str, host: str) -> uvicorn.Server:
    """A uvicorn server of the explorer (run it with ``server.run(sockets=[sock])``).

    Parameters
    ----------
    store : VehicleStore
    default_vehicle : str
        The page's vehicle when its URL names none.
    host : str
        The bound address. On a loopback address requests must name it (or
        localhost) in their Host header (no DNS rebinding); on another address,
        which the user chose to open to others, any Host is served.
    """
    loopback = host in ("127.0.0.1", "localhost", "::1") or host.startswith("127.")
    hosts = tuple({"127.0.0.1", "localhost", "[::1]", host}) if loopback else ("*",)
    app = create_app(store, default_vehicle, allowed_hosts=hosts)
    config = uvicorn.Config(app, log_level="warning", access_log=False, lifespan="off")
    return uvicorn.Server(config)
