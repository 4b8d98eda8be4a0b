"""Seconds per training step (forward + fp32 loss + backward + Adam) of DSM variants on this CPU.

Synthetic inputs of the training crop size; data generation is timed separately (it runs in a worker).
Usage: python bench/train_step_time.py --variants dsm-small,dsm-light --batches 1,2,4 --threads 2
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import torch

from dsm_data.procedural import ProceduralConfig, generate_pair
from models.losses import dsm_loss
from models.registry import build_model


def step_times(variant: str, batch: int, hw: tuple[int, int], bf16: bool, steps: int) -> list[float]:
    torch.manual_seed(0)
    model = build_model(variant).train()
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    d = model.cfg.max_disparity
    left = torch.rand(batch, 3, *hw) * 255
    right = torch.roll(left, -8, dims=3)
    gt = torch.full((batch, 1, *hw), 8.0)
    times = []
    for _ in range(steps + 1):  # the first step warms up (allocations, oneDNN kernel choice)
        t = time.perf_counter()
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            out = model(left, right)
        dsm_loss(out, gt, None, d)["total"].backward()
        opt.step()
        opt.zero_grad(set_to_none=True)
        times.append(time.perf_counter() - t)
    return times[1:]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--variants", default="dsm-small,dsm-light")
    ap.add_argument("--batches", default="1,2,4")
    ap.add_argument("--crop", default="192x384")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument("--precisions", default="bf16,fp32")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    hw = tuple(int(v) for v in args.crop.split("x"))
    t = time.perf_counter()
    for s in range(5):
        generate_pair(s, ProceduralConfig(height=hw[0], width=hw[1]))
    print(f"# load {os.getloadavg()[0]:.1f}; procedural pair {hw[0]}x{hw[1]}: {(time.perf_counter() - t) / 5:.3f} s")
    print("variant,batch,precision,threads,median_s_per_step,s_per_pair,all")
    for v in args.variants.split(","):
        for b in (int(x) for x in args.batches.split(",")):
            for p in args.precisions.split(","):
                ts = step_times(v, b, hw, p == "bf16", args.steps)
                med = statistics.median(ts)
                print(f"{v},{b},{p},{args.threads},{med:.3f},{med / b:.3f},{' '.join(f'{x:.2f}' for x in ts)}",
                      flush=True)


if __name__ == "__main__":
    main()
