"""Head fit (models/head_fit.py): a warm start whose regulariser head changed is fitted to the old network."""

from __future__ import annotations

import json

import pytest

torch = pytest.importorskip("torch")

from models.checkpoint import load_weights, save_checkpoint  # noqa: E402
from models.head_fit import HeadFitError, check_shared_trunk, distribution_kl, fit_head  # noqa: E402
from models.init import randomize  # noqa: E402
from models.registry import build_model  # noqa: E402
from models.train import TrainConfig, train  # noqa: E402
from models.train_config import TrainConfigError  # noqa: E402

from conftest import shifted_sample  # noqa: E402

pytestmark = pytest.mark.torch

HW = (64, 128)


def _batches(n: int):
    from models.dataset import sample_to_tensors

    for i in range(n):
        pairs = [sample_to_tensors(shifted_sample(2 * i + j), HW, None) for j in range(2)]
        yield {k: torch.stack([p[k] for p in pairs]) for k in pairs[0]}


def _pair(tmp_path):
    teacher = randomize(build_model("dsm-fast"), seed=3).eval()
    path = tmp_path / "shuffle.pt"
    save_checkpoint(path, teacher)
    student = build_model("dsm-fast", reg_upsample="trilinear")
    load_weights(student, path, partial=True)
    return teacher, student, path


def test_head_fit_moves_only_the_head_towards_the_old_network(tmp_path):
    torch.manual_seed(0)
    teacher, student, _ = _pair(tmp_path)
    before = {k: v.clone() for k, v in student.state_dict().items()}
    teacher_state = {k: v.clone() for k, v in teacher.state_dict().items()}
    head = {n for n, p in student.named_parameters()
            if any(p is q for q in student.regularizer.head_parameters())}
    result = fit_head(student, teacher, _batches(40), steps=40, lr=3e-3)
    assert result.steps == 40 and result.kl_last < 0.7 * result.kl_first
    after = student.state_dict()
    changed = {k for k in after if not torch.equal(after[k], before[k])}
    assert changed and all(k.startswith(("regularizer.head.", "regularizer.fine.")) for k in changed)
    assert head <= changed  # every head parameter learned
    assert all(torch.equal(v, teacher_state[k]) for k, v in teacher.state_dict().items())
    assert student.training and all(p.requires_grad for p in student.parameters())

    # the KL is zero for the same distribution and positive otherwise
    s = torch.randn(1, 12, 3, 4)
    assert float(distribution_kl(s, s)) == pytest.approx(0.0, abs=1e-6)
    assert float(distribution_kl(s, torch.randn(1, 12, 3, 4))) > 0.01


def test_head_fit_refuses_networks_that_differ_before_the_head(tmp_path):
    teacher, student, _ = _pair(tmp_path)
    other = randomize(build_model("dsm-fast"), seed=4)
    check_shared_trunk(student, teacher)
    with pytest.raises(HeadFitError, match="before the head differ"):
        check_shared_trunk(student, other)


def test_training_run_with_head_fit_writes_its_record(tmp_path):
    _, _, path = _pair(tmp_path)
    cfg = TrainConfig(variant="dsm-fast", reg_upsample="trilinear", finetune_from=str(path), finetune_partial=True,
                      head_fit_steps=2, crop_height=HW[0], crop_width=HW[1], batch_size=2, steps=1, num_threads=1,
                      num_workers=0, val_pairs=0, log_every=1, checkpoint_every=1, out_dir=str(tmp_path / "run"),
                      progress=False)
    train(cfg)
    record = json.loads((tmp_path / "run" / "head_fit.json").read_text())
    assert record["fit"]["steps"] == 2 and record["fit"]["kl_first"] > 0
    assert record["before"] == {} == record["after"]  # no validation pairs in this run
    with pytest.raises(TrainConfigError, match="needs finetune_from"):
        TrainConfig(head_fit_steps=5)
