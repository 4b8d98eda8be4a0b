"""Ablation in the spirit of the paper's Table 2: score several training checkpoints in one table on the
same procedural validation pairs (PyTorch, fp32, eval mode), optionally on the photo-based validation
pairs (held-out photographs, ``--photo N``) and on Motorcycle beside the scene-range SGBM (``--real``:
each checkpoint exported to ONNX and run by the engine at ``--scale auto``, CPU provider, fp32).

    python bench/ablation.py --run full=runs/abl-full/last.pt --run baseline=runs/abl-baseline/last.pt \
        --n 20 [--photo 16] [--real] --json bench/results/ablation.json

Prints EPE, >1 px, >3 px and D1 over all GT pixels (pixel-weighted), of the final output and of the
initial soft-argmin disparity, the 8-px grid amplitude of matchability (nats) and initial disparity (px)
(``dsm_eval.artefacts.grid_amplitude``, mean per pair), bad-2 within 2 px of ground-truth depth edges
(``dsm_eval.regions.depth_edge_band``; procedural and photo), and the training recipe each checkpoint records.
The photo sets are also split into the pixels both cameras see (``photo_visible``; its EPE is printed) and those
only the left camera sees (``photo_left_only``: occluded or left of the right view; on stage 3 12 % of the pixels
and 42 % of the error, much of it beyond what the images tell).
The pixel-weighted EPE of 20 procedural pairs is carried by a few gross-error pairs (stage 4b's +5.6 % over
stage 3 came from one pair, 13.7 -> 25.5 px), so the median of the per-pair EPEs is printed beside it, and the
JSON has each pair's EPE (procedural and photo) and the procedural EPE per ground-truth disparity range.
Every run after the first is also compared with the first pair by pair (``paired`` in the JSON): on how many
pairs it is better, and the median per-pair EPE ratio. ``--reference FILE:ROW`` makes a row of an earlier table
(scored with the same pairs) the first row, e.g. a run whose weights are gone; it is marked ``"from": FILE``.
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
    p.add_argument("--photo", type=int, default=0, help="photo-based validation pairs (256x512; 0: none)")
    p.add_argument("--photo-thin", type=int, default=0,
                   help="photo-based validation pairs with thin see-through structures (bars, fences, wheels; "
                        "dsm_data/photo/thin.py) in front, 256x512 (0: none)")
    p.add_argument("--photo-sharp", type=int, default=0,
                   help="photo-based validation pairs rendered sharp (models.dataset.photo_sharp_val_batch: both views "
                        "on a 2x finer grid shrunk by area, noise up to 2 grey levels), 256x512 (0: none)")
    p.add_argument("--softargmin-windows", type=int, nargs="+", default=None,
                   help="score every run with each of these soft-argmin windows (0: all candidates; the "
                        "graphs are built so, no weight changes), as rows NAME_wK")
    p.add_argument("--refine-iterations", type=int, nargs="+", default=None,
                   help="score every run with each of these CSPN step counts (the export's --refine-iterations; "
                        "no weight changes), as rows NAME_iN")
    p.add_argument("--matchability-lowpass", type=int, nargs="+", choices=(0, 1), default=None,
                   help="score every run without (0) and/or with (1) the [1, 2, 1] low-pass of the 1/4 matchability "
                        "map (the export's --matchability-lowpass; no weight changes), as rows NAME_lpK")
    p.add_argument("--real", action="store_true", help="also Motorcycle at scale auto, beside scene-range SGBM")
    p.add_argument("--json", type=Path, help="write the results here")
    p.add_argument("--reference", metavar="FILE:ROW",
                   help="first row (and pair-by-pair reference): ROW of an earlier --json table, not rescored")
    args = p.parse_args(argv)
    results = {}
    if args.reference:
        name, row = reference_row(args.reference, {"n": args.n, "size": list(args.size), "photo_pairs": args.photo,
                                                   "photo_thin_pairs": args.photo_thin, "real": args.real,
                                                   **({"photo_sharp_pairs": args.photo_sharp} if args.photo_sharp
                                                      else {})})
        results[name] = row

    import torch

    from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds
    import numpy as np

    from dsm_eval.artefacts import grid_amplitude
    from dsm_eval.regions import depth_edge_band
    from dsm_eval.metrics import error_counts, pixel_weighted
    from models.checkpoint import load_model, read_checkpoint

    torch.set_num_threads(2)
    cfg = ProceduralConfig(height=args.size[0], width=args.size[1])
    samples = [generate_pair(s, cfg) for s in split_seeds("val", args.n)]
    photo_sets = {}
    if args.photo or args.photo_thin or args.photo_sharp:
        from models.dataset import photo_sharp_val_batch, photo_thin_val_batch, photo_val_batch  # noqa: PLC0415

        if args.photo:
            photo_sets["photo"] = photo_val_batch(args.photo, (256, 512))
        if args.photo_thin:
            photo_sets["photo_thin"] = photo_thin_val_batch(args.photo_thin, (256, 512))
        if args.photo_sharp:
            photo_sets["photo_sharp"] = photo_sharp_val_batch(args.photo_sharp, (256, 512))
    sgbm = _motorcycle(None) if args.real else None
    sgbm_thin = _sgbm_photo(photo_sets["photo_thin"]) if "photo_thin" in photo_sets else None
    runs = [(name, path, {}) for name, _, path in (spec.partition("=") for spec in args.run)]
    # one row per run and value of each weight-free sweep: (values, config field, row suffix, type)
    sweeps = ((args.softargmin_windows, "softargmin_window", "w", int),
              (args.refine_iterations, "refine_iterations", "i", int),
              (args.matchability_lowpass, "matchability_lowpass", "lp", bool))
    for values, key, tag, kind in sweeps:
        if values:
            runs = [(f"{name}_{tag}{v}", path, {**o, key: kind(v)}) for name, path, o in runs for v in values]
    for name, path, overrides in runs:
        model = load_model(path, **overrides)
        ckpt = read_checkpoint(path)
        out = {"final": [], "initial": []}
        grid = {"matchability": [], "initial": []}
        conf = {"matchability": [], "uncertainty": []}
        for s in samples:
            t = [torch.from_numpy(a).permute(2, 0, 1)[None].float() for a in (s.left, s.right)]
            with torch.no_grad():
                o = model(*t)
            out["final"].append(o.refined[0, 0].numpy())
            out["initial"].append(o.initial[0, 0].numpy())
            conf["matchability"].append(o.matchability[0, 0].numpy())
            conf["uncertainty"].append(-o.log_scale[0, 0].numpy())
            grid["matchability"].append(grid_amplitude(conf["matchability"][-1]))
            grid["initial"].append(grid_amplitude(o.initial[0, 0].numpy()))
        row = {"checkpoint": path, "softargmin_window": model.cfg.softargmin_window,
               "refine_iterations": model.cfg.refine_iterations,
               "matchability_lowpass": model.cfg.matchability_lowpass, "step": ckpt.get("step") or 0,
               "train_minutes": ckpt.get("train_s", 0) / 60,
               "refine": model.cfg.refine, "loss_joint": (ckpt.get("config") or {}).get("loss_joint")}
        counts = {key: [error_counts(d, s.disparity, s.valid) for d, s in zip(preds, samples)]
                  for key, preds in out.items()}
        row |= {key: pixel_weighted(c).to_dict() for key, c in counts.items()}
        row |= _per_pair(counts["final"])
        row["epe_by_disparity"] = _epe_by_disparity(out["final"], samples)
        row["edges"] = pixel_weighted(error_counts(d, s.disparity, depth_edge_band(s.disparity, s.valid))
                                      for d, s in zip(out["final"], samples)).to_dict()
        # the 8-px grid (dsm_eval.artefacts) of matchability (nats) and initial disparity (px), mean per pair
        row["grid"] = {k: float(np.mean(v)) for k, v in grid.items()}
        # bad-2 sparsification AUC / optimal of the refined disparity, ranked by matchability and by -uncertainty
        row["auc"] = _ranking(out["final"], [(s.disparity, s.valid) for s in samples], conf)
        for key, pairs in photo_sets.items():
            preds, pconf = [], {"matchability": [], "uncertainty": []}
            for b in pairs:
                with torch.no_grad():
                    o = model(b["left"], b["right"])
                preds.append(o.refined[0, 0].numpy())
                pconf["matchability"].append(o.matchability[0, 0].numpy())
                pconf["uncertainty"].append(-o.log_scale[0, 0].numpy())
            gts = [(b["disparity"][0, 0].numpy(), b["valid"][0, 0].numpy() > 0.5) for b in pairs]
            row[f"{key}_auc"] = _ranking(preds, gts, pconf)
            photo_counts = [error_counts(d, g, v) for d, (g, v) in zip(preds, gts)]
            row[key] = pixel_weighted(photo_counts).to_dict()
            row |= _per_pair(photo_counts, prefix=f"{key}_")

            def over(masks):  # the pixel-weighted metrics of the photo pairs within one mask per pair
                return pixel_weighted(error_counts(d, g, m) for d, (g, _), m in zip(preds, gts, masks)).to_dict()

            row[f"{key}_edges"] = over(depth_edge_band(g, v) for g, v in gts)
            # pixels both cameras see, and those only the left one sees (occluded or left of the right view):
            # the second carry ~40 % of the error, much of it beyond what the images tell
            nocs = [b["noc"][0, 0].numpy() > 0.5 for b in pairs]
            row[f"{key}_visible"] = over(v & n for (_, v), n in zip(gts, nocs))
            row[f"{key}_left_only"] = over(v & ~n for (_, v), n in zip(gts, nocs))
        if args.real:
            row["motorcycle"] = _motorcycle(path, overrides)
        results[name] = row
    print(f"{args.n} procedural validation pairs at {args.size[0]}x{args.size[1]}, all GT pixels"
          + (f"; {args.photo} photo validation pairs" if args.photo else "")
          + (f"; {args.photo_thin} photo pairs with thin structures" if args.photo_thin else "")
          + ("; Motorcycle at scale auto (bad-2 %, EPE)" if args.real else ""))
    width = max([12] + [len(n) + 1 for n in results])
    print(f"{'run':<{width}}{'steps':>7}{'min':>6}  {'EPE':>7}{'median':>8}{'>1px%':>8}{'>3px%':>8}{'D1%':>8}   initial EPE"
          + "   grid M / d   edges >2px%"
          + ("   photo EPE / >3px% / edges >2px% / visible EPE" if args.photo else "")
          + ("   thin EPE / >2px% / edges >2px%" if args.photo_thin else "") + ("   Motorcycle" if args.real else ""))
    for name, r in results.items():
        f = r["final"]
        line = (f"{name:<{width}}{r['step']:>7}{r['train_minutes']:>6.1f}  {f['epe']:>7.3f}{r['median_pair_epe']:>8.3f}{f['bad1']:>8.2f}"
                f"{f['bad3']:>8.2f}{f['d1']:>8.2f}   {r['initial']['epe']:11.3f}"
                f"   {r['grid']['matchability']:.3f} / {r['grid']['initial']:.3f}   {r['edges']['bad2']:11.2f}")
        if "photo" in r:
            line += (f"   {r['photo']['epe']:9.3f} / {r['photo']['bad3']:5.2f} / {r['photo_edges']['bad2']:5.2f}"
                     + (f" / {r['photo_visible']['epe']:11.3f}" if "photo_visible" in r else f" / {'':>11}"))
        if "photo_thin" in r:
            line += (f"   {r['photo_thin']['epe']:8.3f} / {r['photo_thin']['bad2']:5.2f} / "
                     f"{r['photo_thin_edges']['bad2']:5.2f}")
        if "motorcycle" in r:
            line += f"   {r['motorcycle']['bad2']:5.2f} / {r['motorcycle']['epe']:.3f}"
        print(line)
    print("bad-2 sparsification AUC / optimal of the refined disparity, by matchability / by uncertainty (1 = perfect)")
    for name, r in results.items():
        print(f"  {name:<{width}}" + "   ".join(
            f"{key or 'procedural'} {r[k]['matchability']:.3f} / {r[k]['uncertainty']:.3f}"
            for key, k in (("", "auc"), *((p, f"{p}_auc") for p in ("photo", "photo_thin", "photo_sharp")))
            if k in r))
    if args.photo_sharp:
        print(f"{args.photo_sharp} sharp photo validation pairs: EPE / >1px% / >2px% / >3px% / left-only EPE")
        for name, r in results.items():
            if "photo_sharp" in r:
                q = r["photo_sharp"]
                print(f"  {name:<{width}}{q['epe']:7.3f} / {q['bad1']:5.2f} / {q['bad2']:5.2f} / {q['bad3']:5.2f}"
                      f" / {r['photo_sharp_left_only']['epe']:.3f}")
    if sgbm_thin is not None:
        print(f"{'SGBM (thin)':<{width}}{'':>7}{'':>6}  {'':>7}{'':>8}{'':>8}{'':>8}{'':>8}   {'':>11}   {'':>13}   {'':>11}"
              + (f"   {'':>39}" if args.photo else "")
              + f"   {sgbm_thin['all']['epe']:8.3f} / {sgbm_thin['all']['bad2']:5.2f} / {sgbm_thin['edges']['bad2']:5.2f}")
    if sgbm is not None:
        print(f"{'SGBM':<{width}}{'':>7}{'':>6}  {'':>7}{'':>8}{'':>8}{'':>8}{'':>8}   {'':>11}   {'':>13}   {'':>11}"
              + (f"   {'':>39}" if args.photo else "") + (f"   {'':>24}" if args.photo_thin else "")
              + f"   {sgbm['bad2']:5.2f} / {sgbm['epe']:.3f}")
    if args.reference:
        print(f"first row: {next(iter(results))} of {args.reference.rpartition(':')[0]}, not rescored")
    paired = paired_with_first(results)
    for name, sets in paired.items():
        print(f"per pair against {next(iter(results))}: {name:<{width}}" + ", ".join(
            f"{key} better on {c['better']} of {c['pairs']} (median EPE ratio {c['median_ratio']:.3f})"
            for key, c in sets.items()))
    if args.json:
        args.json.write_text(json.dumps({"n": args.n, "size": list(args.size), "photo_pairs": args.photo,
                                         "photo_thin_pairs": args.photo_thin, "photo_sharp_pairs": args.photo_sharp,
                                         "motorcycle_sgbm": sgbm,
                                         "photo_thin_sgbm": sgbm_thin, "runs": results, "paired": paired},
                                        indent=2))
    return 0


def reference_row(spec: str, scored: dict) -> tuple[str, dict]:
    """``FILE:ROW`` -> (ROW, its row from the earlier table FILE, marked ``"from": FILE``). The earlier table must
    have scored the same sets (``n``, ``size``, ``photo_pairs``, ``photo_thin_pairs``; Motorcycle if ``real``),
    since the pair-by-pair view compares pair i with pair i."""
    file, _, name = spec.rpartition(":")
    try:
        table = json.loads(Path(file).read_text())
    except (OSError, ValueError) as e:
        raise SystemExit(f"--reference: cannot read {file!r}: {e}")
    if name not in table.get("runs", {}):
        raise SystemExit(f"--reference: {file} has no row {name!r} (rows: {', '.join(table.get('runs', {}))})")
    row = table["runs"][name]
    scored = dict(scored)
    if scored.pop("real") and "motorcycle" not in row:
        raise SystemExit(f"--reference: {file}'s row {name!r} has no Motorcycle score (real = False), this run has")
    for key, value in scored.items():
        if table.get(key) != value:
            raise SystemExit(f"--reference: {file} was scored with {key} = {table.get(key)}, this run with {value}")
    return name, {**row, "from": file}


def paired_with_first(results: dict[str, dict]) -> dict[str, dict[str, dict[str, float]]]:
    """Each later run against the first, pair by pair: on how many pairs its EPE is lower, and the median of
    its per-pair EPE over the first run's, for every set scored (``procedural``, ``photo``, ``photo_thin``).

    A mean over 32 pairs moves with one pair (stage 8's last step: better than stage 3 on 24 of 32 photo
    pairs, worse on the mean because one pair got 1.6 px worse); this is the view beside it.
    """
    import numpy as np  # noqa: PLC0415

    names = list(results)
    if not names:
        return {}
    ref = results[names[0]]
    sets = {"procedural": "per_pair_epe", "photo": "photo_per_pair_epe", "photo_thin": "photo_thin_per_pair_epe"}
    out: dict[str, dict[str, dict[str, float]]] = {}
    for name in names[1:]:
        row = {}
        for key, field in sets.items():
            if field not in ref or field not in results[name]:
                continue
            a, b = np.asarray(results[name][field], float), np.asarray(ref[field], float)
            # lower by more than float noise (the same weights differ by ~1e-7 between thread splits)
            row[key] = {"better": int((a < b * (1 - 1e-5)).sum()), "pairs": int(a.size),
                        "median_ratio": float(np.median(a / np.maximum(b, 1e-9)))}
        out[name] = row
    return out


#: Ground-truth disparity ranges (px) of ``epe_by_disparity``.
DISPARITY_RANGES = ((0, 16), (16, 32), (32, 64), (64, 96), (96, 128), (128, 192))


def _ranking(preds, gts, confidences) -> dict[str, float]:
    """How each confidence ranks the bad-2 pixels of a set of pairs (dsm_eval.confidence): the sum of the pairs'
    sparsification AUCs over the sum of their optimal AUCs (pairs with many errors weigh more, as in a pooled
    metric), for each named confidence map list."""
    from dsm_eval.confidence import Sparsification, sparsify  # noqa: PLC0415

    out = {}
    for name, maps in confidences.items():
        sp = [sparsify(d, g, v, c) for d, (g, v), c in zip(preds, gts, maps)]
        out[name] = Sparsification((), sum(x.auc for x in sp), sum(x.optimal for x in sp)).ratio
    return out


def _per_pair(counts, prefix: str = "") -> dict:
    """Each pair's EPE (``dsm_eval.metrics.ErrorCounts`` per pair) and their median."""
    import numpy as np  # noqa: PLC0415

    epes = [c.to_metrics().epe for c in counts]
    return {f"{prefix}per_pair_epe": epes, f"{prefix}median_pair_epe": float(np.median(epes))}


