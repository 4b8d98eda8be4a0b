"""What the contract check reads of a graph file, whichever runtime read it (onnxruntime's session or OpenVINO's
model): its tensors and its metadata_props (:func:`.session.describe_session`, :func:`.openvino.describe`)."""

from __future__ import annotations

from dataclasses import dataclass

#: The element type every graph tensor has (as :class:`TensorInfo` spells it).
FLOAT32 = "float32"


@dataclass(frozen=True)
class TensorInfo:
    """One input or output of a graph as a runtime reads it: its element type (``FLOAT32`` for float32, else
    the runtime's own name) and its dims (an int where static, None or a symbol where not)."""

    name: str
    type: str
    shape: tuple


@dataclass(frozen=True)
class GraphInfo:
    """What the contract check reads of one graph file: its tensors and its metadata_props."""

    inputs: tuple[TensorInfo, ...]
    outputs: tuple[TensorInfo, ...]
    meta: dict[str, str]
