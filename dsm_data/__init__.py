"""Torch-free stereo data: samples, the procedural generator, readers for real datasets."""

from .sample import StereoSample

__all__ = ["StereoSample"]
