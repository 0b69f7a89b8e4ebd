"""``hoverlta explore`` in a real browser: Debian's chromium driven by Playwright.

The server runs in a thread on a free port of 127.0.0.1. The page must show
``hoverlta analyze``'s damping ratios (to the three significant digits both print),
follow the payload slider to analyze's figures at that payload, show a bad input's
field path beside the field, keep two browser contexts apart and show a file's text
as text. A screenshot is kept in ``$HOVERLTA_ARTIFACTS`` (default ``tests/artifacts/``,
ignored by git). Without chromium the test is skipped, except in CI (``CI=true``),
where it must run (``.ci/run`` installs chromium).
"""

from __future__ import annotations

import json
import os
import shutil
import threading
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app as cli_app
from hoverlta.core.constants import G0
from hoverlta.model.loader import read_vehicle_text

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
IN_CI = os.environ.get("CI", "").lower() in ("true", "1", "yes")
ARTIFACTS = Path(os.environ.get("HOVERLTA_ARTIFACTS") or Path(__file__).parent / "artifacts")
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TIMEOUT = 30_000  # [ms] page waits (a loaded 2-core machine)
LBF = 4.4482216152605  # [N]

if not Path(CHROMIUM).exists() and not IN_CI:
    pytest.skip("Debian's chromium is not installed (apt-get install chromium); CI installs it "
                "and runs this test", allow_module_level=True)  # fmt: skip
if IN_CI:  # CI must run it: a missing playwright is a failure, not a skip
    from playwright import sync_api
else:
    sync_api = pytest.importorskip("playwright.sync_api")


@pytest.fixture(scope="module")
def server():
    from hoverlta.explore.server import bind, make_server, url_of
    from hoverlta.explore.store import VehicleStore

    sock = bind("127.0.0.1", 0)
    srv = make_server(VehicleStore(), "trirotor", "127.0.0.1")
    thread = threading.Thread(target=srv.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not srv.started and time.monotonic() < deadline:
        time.sleep(0.02)
    assert srv.started, "the explorer did not start"
    yield url_of(sock)
    srv.should_exit = True
    thread.join(10)
    sock.close()


@pytest.fixture(scope="module")
def browser():
    assert Path(CHROMIUM).exists(), f"{CHROMIUM} is missing (CI must install chromium)"
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


def _open(context, url: str):
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(url)
    page.wait_for_selector("body[data-updates]", timeout=TIMEOUT)
    page.errors = errors
    return page


def _updates(page) -> int:
    return int(page.get_attribute("body", "data-updates") or 0)


def _wait_update(page, before: int) -> None:
    """Wait until the page has finished an update after ``before`` and is idle."""
    deadline = time.monotonic() + TIMEOUT / 1000
    while _updates(page) <= before:
        assert time.monotonic() < deadline, "the page did not update"
        time.sleep(0.05)
    # a slider moves by many input events: wait until the last one is drawn
    while True:
        n = _updates(page)
        time.sleep(0.15)
        if _updates(page) == n and page.get_attribute("#status", "class") == "status":
            return


def _zetas(page) -> dict[str, str]:
    rows = page.locator("#modes-table tbody tr")
    return {rows.nth(i).get_attribute("data-row"): rows.nth(i).locator("td.zeta").inner_text()
            for i in range(rows.count())}  # fmt: skip


def _analyze_zetas(*args: str) -> dict[str, str]:
    res = CliRunner().invoke(cli_app, ["analyze", "trirotor", *args, "--format", "json"])
    assert res.exit_code == 0, res.output
    modes = json.loads(res.stdout)["modes"]
    return {f"{m['axis']}:{m['name']}": "-" if m["damping_ratio"] is None
            else f"{m['damping_ratio']:.3g}" for m in modes}  # fmt: skip


def _final_w_dc(payload: str) -> float:
    """The last w_DC of the page's step response at ``payload``, from its server code [ft/s]."""
    from hoverlta.explore.controls import parse_state
    from hoverlta.explore.store import VehicleStore
    from hoverlta.explore.views import explore_view

    item = VehicleStore().get("trirotor")
    d = explore_view(item, parse_state({"payload": payload}, item.vehicle, "trirotor"))
    return d["response"]["outputs"]["w_DC"]["values"][-1]


def test_modes_follow_the_payload_slider(server, browser):
    # a window that shows every view, so that each is drawn (a plot off screen waits)
    context = browser.new_context(viewport={"width": 1600, "height": 2300})
    page = _open(context, server + "?vehicle=trirotor")
    assert _zetas(page) == _analyze_zetas()
    assert "10000" in page.input_value('[data-key="payload"] input.text')
    before = _updates(page)
    page.fill('[data-key="payload"] input.range', "4000")  # the slider, in lbf
    _wait_update(page, before)
    shown = page.input_value('[data-key="payload"] input.text')
    assert float(shown) == pytest.approx(4000.0)
    assert "payload=4000+lbf" in page.url or "payload=4000%20lbf" in page.url
    assert _zetas(page) == _analyze_zetas("--payload", f"{shown} lbf")
    assert _zetas(page) != _analyze_zetas()
    with page.expect_download() as download:  # the edited vehicle as a vehicle file
        page.click("#download")
    assert download.value.suggested_filename == "trirotor-edited.toml"
    edited = read_vehicle_text(Path(download.value.path()).read_text())
    assert edited.payload_mass * G0 == pytest.approx(float(shown) * LBF)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "explorer-trirotor.png"), full_page=True)
    # the URL holds the state: a new page at that address shows the same
    again = _open(context, page.url)
    assert _zetas(again) == _zetas(page)
    assert page.errors == [] and again.errors == []
    context.close()


