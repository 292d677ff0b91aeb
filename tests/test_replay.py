"""Replays: a stored trace with the hybrid planner's candidates, and a re-simulated episode."""

from __future__ import annotations

import pytest
from PIL import Image

from hylear_sumo.runner.batch import BatchConfig, run_batch
from hylear_sumo.runner.methods import parse_methods
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.viz.replay import _candidate_rows, episode_trace, replay_episode


def _batch(tmp_path, methods, scenes, traces):
    store = tmp_path / "r.sqlite"
    cfg = BatchConfig(
        methods=parse_methods(methods), scenes=scenes, store=store, workers=1, traces=traces, command="test"
    )
    assert run_batch(cfg, progress=False).errors == 0
    return store


@pytest.mark.slow
def test_replay_of_a_stored_hybrid_trace_draws_its_candidate_paths(tmp_path):
    store = _batch(tmp_path, "ttc:path=hybrid", [Scene("12", car_speed_kmh=20.0)], traces=True)
    row, trace, info = episode_trace(store, 1)
    assert info["source"] == "stored trace" and row["goal"] == 1
    candidates = _candidate_rows(trace)
    assert len(candidates) == len(trace) and max(len(c) for c in candidates) == 3
    assert all(len(c["points"]) >= 2 for c in candidates[-1])
    assert trace["path_x"].notna().any() and trace["rule"].notna().any()
    out = tmp_path / "ep.png"
    replay_episode(store, 1, out, frames=4)
    assert Image.open(out).size[0] > 800


@pytest.mark.slow
def test_replay_without_a_trace_re_simulates_the_same_outcome(tmp_path):
    store = _batch(tmp_path, "constant", [Scene("01", ped_speed=2.0, trigger=40.0)], traces=False)
    out = tmp_path / "ep.gif"
    info = replay_episode(store, 1, out, fps=2)
    assert info["source"] == "re-simulated" and info["mismatch"] is None
    gif = Image.open(out)
    assert gif.n_frames == info["frames"] and gif.n_frames > 5
