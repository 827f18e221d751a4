"""The viewer in a real browser: Debian's Chromium, headless, driven by Playwright against the live server.

Checks what a user sees and does: the arm renders and moves with phi, the phi slider keeps the hand on its
target (to 1e-9, read back from the page and re-checked through /v1/fk), a dragged target is solved again, an
unreachable or infeasible target shows the API's own reason, a planned and an uploaded trajectory play to their
last sample, the screenshot button gives a PNG, and /docs and /redoc render with no request leaving the machine.
Screenshots and the frame-rate measurement are kept under the artifacts folder printed at the start
(``SWIVEL_TEST_ARTIFACTS`` to choose it).
"""

from __future__ import annotations

import io
import json
import os
import shutil
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from urllib.parse import urlsplit

import httpx
import numpy as np
import pytest
from PIL import Image
from playwright import sync_api

from swivel import load_model
from swivel.trajectories.export import to_mot
from swivel.trajectories.samples import Samples

CHROMIUM = "/usr/bin/chromium"  # Debian's package (make chromium); Playwright's bundled driver drives it
#: No GPU here: WebGL on SwiftShader (ANGLE's Vulkan backend; the one software path this Chromium has: its GL path
#: on Mesa's llvmpipe gives no WebGL 2) and the page composited in software. Measured against --disable-gpu and
#: against compositing through SwiftShader too (README, "The 3D viewer"): this is the fastest of the three.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-gpu-compositing",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
TOLERANCE = 1e-9
VIEWPORT = {"width": 1280, "height": 800}

if not Path(CHROMIUM).exists():
    pytest.fail(f"{CHROMIUM} is missing: `make chromium` installs Debian's chromium", pytrace=False)


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory) -> Path:
    chosen = os.environ.get("SWIVEL_TEST_ARTIFACTS")
    folder = Path(chosen) if chosen else tmp_path_factory.mktemp("viewer-artifacts")
    folder.mkdir(parents=True, exist_ok=True)
    print(f"\nviewer test artifacts: {folder}")
    return folder


class Browser:
    """One Chromium with a fresh profile; requests to any host but the test server are refused and recorded."""

    def __init__(self, playwright, server_url: str) -> None:
        self.profile = tempfile.mkdtemp(prefix="swivel-chromium-")
        self.context = playwright.chromium.launch_persistent_context(
            self.profile,
            executable_path=CHROMIUM,
            args=[*CHROMIUM_ARGS],
            headless=True,
            viewport=VIEWPORT,
            accept_downloads=True,
        )
        self.local_host = urlsplit(server_url).netloc
        self.foreign: list[str] = []
        self.errors: list[str] = []
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.on("pageerror", lambda err: self.errors.append(str(err)))
        self.page.on("console", self._console)

    def _console(self, message) -> None:
        # a 4xx answer to the page's fetch is logged by Chromium; the page shows those problems (tested)
        if message.type == "error" and not message.text.startswith("Failed to load resource: the server responded"):
            self.errors.append(message.text)

    def _route(self, route) -> None:
        parts = urlsplit(route.request.url)
        if parts.scheme in ("data", "blob") or parts.netloc == self.local_host:
            route.continue_()
        else:
            self.foreign.append(route.request.url)
            route.abort()

    def close(self) -> None:
        self.context.close()
        shutil.rmtree(self.profile, ignore_errors=True)


@pytest.fixture(scope="module")
def browser(server_url) -> Iterator[Browser]:
    with sync_api.sync_playwright() as playwright:
        running = Browser(playwright, server_url)
        yield running
        running.close()


def idle(page) -> None:
    """Wait until the page has shown the answer to everything it asked."""
    page.wait_for_function("window.swivelViewer && window.swivelViewer.state.ready")
    page.evaluate("window.swivelViewer.idle()")
    page.wait_for_function("!window.swivelViewer.state.busy")


def state(page) -> dict:
    return page.evaluate(
        "(() => { const s = window.swivelViewer.state; return JSON.parse(JSON.stringify({"
        "q: s.q, phi: s.phi, target: s.target, poseError: s.poseError, error: s.error, errorKind: s.errorKind,"
        "feasible: s.feasible, branch: s.branch, solves: s.solves, model: s.model,"
        "configuration: s.configuration})); })()"
    )


