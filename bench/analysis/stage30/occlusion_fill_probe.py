"""Stage 30's probe: the final disparity checked against SGBM's right-view disparity, failures refilled.

Runs the packaged engine (``auto`` backend) on held-out generated photo pairs (sharp and default rendering, 256x512)
and Motorcycle (a check), at scale 1 and with ``--scale auto``, and scores bad-2 / EPE (pooled) without and with
:func:`dsm_infer.classical.occlusion.refill_occluded` (tau 2 px); under ``auto`` the check runs either on the input
after the maps are brought back (one SGBM pass at the input's size) or at the scale the network ran (SGBM on the
resized pair, the result brought back). For the confidence, the bad-2 sparsification AUC over the optimal with a
refilled pixel's confidence kept or set to 0. Writes ``--json``.

    PYTHONPATH=. python bench/analysis/stage30/occlusion_fill_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage30/occlusion_fill_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.errors.motorcycle_errors import left_only  # noqa: E402
from dsm_cli.options import write_json  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from dsm_infer.classical.occlusion import refill_occluded, right_view_disparity  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime.scaling import resize_views, restore_map  # noqa: E402


def write_result(path: Path | None, out: dict) -> None:
    """The probe's JSON at ``path`` (its folder made), atomically; nothing where ``path`` is None."""
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_json(path, out)


def refill(left, right, disparity):
    dr, vr = right_view_disparity(left, right, disparity)
    return refill_occluded(disparity, dr, vr)


class Tally:
    def __init__(self):
        self.bad = self.n = 0
        self.err = 0.0
        self.lo_bad = self.lo_n = 0
        self.sp: dict[str, list] = {"kept": [], "zero": []}
        self.refilled = 0

    def add(self, d, gt, valid, lo=None, conf=None, refilled=None):
        e = np.abs(d - gt)[valid]
        self.bad += int((e > 2).sum())
        self.n += e.size
        self.err += float(e.sum())
        if lo is not None and lo.any():
            el = np.abs(d - gt)[lo]
            self.lo_bad += int((el > 2).sum())
            self.lo_n += el.size
        if conf is not None:
            g = np.where(valid, gt, np.nan)
            self.sp["kept"].append(sparsify(d, g, valid, conf))
            if refilled is not None:
                self.sp["zero"].append(sparsify(d, g, valid, np.where(refilled, 0.0, conf)))
                self.refilled += int(refilled[valid].sum())

    def result(self) -> dict:
        out = {"bad2": 100.0 * self.bad / max(self.n, 1), "epe": self.err / max(self.n, 1)}
        if self.lo_n:
            out["left_only_bad2"] = 100.0 * self.lo_bad / self.lo_n
        for k, items in self.sp.items():
            if items:
                m = mean_sparsification(items)
                out[f"auc_ratio_{k}"] = m.auc / m.optimal
                out[f"auc_{k}"] = m.auc
                out[f"curve_{k}"] = [round(v, 5) for v in m.curve]
        if self.sp["kept"]:
            out["optimal_auc"] = mean_sparsification(self.sp["kept"]).optimal
        if self.refilled:
            out["refilled_pct"] = 100.0 * self.refilled / max(self.n, 1)
        return out


def run_set(engines, pairs, motorcycle: bool) -> dict:
    modes = ("scale1", "scale1_refill", "auto", "auto_refill_input", "auto_refill_network")
    tallies = {m: Tally() for m in modes}
    seconds = []
    for left, right, gt, valid in pairs:
        lo = left_only(np.where(valid, gt, np.nan)) & valid if motorcycle else None
        r1 = engines["1"].predict(left, right)
        tallies["scale1"].add(r1.disparity, gt, valid, lo, r1.confidence)
        t0 = time.perf_counter()
        d1, f1 = refill(left, right, r1.disparity)
        seconds.append(time.perf_counter() - t0)
        tallies["scale1_refill"].add(d1, gt, valid, lo, r1.confidence, f1)
        ra = engines["auto"].predict(left, right)
        tallies["auto"].add(ra.disparity, gt, valid, lo, ra.confidence)
        da, fa = refill(left, right, ra.disparity)
        tallies["auto_refill_input"].add(da, gt, valid, lo, ra.confidence, fa)
        if ra.scale == 1.0:
            dn, fn = da, fa
        else:
            lv, rv = resize_views(left, right, ra.scale)
            rn = engines["1"].predict(lv, rv)
            dn_net, fn_net = refill(lv, rv, rn.disparity)
            dn = restore_map(dn_net, gt.shape, ra.scale)
            fn = restore_map(fn_net.astype(np.float32), gt.shape, 1.0) > 0.5
        tallies["auto_refill_network"].add(dn, gt, valid, lo, ra.confidence, fn)
    out = {m: t.result() for m, t in tallies.items()}
    out["refill_seconds_median"] = float(np.median(seconds))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    engines = {"1": StereoEngine(EngineConfig(scale="1")), "auto": StereoEngine(EngineConfig())}
    print({k: len(v) for k, v in sets.items()}, "pairs,", engines["1"].backend.label, flush=True)
    out = {"backend": engines["1"].backend.label, "pairs": {k: len(v) for k, v in sets.items()}, "sets": {}}
    for name, pairs in sets.items():
        out["sets"][name] = res = run_set(engines, pairs, name == "motorcycle")
        print(name, json.dumps({k: ({q: round(x, 4) for q, x in v.items() if not q.startswith("curve")}
                                    if isinstance(v, dict) else round(v, 4)) for k, v in res.items()}), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
