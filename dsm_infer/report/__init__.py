"""The HTML batch report of an output folder (``dsm report OUT``, ``dsm infer ... --report``)."""

from .page import REPORT_FILE, ReportError, build_report

__all__ = ["REPORT_FILE", "ReportError", "build_report"]
