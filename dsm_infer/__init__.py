"""dsm_infer: the torch-free DSM stereo engine (onnxruntime + numpy + OpenCV)."""

from .errors import (ContractError, DatasetError, DsmError, ImageError, InputMismatchError,
                     ModelNotFoundError, OutputError)

__all__ = ["ContractError", "DatasetError", "DsmError", "ImageError", "InputMismatchError",
           "ModelNotFoundError", "OutputError"]
