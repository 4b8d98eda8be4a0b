"""Ablation in the spirit of the paper's Table 2: score several training checkpoints on the same
procedural validation pairs (PyTorch, fp32, eval mode).

    python bench/ablation.py --run full=runs/abl-full/last.pt --run baseline=runs/abl-baseline/last.pt \
        --n 20 --json bench/results/ablation.json

Prints EPE, >1 px, >3 px and D1 over all GT pixels (pixel-weighted), of the final output and of the
initial soft-argmin disparity, and the training recipe each checkpoint records.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench.cli_args import size_type  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--run", action="append", required=True, help="NAME=CHECKPOINT (repeatable)")
    p.add_argument("--n", type=int, default=20, help="procedural validation pairs")
    p.add_argument("--size", type=size_type("384x768"), default=(384, 768), help="HEIGHTxWIDTH")
    p.add_argument("--json", type=Path, help="write the results here")
    args = p.parse_args(argv)

    import torch

    from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds
    from dsm_eval.metrics import error_counts, pixel_weighted
    from models.checkpoint import load_model, read_checkpoint

    torch.set_num_threads(2)
    cfg = ProceduralConfig(height=args.size[0], width=args.size[1])
    samples = [generate_pair(s, cfg) for s in split_seeds("val", args.n)]
    results = {}
    for spec in args.run:
        name, _, path = spec.partition("=")
        model = load_model(path)
        ckpt = read_checkpoint(path)
        out = {"final": [], "initial": []}
        for s in samples:
            t = [torch.from_numpy(a).permute(2, 0, 1)[None].float() for a in (s.left, s.right)]
            with torch.no_grad():
                o = model(*t)
            out["final"].append(o.refined[0, 0].numpy())
            out["initial"].append(o.initial[0, 0].numpy())
        row = {"checkpoint": path, "step": ckpt.get("step") or 0, "train_minutes": ckpt.get("train_s", 0) / 60,
               "refine": model.cfg.refine, "loss_joint": (ckpt.get("config") or {}).get("loss_joint")}
        for key, preds in out.items():
            m = pixel_weighted(error_counts(d, s.disparity, s.valid) for d, s in zip(preds, samples))
            row[key] = m.to_dict()
        results[name] = row
    print(f"{args.n} procedural validation pairs at {args.size[0]}x{args.size[1]}, all GT pixels")
    print(f"{'run':<12}{'steps':>7}{'min':>6}  {'EPE':>7}{'>1px%':>8}{'>3px%':>8}{'D1%':>8}   initial EPE")
    for name, r in results.items():
        f = r["final"]
        print(f"{name:<12}{r['step']:>7}{r['train_minutes']:>6.1f}  {f['epe']:>7.3f}{f['bad1']:>8.2f}"
              f"{f['bad3']:>8.2f}{f['d1']:>8.2f}   {r['initial']['epe']:.3f}")
    if args.json:
        args.json.write_text(json.dumps({"n": args.n, "size": list(args.size), "runs": results}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
