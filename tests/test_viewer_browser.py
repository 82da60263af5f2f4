"""The viewer page in a real browser: Debian's chromium, headless, driven by Playwright.

A recording and a live game: frames advance, pause / step / scrub / goal jumps change the
displayed tick (``data-tick``), overlays toggle, and screenshots show the field and the
robots (their pixels' colours).  CI installs chromium with ``.ci/install-browser``; without
it (or without playwright) these tests skip and say so.  Set ANTSOCCER_SCREENSHOTS=DIR to
keep the screenshots.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

CHROMIUM = "/usr/bin/chromium"
if not Path(CHROMIUM).exists():
    pytest.skip(f"no browser at {CHROMIUM} (install it with .ci/install-browser, or "
                "apt-get install chromium)", allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed "
                               "(pip install -e '.[test]')")

from PIL import Image  # noqa: E402

from antsoccer.viewer.sample import synthetic_recording  # noqa: E402
from antsoccer.viewer.server import (  # noqa: E402
    LiveApp,
    ViewApp,
    make_server,
    serve_in_thread,
    shutdown,
)

FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--disable-extensions", "--mute-audio"]
WEST, EAST, GRASS, BALL = (40, 110, 230), (235, 190, 30), (34, 120, 52), (255, 120, 20)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    profile = tmp_path_factory.mktemp("chromium-profile")  # a fresh --user-data-dir
    with sync_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(profile), executable_path=CHROMIUM, headless=True, args=FLAGS,
            viewport={"width": 1280, "height": 900}, device_scale_factor=1,
            service_workers="block")
        # only our own server may be reached: anything else is a bug in the page
        ctx.route("**/*", lambda route: route.continue_()
                  if route.request.url.startswith("http://127.0.0.1:") else route.abort())
        yield ctx
        ctx.close()


def serve(app):
    server = make_server(app)
    serve_in_thread(server)
    return server


def open_page(browser, url):
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto(url)
    page.wait_for_selector("body[data-ready='1']", timeout=30000)
    return page, errors


# The context routes every request through Python (only our own server may be reached), and
# a sync Playwright route handler runs only while the test is inside a Playwright call: so
# the tests wait with page.wait_for_timeout, never time.sleep, or the page's requests stall.


def tick(page) -> int:
    return int(page.get_attribute("body", "data-tick"))


def wait_tick(page, op: str, value: float, tol: float = 0, timeout=30000) -> int:
    """Wait until the displayed tick t is == / > / < value (or within tol of it), and
    return it.  (Functions, never expression strings: the page's CSP forbids eval.)"""
    page.wait_for_function(
        "([op, v, tol]) => { const t = +document.body.dataset.tick; return op === '==' ? "
        "t === v : op === '>' ? t > v : op === '<' ? t < v : Math.abs(t - v) <= tol; }",
        arg=[op, value, tol], timeout=timeout)
    return tick(page)


def shot(page, tmp_path, name) -> Image.Image:
    path = tmp_path / f"{name}.png"
    page.screenshot(path=str(path), full_page=True)
    keep = os.environ.get("ANTSOCCER_SCREENSHOTS")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        shutil.copy(path, Path(keep) / path.name)
    return Image.open(path).convert("RGB")


def field_image(page) -> np.ndarray:
    png = page.locator("#field").screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def share(a: np.ndarray, colour, tol=14) -> float:
    return float(np.all(np.abs(a - np.array(colour)) <= tol, axis=-1).mean())


def assert_field_and_robots(a: np.ndarray) -> None:
    assert share(a, GRASS) > 0.4, "the grass is not there"
    assert share(a, WEST) > 0.002, "no West robots to be seen"
    assert share(a, EAST) > 0.002, "no East robots to be seen"
    assert share(a, BALL, 20) > 0.00002, "no ball"


def test_recording_page(browser, tmp_path):
    runs = tmp_path / "runs"
    rec = synthetic_recording(seconds=8.0, seed=3)
    rec.save(runs / "first.npz")
    synthetic_recording(seconds=4.0, seed=4, table=False).save(runs / "sub" / "second.npz")
    server = serve(ViewApp(runs))
    try:
        page, errors = open_page(browser, server.url)
        assert page.get_attribute("body", "data-mode") == "view"
        assert page.locator("#games li").count() == 2
        # it plays: frames advance
        t0 = tick(page)
        wait_tick(page, ">", t0 + 5)
        # pause: the tick stands still
        page.keyboard.press("Space")
        page.wait_for_selector("body[data-playing='0']")
        t1 = tick(page)
        page.wait_for_timeout(300)
        assert tick(page) == t1
        # single steps, forward and back; a second with Shift
        page.keyboard.press("ArrowRight")
        assert wait_tick(page, "==", t1 + 1) == t1 + 1
        page.keyboard.press("ArrowLeft")
        page.keyboard.press("ArrowLeft")
        assert wait_tick(page, "==", t1 - 1) == t1 - 1
        page.keyboard.press("Shift+ArrowRight")
        assert wait_tick(page, "==", t1 + 19) == t1 + 19
        page.click("#btn-step")
        assert wait_tick(page, "==", t1 + 20) == t1 + 20
        # scrub: a click on the timeline at 3/4 of its width
        box = page.locator("#scrub").bounding_box()
        page.mouse.click(box["x"] + 0.75 * box["width"], box["y"] + box["height"] / 2)
        t2 = wait_tick(page, "near", 0.75 * (rec.n_ticks - 1), tol=8)
        # goals: next / previous jump to the goal ticks of the meta
        goals = [g[0] for g in rec.meta["goals"]]
        page.keyboard.press("Home")
        wait_tick(page, "==", 0)
        page.keyboard.press("g")
        assert wait_tick(page, "==", goals[0]) == goals[0]
        page.keyboard.press("g")
        assert wait_tick(page, "==", goals[1]) == goals[1]
        page.keyboard.press("Shift+G")
        assert wait_tick(page, "==", goals[0]) == goals[0]
        assert t2 != goals[0]
        # the goal is being scored (the text is redrawn a moment after the tick changes)
        page.wait_for_function("() => document.getElementById('score').textContent.trim() "
                               "=== '0 - 0'")
        page.keyboard.press("ArrowRight")
        wait_tick(page, "==", goals[0] + 1)
        page.wait_for_function("() => document.getElementById('score').textContent.trim() "
                               "=== '1 - 0'")
        # overlays: keys and checkboxes toggle them, and the field's pixels change
        page.evaluate("window.scrollTo(0, 0)")
        before = field_image(page)
        assert_field_and_robots(before)
        page.keyboard.press("1")
        page.wait_for_function("() => document.body.dataset.overlays.split(',').includes('grid')")
        assert page.is_checked("[data-overlay=grid]")
        page.wait_for_timeout(200)
        with_grid = field_image(page)
        assert np.any(with_grid != before, axis=-1).mean() > 0.02
        page.click("[data-overlay=vectors]")
        page.wait_for_function("() => document.body.dataset.overlays.includes('vectors')")
        page.wait_for_timeout(200)
        vec = field_image(page)
        assert share(vec, (255, 255, 120), 10) > share(with_grid, (255, 255, 120), 10)
        assert page.is_visible("#heat-panel") and page.is_visible("#robots-panel")
        page.keyboard.press("5")
        page.wait_for_selector("#heat-panel", state="hidden")
        page.keyboard.press("5")
        page.wait_for_selector("#heat-panel", state="visible")
        rows = page.locator("#robots tbody tr").count()
        assert rows == rec.n_robots  # learners and MarketTeam's robots are listed
        page.keyboard.press("2")
        page.keyboard.press("4")
        page.wait_for_function("() => !document.body.dataset.overlays.includes('actions')")
        img = shot(page, tmp_path, "viewer-recording")
        assert img.size[0] == 1280
        # the other game of the folder
        page.click("#games li[data-id='1']")
        page.wait_for_function("() => document.body.dataset.game === '1'")
        page.wait_for_selector("#heat-panel", state="hidden")  # that one has no table
        assert_field_and_robots(field_image(page))
        assert not errors, errors
        page.close()
    finally:
        shutdown(server)


def server_state(server) -> dict:
    with urllib.request.urlopen(server.url + "api/session", timeout=10) as r:
        return json.loads(r.read())["state"]


def test_live_page(browser, tmp_path):
    from antsoccer.config import MatchConfig, RulesConfig
    from antsoccer.live import LiveGame

    cfg = MatchConfig(rules=RulesConfig(length_s=90))
    app = LiveApp(lambda: LiveGame("braitenberg", "gotoball", 5, cfg), title="live test",
                  speed=4.0, playing=True)
    server = serve(app)
    try:
        page, errors = open_page(browser, server.url)
        assert page.get_attribute("body", "data-mode") == "live"
        t0 = wait_tick(page, ">", 20, timeout=20000)
        wait_tick(page, ">", t0 + 10)  # the game streams in
        # pause: the server's clock stops, and so does the page
        page.keyboard.press("Space")
        page.wait_for_selector("body[data-playing='0']")
        deadline = time.monotonic() + 30
        while server_state(server)["playing"] and time.monotonic() < deadline:
            page.wait_for_timeout(50)
        st = server_state(server)
        assert not st["playing"]
        page.wait_for_function(f"() => +document.body.dataset.avail === {st['tick']}")
        t1 = wait_tick(page, "==", st['tick'] - 1)  # the latest frame
        page.wait_for_timeout(300)
        assert tick(page) == t1 and server_state(server)["tick"] == st["tick"]
        # a step at the latest frame asks the server for one more tick
        page.keyboard.press("ArrowRight")
        assert wait_tick(page, "==", t1 + 1) == t1 + 1
        assert server_state(server)["tick"] == st["tick"] + 1
        # back steps and the timeline browse what was streamed
        page.keyboard.press("ArrowLeft")
        page.keyboard.press("ArrowLeft")
        assert wait_tick(page, "==", t1 - 1) == t1 - 1
        page.evaluate("(() => { const s = document.getElementById('scrub'); s.value = 10; "
                      "s.dispatchEvent(new Event('input')); })()")
        assert wait_tick(page, "==", 10) == 10
        # speed
        page.keyboard.press("+")
        page.wait_for_function("() => document.body.dataset.speed === '8'")
        deadline = time.monotonic() + 30
        while server_state(server)["speed"] != 8.0 and time.monotonic() < deadline:
            page.wait_for_timeout(50)
        assert server_state(server)["speed"] == 8.0
        # overlays on a live game
        for key, name in (("1", "grid"), ("3", "vectors")):
            page.keyboard.press(key)
            page.wait_for_function(f"() => document.body.dataset.overlays.includes('{name}')")
        assert page.is_visible("#heat-panel")  # the learner's table
        page.keyboard.press("End")
        page.click("#btn-play")
        wait_tick(page, ">", t1 + 20)
        page.evaluate("window.scrollTo(0, 0)")
        assert_field_and_robots(field_image(page))
        shot(page, tmp_path, "viewer-live")
        # restart: a new game from kick-off
        game = server_state(server)["game"]
        before = tick(page)
        page.keyboard.press("r")
        deadline = time.monotonic() + 60
        while server_state(server)["game"] == game and time.monotonic() < deadline:
            page.wait_for_timeout(50)
        assert server_state(server)["game"] == game + 1
        assert wait_tick(page, "<", before) < before
        assert not errors, errors
        page.close()
    finally:
        shutdown(server)


def bunched_recording(table: bool):
    """A synthetic game in which all ten robots stand within 0.3 m of the ball."""
    rec = synthetic_recording(seconds=4.0, seed=5, table=table)
    rng = np.random.default_rng(0)
    T, n = rec.robots.shape[:2]
    rec.robots[:, :, 0] = rec.ball[:, None, 0] + rng.uniform(-0.3, 0.3, (1, n))
    rec.robots[:, :, 1] = rec.ball[:, None, 1] + rng.uniform(-0.3, 0.3, (1, n))
    return rec


def test_labels_are_words_and_never_overlap(browser, tmp_path):
    runs = tmp_path / "bunch"
    bunched_recording(True).save(runs / "a-with-table.npz")
    bunched_recording(False).save(runs / "b-no-table.npz")
    server = serve(ViewApp(runs))
    try:
        page, errors = open_page(browser, server.url)
        page.keyboard.press("Space")
        page.wait_for_selector("body[data-playing='0']")
        page.wait_for_timeout(300)
        st = page.evaluate("window.antsoccerViewer.state()")
        words = {"attack", "support", "defend", "pass-cl", "pass-fw", "goalie",
                 "attacker", "defender"}
        assert st["labels"], "no labels drawn"
        assert {lab["text"] for lab in st["labels"]} <= words
        boxes = [lab["box"] for lab in st["labels"]]
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                assert not (a[0] < b[2] and a[2] > b[0] and a[1] < b[3] and a[3] > b[1]), (a, b)
        # the robots panel says the state in words
        state_cell = page.locator("#robots tbody tr td").nth(3).inner_text()
        assert state_cell.startswith("ball in cell") and "nearest" in state_cell
        # the legend explains heading lines, force vectors and ring colours
        legend = page.locator("#legend-panel").inner_text()
        assert "heading" in legend and "force vector" in legend and "attack" in legend
        heat = page.locator("label", has=page.locator("[data-overlay=heatmap]"))
        assert heat.is_visible()  # this game carries a table
        page.evaluate("window.scrollTo(0, 0)")
        shot(page, tmp_path, "viewer-bunched")
        page.click("#games li[data-id='1']")
        page.wait_for_function("() => document.body.dataset.game === '1'")
        page.wait_for_selector("body[data-table='0']")
        assert not heat.is_visible()  # no table: no heatmap offered
        assert not errors, errors
        page.close()
    finally:
        shutdown(server)
