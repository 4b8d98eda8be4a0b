"""Whether the network is being traced for export: the modules that have an export form ask here."""

from __future__ import annotations

import torch


def exporting() -> bool:
    """True while ``torch.onnx.export`` (or ``torch.jit.trace``) records the graph."""
    return torch.jit.is_tracing() or torch.onnx.is_in_onnx_export()
