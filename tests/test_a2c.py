"""A2C-CADRL-p: n-step returns, the losses, the recurrent agent, checkpoints, training and its resume."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch
from training_helpers import bench_rows, children

from hylear_sumo.agents.learned import RecurrentPolicyAgent
from hylear_sumo.checkpoint import load_state, read_meta, save_checkpoint
from hylear_sumo.envs import CTSEnv
from hylear_sumo.learning.a2c import (
    A2C,
    OBSERVATION,
    A2CConfig,
    A2CNet,
    pad_episodes,
    returns_and_advantages,
)
from hylear_sumo.learning.policy import load_policy
from hylear_sumo.observation.encoder import CADRL_PEDESTRIANS, VECTOR_SIZE
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.session import Session
from hylear_sumo.training.train_a2c import worker_segment, worker_setup

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]
SMALL = A2CConfig(
    observation="rgb",
    image_height=36,
    image_width=36,
    image_ego_row=30,
    features=32,
    pedestrian_hidden=8,
    lstm_hidden=16,
)


def test_n_step_returns_and_advantages_match_hand_computed_values():
    # two episodes, padded: [1, 0, 2, -1] (4 steps) and [3, 4] (2 steps); V of s_0..s_T (s_T the final observation)
    rewards = np.array([[1.0, 0.0, 2.0, -1.0], [3.0, 4.0, 0.0, 0.0]])
    values = np.array([[0.5, 0.4, 0.3, 0.2, 0.9], [0.1, 0.2, 1.0, 0.0, 0.0]])
    lengths = np.array([4, 2])
    g, a = returns_and_advantages(rewards, values, lengths, np.array([False, True]), gamma=0.5, n=2)
    # episode 0 truncated: G_t = r_t + 0.5 r_{t+1} + 0.25 V(s_{t+2}), cut at the end and bootstrapped from V(s_4)
    expected0 = [1 + 0 + 0.25 * 0.3, 0 + 0.5 * 2 + 0.25 * 0.2, 2 + 0.5 * -1 + 0.25 * 0.9, -1 + 0.5 * 0.9]
    # episode 1 terminal: nothing after its end
    expected1 = [3 + 0.5 * 4, 4, 0, 0]
    assert g.numpy() == pytest.approx(np.array([expected0, expected1]), abs=1e-6)
    v = np.array([[0.5, 0.4, 0.3, 0.2], [0.1, 0.2, 0, 0]])
    assert a.numpy() == pytest.approx(np.array([expected0, expected1]) - v, abs=1e-6)
    g_term, _ = returns_and_advantages(rewards, values, lengths, np.array([True, True]), gamma=0.5, n=2)
    assert g_term[0].numpy() == pytest.approx([1.075, 1.05, 1.5, -1.0], abs=1e-6)
    g_long, _ = returns_and_advantages(rewards, values, lengths, np.array([True, True]), gamma=0.5, n=10)
    assert g_long[0].numpy() == pytest.approx([1 + 0.5 + -0.125, 0 + 1 - 0.25, 2 - 0.5, -1], abs=1e-6)  # Monte Carlo


def _toy_episodes(rng, n: int, cfg: A2CConfig) -> list[dict]:
    """One-step episodes: a red image wants brake (+1), a grey one accelerate (+1); the wrong action -1."""
    out = []
    h, w, _ = cfg.image.shape
    for i in range(n):
        red = i % 2 == 0
        img = np.full((2, h, w, 3), 110, dtype=np.uint8)
        if red:
            img[:, : h // 2] = (255, 0, 0)
        action = int(rng.integers(3))
        right = 2 if red else 0
        out.append(
            {
                "image": img,
                "vector": np.zeros((2, VECTOR_SIZE), np.float32),
                "pedestrians": np.zeros((2, CADRL_PEDESTRIANS, 6), np.float32),
                "action": np.array([action]),
                "reward": np.array([1.0 if action == right else -1.0], np.float32),
                "terminal": True,
            }
        )
    return out


def test_the_losses_learn_a_toy_batch_whose_answer_is_known():
    uniform = (1 / 3,) * 3
    cfg = A2CConfig(**{**SMALL.to_dict(), "learning_rate": 3e-3, "grad_clip": 5.0, "initial_probabilities": uniform})
    algo = A2C(cfg, seed=0)
    batch = pad_episodes(_toy_episodes(np.random.default_rng(0), 24, cfg))
    for _ in range(80):
        algo.update(batch)
    with torch.no_grad():
        first = {k: torch.from_numpy(batch[k][:2, :1]) for k in OBSERVATION}
        logits, values, _ = algo.net(first["image"], first["vector"], first["pedestrians"])
    assert logits[0, 0].argmax() == 2 and logits[1, 0].argmax() == 0  # red: brake; grey: accelerate
    # the critic: each kind of image's mean reward in the batch (its actions are random)
    r = batch["reward"][:, 0]
    assert float(values[0, 0]) == pytest.approx(r[0::2].mean(), abs=0.15)
    assert float(values[1, 0]) == pytest.approx(r[1::2].mean(), abs=0.15)


def test_the_first_policy_drives_on():
    net = A2CNet(A2CConfig())
    obs = {
        "image": np.zeros(A2CConfig().image.shape, np.uint8),
        "vector": np.zeros(VECTOR_SIZE, np.float32),
        "pedestrians": np.zeros((CADRL_PEDESTRIANS, 6), np.float32),
    }
    logits, _, _ = net.step(obs)
    assert torch.softmax(logits, 0).numpy() == pytest.approx([0.6, 0.25, 0.15], abs=0.05)


def _checkpoint(tmp_path: Path, cfg: A2CConfig | None = None, seed: int = 0) -> Path:
    cfg = cfg or A2CConfig()
    algo = A2C(cfg, seed=seed)
    path = tmp_path / "a2c.pt"
    save_checkpoint(
        path,
        algo.policy_state_dict(),
        {"algorithm": "a2c", "method": "a2c-cadrl-p", "config": cfg.to_dict(), "training_time_s": 7.5},
    )
    return path


def test_checkpoint_round_trip_with_weights_only_loading(tmp_path):
    algo = A2C(SMALL, seed=3)
    batch = pad_episodes(_toy_episodes(np.random.default_rng(1), 8, SMALL))
    algo.update(batch)
    save_checkpoint(tmp_path / "p.pt", algo.policy_state_dict(), {"algorithm": "a2c", "config": SMALL.to_dict()})
    policy = load_policy(tmp_path / "p.pt", "a2c")
    obs = {k: batch[k][0, 0] for k in OBSERVATION}
    assert torch.equal(policy.net.step(obs)[0], algo.net.step(obs)[0])
    save_checkpoint(tmp_path / "last.pt", algo.state_dict(), {"algorithm": "a2c", "config": SMALL.to_dict()})
    again = A2C(SMALL, seed=99)
    again.load_state_dict(load_state(tmp_path / "last.pt"))  # torch.load(weights_only=True)
    assert again.update(batch) == algo.update(batch)
    with pytest.raises(Exception, match="navsac"):  # an A2C checkpoint is not NavSAC's
        load_policy(tmp_path / "p.pt", "navsac")


def test_the_agent_sees_what_the_env_shows_and_its_lstm_starts_afresh_each_episode(tmp_path):
    cfg = A2CConfig()
    policy = load_policy(_checkpoint(tmp_path, cfg, seed=1), "a2c")
    scene = Scene("01", ped_speed=1.5, trigger=25.0)
    agent = RecurrentPolicyAgent("a2c-cadrl-p", policy, "astar", keep_observations=True)
    with Session() as session:
        first = run_episode(scene, agent, session)
        seen = list(agent.observations)
        second = run_episode(scene, agent, session)  # the same agent again: its LSTM state starts at zero
    assert agent.state is not None
    assert np.array_equal(first.trace.action_agent, second.trace.action_agent)
    actions = first.trace.action_agent[1 :: cfg.decision_period]
    # the whole-sequence forward pass (training's) gives the agent's step-by-step greedy actions
    stack = {k: torch.from_numpy(np.stack([o[k] for o in seen]))[None] for k in OBSERVATION}
    logits, _, _ = policy.net(stack["image"], stack["vector"], stack["pedestrians"])
    assert list(logits[0].argmax(1).numpy()) == list(actions)
    # the env shows the same arrays, the pedestrians' CADRL features included
    env = CTSEnv(scenes=[scene], path="astar", observation=OBSERVATION, image=cfg.image, decision_period=5)
    obs, _ = env.reset(seed=0, options={"scene": scene})
    env_obs = [obs]
    for a in actions[:-1]:
        env_obs.append(env.step(int(a))[0])
    env.close()
    assert len(env_obs) == len(seen) > 10
    for e, p in zip(env_obs, seen):
        for k in OBSERVATION:
            assert np.array_equal(e[k], p[k]), k
    peds = np.stack([o["pedestrians"] for o in seen])
    x = peds[peds[:, 0, 5] > 0, 0, 0]
    assert len(x) > 5 and x[0] > 0 and x[-1] < x[0]  # seen ahead of the ego first, then nearer (or passed)


def _segments(worker: dict, scene: Scene, seed: int, decisions: int) -> list[dict]:
    """One whole episode of ``scene`` as segments of ``decisions`` decisions."""
    out = [
        worker_segment(
            worker,
            {
                "new": True,
                "scene": scene,
                "seed": seed,
                "decisions": decisions,
                "weights": None,
                "version": worker["version"],
            },
        )
    ]
    while not out[-1]["ended"]:
        out.append(
            worker_segment(
                worker, {"new": False, "decisions": decisions, "weights": None, "version": worker["version"]}
            )
        )
    return out


def test_segments_continue_their_episode_and_the_lstm_starts_at_zero_each_episode():
    cfg = SMALL
    worker = worker_setup(cfg.to_dict(), "astar")
    worker["version"] = 0  # the worker's own (seeded) weights act: no job carries weights
    torch.manual_seed(5)
    worker["net"] = A2CNet(cfg).eval()
    scene = Scene("01", ped_speed=1.5, trigger=25.0)
    try:
        short = _segments(worker, scene, seed=7, decisions=4)
        long = _segments(worker, scene, seed=7, decisions=9)
    finally:
        worker["env"].close()
    assert len(short) > 3 and all(len(s["action"]) == 4 for s in short[:-1]) and 1 <= len(short[-1]["action"]) <= 4
    # the cut does not change the episode: the same sampled actions, rewards and observations
    for key in ("action", "reward"):
        assert np.array_equal(np.concatenate([s[key] for s in short]), np.concatenate([s[key] for s in long]))
    assert short[-1]["episode_return"] == pytest.approx(float(np.concatenate([s["reward"] for s in short]).sum()))
    timing = ("exec_ms", "exec_ms_p50", "exec_ms_p95")
    assert short[-1]["terminal"] == long[-1]["terminal"]
    assert {k: v for k, v in short[-1]["metrics"].items() if k not in timing} == {
        k: v for k, v in long[-1]["metrics"].items() if k not in timing
    }
    # each segment starts where the last one ended, the LSTM from the state it reached there
    assert not short[0]["h0"].any() and not short[0]["c0"].any()  # zero at the episode's start
    stack = {k: torch.from_numpy(np.concatenate([s[k][:-1] for s in short[:2]]))[None] for k in OBSERVATION}
    with torch.no_grad():
        _, _, (h, c) = worker["net"](stack["image"], stack["vector"], stack["pedestrians"])
    for a, b in zip(short, short[1:]):
        for k in OBSERVATION:
            assert np.array_equal(a[k][-1], b[k][0])
    assert short[2]["h0"] == pytest.approx(h[0, 0].numpy(), abs=1e-5)
    assert short[2]["c0"] == pytest.approx(c[0, 0].numpy(), abs=1e-5) and short[2]["h0"].any()
    assert not long[0]["h0"].any()  # the second episode started afresh
    # an update from the segments' start states runs (the batch carries them)
    batch = pad_episodes(short[:3])
    assert batch["h0"].shape == (3, cfg.lstm_hidden)
    assert np.isfinite(list(A2C(cfg).update(batch).values())).all()


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _wait_for_updates(out: Path, timeout_s: float) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            if json.loads((out / "last.json").read_text()).get("updates", 0) > 0:
                return
        except (OSError, ValueError):
            pass
        time.sleep(0.5)
    pytest.fail(f"no checkpoint with updates within {timeout_s:.0f} s")


@pytest.mark.slow
def test_kill_9_mid_training_leaves_no_worker_and_resume_goes_on(tmp_path):
    out = tmp_path / "run"
    args = CLI + [
        "train",
        "a2c-cadrl-p",
        "--out",
        str(out),
        "--hours",
        "1",
        "--checkpoint-every",
        "0.02",
        "--eval-every",
        "600",
        "--eval-per-scenario",
        "1",
        "--no-progress",
        "--collectors",
        "1",
        "--set",
        "rollout_decisions=8",
        "--set",
        "features=32",
        "--set",
        "lstm_hidden=16",
    ]
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _wait_for_updates(out, 400)  # the pool starts and an episode runs first (minutes on a loaded machine)
        workers = children(proc.pid)
        os.kill(proc.pid, signal.SIGKILL)  # the learner only: its workers must follow it
        proc.wait(timeout=30)
        deadline = time.monotonic() + 20
        while any(_alive(w) for w in workers) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert workers and not any(_alive(w) for w in workers)
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    before = read_meta(out / "last.pt", "a2c")
    res = subprocess.run(
        args + ["--resume", "--max-steps", str(before["env_steps"] + 1)], capture_output=True, text=True, timeout=400
    )
    assert res.returncode == 0, res.stderr[-2000:]
    after = read_meta(out / "last.pt", "a2c")
    assert after["env_steps"] > before["env_steps"] and after["updates"] > before["updates"]
    assert after["training_time_s"] > before["training_time_s"] and after["config"]["lstm_hidden"] == 16
    assert read_meta(out / "best.pt", "a2c")["validation"]["episodes"] == 9
    for name in ("train.csv", "eval.csv", "curve.png"):
        assert (out / name).stat().st_size > 0
    again = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert again.returncode == 2 and "--resume" in again.stderr


@pytest.mark.slow
def test_bench_stores_rows_with_the_checkpoint_hash(tmp_path):
    method = "a2c-cadrl-p"
    weights = _checkpoint(tmp_path)
    digest = read_meta(weights)["checkpoint_hash"]
    rows = bench_rows(f"{method}:checkpoint={weights}", tmp_path / "s.sqlite")
    assert len(rows) == 2
    for name, options, version, status, training in rows:
        assert name == method and status == "ok" and version == digest
        assert json.loads(options)["weights"] == digest and training == 7.5
    bad = subprocess.run(
        CLI
        + [
            "run",
            "--scenario",
            "01",
            "--ped-speed",
            "1",
            "--trigger",
            "10",
            "--agent",
            f"{method}:checkpoint={weights};colour=red",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "Traceback" not in bad.stderr
