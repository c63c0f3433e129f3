"""Meshcat worth opening: the page a person opens with `c4drake --meshcat` shows the arm and the board.

The robot is started the way the command starts it; headless Chromium opens
the page and is driven over its DevTools pipe (`--remote-debugging-pipe`,
JSON messages ended by NUL on file descriptors 3 and 4, so no extra library),
taking screenshots until the scene has finished loading. Every wait is
bounded. Without Chromium the test is skipped with the command that installs
it; `.ci/run` installs it first.
"""
from __future__ import annotations

import argparse
import base64
import itertools
import json
import os
import select
import shutil
import signal
import subprocess
import tempfile
import time
from typing import Any

import numpy as np
import pytest

INSTALL = "apt-get install -y chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
WIDTH, HEIGHT = 800, 600


def chromium() -> str:
    found = next((shutil.which(name) for name in ("chromium", "chromium-browser", "google-chrome")
                  if shutil.which(name)), None)
    if found is None:
        pytest.skip(f"Chromium is not installed: `{INSTALL}` (as root) installs it, as .ci/run does")
    return found


class Browser:
    """Headless Chromium, spoken to over the DevTools pipe; `call` waits at most ``timeout`` seconds."""

    def __init__(self, executable: str, profile: str) -> None:
        to_browser, self._commands = os.pipe()
        self._replies, from_browser = os.pipe()
        # the browser reads commands on fd 3 and writes replies on fd 4; bash puts the pipes there
        wiring = f'exec "$0" "$@" 3<&{to_browser} 4>&{from_browser} {to_browser}<&- {from_browser}>&-'
        self.process = subprocess.Popen(["bash", "-c", wiring, executable, *FLAGS, f"--user-data-dir={profile}",
                                         "--remote-debugging-pipe", f"--window-size={WIDTH},{HEIGHT}", "about:blank"],
                                        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL, pass_fds=(to_browser, from_browser),
                                        start_new_session=True)
        os.close(to_browser)
        os.close(from_browser)
        self._id, self._pending = 0, b""

    def call(self, method: str, params: dict[str, Any] | None = None, session: str | None = None,
             timeout: float = 30.0) -> dict[str, Any]:
        self._id += 1
        message: dict[str, Any] = {"id": self._id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._commands, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" in self._pending:
                raw, self._pending = self._pending.split(b"\0", 1)
                reply = json.loads(raw)
                if reply.get("id") == self._id:
                    assert "error" not in reply, f"{method}: {reply['error']}"
                    return reply["result"]
            left = deadline - time.monotonic()
            assert left > 0, f"Chromium did not answer {method} within {timeout} s"
            if select.select([self._replies], [], [], left)[0]:
                chunk = os.read(self._replies, 1 << 20)
                assert chunk, "Chromium closed its pipe"
                self._pending += chunk

    def close(self) -> None:
        """Ask the browser to quit (its helper processes with it); kill its process group if it will not."""
        try:
            os.write(self._commands, json.dumps({"id": 0, "method": "Browser.close"}).encode() + b"\0")
            self.process.wait(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait(timeout=10)
        finally:
            os.close(self._commands)
            os.close(self._replies)


def screenshots(browser: Browser, url: str, seconds: float):  # type: ignore[no-untyped-def]
    """RGB screenshots of ``url``, one every half second, for at most ``seconds``."""
    import cv2

    target = browser.call("Target.createTarget", {"url": url})["targetId"]
    session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False}, session)
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        data = base64.b64decode(browser.call("Page.captureScreenshot", {"format": "png"}, session)["data"])
        yield cv2.cvtColor(cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
        time.sleep(0.5)


def board_blue(image: np.ndarray) -> np.ndarray:
    r, g, b = (image[:, :, k].astype(int) for k in range(3))
    return (b > 120) & (r < 60) & (g < 90) & (b > r + 60)


def shares(image: np.ndarray) -> dict[str, float]:
    """How much of the picture is the board's blue, Baxter's red and a chip's yellow."""
    r, g, b = (image[:, :, k].astype(int) for k in range(3))
    return {"board": float(board_blue(image).mean()),
            "arm": float(((r > 140) & (g < 60) & (b < 60)).mean()),
            "chips": float(((r > 200) & (g > 170) & (b < 90)).mean())}


def test_the_meshcat_page_opens_on_the_arm_and_the_board(tmp_path: Any) -> None:
    executable = chromium()
    from c4drake.cli.dialogue import _robot

    robot = _robot(argparse.Namespace(meshcat=True, known_board=True), lambda _text: None)
    browser = Browser(executable, tempfile.mkdtemp(dir=tmp_path))
    try:
        shots: list[np.ndarray] = []
        settled = None
        for image in screenshots(browser, robot.meshcat_url, seconds=60):
            shots = [*shots[-2:], image.astype(int)]
            # loaded: the board and the arm in sight, and nothing changed over the last three shots (a second)
            if len(shots) == 3 and all(np.abs(a - b).mean() < 0.5 for a, b in itertools.pairwise(shots)) \
                    and shares(image)["board"] > 0 and shares(image)["arm"] > 0:
                settled = image
                break
    finally:
        browser.close()
    assert settled is not None, f"the page never settled in 60 s (last: {shares(shots[-1]) if shots else 'none'})"
    seen = shares(settled)
    # the whole-floor view shows the board at 0.06 % of the picture and the arm at 0.2 %
    assert seen["board"] > 0.002 and seen["arm"] > 0.01, seen
    assert seen["chips"] < 0.0005, seen  # the stored chips lie out of sight, under the table
    rows, columns = np.nonzero(board_blue(settled))
    assert WIDTH * 0.15 < columns.mean() < WIDTH * 0.85 and HEIGHT * 0.15 < rows.mean() < HEIGHT * 0.85
