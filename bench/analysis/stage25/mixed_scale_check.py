"""Motorcycle: the shipped model at scale 1 with SGBM run on the pair enlarged 2x (brought back by area), fused
by the stage-25 probe's stage (``sgbm_fusion_probe.py``'s saved weights in /tmp/probe/fusion.pt), by the hand rule,
and SGBM at 2x alone. A check of one design, printed (figures in docs/experiments/stages.md, stage 25).

    PYTHONPATH=. python bench/analysis/stage25/mixed_scale_check.py
"""
import sys, numpy as np, torch, torch.nn.functional as F, cv2
sys.path.insert(0, "/work/main")
from bench.real_pairs import load_motorcycle
from bench.analysis.stage16.cache_frozen import frozen, CHECKPOINT
from bench.analysis.stage25.sgbm_fusion_probe import Fusion, with_sgbm
from bench.analysis.errors.motorcycle_errors import left_only
from dsm_infer.runtime.scaling import resize_views, restore_map
from models.checkpoint import load_model
torch.set_num_threads(2)
model = load_model(CHECKPOINT).eval()
fus = Fusion(); fus.load_state_dict(torch.load("/tmp/probe/fusion.pt")); fus.eval()
left, right, gt = load_motorcycle()
h, w = gt.shape
known = np.isfinite(gt); truth = np.nan_to_num(gt)
def T(a, hh, ww):
    return F.pad(torch.from_numpy(np.ascontiguousarray(a.astype(np.float32).transpose(2, 0, 1)))[None], (0, (-ww) % 32, 0, (-hh) % 32), mode="replicate")
lt, rt = T(left, h, w), T(right, h, w)
with torch.no_grad():
    dc, m, dr = frozen(model, lt, rt)
    # SGBM at 2x, brought back to 1x (area), its validity = share of valid children > 0.5
    l2, r2 = resize_views(left, right, 0.5)
    hint2 = F.interpolate(dr[..., :h, :w], size=l2.shape[:2], mode="bilinear") * 2
    ds2, sv2 = with_sgbm(T(l2, *l2.shape[:2])[..., :l2.shape[0], :l2.shape[1]], T(r2, *r2.shape[:2])[..., :r2.shape[0], :r2.shape[1]], hint2)
    ds1 = torch.from_numpy(cv2.resize(ds2[0, 0].numpy(), (w, h), interpolation=cv2.INTER_AREA) / 2)[None, None]
    sv1 = torch.from_numpy((cv2.resize(sv2[0, 0].numpy(), (w, h), interpolation=cv2.INTER_AREA) > 0.5).astype(np.float32))[None, None]
    pad = (0, lt.shape[-1] - w, 0, lt.shape[-2] - h)
    ds, sv = F.pad(ds1, pad, mode="replicate"), F.pad(sv1, pad)
    ln, rn = model.normalize(lt), model.normalize(rt)
    soft = fus(ln, dc, ds, sv, m); hard = torch.where(fus.last > 0, ds, dc)
    rule = torch.where(sv > 0, ds, dc)
    for name, d in (("net", dr), ("sgbm2x", ds), ("soft", model.rematch(ln, rn, soft, m)), ("hard", model.rematch(ln, rn, hard, m)), ("rule", model.rematch(ln, rn, rule, m))):
        e = np.abs(d[0, 0, :h, :w].numpy() - truth)[known]
        print(name, round(100 * float((e > 2).mean()), 2), round(float(e.mean()), 3))
