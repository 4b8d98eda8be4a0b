"""Measure an exported model folder's memory per padded pixel on every available backend.

``python -m export.measure_memory MODEL_DIR [LABEL,LABEL]``, or :func:`measure_model` (what
:func:`export.export.store_memory_profile` calls after an export), measures each backend in a process of its
own, without PyTorch, so that no other allocation moves the peak. The command prints one JSON object,
``{backend label: MemoryProfile.to_dict()}``, which the export stores in ``initial.onnx`` as
``contract.META_MEMORY``.

It lives here, above the engine, because it builds engines: ``dsm_infer.runtime.memory`` only fits and
applies the profiles, and the engine imports it.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.runtime.memory import MEASURE_REPEATS
from dsm_infer.runtime.openvino import int8_graphs
from dsm_infer.runtime.providers import openvino_devices


def engine_for(model_dir: Path, label: str) -> StereoEngine | None:
    """An engine on the backend ``label`` (e.g. ``openvino-int8``); None where the engine resolves to another."""
    provider, precision = label.split("-")
    engine = StereoEngine(EngineConfig(model_dir=model_dir, provider=provider, precision=precision))
    return engine if engine.backend.label == label else None


def measure_backend(model_dir: Path, label: str) -> dict[str, float] | None:
    """Measure a model folder on one backend in this process; None where the engine does not resolve to it or
    peak memory cannot be read. Each window runs ``MEASURE_REPEATS`` times on onnxruntime's CPU provider, whose
    peaks varied between runs, and once on OpenVINO, whose did not (openvino-int8 at 128x384: 393 MB in each of
    five processes, ``bench/memory_fit.py``)."""
    engine = engine_for(model_dir, label)
    if engine is None:
        return None
    profile = engine.measure_memory(repeats=MEASURE_REPEATS if engine.backend.provider == "cpu" else 1)
    return profile.to_dict() if profile is not None else None


def measure_model(model_dir: Path, labels: tuple[str, ...] | None = None) -> dict[str, dict[str, float]]:
    """Measure a model folder on every available backend (or on ``labels``), each in a process of its own.

    One process per backend: an engine measured after another in the same process starts on the earlier one's
    freed but still resident heap, which its windows reuse without raising the peak (the third backend measured
    so read up to 45 MB low at 128x384, openvino-int8, against a fresh process; ``bench/memory_fit.py``).

    Args:
        model_dir: folder with the three graphs.
        labels: backend labels (``cpu-fp32``, ``openvino-fp32``, ``openvino-bf16``, ``openvino-int8``);
            default: every available one (int8 where the folder has int8 graphs).

    Returns:
        Backend label -> the profile as a dict; a label the engine does not resolve to is left out.
    """
    if labels is None:
        ov = ("openvino-fp32", "openvino-bf16") + (("openvino-int8",) if int8_graphs(model_dir) else ())
        labels = ("cpu-fp32",) + (ov if openvino_devices()[0] else ())
    out = {}
    for label in labels:
        proc = subprocess.run([sys.executable, "-m", "export.measure_memory", "--one", str(model_dir), label],
                              capture_output=True, text=True, check=False)
        lines = proc.stdout.strip().splitlines()
        profile = json.loads(lines[-1]) if proc.returncode == 0 and lines else None
        if profile:
            out[label] = profile
    return out


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) == 3 and args[0] == "--one":  # one backend, in this process (what measure_model starts)
        print(json.dumps(measure_backend(Path(args[1]), args[2])))
        return 0
    if len(args) not in (1, 2):
        print("usage: python -m export.measure_memory MODEL_DIR [LABEL,LABEL]", file=sys.stderr)
        return 2
    labels = tuple(args[1].split(",")) if len(args) == 2 else None
    print(json.dumps(measure_model(Path(args[0]), labels)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
