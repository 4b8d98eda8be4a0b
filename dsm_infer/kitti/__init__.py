"""KITTI Stereo 2012/2015: folder layout, submission zips, zip checks and devkit-exact evaluation.

Torch-free (numpy, OpenCV, stdlib ``zipfile``). The facts implemented here (folder names, counts, PNG
encoding, zip layout, the evaluators' checks, interpolation and metrics) are those of the official
devkits, as collected in the project's FORMATS reference, parts 1-3.
"""

from .check import check_submission
from .devkit import DevkitReport, interpolate_background
from .evaluate import evaluate_result_pngs, evaluate_training
from .layout import BENCHMARKS, EXPECTED_COUNTS, KittiLayout, KittiPair, find_kitti
from .submission import Predictor, SubmissionReport, write_submission

__all__ = ["BENCHMARKS", "EXPECTED_COUNTS", "DevkitReport", "KittiLayout", "KittiPair", "Predictor",
           "SubmissionReport", "check_submission", "evaluate_result_pngs", "evaluate_training", "find_kitti",
           "interpolate_background", "write_submission"]
