"""Ray on a local 2-CPU instance: the Ray executor gives the same results as the local executor, the Ray
pool works as the process pool does, and HyLEAR's and NavSAC-p's collectors on Ray deliver episodes their
learner takes."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pool_jobs as jobs
import pytest

from hylear_sumo.cli.bench import select_scenes
from hylear_sumo.parallel import ProcessPool, RayPool, Weights, WorkerFailed, WorkerSettings
from hylear_sumo.runner.batch import BatchConfig, run_batch
from hylear_sumo.runner.methods import parse_methods
from hylear_sumo.runner.store import METRIC_COLUMNS, Store

ray = pytest.importorskip("ray")

TIMING = {"exec_ms", "exec_ms_p50", "exec_ms_p95"}
TESTS = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def local_ray():
    """One local Ray instance of 2 CPUs for the module; its workers import the tests' job modules."""
    path = os.pathsep.join([str(TESTS), *sys.path])
    ray.init(
        num_cpus=2,
        include_dashboard=False,
        log_to_driver=False,
        runtime_env={"env_vars": {"PYTHONPATH": path}},
    )
    try:
        yield ray
    finally:
        ray.shutdown()


def _results(path):
    with Store(path, readonly=True) as store:
        df = store.episodes()
    cols = [c for c in METRIC_COLUMNS if c not in TIMING]
    return {
        (r["method"], r["scene_key"]): tuple(None if pd.isna(r[c]) else r[c] for c in cols) for _, r in df.iterrows()
    }, df


@pytest.mark.slow
def test_ray_and_local_agree(tmp_path, local_ray):
    scenes = select_scenes("quick", "01,11", max_scenes=2)
    methods = parse_methods("constant,ttc")
    local = BatchConfig(
        methods=methods, scenes=scenes, store=tmp_path / "local.sqlite", workers=2, log_file=tmp_path / "sumo.log"
    )
    run_batch(local, progress=False)
    remote = BatchConfig(
        methods=methods,
        scenes=scenes,
        store=tmp_path / "ray.sqlite",
        workers=2,
        executor="ray",
        log_file=tmp_path / "sumo.log",
    )
    summary = run_batch(remote, progress=False)
    assert ray.is_initialized()  # the executor used the instance it found and left it running
    assert summary.done == len(scenes) * 2 and summary.errors == 0
    a, df_local = _results(local.store)
    b, df_ray = _results(remote.store)
    assert len(a) == len(scenes) * 2 and a == b
    assert (df_ray["status"] == "ok").all() and (df_local["status"] == "ok").all()


def test_the_ray_pool_answers_keeps_state_sends_weights_once_and_fails_as_the_process_pool(tmp_path, local_ray):
    log = tmp_path / "logs" / "sumo.log"
    settings = WorkerSettings(log_file=str(log))
    with RayPool(2, jobs.Counter, lambda i: (f"w{i}",), settings=settings, load_weights=jobs.load, timeout_s=3.0) as p:
        assert not p._owns_ray  # Ray was initialised here already: the pool uses it and leaves it running
        answers = p.map(jobs.echo, range(6))
        assert [a["job"] for a in answers] == list(range(6))
        per = {}
        for a in answers:  # one state object per actor, kept between jobs
            assert a["tag"] in ("w0", "w1") and a["jobs"] > per.get(a["pid"], 0)
            per[a["pid"]] = a["jobs"]
        assert [p.submit(jobs.echo, w, worker=w).result()["tag"] for w in (1, 0, 1)] == ["w1", "w0", "w1"]
        for version in (1, 1, 2, 2):
            p.publish(Weights(version, {"x": np.zeros(3)}))
            assert [p.submit(jobs.weights_sum, None, worker=w).result() for w in (0, 1)] == [version, version]
        assert [p.submit(jobs.stats, None, worker=w).result()["loads"] for w in (0, 1)] == [[1, 2], [1, 2]]
        assert p.submit(jobs.sigint_ignored, None).result() is True
        assert p.submit(jobs.stderr_line, "a line for the log").result()
        handles = [p.submit(jobs.fail, 7), p.submit(jobs.crash, None), p.submit(jobs.sleep, 30), p.submit(jobs.echo, 1)]
        assert sorted(p.as_completed(handles), key=handles.index) == handles
        by = {h.fn.__name__: h for h in handles}
        with ProcessPool(1, jobs.Counter, ("t",)) as local:  # the same one-line reason as a process's
            same = local.submit(jobs.fail, 7)
            local.wait([same])
        assert by["fail"].failure == same.failure and same.failure.startswith("ValueError: bad job 7 (at pool_jobs.py:")
        assert by["crash"].failure.startswith("WorkerDied: the Ray actor died during the job (")
        assert by["sleep"].failure == "Timeout: no result after 3 s; worker killed"
        assert by["echo"].failure is None and by["echo"].answer["job"] == 1
        assert p.replaced == 2  # the dead actor and the overrunning one; a raising one stays
        with pytest.raises(WorkerFailed, match="WorkerDied"):
            by["crash"].result()
        assert "\n" not in by["crash"].failure
        fresh = [p.submit(jobs.weights_sum, None, worker=w).result() for w in (0, 1)]
        assert fresh == [2, 2]  # fresh actors took their places, with the published weights
    assert "a line for the log" in log.read_text()
    with RayPool(1, jobs.broken_setup, ("x",)) as p:
        with pytest.raises(WorkerFailed, match="could not start: RuntimeError: cannot build x"):
            p.submit(jobs.echo, 1).result()
    assert ray.is_initialized()


