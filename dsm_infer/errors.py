"""Typed errors of the engine. ``cli.py`` is the only place that turns them into click errors."""


class DsmError(Exception):
    """Base class of every error the engine raises on bad input or a bad model."""


class ConfigError(DsmError, ValueError):
    """An engine setting that cannot work (e.g. bf16 with onnxruntime's CPU provider)."""


class ContractError(DsmError):
    """An ONNX graph does not match the graph contract (names, ranks, metadata)."""


class ModelNotFoundError(DsmError):
    """No model directory, or one without the three graphs."""


class ImageError(DsmError):
    """An input image is missing, unreadable, truncated or of an unusable size."""


class InputMismatchError(DsmError):
    """A left/right pair whose images do not fit together (e.g. different sizes)."""


class OutputError(DsmError):
    """An output cannot be written (unwritable folder, bad name)."""


class DatasetError(DsmError):
    """A dataset root that is missing files or is laid out in an unexpected way."""


class KittiError(DsmError):
    """A KITTI tree, submission or evaluation that is incomplete, mislaid or malformed."""


class InferenceError(DsmError):
    """onnxruntime failed while running a graph on valid inputs (e.g. it ran out of memory)."""


class MemoryBudgetError(InferenceError):
    """An image whose smallest tile cannot run within the memory budget (``EngineConfig.max_memory``)."""


class DistributedError(DsmError):
    """A Ray run that cannot start or that the cluster ended (Ray missing, unreachable address)."""
