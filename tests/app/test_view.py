"""The browser view of a real run: its scene (one node per mark, the robot following the slider), and
the page in a real headless Chromium, as a person would open it."""

from __future__ import annotations

import json
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from semkin.app.view import load_run, serve
from semkin.core.errors import SemkinError
from semkin.robot import fk
from tests.app.browser import Browser, chromium


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_view_scene_holds_one_node_per_mark_and_the_robot_follows_the_slider(recorded_run: dict[str, Any]) -> None:
    out = recorded_run["out"]
    marks = json.loads((out / "marks.json").read_text())["marks"]
    view = serve(out, port=_free_port())
    try:
        assert view.server.get_host() == "127.0.0.1"
        assert view.mark_nodes() == sorted(f"/marks/mark_{m['id']}" for m in marks)
        for m in marks:
            assert f"/marks/mark_{m['id']}/label" in view.nodes
        # the registry is what viser's scene holds
        held = getattr(view.server.scene, "_handle_from_node_name", None)
        if held is not None:
            assert set(view.nodes) <= set(held)
        assert {"/robot/base_link", "/robot/tool0", "/robot/finger_left"} <= set(view.nodes)
        assert any(n.startswith("/planning_scene/") for n in view.nodes)
        assert {"/trajectories/planned", "/trajectories/executed"} <= set(view.nodes)
        assert set(view.run.timelines) == {"executed", "planned", "measured"}
        # the slider's end puts tool0 where forward kinematics of the last executed sample puts it
        tl = view.run.timelines["executed"]
        view.gui["time"].value = tl.duration_s
        view.set_time(tl.duration_s)
        np.testing.assert_allclose(view.nodes["/robot/tool0"].position, fk(tl.q[-1]).t, atol=1e-9)
        view.set_time(0.0, "planned")
        np.testing.assert_allclose(view.nodes["/robot/tool0"].position, fk(view.run.timelines["planned"].q[0]).t,
                                   atol=1e-9)
        with pytest.raises(SemkinError, match="unknown trajectory"):
            view.set_time(0.0, "dreamt")
    finally:
        view.stop()


def _changed(a: np.ndarray, b: np.ndarray) -> int:
    return int((np.abs(a - b).sum(-1) > 30).sum())


def test_view_refuses_a_folder_without_a_run(tmp_path: Path) -> None:
    with pytest.raises(SemkinError, match="does not exist"):
        load_run(tmp_path / "nowhere")
    with pytest.raises(SemkinError, match="report.json"):
        load_run(tmp_path)


def _wait_for_text(b: Browser, texts: tuple[str, ...], timeout_s: float = 40.0) -> str:
    deadline = time.monotonic() + timeout_s
    body = ""
    while time.monotonic() < deadline:
        body = b.evaluate("document.body ? document.body.innerText : ''") or ""
        if all(t in body for t in texts):
            return body
        time.sleep(0.3)
    raise AssertionError(f"the page never showed {texts}; it showed: {body[:500]!r}")


