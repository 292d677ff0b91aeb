"""Every learned method runs in ``bench`` from the weights the package ships (no ``checkpoint=``), and its
rows carry those weights' hash and training time."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys

import pytest

from hylear_sumo.learning.checkpoint import read_meta
from hylear_sumo.learning.policy import DEFAULT_CHECKPOINTS

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]


@pytest.mark.slow
@pytest.mark.parametrize("method", sorted(DEFAULT_CHECKPOINTS))
def test_a_learned_method_runs_in_bench_from_its_shipped_weights(tmp_path, method):
    shipped = DEFAULT_CHECKPOINTS[method]
    assert shipped.exists(), f"{method}: no shipped weights at {shipped}"
    meta = read_meta(shipped)
    store = tmp_path / "s.sqlite"
    out = subprocess.run(CLI + ["bench", "--methods", method, "--scenarios", "01,09", "--max-scenes", "1",
                                "--split", "quick", "--workers", "1", "--store", str(store), "--no-progress"],
                         capture_output=True, text=True, timeout=600)  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    with sqlite3.connect(store) as db:
        rows = db.execute("SELECT method, options, method_version, status, training_time_s FROM episodes").fetchall()
    assert len(rows) == 2
    for name, options, version, status, training in rows:
        assert name == method and status == "ok"
        assert version == meta["checkpoint_hash"] and json.loads(options)["weights"] == meta["checkpoint_hash"]
        assert training == pytest.approx(meta["training_time_s"])