def open_viewer(browser: Browser, server_url: str, model: str) -> dict:
    """The viewer showing a built-in ``model``: the page is loaded once, then the model chosen in its menu."""
    page = browser.page
    if not page.url.startswith(f"{server_url}/viewer"):
        page.goto(f"{server_url}/viewer?model={model}")
        idle(page)
    if page.evaluate("window.swivelViewer.state.model") != model:
        page.locator("#model-select").select_option(model)
        page.wait_for_function(f"window.swivelViewer.state.model === {json.dumps(model)}")
    idle(page)
    return state(page)


def canvas_png(page, path: Path) -> np.ndarray:
    page.locator("#canvas").screenshot(path=str(path))
    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def set_phi(page, phi: float) -> None:
    page.locator("#phi-slider").fill(f"{np.degrees(phi):.1f}")
    idle(page)


def interior_phis(feasible: list[dict], branch: dict) -> tuple[float, float]:
    """Two phi a good way apart inside the selected branch's widest feasible interval."""
    entry = next(f for f in feasible if f["branch"] == branch)
    low, high = max(entry["intervals"], key=lambda i: i[1] - i[0])
    return low + 0.3 * (high - low), low + 0.7 * (high - low)


def slider_x(page, phi: float) -> tuple[float, float]:
    box = page.locator("#phi-slider").bounding_box()
    # a range input's thumb centre runs from half a thumb inside the left edge to half a thumb inside the right
    thumb = 16
    fraction = (np.degrees(phi) + 180) / 360
    return box["x"] + thumb / 2 + fraction * (box["width"] - thumb), box["y"] + box["height"] / 2


def test_arm_renders_and_differs_between_two_phi(browser, server_url, artifacts):
    start = open_viewer(browser, server_url, "human-arm-left")
    assert start["error"] is None, start["error"]
    phi_a, phi_b = interior_phis(start["feasible"], start["branch"])
    set_phi(browser.page, phi_a)
    first = canvas_png(browser.page, artifacts / "human-arm-left-phi-a.png")
    set_phi(browser.page, phi_b)
    second = canvas_png(browser.page, artifacts / "human-arm-left-phi-b.png")
    browser.page.wait_for_function("window.swivelViewer.grid.current() !== null")  # the bands' margins, the circle
    browser.page.wait_for_timeout(100)
    browser.page.screenshot(path=str(artifacts / "viewer-human-arm-left.png"))
    background = first[2, 2]
    drawn = np.abs(first - background).sum(axis=2) > 30
    assert drawn.mean() > 0.02, "the canvas is (nearly) blank"
    colours = first.astype(np.int64) @ np.array([1 << 16, 1 << 8, 1])
    assert len(np.unique(colours)) > 50, "the canvas has almost no shading"
    changed = np.abs(first - second).sum(axis=2) > 30
    assert changed.sum() > 200, f"the picture barely changes between phi {phi_a:.3f} and {phi_b:.3f} rad"
    assert not browser.errors, browser.errors


def median_p95(values: np.ndarray) -> list[float]:
    return [round(float(np.median(values)), 1), round(float(np.percentile(values, 95)), 1)]


