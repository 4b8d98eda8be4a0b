# Run from the repository root: PYTHONPATH=. python bench/results/default_model/analysis_stage9/start_val9.py
"""Stage 3 (= stage 9's identity start) on stage 9's own validation batches, for its learning curve's step 0."""
import json, sys
import torch
from models.recipe import train_config
from models.trainer import evaluate
from models.train_data import procedural_validation, photo_validation, thin_validation
from models.checkpoint import load_model

torch.set_num_threads(1)
cfg = train_config("models/recipes/stage9_select.toml")
net = load_model("models/checkpoints/dsm-fast-stage3.pt")
md = net.cfg.max_disparity if hasattr(net, "cfg") else 192
out = {}
for name, batches in (("", procedural_validation(cfg)), ("photo_", photo_validation(cfg)), ("thin_", thin_validation(cfg))):
    with torch.no_grad():
        out |= {name + k: v for k, v in evaluate(net, batches, md, cfg.bf16).items()}
print(json.dumps(out))
json.dump(out, open(__file__.replace(".py", ".json"), "w"), indent=1)
