"""``hoverlta explore``: the vehicle explorer in the browser (a local web app)."""

from __future__ import annotations

from typing import Annotated

import typer
from rich.markup import escape

from hoverlta.cli.common import err_console, run_guarded

DEFAULT_PORT = 8765

ExploreVehicleArg = Annotated[
    str | None,
    typer.Argument(help="Bundled vehicle name or a TOML path to open (default: trirotor). "
                   "The file is read once, at start."),
]  # fmt: skip
PortOpt = Annotated[int, typer.Option("--port", help="TCP port, 0 to 65535 (0: any free port).")]
HostOpt = Annotated[
    str,
    typer.Option("--host", help="Address to listen on. The default is this machine only; "
                 "another address lets anyone who reaches it use the explorer."),
]  # fmt: skip
NoBrowserOpt = Annotated[
    bool, typer.Option("--no-browser", help="Print the address; do not open a browser.")
]


def _explore(vehicle: str | None, port: int, host: str, no_browser: bool) -> None:
    from pathlib import Path

    from hoverlta.model.catalogue import BUNDLED
    from hoverlta.model.errors import problem
    from hoverlta.model.loader import load_vehicle

    try:
        import plotly  # noqa: F401
        import starlette  # noqa: F401
        import uvicorn  # noqa: F401
    except ImportError as exc:
        raise problem("", f"the explorer needs the 'explore' extra ({exc.name} is missing): "
                          "pip install 'hoverlta[explore]'") from None  # fmt: skip
    from hoverlta.explore.server import bind, make_server, url_of
    from hoverlta.explore.store import VehicleStore

    if not 0 <= port <= 65535:
        raise problem("--port", f"must be between 0 and 65535, got {port}")
    store = VehicleStore()
    key = "trirotor"
    if vehicle is not None:
        load_vehicle(vehicle)  # the command line's checks and messages
        if vehicle in BUNDLED and not Path(vehicle).exists():
            key = vehicle
        else:
            path = Path(vehicle)
            key = store.add_file(path.read_bytes(), path.name).key
    sock = bind(host, port)
    server = make_server(store, key, host)
    url = url_of(sock, key)
    err = err_console()
    if host not in ("127.0.0.1", "localhost", "::1"):
        err.print(f"[yellow]warning:[/] listening on {escape(host)}: anyone who can reach "
                  "this address can use the explorer", soft_wrap=True)  # fmt: skip
    typer.echo(f"hoverlta explore: {url}  (Ctrl-C stops it)")
    if not no_browser:
        import threading
        import webbrowser

        def open_page() -> None:
            try:
                opened = webbrowser.open(url)
            except webbrowser.Error:
                opened = False
            if not opened:
                err.print("note: no web browser found here; open the address above in one",
                          soft_wrap=True)  # fmt: skip

        threading.Timer(0.3, open_page).start()
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()


def explore_cmd(
    vehicle: ExploreVehicleArg = None,
    port: PortOpt = DEFAULT_PORT,
    host: HostOpt = "127.0.0.1",
    no_browser: NoBrowserOpt = False,
) -> None:
    """Explore a vehicle in the browser: move the payload, CB and rotors, watch the modes."""
    run_guarded(_explore, vehicle, port, host, no_browser)