def _drag_report(measured: dict, source: str) -> dict:
    """Frame rate and latency of a phi drag, from the page's performance.now() times [ms]: the animation frames
    (requestAnimationFrame callbacks, frames with nothing new among them) and the frames that drew a new picture."""
    shown = [e for e in measured["trace"] if e["source"] == source and e["shownAt"] is not None]
    start, end = shown[0]["inputAt"], shown[-1]["shownAt"]
    during = np.array([f for f in measured["frames"] if start <= f <= end])
    intervals = np.diff(during)
    drawn = [f for f in measured["renderTimes"] if start <= f <= end]
    latency = np.array([e["shownAt"] - e["inputAt"] for e in shown])
    seconds = (end - start) / 1000
    renders = measured["renders"]
    report = {
        "slider": "phi grid (one request)" if source == "grid" else "a solve per input event",
        "drag_seconds": round(seconds, 2),
        "frames_per_second": round(float(1000 * len(intervals) / intervals.sum()), 1),
        "drawn_frames_per_second": round(len(drawn) / seconds, 1),
        "frame_interval_ms_median_p95": median_p95(intervals),
        "render_ms_mean": round(renders["ms"] / max(1, renders["count"]), 2),
        "input_events_per_second": round(len([e for e in measured["trace"] if e["source"] == source]) / seconds, 1),
        "configurations_shown": len(shown),
        "new_configurations_per_second": round(len({e["shownAt"] for e in shown}) / seconds, 1),
        "input_to_shown_ms_median_p95": median_p95(latency),
        "api_requests_during_drag": len(measured["requests"]),
    }
    if measured["moves"] is not None:
        report["mouse_moves_per_second"] = measured["moves_per_second"]
    return report


START_TRACE = """(() => { const v = window.swivelViewer; v.state.trace = []; v.view.frameTimes = [];
  v.view.renderTimes = []; v.view.renders = 0; v.view.renderMs = 0; })()"""
STOP_TRACE = """(() => { const v = window.swivelViewer;
  const out = {frames: v.view.frameTimes, renderTimes: v.view.renderTimes, trace: v.state.trace,
               renders: {count: v.view.renders, ms: v.view.renderMs}};
  v.view.frameTimes = null; v.view.renderTimes = null; v.state.trace = null; return out; })()"""

#: Playwright's mouse moves on a 60 Hz clock: move i is sent at i / 60 s (at once when the previous one's round
#: trip ran late), so the page gets an input event every frame whenever it can take them.
MOUSE_RATE = 60.0


def _drag(page, phi_from: float, phi_to: float, moves: int = 90) -> dict:
    """A mouse drag of the phi slider (``moves`` moves at up to ``MOUSE_RATE`` a second), then the release; what
    the page traced, every API request sent before the release, and the rate the moves went out at."""
    page.evaluate(START_TRACE)
    requests: list[str] = []
    listen = lambda request: "/v1/" in request.url and requests.append(request.url)  # noqa: E731
    x0, y = slider_x(page, phi_from)
    x1, _ = slider_x(page, phi_to)
    page.mouse.move(x0, y)
    page.on("request", listen)
    page.mouse.down()
    began = time.perf_counter()
    for i in range(1, moves + 1):
        time.sleep(max(0.0, began + i / MOUSE_RATE - time.perf_counter()))
        page.mouse.move(x0 + (x1 - x0) * i / moves, y)
    rate = moves / (time.perf_counter() - began)
    page.remove_listener("request", listen)
    page.mouse.up()  # the release solves that phi once through POST /v1/ik (the refinement)
    idle(page)
    measured = page.evaluate(STOP_TRACE)
    return {**measured, "requests": requests, "moves": moves, "moves_per_second": round(rate, 1)}


#: A slider sweep at the display's pace: each animation frame moves the slider (as a drag delivers one input
#: event a frame) and fires its input event; the page's own timers say when each position reached the screen.
PACED_SWEEP = """async ([from, to, seconds]) => {
  const v = window.swivelViewer; const slider = document.getElementById('phi-slider');
  START_TRACE;
  slider.focus();
  await new Promise((done) => {
    let t0 = null;
    const step = (now) => {
      t0 = t0 ?? now;
      const f = Math.min(1, (now - t0) / (1000 * seconds));
      slider.value = String(from + (to - from) * f);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      if (f < 1) requestAnimationFrame(step); else done();
    };
    requestAnimationFrame(step);
  });
  slider.dispatchEvent(new Event('change', { bubbles: true }));
  await v.idle();
  return STOP_TRACE;
}""".replace("START_TRACE", START_TRACE).replace("STOP_TRACE", STOP_TRACE)

