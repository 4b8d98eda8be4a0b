"""Evaluation, torch-free (numpy + OpenCV): disparity metrics (:mod:`.metrics`), the one evaluation loop
(:func:`.evaluate.evaluate`) and the KITTI benchmark's submission, checks and devkit scoring (:mod:`.kitti`).

It sits above the engine (``dsm_infer``) and the data (``dsm_data``) and below training and the CLI.
"""

from .evaluate import EvalReport, evaluate

__all__ = ["EvalReport", "evaluate"]
