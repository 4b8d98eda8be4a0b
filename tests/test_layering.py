"""Layering, enforced: each package imports with the layers above it (and the dependencies it must not
need) blocked via ``sys.modules[name] = None``, in a fresh interpreter.

engine (``dsm_infer``) <- data (``dsm_data``) <- evaluation (``dsm_eval``) <- training (``models``) /
``export`` / ``cli``. The engine, data and evaluation are torch-free; ``cli`` imports without torch (the
torch side is imported inside the commands that need it); ``export`` never reaches up to ``cli``.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import cv2
import pytest

from conftest import textured_pair

ROOT = Path(__file__).resolve().parents[1]

_TRAINING = ("torch", "onnx")
_ABOVE_ENGINE = ("dsm_data", "dsm_eval", "models", "export", "cli")

#: package -> modules that must not be imported (directly or not) by any of its modules.
BLOCKED = {
    "dsm_infer": (*_TRAINING, *_ABOVE_ENGINE),
    "dsm_data": (*_TRAINING, "onnxruntime", "dsm_eval", "models", "export", "cli"),
    "dsm_eval": (*_TRAINING, "onnxruntime", "models", "export", "cli"),
    "models": ("export", "cli", "onnxruntime"),
    "export": ("cli",),
    "cli": _TRAINING,
}


def _python(code: str, blocked: tuple[str, ...] = _TRAINING) -> subprocess.CompletedProcess:
    block = "import sys\n" + "".join(f"sys.modules[{name!r}] = None\n" for name in blocked)
    return subprocess.run([sys.executable, "-c", block + textwrap.dedent(code)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("package", list(BLOCKED))
def test_package_imports_with_higher_layers_blocked(package: str) -> None:
    """Every module of ``package`` imports while the modules of ``BLOCKED[package]`` cannot be imported."""
    r = _python(f"""
        import importlib, pkgutil
        pkg = importlib.import_module({package!r})
        names = [pkg.__name__]
        if hasattr(pkg, "__path__"):
            names += [m.name for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".")]
        for name in names:
            if name.endswith("__main__"):
                continue
            importlib.import_module(name)
        print(len(names))
    """, BLOCKED[package])
    assert r.returncode == 0 and int(r.stdout.strip()) >= 1, r.stderr[-3000:]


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