#: The floor: the animation frame rate of this browser with the view drawing nothing, clearing the canvas only
#: (the scene hidden), the still scene, and the still scene as a slider drag draws it, each every frame for
#: ``seconds``.
FLOOR = """async (seconds) => {
  const view = window.swivelViewer.view; const out = {};
  const shown = view.scene.children.filter((o) => o.visible);
  for (const mode of ['nothing drawn', 'canvas cleared', 'still scene drawn', 'still scene drawn as in a drag']) {
    shown.forEach((o) => (o.visible = mode !== 'canvas cleared'));
    view.sliderDrag(mode.endsWith('drag'));
    const frames = [];
    await new Promise((done) => {
      const step = (now) => {
        frames.push(now);
        if (mode !== 'nothing drawn') view.renderNow();
        if (now - frames[0] < 1000 * seconds) requestAnimationFrame(step); else done();
      };
      requestAnimationFrame(step);
    });
    out[mode] = Math.round((10000 * (frames.length - 1)) / (frames[frames.length - 1] - frames[0])) / 10;
  }
  shown.forEach((o) => (o.visible = true));
  view.sliderDrag(false);
  return out;
}"""


def _paced(page, seconds: float = 3.0) -> dict:
    """The whole slider, -180 to 180 deg in ``seconds``, one position per frame (2 deg a frame at 60 Hz)."""
    return {**page.evaluate(PACED_SWEEP, [-180, 180, seconds]), "requests": [], "moves": None}


def _exact(trace: list[dict]) -> None:
    for entry in trace:
        assert entry["poseError"]["position"] < TOLERANCE and entry["poseError"]["orientation"] < TOLERANCE, entry
        assert abs(np.angle(np.exp(1j * (entry["fkPhi"] - entry["phi"])))) < 1e-8, entry  # FK's phi is the slider's


@pytest.mark.parametrize("model", ["human-arm-left", "human-arm-right", "kuka-iiwa14"])
def test_phi_drag_moves_q_with_the_hand_fixed(browser, server_url, artifacts, client, model):
    page = browser.page
    start = open_viewer(browser, server_url, model)
    phi_a, phi_b = interior_phis(start["feasible"], start["branch"])
    set_phi(page, phi_a)
    target = state(page)["target"]
    page.wait_for_function("window.swivelViewer.grid.current() !== null")  # fetched once the target settled
    measured = _drag(page, phi_a, phi_b)
    trace = measured["trace"]
    from_grid = [entry for entry in trace if entry["source"] == "grid"]
    assert len(from_grid) >= 20, f"only {len(from_grid)} grid configurations shown during the drag"
    assert not measured["requests"], f"the drag sent requests (the grid answers each position): {measured['requests']}"
    _exact(trace)
    q = np.array([entry["q"] for entry in trace])
    assert np.abs(q[-1] - q[0]).max() > 0.05, "q did not change along the drag"
    refined = trace[-1]
    assert refined["source"] == "solve" and refined["phi"] == from_grid[-1]["phi"]
    assert refined["q"] == from_grid[-1]["q"], "the solve at release differs from the grid's answer at that phi"
    final = state(page)
    assert final["target"] == target
    fk = client.post("/v1/fk", json={"model": final["model"], "q": final["q"]}).json()  # read back, checked apart
    assert np.abs(np.array(fk["pose"]["matrix"]) - np.array(target)).max() < TOLERANCE
    # the rate: the whole slider at one position a frame from the grid (and, for one arm, the old way: a solve per
    # input event), and this browser's floor (nothing drawn, only a clear, the still scene in every frame)
    paced = _paced(page)
    _exact(paced["trace"])
    report = {"model": model, "mouse_drag": _drag_report(measured, "grid"), "paced_grid": _drag_report(paced, "grid")}
    if model == "human-arm-left":
        page.evaluate("window.swivelViewer.grid.enable(false)")
        try:
            old = _paced(page)
        finally:
            page.evaluate("window.swivelViewer.grid.enable(true)")
        _exact(old["trace"])
        report["paced_per_event"] = _drag_report(old, "solve")
        report["floor_frames_per_second"] = page.evaluate(FLOOR, 2.0)
    report["renderer"] = page.evaluate("window.swivelViewer.view.rendererName")
    (artifacts / f"phi-drag-fps-{model}.json").write_text(json.dumps(report, indent=1))
    print(f"\nphi drag: {json.dumps(report)}")


