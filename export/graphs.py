"""One thin wrapper module per ONNX graph, each with a fixed, single-typed output (dsm_infer.contract)."""

from __future__ import annotations

from torch import nn

from models.net import DSMNet


class InitialGraph(nn.Module):
    """left, right (B, 3, H, W) raw BGR -> score (B, D/4, H/4, W/4)."""

    def __init__(self, net: DSMNet):
        super().__init__()
        self.net = net

    def forward(self, left, right):
        return self.net.score(left, right)


class MatchabilityGraph(nn.Module):
    """score -> disparity, matchability, uncertainty (expected |error| px = exp(log_scale))."""

    def __init__(self, net: DSMNet):
        super().__init__()
        self.net = net

    def forward(self, score):
        disparity, m, s = self.net.matchability(score)
        return disparity, m, s.exp()


class RefineGraph(nn.Module):
    """left, disparity, matchability -> refined disparity."""

    def __init__(self, net: DSMNet):
        super().__init__()
        self.net = net

    def forward(self, left, disparity, matchability):
        out = self.net.refine(left, disparity, matchability)
        # Keep every contract input in the graph (the exporter drops unused ones) for the ablation
        # variants whose refinement ignores some of them.
        if self.net.refinement is None:
            out = out + 0.0 * left[:, :1]
        if self.net.refinement is None or not self.net.cfg.refine_matchability:
            out = out + 0.0 * matchability
        return out
