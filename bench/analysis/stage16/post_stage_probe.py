"""Train a post-CSPN stage on cached frozen outputs (cache_frozen.py) and score it on the cached held-out pairs.

Modes (each trained alone, the shipped re-match stage after it frozen unless said):
- ``rematch``: the shipped re-match stage itself trained on (a control: does more of the same help?);
- ``select``: candidate selection before the re-match stage (:class:`Select`): the CSPN's disparity and its
  local minimum and maximum over 7 / 15 px windows and its minimum over 16 / 40 px to the left (the nearest
  background and foreground values; left-only pixels take the background on their left), each scored by the
  fixed ZNCC of the re-match stage at 3 offsets, read by a 4-layer CNN (24 channels, dilations to 8) with the
  window's contrast and the matchability; trained with the L1 plus a cross-entropy towards the candidate nearest
  the truth (where one is within 1 px), run with the arg-max candidate; re-match stage trained with it;
- ``wide``: a second re-match stage before the shipped one, offsets +-RADIUS px in STEP px (default 6, 1);
- ``learned``: a learned local match before the shipped re-match stage (:class:`LearnedMatch`): siamese
  full-resolution features (3 convolutions, receptive field 9 px, unit norm per pixel), their cosine correlation
  at +-RADIUS px in STEP px around the CSPN's disparity, read by the re-match stage's CNN shape with the
  matchability; the features are also trained directly, MC-CNN style, by a cross-entropy of the correlation's
  own softmax towards the true offset (``--match-weight``; visible pixels whose error is within the radius),
  which stage 14's fine stage lacked (its zero-initialised head gave its features no gradient).

Loss: L1 of the final disparity over the valid pixels, left-only pixels counted twice; Adam 1e-3, 50-step warm-up,
halved at 50 / 75 %; batches of 4 random 128x256 windows of the cached 192x384 crops.

    PYTHONPATH=. python bench/analysis/stage16/post_stage_probe.py MODE --cache /tmp/probe [--steps 800]
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F
from torch import nn

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from models.checkpoint import load_model  # noqa: E402
from models.fine import MATCHABILITY_SCALE, offsets, sample_along_x  # noqa: E402
from models.rematch import BETA_SCALE, RematchStage, zncc_scores  # noqa: E402

CHECKPOINT = ROOT / "models/checkpoints/dsm-fast-default.pt"
SPEC = (("min", 7), ("max", 7), ("min", 15), ("max", 15), ("lmin", 16), ("lmin", 40))
WINDOW_HW = (128, 256)


def candidate(d: torch.Tensor, kind: str, w: int) -> torch.Tensor:
    if kind == "min":
        return -F.max_pool2d(-d, w, 1, w // 2)
    if kind == "max":
        return F.max_pool2d(d, w, 1, w // 2)
    return -F.max_pool2d(F.pad(-d, (w - 1, 0, 0, 0), mode="replicate"), (1, w), 1)  # min over [x - w + 1, x]


def score_held_out(held_out: dict[str, list[dict]], forward, extra: tuple[str, ...] = ()
                   ) -> dict[str, dict[str, float]]:
    """EPE and bad-k of ``forward(left, right, cspn_disparity, matchability, *extra maps)`` on each cached held-out
    set (pooled over its pairs; a pair cached with its padded ``full`` inputs runs on those and is cropped back;
    ``extra`` names further maps the items carry, passed in that order)."""
    res = {}
    with torch.no_grad():
        for name, items in held_out.items():
            errs, occ = [], []
            for it in items:
                f = it.get("full", it)
                out = forward(f["left"], f["right"], f["dcspn"], f["m"], *(f[k] for k in extra)
                              )[..., :it["gt"].shape[-2], :it["gt"].shape[-1]]
                v = it["valid"]
                errs.append((out - it["gt"]).abs()[v])
                occ.append((~it["noc"])[v])
            e, o = torch.cat(errs), torch.cat(occ)
            res[name] = {"epe": e.mean().item(), "bad1": 100 * (e > 1).float().mean().item(),
                         "bad2": 100 * (e > 2).float().mean().item(),
                         "bad2_visible": 100 * (e[~o] > 2).float().mean().item(),
                         "bad2_left_only": 100 * (e[o] > 2).float().mean().item()}
    return res


def probe_lr(step: int, steps: int) -> float:
    """1e-3, 50-step warm-up, halved at 50 and at 75 % of the run."""
    return 1e-3 * (0.5 if step > steps * 0.5 else 1) * (0.5 if step > steps * 0.75 else 1) * min(1, step / 50)


def sample_window(cache: dict, g: torch.Generator):
    """A random batch of 4 cached crops cut to one random ``WINDOW_HW`` window: returns ``win(tensor)``."""
    hh, ww = WINDOW_HW
    idx = torch.randint(0, cache["gt"].shape[0], (4,), generator=g)
    y = int(torch.randint(0, cache["gt"].shape[-2] - hh + 1, (1,), generator=g))
    x = int(torch.randint(0, cache["gt"].shape[-1] - ww + 1, (1,), generator=g))
    return lambda t: t[idx][..., y:y + hh, x:x + ww]


def window_l1(out: torch.Tensor, win, cache: dict, cap: float | None = None
              ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(loss, valid mask, truth) on a window: L1 over the valid pixels with left-only ones counted twice (each pixel's
    error capped at ``cap`` px where given)."""
    gt = win(cache["gt"])
    v = win(cache["valid"]) & (gt > 0) & (gt < 191)
    occ = v & ~win(cache["noc"])
    e = (out - gt).abs()
    if cap is not None:
        e = e.clamp(max=cap)
    return (e[v].sum() + e[occ].sum()) / v.sum().clamp(min=1), v, gt