def _epe_by_disparity(preds, samples) -> dict[str, dict[str, float]]:
    """EPE over the pixels whose ground truth lies in each of :data:`DISPARITY_RANGES`, and their share."""
    from dsm_eval.metrics import error_counts, pixel_weighted  # noqa: PLC0415

    total = sum(int(s.valid.astype(bool).sum()) for s in samples)
    out = {}
    for lo, hi in DISPARITY_RANGES:
        m = pixel_weighted(error_counts(d, s.disparity, s.valid.astype(bool) & (s.disparity >= lo) & (s.disparity < hi))
                           for d, s in zip(preds, samples))
        out[f"{lo}-{hi}"] = {"epe": m.epe if m.n_pixels else None, "share": m.n_pixels / total}
    return out


def _sgbm_photo(pairs) -> dict[str, dict[str, float]]:
    """SGBM on photo-based validation pairs, each with its own scene range (a multiple of 16 above its
    largest disparity), holes filled: all pixels and the depth-edge band."""
    from bench.real_pairs import scene_range  # noqa: PLC0415
    from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense  # noqa: PLC0415
    from dsm_eval.metrics import error_counts, pixel_weighted  # noqa: PLC0415
    from dsm_eval.regions import depth_edge_band  # noqa: PLC0415

    every, edges = [], []
    for b in pairs:
        left, right = (b[k][0].permute(1, 2, 0).numpy().astype("uint8") for k in ("left", "right"))
        g, v = b["disparity"][0, 0].numpy(), b["valid"][0, 0].numpy() > 0.5
        d = sgbm_dense(make_sgbm(SGBMConfig(num_disparities=scene_range(g))), left, right)[0]
        every.append(error_counts(d, g, v))
        edges.append(error_counts(d, g, depth_edge_band(g, v)))
    return {"all": pixel_weighted(every).to_dict(), "edges": pixel_weighted(edges).to_dict()}


