"""Stage 33 probe: pairs whose disparities exceed the model's range, which ``--scale auto`` shrinks, and the block
restore there (``runtime.scaling.restore_blocks`` on the shrunk run's maps) against the bilinear resize.

A generated wide-disparity set: the photo generator's held-out photographs at 384x768 with the largest disparity
log-uniform in ``--max-disparity`` (default 170-320 px, beyond 0.8 of the 192-px model's range, so ``auto`` runs
them at half size or smaller), sharp and default rendering. Through the engine on ``auto``'s backend at ``--scale
auto``: bad-2 / EPE pooled, the confidence's AUC over the optimal and its absolute AUC, the scales ``auto`` chose.

    PYTHONPATH=. python bench/analysis/stage33/wide_disparity_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage33/wide_disparity_probe.json
    PYTHONPATH=. python bench/analysis/stage33/wide_disparity_probe.py --pairs 64 --first 32 \
        --json bench/results/default_model/analysis_stage33/wide_disparity_new.json
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import _pair  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage33.shrunk_restore_probe import Blocks  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402


def wide_sets(pairs: int, max_disparity: tuple[float, float], hw: tuple[int, int]) -> dict[str, list]:
    from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415
    from dsm_data.photo.scene import SceneConfig  # noqa: PLC0415
    from models.dataset import photo_val_batch, sharp_photo_config  # noqa: PLC0415

    scene = SceneConfig(max_disparity=max_disparity)
    return {"wide_sharp": [_pair(b) for b in photo_val_batch(pairs, hw, photo_cfg=sharp_photo_config(scene=scene))],
            "wide_photo": [_pair(b) for b in photo_val_batch(pairs, hw, photo_cfg=PhotoPairConfig(scene=scene))]}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32, help="pairs generated per set")
    ap.add_argument("--first", type=int, default=0, help="score pairs first..pairs-1 only")
    ap.add_argument("--max-disparity", nargs=2, type=float, default=[170.0, 320.0])
    ap.add_argument("--size", nargs=2, type=int, default=[384, 768])
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = {k: v[args.first:] for k, v in wide_sets(args.pairs, tuple(args.max_disparity), tuple(args.size)).items()}
    blocks = Blocks()
    engine = E.StereoEngine(EngineConfig(scale="auto"))
    out: dict = {"backend": engine.backend.label, "first": args.first, "pairs": args.pairs,
                 "max_disparity": args.max_disparity, "size": args.size, "sets": {}}
    for name, pairs in sets.items():
        scales = Counter(engine.predict(left, right).scale for left, right, _, _ in pairs)
        row = {"scales": {str(k): v for k, v in sorted(scales.items())}, **blocks.compare(engine, pairs)}
        out["sets"][name] = row
        print(name, json.dumps(row), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
