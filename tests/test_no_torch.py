"""The engine and `dsm infer` must work where torch is not installed (``sys.modules['torch'] = None``)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import cv2

from test_engine import textured_pair

ROOT = Path(__file__).resolve().parents[1]

_BLOCK = "import sys; sys.modules['torch'] = None\n"


def _python(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _BLOCK + textwrap.dedent(code)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def test_import_without_torch():
    r = _python("""
        import importlib
        import dsm_infer, cli
        for m in ("config", "session", "padding", "tiling", "engine", "imageio", "colormap", "outputs",
                  "pipeline", "pfm", "disparity_png", "atomic", "types", "contract", "errors"):
            importlib.import_module("dsm_infer." + m)
        assert sys.modules["torch"] is None
        print("ok")
    """)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_infer_without_torch(onnx_model_dir, tmp_path):
    left, right = textured_pair(40, 64)
    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    out = tmp_path / "out"
    r = _python(f"""
        import cli
        cli.main(["infer", {str(tmp_path / 'l.png')!r}, {str(tmp_path / 'r.png')!r}, "-o", {str(out)!r},
                  "--model", {str(onnx_model_dir)!r}])
    """)
    assert r.returncode == 0, r.stderr
    assert (out / "l_disparity.png").is_file() and (out / "l_matchability.pfm").is_file()