@pytest.mark.slow
def test_hylear_collectors_on_ray_deliver_episodes_that_the_learner_takes(tmp_path, local_ray, monkeypatch):
    import hylear_sumo.parallel as parallel
    from hylear_sumo.learning.navsac import NavSACConfig
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.training.hylear_config import HyLEARConfig, MixSchedule
    from hylear_sumo.training.run import RunConfig
    from hylear_sumo.training.train_hylear import train_hylear

    pools = []
    make_pool = parallel.make_pool
    monkeypatch.setattr(parallel, "make_pool", lambda *a, **k: pools.append(make_pool(*a, **k)) or pools[-1])
    cfg = NavSACConfig.parse_pairs(["batch_size=8", "buffer_size=3000", "warmup_decisions=20"])
    hcfg = HyLEARConfig(mix=MixSchedule(anneal_steps=2000), collectors=2)
    run = RunConfig(
        method="hylear",
        path="hybrid",
        max_env_steps=400,
        eval_every_s=36000.0,
        eval_per_scenario=1,
        checkpoint_every_s=3600.0,
    )
    out = tmp_path / "run"
    result = train_hylear(
        out,
        run,
        cfg,
        hcfg,
        progress=False,
        eval_scenes=[Scene("01", ped_speed=1.5, trigger=25.0)],
        executor="ray",
    )
    assert len(pools) == 1 and isinstance(pools[0], parallel.RayPool) and pools[0].slots == []  # closed
    assert result["stopped"] == "step budget" and result["env_steps"] >= 400
    assert result["episodes"] >= 1 and result["decisions"] > 0 and result["weights_version"] >= 1
    with np.load(out / "buffer.npz", allow_pickle=False) as buffer:  # the learner's buffer, as checkpointed
        assert len(buffer["action"]) == result["decisions"]  # every collected decision went into it
        assert set(buffer["label"]) <= {0, 1, 2}  # each with IS-DESPOT's label from the collector
    assert result["updates"] > 0  # past the warm-up, the learner trained on them
    assert result["validation"] is not None and (out / "last.pt").exists()
    assert ray.is_initialized()


@pytest.mark.slow
def test_navsac_p_collectors_on_ray_deliver_episodes_that_the_learner_takes(tmp_path, local_ray, monkeypatch):
    import hylear_sumo.parallel as parallel
    from hylear_sumo.checkpoint import read_meta
    from hylear_sumo.learning.navsac import NavSACConfig
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.training.run import RunConfig
    from hylear_sumo.training.train_navsac import train_navsac

    pools = []
    make_pool = parallel.make_pool
    monkeypatch.setattr(parallel, "make_pool", lambda *a, **k: pools.append(make_pool(*a, **k)) or pools[-1])
    cfg = NavSACConfig.parse_pairs(["batch_size=8", "buffer_size=3000", "warmup_decisions=20"])
    run = RunConfig(max_env_steps=400, eval_every_s=36000.0, eval_per_scenario=1, checkpoint_every_s=3600.0)
    out = tmp_path / "run"
    scenes = [Scene("01", ped_speed=1.5, trigger=25.0)]
    result = train_navsac(out, run, cfg, progress=False, eval_scenes=scenes, collectors=2, executor="ray")
    assert len(pools) == 1 and isinstance(pools[0], parallel.RayPool) and pools[0].slots == []  # closed
    assert result["stopped"] == "step budget" and result["env_steps"] >= 400
    assert result["episodes"] >= 1 and result["decisions"] > 0 and result["weights_version"] >= 1
    with np.load(out / "buffer.npz", allow_pickle=False) as buffer:  # the learner's buffer, as checkpointed
        assert len(buffer["action"]) == result["decisions"]  # every collected decision went into it
        assert (buffer["label"] == -1).all()  # NavSAC-p's transitions carry no planner's label
    assert result["updates"] > 0  # past the warm-up, the learner trained on them
    assert result["validation"] is not None
    assert read_meta(out / "last.pt", "navsac")["extra_config"] == {"collectors": 2}  # what a resume starts again
    assert ray.is_initialized()
