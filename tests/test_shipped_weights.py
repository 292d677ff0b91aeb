"""Every learned method runs in ``bench`` from the weights the package ships (no ``checkpoint=``), and its
rows carry those weights' hash and training time."""

from __future__ import annotations

import json

import pytest
from training_helpers import bench_rows

from hylear_sumo.checkpoint import read_meta
from hylear_sumo.learning.policy import DEFAULT_CHECKPOINTS


@pytest.mark.slow
@pytest.mark.parametrize("method", sorted(DEFAULT_CHECKPOINTS))
def test_a_learned_method_runs_in_bench_from_its_shipped_weights(tmp_path, method):
    shipped = DEFAULT_CHECKPOINTS[method]
    assert shipped.exists(), f"{method}: no shipped weights at {shipped}"
    meta = read_meta(shipped)
    rows = bench_rows(method, tmp_path / "s.sqlite", "01,09", "--split", "quick")
    assert len(rows) == 2
    for name, options, version, status, training in rows:
        assert name == method and status == "ok"
        assert version == meta["checkpoint_hash"] and json.loads(options)["weights"] == meta["checkpoint_hash"]
        assert training == pytest.approx(meta["training_time_s"])