def test_dragging_the_target_solves_again(browser, server_url):
    page = browser.page
    before = open_viewer(browser, server_url, "kuka-iiwa14")
    page.locator("#mode-translate").click()
    # drag the gizmo's arrow along the world axis that points most towards the shoulder (stays reachable)
    inwards = np.array(before["configuration"]["points"]["shoulder"]) - np.array(before["target"])[:3, 3]
    axis = int(np.argmax(np.abs(inwards)))
    name = "XYZ"[axis]
    grip = page.evaluate(f"window.swivelViewer.handlePoint('{name}', 0.4)")
    tip = page.evaluate(f"window.swivelViewer.handlePoint('{name}', 0.8)")
    direction = np.array([tip["x"] - grip["x"], tip["y"] - grip["y"]])
    direction *= np.sign(inwards[axis]) / np.linalg.norm(direction)
    page.mouse.move(grip["x"], grip["y"])
    page.mouse.down()
    for i in range(1, 11):
        page.mouse.move(grip["x"] + 3 * i * direction[0], grip["y"] + 3 * i * direction[1])
        page.wait_for_timeout(20)
    page.mouse.up()
    idle(page)
    after = state(page)
    moved = np.array(after["target"])[:3, 3] - np.array(before["target"])[:3, 3]
    others = [i for i in range(3) if i != axis]
    assert moved[axis] * inwards[axis] > 0 and abs(moved[axis]) > 1e-3, f"the target moved by {moved}"
    assert np.abs(moved[others]).max() < 1e-9, f"the target left the dragged axis: {moved}"
    assert after["error"] is None, after["error"]
    assert after["solves"] > before["solves"]
    assert after["q"] != before["q"]
    assert after["poseError"]["position"] < TOLERANCE and after["poseError"]["orientation"] < TOLERANCE


def test_unreachable_target_shows_the_api_reason(browser, server_url, client):
    page = browser.page
    open_viewer(browser, server_url, "kuka-iiwa14")
    page.locator("#reset").click()
    idle(page)
    page.locator("#target-x").fill("5")
    page.locator("#target-x").dispatch_event("change")
    idle(page)
    shown = state(page)
    answer = client.post("/v1/ik", json={"model": "kuka-iiwa14", "pose": {"matrix": shown["target"]}})
    assert answer.status_code == 422 and answer.json()["type"] == "/problems/unreachable"
    assert shown["errorKind"] == "unreachable"
    assert page.locator("#status").inner_text() == answer.json()["detail"]


def test_infeasible_target_shows_the_api_reason(browser, server_url, client):
    page = browser.page
    open_viewer(browser, server_url, "kuka-iiwa14")
    q = np.array(state(page)["q"])
    narrow = {"id": "kuka-iiwa14", "limits": [[v - 0.02, v + 0.02] for v in q.tolist()]}  # a subject's own limits
    page.locator("#model-json-box summary").click()
    page.locator("#model-json").fill(json.dumps(narrow))
    page.locator("#model-json-load").click()
    page.wait_for_function("window.swivelViewer.state.model && typeof window.swivelViewer.state.model === 'object'")
    idle(page)
    assert state(page)["error"] is None
    start = state(page)
    inwards = np.array(start["configuration"]["points"]["shoulder"]) - np.array(start["target"])[:3, 3]
    axis = int(np.argmax(np.abs(inwards)))  # towards the shoulder: the elbow must bend, the hand stays reachable
    field = page.locator(f"#target-{'xyz'[axis]}")
    field.fill(f"{start['target'][axis][3] + 0.08 * np.sign(inwards[axis]):.4f}")
    field.dispatch_event("change")
    idle(page)
    shown = state(page)
    body = {
        "model": narrow,
        "pose": {"matrix": shown["target"]},
        "objective": {"type": "closest_phi", "phi": shown["phi"]},
    }
    answer = client.post("/v1/ik", json=body)
    assert answer.status_code == 422 and answer.json()["type"] == "/problems/infeasible", answer.text
    assert shown["errorKind"] == "infeasible"
    assert page.locator("#status").inner_text() == answer.json()["detail"]


