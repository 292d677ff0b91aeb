"""HyLEAP: node features, the learned bounds in the search, the untrained agent, the learner, checkpoints."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import torch
from training_helpers import bench_rows

from hylear_sumo.actions import ACCELERATE, BRAKE, MAINTAIN
from hylear_sumo.agents import make_agent
from hylear_sumo.agents.hyleap import HyLEAPAgent
from hylear_sumo.checkpoint import read_meta, save_checkpoint
from hylear_sumo.geometry import Polyline
from hylear_sumo.learning.hyleap import (
    HyLEAP,
    HyLEAPConfig,
    HyLEAPNet,
    NodeHeadMLP,
    discounted_returns,
)
from hylear_sumo.learning.policy import load_policy
from hylear_sumo.observation.encoder import VECTOR_SIZE
from hylear_sumo.planning.paths import PATH_SOURCES
from hylear_sumo.pomdp.despot import Despot, DespotParams, OpenLoopLowerBound
from hylear_sumo.pomdp.learned import (
    EGO_FEATURES,
    N_FEATURES,
    LearnedLowerBound,
    LearnedUpperBound,
    NodeEvaluator,
    learned_bounds,
    node_features,
)
from hylear_sumo.pomdp.model import ModelParams, SpeedModel, rows_for
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.training.train_hyleap import pad, play_episode

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]
FAST = {"K": 30, "trials": 4}
PATH = "astar" if "astar" in PATH_SOURCES else "lane"
STRAIGHT = Polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def _head(
    value_on_prev: int | None = None, value: float = 0.3, constant: float = 0.0, logits=(0.0, 0.0, 0.0)
) -> NodeHeadMLP:
    """A node head with a known output: ``value`` where the row's previous action is ``value_on_prev``
    (plus ``constant`` everywhere), and fixed ``logits``."""
    hidden = 4
    w1f = np.zeros((hidden, N_FEATURES))
    if value_on_prev is not None:
        w1f[0, 3 + value_on_prev] = 1.0  # the one-hot of the previous action
    b1 = np.array([0.0, 1.0, 0.0, 0.0])  # unit 1 is always 1
    w3 = np.zeros((4, hidden))
    w3[0, 0], w3[0, 1] = value, constant
    w3[1:, 1] = logits
    return NodeHeadMLP(w1f, np.zeros((hidden, 2)), b1, np.eye(hidden), np.zeros(hidden), w3, np.zeros(4))


def _model(depth: int, v0: float = 8.0, k: int = 10, seed: int = 0) -> SpeedModel:
    params = ModelParams(depth=depth, action_failure=0.0)
    return SpeedModel(
        params, STRAIGHT, 0.0, d_goal=200.0, route_length=200.0, n_scenarios=k, rng=np.random.default_rng(seed)
    )


# --- node features -------------------------------------------------------------------------------------------
def test_node_features_put_a_pedestrian_in_the_egos_frame():
    model = _model(4, k=2)
    model.set_pedestrians(np.full((2, 1), 10.0), np.full((2, 1), 2.0), np.full((2, 1), math.pi / 2), np.ones((2, 1)))
    rows = rows_for(2, 0.0, 5.0, BRAKE)
    f = node_features(model, rows, 0)
    assert f.shape == (2, N_FEATURES) and f.dtype == np.float32
    assert f[0, 0] == pytest.approx(5.0 / 13.89) and f[0, 3 + BRAKE] == 1.0 and f[0, 3 + ACCELERATE] == 0.0
    x = EGO_FEATURES
    assert f[0, x : x + 5] == pytest.approx([10 / 20, 2 / 20, -5 / 13.89, 1 / 13.89, 1.0], abs=1e-3)  # centre ~ 1 m fwd
    assert f[0, x + 5 :].max() == 0.0  # no second pedestrian, no vehicle
    observed = node_features(model, rows, 0, ped_velocity=np.array([[0.0, 0.0]]))
    assert observed[0, x + 3] == 0.0
    later = node_features(model, rows, 2)  # two steps (0.5 s) on, the scenario's pedestrian has walked 0.5 m left
    assert later[0, x + 1] == pytest.approx(f[0, x + 1] + 0.5 / 20, abs=0.2 / 20)


# --- the learned bounds in the search --------------------------------------------------------------------------
@pytest.mark.parametrize("favoured", [MAINTAIN, BRAKE])
def test_a_network_that_values_one_action_makes_the_search_choose_it(favoured):
    """At the horizon a node's value is the head's: a head that values the nodes reached by one action
    (0.3 where the previous action is it, 0 elsewhere) makes the search take that action; the default
    bounds (the optimistic time to goal) accelerate on the free road."""
    model = _model(depth=1)
    rows = rows_for(10, 0.0, 8.0, ACCELERATE)
    w = np.ones(10)
    params = DespotParams(scenarios=10, depth=1, max_trials=1)
    assert Despot(params).search(model, rows, w).action == ACCELERATE
    head = _head(value_on_prev=favoured)
    lower, upper = learned_bounds(head, rollout_steps=2)
    despot = Despot(params, lower=lower, upper=upper)
    result = despot.search(model, rows, w)
    assert result.action == favoured
    assert result.action_lower[favoured] == pytest.approx(max(result.action_lower))
    assert result.action_lower[favoured] - result.action_lower[ACCELERATE] == pytest.approx(0.98 * 0.3, abs=0.01)


def _braking_rollout(model, rows, steps: int, depth: int):
    """By hand: ``steps`` braking model steps from ``rows`` at ``depth``: (rewards, discount, end rows)."""
    total, disc, cur = np.zeros(len(rows)), 1.0, rows
    for j in range(steps):
        res = model.step(cur, np.full(len(rows), BRAKE), depth + j)
        assert not res.terminal.any()
        total += disc * res.reward
        disc *= model.gamma
        cur = res.rows
    return total, disc, cur


def test_the_learned_rollout_follows_the_heads_policy_and_ends_with_its_value():
    model = _model(depth=8)
    rows = rows_for(10, 0.0, 8.0, ACCELERATE)
    head = _head(constant=0.2, logits=(0.0, 0.0, 5.0))  # always brake; value 0.2
    upper = LearnedUpperBound(NodeEvaluator(head))
    got = LearnedLowerBound(upper, rollout_steps=3, profiles=False, leaf="value").value(model, rows, 2)
    total, disc, cur = _braking_rollout(model, rows, 3, 2)  # three braking steps, then the learned value
    expected = total + disc * np.minimum(0.2, model.optimistic_value(cur.s, cur.v))
    assert got.shape == (10, 1) and got[:, 0] == pytest.approx(expected)
    both = LearnedLowerBound(upper, rollout_steps=3, profiles=True, leaf="value").value(model, rows, 2)
    assert both.shape == (10, 7) and both[:, -1] == pytest.approx(expected)  # 6 open-loop profiles + the rollout


def test_by_default_the_open_loop_profiles_take_over_after_the_learned_rollout():
    """The default lower bound stays the value of policies: the learned policy for rollout_steps, then
    each open-loop profile; an optimistic head value (here 5, cut to the time-to-goal value) never
    enters it."""
    model = _model(depth=8)
    rows = rows_for(10, 0.0, 8.0, ACCELERATE)
    upper = LearnedUpperBound(NodeEvaluator(_head(constant=5.0, logits=(0.0, 0.0, 5.0))))
    got = LearnedLowerBound(upper, rollout_steps=3, profiles=True).value(model, rows, 2)
    total, disc, cur = _braking_rollout(model, rows, 3, 2)
    tails = OpenLoopLowerBound().value(model, cur, 5)  # (10, 6) from where the rollout ended
    assert got.shape == (10, 12)
    assert got[:, :6] == pytest.approx(OpenLoopLowerBound().value(model, rows, 2))
    assert got[:, 6:] == pytest.approx(total[:, None] + disc * tails)
    with pytest.raises(ValueError, match="rollout leaf"):
        LearnedLowerBound(upper, rollout_steps=3, leaf="guess")


def test_an_upper_bound_below_the_lower_bound_is_repaired():
    """A learned value is no bound: below the node's lower bound the search lifts it to the lower bound
    (u ≥ l at every node), above the optimistic value it is cut to it (counted in clipped_share)."""
    model = _model(depth=4)
    rows = rows_for(10, 0.0, 8.0, ACCELERATE)
    low = LearnedUpperBound(NodeEvaluator(_head(constant=-5.0)))
    assert low.value(model, rows, 0) == pytest.approx(-5.0)
    despot = Despot(DespotParams(scenarios=10, depth=4, max_trials=3), upper=low)
    lo, up = despot._bounds(model, rows, 1)
    assert (up >= lo.max(axis=1) - 1e-12).all()
    r = despot.search(model, rows, np.ones(10))
    assert r.root_upper >= r.root_lower - 1e-12
    assert all(u >= lw - 1e-12 for u, lw in zip(r.action_upper, r.action_lower))
    high = LearnedUpperBound(NodeEvaluator(_head(constant=5.0)))
    assert high.value(model, rows, 0) == pytest.approx(model.optimistic_value(rows.s, rows.v))
    assert high.clipped_share == 1.0 and low.clipped_share == 0.0


# --- the agent --------------------------------------------------------------------------------------------------
def test_untrained_hyleap_is_is_despot_p_and_records_what_it_learns_from(session):
    scene = Scene("01", ped_speed=1.5, trigger=25.0)
    ref = run_episode(scene, make_agent("is-despot-p", path=PATH, **FAST), session)
    agent = HyLEAPAgent(HyLEAPConfig(), None, PATH, FAST, record=True)
    trace, metrics, final = play_episode(agent, session, scene)
    assert trace.action_agent == ref.trace.action_agent and trace.ego == ref.trace.ego
    assert metrics["goal"]
    samples = agent.finish(final.observed())
    n = len(trace.action_agent[1::5])
    assert len(samples["value_target"]) == n and samples["features"].shape == (n, N_FEATURES)
    assert samples["value_target"] == pytest.approx(discounted_returns(samples["reward"], 0.98), abs=1e-6)
    assert samples["reward"][-1] > 0.9  # the goal's reward, paid by the last step
    assert samples["policy_target"].sum(axis=1) == pytest.approx(1.0)
    searched = samples["searched"]
    assert 0 < searched.sum() < n  # searched near the pedestrian, skipped on the free road
    assert (samples["policy_target"][~searched].max(axis=1) == 1.0).all()


# --- the learner -------------------------------------------------------------------------------------------------
def _toy_batch(cfg: HyLEAPConfig, rng, episodes: int = 6, steps: int = 5) -> dict:
    """Episodes whose value target is the first feature and whose policy target is brake where the second
    feature is positive, accelerate elsewhere."""
    eps = []
    for _ in range(episodes):
        f = rng.normal(size=(steps, N_FEATURES)).astype(np.float32)
        pi = np.zeros((steps, 3), np.float32)
        pi[np.arange(steps), np.where(f[:, 1] > 0, BRAKE, ACCELERATE)] = 1.0
        eps.append(
            {
                "image": rng.integers(0, 255, (steps, *cfg.image.shape), dtype=np.uint8),
                "vector": np.zeros((steps, VECTOR_SIZE), np.float32),
                "features": f,
                "value_target": 0.5 * f[:, 0],
                "policy_target": pi,
            }
        )
    return pad(eps)


def test_the_losses_decrease_on_a_toy_batch():
    cfg = HyLEAPConfig(
        image_height=36, image_width=36, image_ego_row=30, features=32, context_size=16, learning_rate=3e-3
    )
    algo = HyLEAP(cfg, seed=0)
    batch = _toy_batch(cfg, np.random.default_rng(0))
    first = algo.update(batch)
    for _ in range(60):
        last = algo.update(batch)
    assert last["value_loss"] < 0.3 * first["value_loss"] and last["policy_kl"] < 0.5 * first["policy_kl"]


def test_checkpoint_round_trip_with_weights_only_loading(tmp_path):
    cfg = HyLEAPConfig(features=64, context_size=32)
    algo = HyLEAP(cfg, seed=2)
    algo.update(_toy_batch(cfg, np.random.default_rng(1), episodes=2))
    path = tmp_path / "h.pt"
    save_checkpoint(path, algo.policy_state_dict(), {"algorithm": "hyleap", "config": cfg.to_dict()})
    policy = load_policy(path, "hyleap")  # torch.load(weights_only=True)
    obs = {"image": np.zeros(cfg.image.shape, np.uint8), "vector": np.ones(VECTOR_SIZE, np.float32)}
    ctx, _ = policy.net.context_step(obs)
    assert ctx == pytest.approx(algo.net.context_step(obs)[0])
    mine, theirs = policy.net.node_head(), algo.net.node_head()
    mine.set_context(ctx)
    theirs.set_context(ctx)
    x = np.random.default_rng(3).normal(size=(7, N_FEATURES)).astype(np.float32)
    assert mine.evaluate(x)[0] == pytest.approx(theirs.evaluate(x)[0], abs=1e-5)
    # the numpy head is the torch head
    with torch.no_grad():
        v, logits = algo.net.head(torch.from_numpy(np.tile(ctx, (7, 1))), torch.from_numpy(x))
    assert mine.evaluate(x)[0] == pytest.approx(v.numpy(), abs=1e-5)
    assert mine.evaluate(x)[1] == pytest.approx(logits.numpy(), abs=1e-5)


@pytest.mark.slow
def test_bench_with_hyleap_stores_rows_with_the_checkpoint_hash(tmp_path):
    cfg = HyLEAPConfig()
    weights = tmp_path / "hyleap.pt"
    meta = {"algorithm": "hyleap", "method": "hyleap", "config": cfg.to_dict(), "training_time_s": 7.5}
    save_checkpoint(weights, HyLEAP(cfg).policy_state_dict(), meta)
    digest = read_meta(weights)["checkpoint_hash"]
    rows = bench_rows(f"hyleap:checkpoint={weights};K=30", tmp_path / "s.sqlite")
    assert len(rows) == 2
    for name, options, version, status, training in rows:
        assert name == "hyleap" and status == "ok" and version == digest
        assert json.loads(options)["weights"] == digest and training == 7.5
    for bad in (f"hyleap:checkpoint={weights};colour=red", "hyleap:checkpoint=/nowhere.pt"):
        res = subprocess.run(
            CLI + ["run", "--scenario", "01", "--ped-speed", "1", "--trigger", "10", "--agent", bad],
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr


@pytest.mark.slow
def test_a_tiny_training_runs_two_rounds_and_plans_with_its_network(tmp_path):
    from hylear_sumo.training.run import RunConfig
    from hylear_sumo.training.train_hyleap import train_hyleap

    cfg = HyLEAPConfig(
        rounds=2,
        episodes_per_round=2,
        updates_per_round=3,
        batch_episodes=1,
        collectors=1,
        features=32,
        context_size=16,
    )
    run = RunConfig(method="hyleap", path="astar", hours=1.0, checkpoint_every_s=5.0)
    result = train_hyleap(tmp_path, run, cfg, progress=False, eval_scenes=[Scene("01", ped_speed=1.5, trigger=25.0)])
    assert result["stopped"] == "rounds done" and result["rounds_done"] == 2 and result["updates"] == 6
    assert result["episodes"] == 4 and result["validation"]["episodes"] == 1
    assert len(list((tmp_path / "data").glob("chunk-*.npz"))) >= 2
    assert isinstance(load_policy(tmp_path / "best.pt", "hyleap").net, HyLEAPNet)
    for name in ("train.csv", "eval.csv", "curve.png", "last.pt"):
        assert (tmp_path / name).stat().st_size > 0