def optimise(opt: torch.optim.Optimizer, loss: torch.Tensor, step: int, t0: float) -> None:
    """One Adam step on ``loss``; a line every 100 steps."""
    opt.zero_grad()
    loss.backward()
    opt.step()
    if step % 100 == 0:
        print(f"step {step} loss {loss.item():.3f} {time.time() - t0:.0f} s", flush=True)


class Select(nn.Module):
    def __init__(self, spec=SPEC, width: int = 24, window: int = 7, offs=(-0.5, 0.0, 0.5)):
        super().__init__()
        self.spec, self.window, self.offs = spec, window, offs
        n = len(spec) + 1
        cin = n * len(offs) + (n - 1) + 2
        layers: list[nn.Module] = []
        for i, dil in enumerate((1, 2, 4, 8)):
            layers += [nn.Conv2d(cin if i == 0 else width, width, 3, padding=dil, dilation=dil), nn.LeakyReLU(0.1)]
        self.body = nn.Sequential(*layers)
        self.head = nn.Conv2d(width, n, 3, padding=1)
        nn.init.zeros_(self.head.weight)
        nn.init.zeros_(self.head.bias)
        self.prior = nn.Parameter(torch.tensor(0.1))  # x BETA_SCALE on the CSPN's own disparity's logit
        self.last = None

    def forward(self, ln, rn, d, m):
        lg, rg = ln.mean(1, keepdim=True), rn.mean(1, keepdim=True)
        c = [d] + [candidate(d, k, w) for k, w in self.spec]
        s = [zncc_scores(lg, rg, ci, self.offs, self.window) for ci in c]
        mu = F.avg_pool2d(lg, self.window, 1, self.window // 2, count_include_pad=False)
        sd = (F.avg_pool2d(lg * lg, self.window, 1, self.window // 2, count_include_pad=False) - mu * mu
              ).clamp(min=1e-6).sqrt()
        h = self.body(torch.cat(s + [(ci - d) / 8.0 for ci in c[1:]] + [m / MATCHABILITY_SCALE, sd * 10], 1))
        logits = self.head(h)
        logits = torch.cat([logits[:, :1] + BETA_SCALE * self.prior, logits[:, 1:]], 1)
        cc = torch.cat(c, 1)
        self.last = (logits, cc)
        if self.training:
            return (torch.softmax(logits, 1) * cc).sum(1, keepdim=True)
        return cc.gather(1, logits.argmax(1, keepdim=True))


class LearnedMatch(nn.Module):
    def __init__(self, width: int = 16, radius: float = 6.0, step: float = 1.0, hidden: int = 24):
        super().__init__()
        self.offsets = offsets(radius, step)
        self.features = nn.Sequential(
            nn.Conv2d(3, width, 3, padding=1), nn.LeakyReLU(0.1),
            nn.Conv2d(width, width, 3, padding=2, dilation=2), nn.LeakyReLU(0.1),
            nn.Conv2d(width, width, 3, padding=1))
        readout = RematchStage(hidden, radius, step)  # its read-out CNN (zero head, zero gain), over K + 1 maps
        self.body, self.head, self.beta = readout.body, readout.head, readout.beta
        self.log_temperature = nn.Parameter(torch.tensor(math.log(0.1)))  # of the direct matching loss
        self.last = None

    def feats(self, x):
        f = self.features(x)
        return f * torch.rsqrt(f.pow(2).sum(dim=1, keepdim=True) + 1e-6)

    def forward(self, ln, rn, d, m):
        f = self.feats(torch.cat([ln, rn], dim=0))
        fl, fr = f.chunk(2, dim=0)
        c = torch.cat([(fl * sample_along_x(fr, d + o)).sum(dim=1, keepdim=True) for o in self.offsets], dim=1)
        logits = self.head(self.body(torch.cat([c, m / MATCHABILITY_SCALE], dim=1))) + (BETA_SCALE * self.beta) * c
        self.last = c
        o = torch.tensor(self.offsets, dtype=d.dtype).view(1, -1, 1, 1)
        return d + (torch.softmax(logits, dim=1) * o).sum(dim=1, keepdim=True)

    def match_loss(self, d, gt, mask):
        """Cross-entropy of softmax(correlation / temperature) towards the true offset (split linearly between
        its two neighbouring offsets), over ``mask`` pixels whose true offset lies within the radius."""
        o = torch.tensor(self.offsets, dtype=d.dtype).view(1, -1, 1, 1)
        step = self.offsets[1] - self.offsets[0]
        t = (1 - ((gt - d) - o).abs() / step).clamp(min=0)  # (B, K, H, W) soft one-hot
        ok = mask[:, 0] & ((gt - d).abs()[:, 0] <= self.offsets[-1])
        logp = torch.log_softmax(self.last / self.log_temperature.exp(), dim=1)
        ce = -(t * logp).sum(dim=1)[ok]
        return ce.mean() if ce.numel() else logp.sum() * 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=("rematch", "select", "wide", "learned"))
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=800)
    ap.add_argument("--eval-every", type=int, default=400)
    ap.add_argument("--radius", type=float, default=6.0)
    ap.add_argument("--step", type=float, default=1.0)
    ap.add_argument("--match-weight", type=float, default=1.0, help="learned: weight of the direct matching loss")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(0)
    base = load_model(CHECKPOINT)
    norm = base.normalize
    rem = copy.deepcopy(base.rematch).train()
    sel = {"select": Select, "wide": lambda: RematchStage(16, args.radius, args.step, 7),
           "learned": lambda: LearnedMatch(16, args.radius, args.step)}.get(args.mode, lambda: None)()
    params = list(sel.parameters()) if args.mode in ("wide", "learned") else \
        list(rem.parameters()) + (list(sel.parameters()) if sel is not None else [])
    opt = torch.optim.Adam(params, lr=1e-3)
    cache = torch.load(args.cache / "c_train.pt")
    held_out = torch.load(args.cache / "c_eval.pt")

    def forward(left, right, dc, m):
        ln, rn = norm(left.float()), norm(right.float())
        d = dc if sel is None else sel(ln, rn, dc, m)
        return rem(ln, rn, d, m).clamp(0, 191)

    def evaluate() -> dict:
        if sel is not None:
            sel.eval()
        res = score_held_out(held_out, forward)
        if sel is not None:
            sel.train()
        print(" | ".join(f"{k}: EPE {v['epe']:.3f} bad-1 {v['bad1']:.2f} bad-2 {v['bad2']:.2f} (visible "
                         f"{v['bad2_visible']:.2f}, left-only {v['bad2_left_only']:.2f})" for k, v in res.items()),
              flush=True)
        return res

    log = {"mode": args.mode, "steps": args.steps, "scores": {"0": evaluate()}}
    g = torch.Generator().manual_seed(1)
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        out = forward(win(cache["left"]), win(cache["right"]), win(cache["dcspn"]), win(cache["m"]))
        loss, v, gt = window_l1(out, win, cache)
        if args.mode == "select":
            logits, cc = sel.last
            dist = (cc - gt).abs()
            ok = v[:, 0] & (dist.min(1).values < 1.0)
            ce = F.cross_entropy(logits, dist.argmin(1), reduction="none")[ok]
            if ce.numel():
                loss = loss + ce.mean()
        if args.mode == "learned":
            loss = loss + args.match_weight * sel.match_loss(win(cache["dcspn"]), gt, v & win(cache["noc"]))
        optimise(opt, loss, step, t0)
        if step % args.eval_every == 0:
            log["scores"][str(step)] = evaluate()
    if args.json:
        args.json.write_text(json.dumps(log, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
