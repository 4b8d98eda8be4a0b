"""Headless Chromium for the report tests (Debian's ``chromium`` package; ``.ci/run`` installs it).

Flags: the closed network here refuses Chromium's background connections, so those are off, and a fresh
profile per call keeps runs independent.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--virtual-time-budget=5000")


def chromium() -> str:
    """Path of the browser; skips the test when there is none, fails instead in CI (DSM_REQUIRE_BROWSER=1)."""
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        if os.environ.get("DSM_REQUIRE_BROWSER") == "1":
            pytest.fail("chromium is not installed (apt-get install -y chromium)")
        pytest.skip("chromium is not installed (apt-get install -y chromium)")
    return exe


def run_chromium(url: str, *args: str, timeout: float = 120) -> str:
    """Run headless Chromium on ``url`` with extra ``args``; returns its stdout."""
    with tempfile.TemporaryDirectory(prefix="dsm-chromium-") as profile:
        proc = subprocess.run([chromium(), *FLAGS, f"--user-data-dir={profile}", *args, url],
                              capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def dump_dom(url: str) -> str:
    """The page's DOM after its load event (scripts run, images loaded or failed)."""
    return run_chromium(url, "--dump-dom")


def screenshot(url: str, path: Path, size: tuple[int, int] = (1400, 1000)) -> Path:
    """A PNG screenshot of the page."""
    run_chromium(url, f"--window-size={size[0]},{size[1]}", f"--screenshot={path}")
    assert path.is_file() and path.stat().st_size > 0, path
    return path