def _play_to_end(page) -> dict:
    page.wait_for_function("window.swivelViewer.state.playback && !document.getElementById('play').disabled")
    page.locator("#play").click()
    page.wait_for_function("window.swivelViewer.state.playback.reachedEnd", timeout=20_000)
    return page.evaluate(
        "(() => { const p = window.swivelViewer.state.playback; return {index: p.index, n: p.t.length,"
        "time: p.time, duration: p.duration, last: p.q[p.t.length - 1], shown: window.swivelViewer.state.q}; })()"
    )


def test_planned_and_uploaded_trajectories_play_to_the_last_sample(browser, server_url, artifacts, tmp_path):
    page = browser.page
    open_viewer(browser, server_url, "kuka-iiwa14")
    page.locator("#plan-kind").select_option("joint")
    page.locator("#plan").click()
    played = _play_to_end(page)
    assert played["n"] > 10 and played["index"] == played["n"] - 1
    assert played["time"] == played["duration"] and played["shown"] == played["last"]
    assert page.locator("#time-value").inner_text().endswith(f"sample {played['n']} of {played['n']}")
    page.locator("#canvas").screenshot(path=str(artifacts / "kuka-iiwa14-trajectory-end.png"))

    model = load_model("kuka-iiwa14")  # an OpenSim .mot export, as `swivel plan -o motion.mot` writes it
    t = np.linspace(0.0, 0.6, 31)
    q = np.array(played["last"])[None, :] + 0.3 * np.sin(np.pi * t / 0.6)[:, None] * np.ones(7)
    zeros = np.zeros_like(q)
    mot = tmp_path / "motion.mot"
    mot.write_text(to_mot(model.joint_names, Samples(t=t, q=q, qd=zeros, qdd=zeros, qddd=zeros)))
    page.evaluate("window.shownPlayback = window.swivelViewer.state.playback")
    page.locator("#trajectory-file").set_input_files(str(mot))
    # Play only once the file's frames are in (until then the planned trajectory is still the one loaded)
    page.wait_for_function("window.swivelViewer.state.playback !== window.shownPlayback", timeout=20_000)
    uploaded = _play_to_end(page)
    assert uploaded["n"] == len(t) and uploaded["index"] == len(t) - 1
    assert np.abs(np.array(uploaded["shown"]) - q[-1]).max() < 1e-6  # .mot keeps degrees to 1e-8 or so


def test_screenshot_button_downloads_a_png(browser, server_url, artifacts):
    page = browser.page
    open_viewer(browser, server_url, "human-arm-right")
    with page.expect_download() as download:
        page.locator("#screenshot").click()
    path = artifacts / download.value.suggested_filename
    download.value.save_as(str(path))
    image = Image.open(io.BytesIO(path.read_bytes()))
    assert image.format == "PNG" and image.size[0] > 300 and image.size[1] > 300
    assert path.name.startswith("swivel-human-arm-right")


def test_manual_renders_offline(browser, server_url, artifacts, client):
    page = browser.page
    # The server builds its OpenAPI document on the first request (15 s seen on this machine under load): build it
    # first, so the 20 s below time the manual's rendering, not that
    assert client.get("/openapi.json").status_code == 200
    page.goto(f"{server_url}/docs")
    page.wait_for_selector(".swagger-ui .info .title", timeout=20_000)
    assert "Swivel" in page.locator(".swagger-ui .info .title").inner_text()
    page.wait_for_selector(".opblock-summary-path[data-path='/v1/fk/frames']")
    page.screenshot(path=str(artifacts / "docs.png"))
    page.goto(f"{server_url}/redoc")
    page.wait_for_selector("h1:has-text('Swivel')", timeout=20_000)
    page.screenshot(path=str(artifacts / "redoc.png"))
    assert not browser.foreign, f"requests left the machine: {browser.foreign}"
    assert not browser.errors, browser.errors
    assert httpx.get(f"{server_url}/docs").status_code == 200