def test_bad_input_shows_the_field_path_beside_the_field(server, browser):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = _open(context, server + "?vehicle=trirotor")
    good = _zetas(page)
    before = _updates(page)
    cell = '[data-key="rotor.tail.diameter"]'
    page.fill(f"{cell} input.text", "-3")
    page.press(f"{cell} input.text", "Enter")
    _wait_update(page, before)
    assert page.get_attribute("body", "data-state") == "error"
    assert "bad" in page.get_attribute(cell, "class")  # the cell is marked, the message under it
    assert "rotors[2].diameter: must be greater than zero" in page.inner_text("#rotor-errors")
    assert page.inner_text("#error-banner").startswith("error: trirotor: rotors[2].diameter: ")
    assert _zetas(page) == good  # the last good views stay, dimmed
    before = _updates(page)
    page.fill('[data-key="payload"] input.text', "5 m")
    page.press('[data-key="payload"] input.text', "Enter")
    _wait_update(page, before)
    assert "payload: wrong dimension: '5 m' is neither a mass nor a weight" in page.inner_text(
        '[data-key="payload"] .error')  # fmt: skip
    assert page.errors == []
    context.close()


def test_two_contexts_do_not_share_state(server, browser):
    a_ctx, b_ctx = browser.new_context(), browser.new_context()
    a = _open(a_ctx, server + "?vehicle=trirotor")
    b = _open(b_ctx, server + "?vehicle=trirotor")
    base = _zetas(b)
    before = _updates(a)
    a.fill('[data-key="payload"] input.text', "2000")
    a.press('[data-key="payload"] input.text', "Enter")
    _wait_update(a, before)
    assert _zetas(a) == _analyze_zetas("--payload", "2000 lbf") != base
    # the step response, off screen in this window, is drawn with the new payload when seen
    a.locator("#response").scroll_into_view_if_needed()
    a.wait_for_timeout(500)
    final = a.evaluate("document.getElementById('response').data[1].y.at(-1)")  # w_DC
    assert final == pytest.approx(_final_w_dc("2000 lbf"), rel=1e-6)
    assert final != pytest.approx(_final_w_dc("10000 lbf"), rel=1e-3)
    b.reload()
    b.wait_for_selector("body[data-updates]", timeout=TIMEOUT)
    assert _zetas(b) == base and "payload" not in b.url
    a_ctx.close()
    b_ctx.close()


def test_text_from_a_file_is_shown_as_text(server, browser):
    context = browser.new_context()
    page = _open(context, server + "?vehicle=trirotor")
    attack = '<img src=x onerror="document.body.dataset.pwned=1"> & <b>bold</b>'
    text = (EXAMPLES / "metric-quadrotor.toml").read_text().replace(
        'description = "Invented 120 m hybrid airship, four 8 m rotors, SI units."',
        f"description = '{attack}'")  # fmt: skip
    before = _updates(page)
    page.set_input_files("#vehicle-file", files=[{"name": "<i>ship</i>.toml",
                                                  "mimeType": "text/plain",
                                                  "buffer": text.encode()}])  # fmt: skip
    _wait_update(page, before)
    assert page.inner_text("#vehicle-description") == attack
    assert page.locator("#vehicle-description img, #vehicle-description b").count() == 0
    assert page.get_attribute("body", "data-pwned") is None
    assert "<i>ship</i>.toml (file)" in page.inner_text("#vehicle-select")
    assert "vehicle=f-" in page.url
    assert page.errors == []
    context.close()