def _scene_pixels(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    img = np.asarray(iio.imread(path))[..., :3].astype(int)
    return img[:, : int(img.shape[1] * 0.6)]  # the 3D canvas, left of the GUI panel


def _robot_pixels(px: np.ndarray) -> int:
    """Pixels of the arm's blue links (rgba 0.45 0.6 0.75), shaded."""
    r, g, b = px[..., 0], px[..., 1], px[..., 2]
    return int(((np.abs(r - 150) < 45) & (np.abs(g - 180) < 40) & (b > 200)).sum())


def _rendered(b: Browser, path: Path, timeout_s: float = 90.0) -> np.ndarray:
    """A screenshot once the scene has faded in (software WebGL on two shared cores is slow)."""
    deadline = time.monotonic() + timeout_s
    while True:
        px = _scene_pixels(b.screenshot(path))
        if _robot_pixels(px) > 300 or time.monotonic() > deadline:
            time.sleep(1.0)  # one more second for the last frames
            return _scene_pixels(b.screenshot(path))
        time.sleep(1.0)


@pytest.mark.slow
@pytest.mark.flaky(reruns=2)  # software WebGL paints on wall-clock time
def test_view_in_headless_chromium(recorded_run: dict[str, Any], tmp_path: Path) -> None:
    """`semkin view RUN_DIR` in a subprocess, opened in Chromium: the GUI and a non-blank 3D view with
    the robot. Then, on a view served in-process, hiding the marks (server side) changes the picture
    where they are, and hiding the robot takes its pixels away: the screenshot shows both."""
    if chromium() is None:
        pytest.skip("chromium is not installed (apt-get install -y chromium; .ci/run installs it)")
    out = recorded_run["out"]
    n_marks = len(json.loads((out / "marks.json").read_text())["marks"])
    browser = Browser(width=1100, height=720)
    try:
        err = _check_cli_view(browser, out, tmp_path)
        m = re.search(r"(\d+)\s+marks,\s+(\d+)\s+scene\s+nodes", err)
        assert m is not None, err[-2000:]
        assert int(m.group(1)) == n_marks
        _check_marks_and_robot_visible(browser, out, tmp_path)
    finally:
        browser.close()


def _check_cli_view(browser: Browser, out: Path, tmp_path: Path) -> str:
    """Load the page of a `semkin view` subprocess; returns its stderr."""
    port = _free_port()
    server = subprocess.Popen([sys.executable, "-m", "semkin.cli", "view", str(out), "--port", str(port)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while True:
            assert server.poll() is None, f"semkin view exited: {server.communicate()[1][-2000:]}"
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
                break
            except OSError:
                assert time.monotonic() < deadline, "semkin view never listened"
                time.sleep(0.2)
        browser.load(f"http://127.0.0.1:{port}/")
        t0 = time.monotonic()
        _wait_for_text(browser, ("succeeded", "put the blue box on the white plate", "Set-of-Mark (last)", "time (s)"))
        t1 = time.monotonic()
        px = _rendered(browser, tmp_path / "view.png")
        print(f"page text after {t1 - t0:.1f} s, rendered after {time.monotonic() - t1:.1f} s more")
        assert px.std() > 8 and len(np.unique(px.reshape(-1, 3), axis=0)) > 500, "the 3D view is blank"
        assert _robot_pixels(px) > 300, "the robot is not in the picture"
        # both SoM pictures arrived as images in the GUI
        n_img = browser.evaluate("Array.from(document.images).filter(i => i.complete && i.naturalWidth >= 320).length")
        assert n_img >= 2
    finally:
        server.send_signal(signal.SIGINT)
        try:
            _, err = server.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            _, err = server.communicate()
    return err


def _check_marks_and_robot_visible(browser: Browser, out: Path, tmp_path: Path) -> None:
    view = serve(out, port=_free_port())
    try:
        browser.load(f"http://127.0.0.1:{view.port}/")
        _wait_for_text(browser, ("Set-of-Mark (last)",))
        full = _rendered(browser, tmp_path / "full.png")
        robot_px = _robot_pixels(full)

        def shot_after(name: str, done: Any) -> np.ndarray:
            deadline = time.monotonic() + 60
            while True:
                px = _scene_pixels(browser.screenshot(tmp_path / name))
                if done(px) or time.monotonic() > deadline:
                    return px
                time.sleep(1.0)

        marks = [n for n in view.nodes if n.startswith("/marks/") and n.count("/") == 2]
        robot = [n for n in view.nodes if n.startswith("/robot/") and n.count("/") == 2]
        for n in marks:
            view.nodes[n].visible = False
        no_marks = shot_after("no_marks.png", lambda px: _changed(full, px) > 200)
        for n in marks:
            view.nodes[n].visible = True
        for n in robot:
            view.nodes[n].visible = False
        no_robot = shot_after("no_robot.png", lambda px: _changed(full, px) > 3000)
        assert _changed(full, no_marks) > 200, "the marks are not in the picture"
        assert _changed(full, no_robot) > 3000, "the robot is not in the picture"
        assert _robot_pixels(no_robot) < robot_px / 2, "the arm's blue links are still there"
    finally:
        view.stop()
