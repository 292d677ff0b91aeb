"""The Ray executor on a local 2-CPU Ray instance gives the same results as the local executor."""

from __future__ import annotations

import pandas as pd
import pytest

from hylear_sumo.cli.bench import select_scenes
from hylear_sumo.runner.batch import BatchConfig, run_batch
from hylear_sumo.runner.methods import parse_methods
from hylear_sumo.runner.store import METRIC_COLUMNS, Store

ray = pytest.importorskip("ray")

TIMING = {"exec_ms", "exec_ms_p50", "exec_ms_p95"}


def _results(path):
    with Store(path, readonly=True) as store:
        df = store.episodes()
    cols = [c for c in METRIC_COLUMNS if c not in TIMING]
    return {
        (r["method"], r["scene_key"]): tuple(None if pd.isna(r[c]) else r[c] for c in cols) for _, r in df.iterrows()
    }, df


@pytest.mark.slow
def test_ray_and_local_agree(tmp_path):
    scenes = select_scenes("quick", "01,11", max_scenes=2)
    methods = parse_methods("constant,ttc")
    local = BatchConfig(
        methods=methods, scenes=scenes, store=tmp_path / "local.sqlite", workers=2, log_file=tmp_path / "sumo.log"
    )
    run_batch(local, progress=False)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        remote = BatchConfig(
            methods=methods,
            scenes=scenes,
            store=tmp_path / "ray.sqlite",
            workers=2,
            executor="ray",
            log_file=tmp_path / "sumo.log",
        )
        summary = run_batch(remote, progress=False)
    finally:
        ray.shutdown()
    assert summary.done == len(scenes) * 2 and summary.errors == 0
    a, df_local = _results(local.store)
    b, df_ray = _results(remote.store)
    assert len(a) == len(scenes) * 2 and a == b
    assert (df_ray["status"] == "ok").all() and (df_local["status"] == "ok").all()
