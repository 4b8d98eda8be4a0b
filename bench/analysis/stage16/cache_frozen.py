"""Cache the shipped model's frozen outputs, so that a post-CSPN stage can be probed without the frozen forward pass.

For training crops (stage 15's recipe and data mix, fresh seeds) and for held-out pairs (24 sharp photo pairs, 16
default photo pairs at 256x512, Motorcycle padded to /32 as a check), it stores the images, the CSPN's disparity
(before the re-match stage), the matchability, the shipped re-match stage's output, the ground truth and the
masks (``noc``: seen by both cameras). A training step of a probe on the cache then costs the stage alone
(~0.3-1.5 s at 4 x 128x256 on 2 cores, against 1.95 s a step with the frozen network in the loop).

    PYTHONPATH=. python bench/analysis/stage16/cache_frozen.py --train 1600 --out /tmp/probe

With ``--bf16`` the frozen network's score volume and matchability graph run under PyTorch's bf16 autocast (the CSPN
and the re-match stage in fp32), as the engine's OpenVINO bf16 backend gives them (stage 27d); with ``--openvino
PRECISION`` the shipped initial and matchability graphs (``dsm_infer/weights``) run on OpenVINO at that precision
instead (stage 27e); the same crops.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.errors.motorcycle_errors import left_only  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.dataset import photo_sharp_val_batch, photo_val_batch  # noqa: E402
from models.recipe import train_config  # noqa: E402
from models.train_data import make_train_set  # noqa: E402

RECIPE = ROOT / "models/recipes/stage15_rematch.toml"
CHECKPOINT = ROOT / "models/checkpoints/dsm-fast-default.pt"


#: Whether :func:`frozen` runs the network up to the matchability under bf16 autocast (``--bf16``).
BF16 = {"on": False}
#: With a precision (``--openvino``), :func:`frozen` takes the disparity and matchability from the shipped initial and
#: matchability graphs on OpenVINO at it.
OPENVINO: dict = {"precision": None, "graphs": {}}


def openvino_maps(left: torch.Tensor, right: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(disparity, matchability) of the shipped graphs on OpenVINO at ``OPENVINO["precision"]``, two threads."""
    from dsm_infer import contract as C
    from dsm_infer.config import DEFAULT_MODEL_DIR
    from dsm_infer.runtime.openvino import load_graphs

    precision = OPENVINO["precision"]
    graphs = OPENVINO["graphs"].get(precision)
    if graphs is None:
        graphs = OPENVINO["graphs"][precision] = load_graphs(DEFAULT_MODEL_DIR, precision, 2, (C.INITIAL, C.MATCH))
    ln, rn = left.float().numpy(), right.float().numpy()
    (score,) = graphs[C.INITIAL.name].run([C.SCORE], {C.LEFT: ln, C.RIGHT: rn})
    feeds = {C.SCORE: score, **({C.LEFT: ln} if C.LEFT in graphs[C.MATCH.name].input_names() else {})}
    d, m = graphs[C.MATCH.name].run([C.DISPARITY, C.MATCHABILITY], feeds)
    return torch.from_numpy(d), torch.from_numpy(m)


def frozen(model, left, right):
    """(CSPN disparity, matchability, re-match output) of the shipped model, each (B, 1, H, W)."""
    with torch.no_grad():
        if OPENVINO["precision"]:
            d, m = openvino_maps(left, right)
        else:
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=BF16["on"]):
                d, m, _ = model.matchability(model.score(left, right), left)
        d, m = d.float(), m.float()
        dc = model.refinement(model.normalize(left), d, -m)
        return dc, m, model.rematch(model.normalize(left), model.normalize(right), dc, m)


def padded_tensor(image: np.ndarray) -> torch.Tensor:
    """(H, W, 3) image -> (1, 3, H', W') float32, edge-padded at the bottom and right to multiples of 32."""
    h, w = image.shape[:2]
    t = torch.from_numpy(np.ascontiguousarray(image.astype(np.float32).transpose(2, 0, 1)))[None]
    return F.pad(t, (0, (-w) % 32, 0, (-h) % 32), mode="replicate")


def train_cache(model, n: int, seed: int, **overrides) -> dict[str, torch.Tensor]:
    """``n`` crops of stage 15's mix from data seed ``seed`` (``overrides``: further TrainConfig fields of the mix,
    e.g. ``photo_thin_prob``) with the frozen model's maps."""
    ds = make_train_set(train_config(RECIPE, seed_offset=seed, **overrides))
    buf: dict[str, list] = {k: [] for k in ("left", "right", "dcspn", "m", "drem", "gt", "valid", "noc")}
    t0 = time.time()
    for i0 in range(0, n, 4):
        items = [ds[i] for i in range(i0, min(n, i0 + 4))]
        left, right = torch.stack([it["left"] for it in items]), torch.stack([it["right"] for it in items])
        dc, m, dr = frozen(model, left, right)
        for k, v in (("left", left.half()), ("right", right.half()), ("dcspn", dc), ("m", m), ("drem", dr),
                     ("gt", torch.stack([it["disparity"] for it in items])),
                     ("valid", torch.stack([it["valid"] for it in items]).bool()),
                     ("noc", torch.stack([it.get("noc", it["valid"]) for it in items]).bool())):
            buf[k].append(v)
        if i0 % 200 == 0:
            print(f"{i0} crops, {time.time() - t0:.0f} s", flush=True)
    return {k: torch.cat(v) for k, v in buf.items()}


def eval_cache(model) -> dict[str, list[dict]]:
    out = {}
    for name, batch in (("sharp", photo_sharp_val_batch(24, (256, 512))), ("photo", photo_val_batch(16, (256, 512)))):
        items = []
        for b in batch:
            dc, m, dr = frozen(model, b["left"], b["right"])
            items.append(dict(left=b["left"], right=b["right"], dcspn=dc, m=m, drem=dr, gt=b["disparity"],
                              valid=b["valid"].bool(), noc=b["noc"].bool()))
        out[name] = items
    left, right, gt = load_motorcycle()
    h, w = gt.shape
    lt, rt = padded_tensor(left), padded_tensor(right)
    dc, m, dr = frozen(model, lt, rt)
    known = torch.from_numpy(np.isfinite(gt))[None, None]
    crop = lambda x: x[..., :h, :w]  # noqa: E731
    out["moto"] = [dict(left=crop(lt), right=crop(rt), dcspn=crop(dc), m=crop(m), drem=crop(dr),
                        gt=torch.from_numpy(np.nan_to_num(gt))[None, None], valid=known,
                        noc=torch.from_numpy(~left_only(gt))[None, None] & known,
                        full=dict(left=lt, right=rt, dcspn=dc, m=m))]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--train", type=int, default=1600, help="training crops (192x384)")
    ap.add_argument("--seed", type=int, default=900000, help="data seeds (stage 15 trained on 940000..)")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--bf16", action="store_true", help="score and matchability under bf16 autocast (stage 27d)")
    ap.add_argument("--openvino", choices=("fp32", "bf16", "int8"), default=None,
                    help="disparity and matchability from the shipped graphs on OpenVINO at this precision (27e)")
    args = ap.parse_args(argv)
    BF16["on"] = args.bf16
    OPENVINO["precision"] = args.openvino
    torch.set_num_threads(2)
    model = load_model(CHECKPOINT).eval()
    args.out.mkdir(parents=True, exist_ok=True)
    torch.save(train_cache(model, args.train, args.seed), args.out / "c_train.pt")
    torch.save(eval_cache(model), args.out / "c_eval.pt")
    return 0


if __name__ == "__main__":
    sys.exit(main())
