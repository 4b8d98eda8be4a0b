"""KITTI Stereo 2012/2015: submission zips, zip checks and devkit-exact evaluation (the folder layout is
:mod:`dsm_data.readers.kitti_layout`, shared with the dataset reader).

Torch-free (numpy, OpenCV, stdlib ``zipfile``). The facts implemented here (folder names, counts, PNG
encoding, zip layout, the evaluators' checks, interpolation and metrics) are those of the official
devkits, as collected in the project's FORMATS reference, parts 1-3.
"""

from dsm_data.readers.kitti_layout import BENCHMARKS, EXPECTED_COUNTS, KittiLayout, KittiPair, find_kitti

from .check import check_submission
from .devkit import DevkitReport, interpolate_background
from .evaluate import evaluate_result_pngs, evaluate_training
from .submission import SubmissionReport, write_submission

__all__ = ["BENCHMARKS", "EXPECTED_COUNTS", "DevkitReport", "KittiLayout", "KittiPair", "SubmissionReport",
           "check_submission", "evaluate_result_pngs", "evaluate_training", "find_kitti", "interpolate_background",
           "write_submission"]
