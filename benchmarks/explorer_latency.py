"""Update latency of ``hoverlta explore``, per view, on the bundled vehicles.

Run:  /work/venv/bin/python benchmarks/explorer_latency.py [--repeats 15] [--no-browser]

Server side: for each bundled vehicle, ``repeats`` updates with a new payload each
(what moving the payload slider asks), timing every view's part of
:func:`hoverlta.explore.views.explore_view` (edit and validation, analysis, its JSON,
drawing geometry, roots, Table 2, margins, step response) and, interleaved in the
same loop so that a busy machine slows both alike, the baseline
``hoverlta.analyze(vehicle).to_dict()`` (what ``hoverlta analyze --format json``
computes). Medians are printed with the ratio of the whole update to the baseline.

Browser side (Debian's chromium through Playwright, unless ``--no-browser`` or no
chromium), in a window ``--height`` pixels high (default 2400: every view on
screen, so each is drawn on every update; the page draws a plot that is off
screen only when it is scrolled to): the page of each vehicle, the payload slider
moved ``repeats`` times, each update's request (server and transfer), the time to
draw each view with plotly.js, the time after which each view is shown (from the
request's start; the tables and the drawing are shown before the s-plane and the
response are drawn) and the total to the last view drawn, as the page measures
them (its "Update timing" panel). The goal of issue 17: every update well under
200 ms. The last line printed is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import threading
import time

import hoverlta as hl
from hoverlta.explore.controls import parse_state
from hoverlta.explore.store import VehicleStore
from hoverlta.explore.views import explore_view

GOAL_MS = 200.0


def _median(xs) -> float:
    return float(statistics.median(xs))


def server_side(repeats: int) -> dict:
    store = VehicleStore()
    out = {}
    for name in hl.bundled_names():
        item = store.get(name)
        v = item.vehicle
        parts: dict[str, list[float]] = {}
        totals, baseline = [], []
        for i in range(repeats + 1):
            payload = f"{v.payload_mass * (0.5 + i / (2 * repeats))!r} kg"
            state = parse_state({"payload": payload}, v, name)
            t0 = time.perf_counter()
            d = explore_view(item, state)
            json.dumps(d)  # what the server sends
            t1 = time.perf_counter()
            hl.analyze(v.with_payload(v.payload_mass * (0.5 + i / (2 * repeats)))).to_dict()
            t2 = time.perf_counter()
            if i == 0:
                continue  # first call: imports and caches
            totals.append((t1 - t0) * 1e3)
            baseline.append((t2 - t1) * 1e3)
            for k, x in d["timing_ms"].items():
                parts.setdefault(k, []).append(x)
        out[name] = {"parts_ms": {k: _median(x) for k, x in parts.items()},
                     "update_ms": _median(totals), "baseline_ms": _median(baseline),
                     "ratio": _median(totals) / _median(baseline)}  # fmt: skip
    return out


def browser_side(repeats: int, height: int) -> dict | None:
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    from pathlib import Path

    if not Path(chromium).exists():
        return None
    from hoverlta.explore.server import bind, make_server, url_of

    sock = bind("127.0.0.1", 0)
    srv = make_server(VehicleStore(), "trirotor", "127.0.0.1")
    thread = threading.Thread(target=srv.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    while not srv.started:
        time.sleep(0.02)
    out = {}
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=["--no-sandbox"])
            page = browser.new_page(viewport={"width": 1600, "height": height})
            for name in hl.bundled_names():
                page.goto(url_of(sock, name))
                page.wait_for_selector("body[data-updates]")
                lo = float(page.get_attribute('[data-key="payload"] input.range', "min"))
                hi = float(page.get_attribute('[data-key="payload"] input.range', "max"))
                for i in range(repeats):
                    n = int(page.get_attribute("body", "data-updates"))
                    page.fill('[data-key="payload"] input.range',
                              f"{lo + (hi - lo) * (0.2 + 0.6 * i / repeats):.0f}")
                    page.wait_for_selector(f'body[data-updates="{n + 1}"]')
                entries = page.evaluate("window.__explorer.timings")[1:]  # skip the first load
                entries = entries[-repeats:]
                keys = ("modes", "table2", "margins", "drawing", "roots", "response")
                views = {k: _median([e["client"][k] for e in entries]) for k in keys}
                shown = {k: _median([e["ready_ms"][k] for e in entries])
                         if all(e["ready_ms"][k] is not None for e in entries) else None
                         for k in keys}  # None: off screen, drawn when scrolled to
                out[name] = {"views_ms": views, "shown_after_ms": shown,
                             "request_ms": _median([e["request_ms"] for e in entries]),
                             "render_ms": _median([e["render_ms"] for e in entries]),
                             "total_ms": _median([e["total_ms"] for e in entries]),
                             "total_max_ms": max(e["total_ms"] for e in entries),
                             "updates": len(entries)}  # fmt: skip
            browser.close()
    finally:
        srv.should_exit = True
        thread.join(10)
        sock.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--no-browser", action="store_true")
    ap.add_argument("--height", type=int, default=2400,
                    help="browser window height [px]: 2400 shows every view (each drawn on every "
                    "update); 1000 shows the top (plots below are drawn when scrolled to)")
    args = ap.parse_args()
    server = server_side(args.repeats)
    print("server: median per update [ms] (baseline: analyze(v).to_dict() in the same loop)")
    for name, r in server.items():
        parts = ", ".join(f"{k} {x:.1f}" for k, x in r["parts_ms"].items())
        print(f"  {name:9s} update {r['update_ms']:6.1f}  baseline {r['baseline_ms']:5.1f}  "
              f"ratio {r['ratio']:4.1f}x   ({parts})")  # fmt: skip
    browser = None if args.no_browser else browser_side(args.repeats, args.height)
    if browser is None:
        print("browser: not measured (no chromium or playwright, or --no-browser)")
    else:
        print(f"browser ({args.height} px high): median per update [ms], from the request's "
              f"start to the last view drawn (goal: under {GOAL_MS:.0f} ms)")
        for name, r in browser.items():
            views = ", ".join(f"{k} {x:.1f}" for k, x in r["views_ms"].items())
            shown = ", ".join(f"{k} {'off screen' if x is None else f'{x:.0f}'}"
                              for k, x in r["shown_after_ms"].items())
            print(f"  {name:9s} total {r['total_ms']:6.1f} (max {r['total_max_ms']:6.1f})  "
                  f"request {r['request_ms']:5.1f}  drawing {r['render_ms']:5.1f}   (per view "
                  f"drawing time: {views})\n            each view shown after: {shown}")
    print(json.dumps({"server": server, "browser": browser, "goal_ms": GOAL_MS}))


if __name__ == "__main__":
    main()
