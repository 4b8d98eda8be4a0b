"""The weight average (``models/ema.py``): its arithmetic, its place in training checkpoints across a resume,
and its extraction for export."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")

from models.checkpoint import CheckpointError, load_model  # noqa: E402
from models.ema import EMA_ENTRY, WeightEMA, ema_checkpoint, main  # noqa: E402
from models.train import TrainConfig, train  # noqa: E402
from models.train_config import TrainConfigError  # noqa: E402

from test_train import ShiftSet, tiny_cfg  # noqa: E402

pytestmark = pytest.mark.torch


def test_average_follows_its_recurrence_and_integers_follow_the_model():
    net = torch.nn.Sequential(torch.nn.Linear(2, 1), torch.nn.BatchNorm1d(1))
    with torch.no_grad():
        net[0].weight.fill_(1.0)
    ema = WeightEMA(net, decay=0.75)
    for value in (5.0, 9.0):
        with torch.no_grad():
            net[0].weight.fill_(value)
        net[1].num_batches_tracked += 3
        ema.update(net)
    # 1 -> 0.75 * 1 + 0.25 * 5 = 2 -> 0.75 * 2 + 0.25 * 9 = 3.75
    assert torch.allclose(ema.state_dict()["0.weight"], torch.full((1, 2), 3.75))
    assert int(ema.state_dict()["1.num_batches_tracked"]) == 6
    assert float(net[0].weight.detach()[0, 0]) == 9.0  # the model itself is untouched
    with pytest.raises(ValueError, match="decay"):
        WeightEMA(net, 1.0)
    with pytest.raises(TrainConfigError, match="ema_decay"):
        TrainConfig(ema_decay=1.0)


def test_average_resumes_exactly_and_extracts_for_export(tmp_path):
    data = ShiftSet(n=6)
    cfg = dict(bf16=False, ema_decay=0.5)
    straight = train(tiny_cfg(tmp_path / "a", **cfg), train_set=data)
    train(tiny_cfg(tmp_path / "b", **cfg), train_set=data, max_new_steps=3)
    second = train(tiny_cfg(tmp_path / "b", **cfg), train_set=data, resume=True)
    a = torch.load(straight.checkpoint, weights_only=True)
    b = torch.load(second.checkpoint, weights_only=True)
    for k, v in a[EMA_ENTRY].items():
        assert torch.equal(v, b[EMA_ENTRY][k]), k
    # The average lags the last weights wherever the last steps moved them.
    start = torch.load(tmp_path / "a" / "run" / "step_2.pt", weights_only=True)["model"]
    moved = [k for k, v in a["model"].items() if v.is_floating_point() and not torch.equal(v, start[k])]
    assert moved and all(not torch.equal(a[EMA_ENTRY][k], a["model"][k]) for k in moved)

    broken = torch.load(second.checkpoint, weights_only=True)
    del broken[EMA_ENTRY]
    torch.save(broken, second.checkpoint)
    with pytest.raises(TrainConfigError, match="weight average"):
        train(tiny_cfg(tmp_path / "b", **cfg), train_set=data, resume=True)

    out = tmp_path / "ema.pt"
    assert main([str(out), str(straight.checkpoint)]) == 0
    model = load_model(out)
    for k, v in model.state_dict().items():
        assert torch.equal(v, a[EMA_ENTRY][k]), k
    extracted = torch.load(out, weights_only=True)
    assert not {"optimizer", "rng", EMA_ENTRY} & extracted.keys()
    assert extracted["ema_decay"] == 0.5


def test_extraction_of_a_run_without_average_is_a_clear_error(tmp_path, capsys):
    res = train(tiny_cfg(tmp_path, steps=1), train_set=ShiftSet())
    with pytest.raises(CheckpointError, match="no weight average"):
        ema_checkpoint(res.checkpoint)
    assert main([str(tmp_path / "x.pt"), str(res.checkpoint)]) == 1
    assert "no weight average" in capsys.readouterr().err
    assert not (tmp_path / "x.pt").exists()