def _motorcycle(checkpoint: str | None, overrides: dict | None = None) -> dict[str, float]:
    """Motorcycle bad-k and EPE of ``checkpoint`` exported and run by the engine at scale auto (CPU
    provider, fp32), or of the scene-range SGBM with holes filled when ``checkpoint`` is None."""
    import tempfile  # noqa: PLC0415

    from bench.real_pairs import load_motorcycle, scene_range, score  # noqa: PLC0415
    from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense  # noqa: PLC0415

    left, right, gt = load_motorcycle()
    if checkpoint is None:
        return score(sgbm_dense(make_sgbm(SGBMConfig(num_disparities=scene_range(gt))), left, right)[0], gt)
    from dsm_infer.config import EngineConfig  # noqa: PLC0415
    from dsm_infer.engine import StereoEngine  # noqa: PLC0415
    from dsm_infer.runtime.memory import MB, rss_bytes  # noqa: PLC0415
    from export.export import export_checkpoint  # noqa: PLC0415

    with tempfile.TemporaryDirectory() as tmp:
        # No parity runs and no memory measurement on every backend (they took ~20-40 s a candidate): the engine
        # measures its one backend at load. The budget counts the process's resident memory, and this one holds
        # torch, the models and the validation pairs: give the engine the default budget on top of that, as in a
        # process of its own.
        export_checkpoint(checkpoint, tmp, check=False, parity_sizes=(), measure_memory=False, **(overrides or {}))
        held_mb = (rss_bytes() or 0) // MB
        engine = StereoEngine(EngineConfig(model_dir=Path(tmp), provider="cpu", precision="fp32",
                                           max_memory=held_mb + EngineConfig().max_memory))
        return score(engine.predict(left, right).disparity, gt)


if __name__ == "__main__":
    raise SystemExit(main())
