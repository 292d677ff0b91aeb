"""NavSAC: the shared observation encoder, the learner, checkpoints, training and the navsac-p method."""

from __future__ import annotations

import functools
import hashlib
import json
import os
import signal
import subprocess
import sys
from dataclasses import dataclass, replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
import torch
from training_helpers import bench_rows, small_training_args, wait_for_checkpoint_with_updates

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE
from hylear_sumo.agents.learned import PolicyAgent
from hylear_sumo.checkpoint import CheckpointError, load_state, read_meta, save_checkpoint
from hylear_sumo.envs import CTSEnv
from hylear_sumo.learning.navsac import NavSAC, NavSACConfig
from hylear_sumo.learning.policy import load_policy
from hylear_sumo.learning.replay import ReplayBuffer
from hylear_sumo.observation.encoder import VECTOR_SIZE
from hylear_sumo.observation.layers import PEDESTRIANS
from hylear_sumo.parallel import Weights
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.session import Session
from hylear_sumo.training.run import RunConfig
from hylear_sumo.training.train_navsac import NavSACCollector, train_navsac

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]


DEFAULT = NavSACConfig()


def _policy_file(tmp_path: Path, cfg: NavSACConfig = DEFAULT, favour: int | None = None, seed: int = 0) -> Path:
    """An untrained NavSAC's acting weights as a checkpoint; ``favour`` biases the policy to one action."""
    algo = NavSAC(cfg, seed=seed)
    if favour is not None:
        with torch.no_grad():
            bias = algo.net.policy.net[-1].bias
            bias.zero_()
            bias[favour] = 20.0
    path = tmp_path / "policy.pt"
    save_checkpoint(
        path,
        algo.policy_state_dict(),
        {"algorithm": "navsac", "method": "navsac-p", "config": cfg.to_dict(), "training_time_s": 12.5},
    )
    return path


def _random_obs(rng, cfg: NavSACConfig) -> dict:
    return {
        "image": rng.integers(0, 256, cfg.image.shape, dtype=np.uint8),
        "vector": rng.random(VECTOR_SIZE).astype(np.float32),
    }


# --- one observation, two users --------------------------------------------------------------------------------
RGB_NAVSAC = NavSACConfig(
    observation="rgb", image_height=48, image_width=48, image_resolution=0.8, image_ego_row=42, image_ped_radius=0.8
)


@pytest.mark.parametrize("cfg", [NavSACConfig(), RGB_NAVSAC], ids=["layers", "rgb"])
def test_encoder_gives_the_env_and_the_policy_agent_identical_arrays(tmp_path, cfg):
    scene = Scene("01", ped_speed=1.5, trigger=25.0)  # the pedestrian crosses in view while the ego drives
    policy = load_policy(_policy_file(tmp_path, cfg, favour=ACCELERATE))
    # deciding at the trained period, as the env's decision_period holds: decisions 5 steps apart
    agent = PolicyAgent("navsac-p", policy, "astar", keep_observations=True, period=cfg.decision_period)
    with Session() as session:
        result = run_episode(scene, agent, session)
    seen = agent.observations
    actions = result.trace.action_agent[1 :: cfg.decision_period]
    assert len(seen) == len(actions) > 10
    env = CTSEnv(scenes=[scene], path="astar", image=cfg.image, decision_period=cfg.decision_period)
    obs, _ = env.reset(seed=0, options={"scene": scene})
    env_obs = [obs]
    for a in actions[:-1]:
        obs, _, terminated, truncated, _ = env.step(a)
        env_obs.append(obs)
    env.close()
    assert len(env_obs) == len(seen)
    for i, (e, p) in enumerate(zip(env_obs, seen)):
        assert np.array_equal(e["image"], p["image"]), f"image differs at decision {i}"
        assert np.array_equal(e["vector"], p["vector"]), f"vector differs at decision {i}"
    # the pictures are not trivial: the pedestrian shows in some, the reward and speed change
    if cfg.image.layers:
        assert any(o["image"][..., PEDESTRIANS].any() for o in seen)
        assert not any(o["vector"][2:].any() for o in seen)  # no previous action
    else:
        assert any((o["image"] == (255, 0, 0)).all(axis=-1).any() for o in seen)
    assert len({float(o["vector"][0]) for o in seen}) > 3 and seen[-1]["vector"][1] > 0.5


def test_env_decision_period_holds_the_action_and_sums_the_reward():
    scene = Scene("01", ped_speed=1.0, trigger=0.0)
    one = CTSEnv(scenes=[scene], observation="vector")
    one.reset(seed=0)
    rewards = [one.step(ACCELERATE)[1] for _ in range(5)]
    speed_one = one.state.ego.speed
    one.close()
    five = CTSEnv(scenes=[scene], observation="vector", decision_period=5)
    five.reset(seed=0)
    _, reward, *_, info = five.step(ACCELERATE)
    assert info["step"] == 5 and five.state.ego.speed == pytest.approx(speed_one)
    assert reward == pytest.approx(sum(rewards))
    five.close()
    with pytest.raises(ValueError, match="decision_period"):
        CTSEnv(scenes=[scene], decision_period=0)
    env = CTSEnv(scenes=[scene], observation="vector")
    env.reset(seed=0)
    for bad in (1.0, 0.5, "1", True, 3, -1, np.array([1])):  # refused, not truncated to an action
        with pytest.raises(ValueError, match="Discrete"):
            env.step(bad)
    env.step(np.int64(1))
    env.close()


# --- the learner ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TaskScene:
    scenario: str
    ped: bool


class SignalTask(gym.Env):
    """One decision per episode: a red half-image means a pedestrian ahead (brake is right), grey means a
    free road (accelerate is right); the right action earns +1, a wrong one -1, and the episode ends."""

    def __init__(self, cfg: NavSACConfig, seed: int = 0) -> None:
        self.cfg = cfg
        self.rng = np.random.default_rng(seed)
        h, w, _ = cfg.image.shape
        self.observation_space = gym.spaces.Dict(
            {
                "image": gym.spaces.Box(0, 255, (h, w, 3), np.uint8),
                "vector": gym.spaces.Box(-2, 2, (VECTOR_SIZE,), np.float32),
            }
        )
        self.action_space = gym.spaces.Discrete(3)

    def obs(self, ped: bool) -> dict:
        img = np.full(self.cfg.image.shape, 110, dtype=np.uint8)
        if ped:
            img[: img.shape[0] // 2] = (255, 0, 0)
        return {"image": img, "vector": np.zeros(VECTOR_SIZE, dtype=np.float32)}

    def reset(self, *, seed=None, options=None):
        scene = (options or {}).get("scene")
        self.ped = scene.ped if scene is not None else bool(self.rng.random() < 0.5)
        return self.obs(self.ped), {}

    def step(self, action):
        right = BRAKE if self.ped else ACCELERATE
        ok = int(action) == right
        metrics = {"crash": not ok and self.ped, "near_miss": False, "goal": ok}
        return self.obs(self.ped), 1.0 if ok else -1.0, True, False, {"metrics": metrics, "step": 1}


def test_a_short_training_run_learns_a_task_whose_answer_is_known(tmp_path):
    uniform = (1 / 3, 1 / 3, 1 / 3)
    cfg = NavSACConfig(
        observation="rgb",  # the task's picture is red or grey
        image_height=36,
        image_width=36,
        image_ego_row=30,
        batch_size=32,
        buffer_size=2000,
        warmup_decisions=100,
        learning_rate=1e-3,
        warmup_probabilities=uniform,
    )
    run = RunConfig(hours=1.0, max_env_steps=700, eval_every_s=3600, checkpoint_every_s=3600)
    scenes = [TaskScene("ped", True), TaskScene("free", False)]
    result = train_navsac(tmp_path, run, cfg, progress=False, make_env=lambda: SignalTask(cfg), eval_scenes=scenes)
    assert result["updates"] >= 500
    policy = load_policy(tmp_path / "best.pt")
    task = SignalTask(cfg)
    assert policy.net.greedy(task.obs(True)) == BRAKE
    assert policy.net.greedy(task.obs(False)) == ACCELERATE
    assert result["validation"]["goal_pct"] == 100.0
    for name in ("train.csv", "eval.csv", "curve.png", "last.pt", "last.json", "buffer.npz"):
        assert (tmp_path / name).stat().st_size > 0
    assert list((tmp_path / "tb").iterdir()), "no TensorBoard event file"


TASK_NAVSAC = NavSACConfig(observation="rgb", image_height=36, image_width=36, image_ego_row=30)


class InterruptedInKernel(SignalTask):
    """A Ctrl-C that lands inside a compiled kernel on the 40th step: numba returns a SystemError whose
    cause is the KeyboardInterrupt ("returned a result with an exception set")."""

    steps = 0

    def step(self, action):
        InterruptedInKernel.steps += 1
        if InterruptedInKernel.steps == 40:
            try:
                raise KeyboardInterrupt
            except KeyboardInterrupt as exc:
                raise SystemError("CPUDispatcher(<function poses>) returned a result with an exception set") from exc
        return super().step(action)


def test_a_signal_inside_a_compiled_kernel_ends_a_training_as_ctrl_c_does(tmp_path):
    from hylear_sumo.errors import interrupt_behind

    inner = KeyboardInterrupt()
    wrapped = SystemError("returned a result with an exception set")
    wrapped.__cause__ = inner
    assert interrupt_behind(inner) is inner and interrupt_behind(wrapped) is inner
    assert interrupt_behind(SystemError("a bug")) is None and interrupt_behind(ValueError()) is None
    cfg = replace(TASK_NAVSAC, batch_size=8, buffer_size=500, warmup_decisions=20)
    run = RunConfig(max_env_steps=10_000, eval_every_s=3600, checkpoint_every_s=3600)
    InterruptedInKernel.steps = 0
    result = train_navsac(
        tmp_path,
        run,
        cfg,
        progress=False,
        make_env=lambda: InterruptedInKernel(cfg),
        eval_scenes=[TaskScene("ped", True)],
    )
    assert result["stopped"] == "interrupted" and 35 <= result["env_steps"] < 40 and (tmp_path / "last.pt").exists()
    with pytest.raises(SystemError, match="a bug"):  # any other SystemError is a bug and stays one

        class Broken(SignalTask):
            def step(self, action):
                raise SystemError("a bug")

        train_navsac(tmp_path / "b", run, cfg, progress=False, make_env=lambda: Broken(cfg), eval_scenes=[])


def test_a_navsac_p_collector_acts_by_its_seed_from_the_warm_up_then_from_pi():
    cfg = replace(TASK_NAVSAC, warmup_decisions=10, warmup_probabilities=(0.0, 0.0, 1.0))
    algo = NavSAC(cfg, seed=0)

    def collector(seed: int, decisions: int, favour: int | None = None) -> NavSACCollector:
        c = NavSACCollector(seed, "train", "astar", cfg.to_dict(), functools.partial(SignalTask, cfg))
        state = algo.policy_state_dict()
        if favour is not None:
            state = {**state, "policy": {**state["policy"]}}
            last = [k for k in state["policy"] if k.endswith("bias")][-1]  # the output layer's
            bias = state["policy"][last] = torch.zeros_like(state["policy"][last])
            bias[favour] = 30.0
        c.load_weights(Weights.of(1, state, env_steps=0, decisions=decisions))
        return c

    def actions(c: NavSACCollector, n: int) -> list[int]:
        return [int(a) for _ in range(n) for a in c.episode().action]

    favouring = collector(0, decisions=4, favour=ACCELERATE)
    # the learner had 4 decisions: 6 more from the warm-up's probabilities (all brake here), then π's
    assert actions(favouring, 16) == [BRAKE] * 6 + [ACCELERATE] * 10
    favouring.load_weights(Weights.of(2, algo.policy_state_dict(), env_steps=0, decisions=0))
    assert favouring.decisions == 0 and favouring.weights_version == 2  # the learner's count again
    same, other = (actions(collector(s, decisions=10), 40) for s in (5, 5)), actions(collector(6, decisions=10), 40)
    first, second = same
    assert first == second and first != other and len(set(first)) > 1  # π sampled with the seed's RNG
    ep = collector(5, decisions=10).episode()
    assert ep.label.tolist() == [-1] and ep.terminal.tolist() == [1.0] and ep.env_steps == 1


def test_navsac_p_with_a_collector_process_trains_on_its_episodes_and_resumes_with_a_fresh_one(
    tmp_path, monkeypatch, capsys
):
    from hylear_sumo.cli.main import main

    cfg = replace(TASK_NAVSAC, batch_size=8, buffer_size=500, warmup_decisions=20)
    run = RunConfig(max_env_steps=60, eval_every_s=3600, checkpoint_every_s=3600)
    scenes = [TaskScene("ped", True), TaskScene("free", False)]
    task = functools.partial(SignalTask, cfg)  # pickles: each collector process builds its own
    given = {"progress": False, "make_env": task, "eval_scenes": scenes}
    result = train_navsac(tmp_path, run, cfg, collectors=1, **given)
    assert result["stopped"] == "step budget" and result["env_steps"] >= 60
    assert result["episodes"] == result["decisions"] == result["env_steps"]  # one decision, one step an episode
    assert result["updates"] > 0 and result["weights_version"] >= 1 and result["validation"]["episodes"] == 2
    with np.load(tmp_path / "buffer.npz", allow_pickle=False) as buffer:
        assert len(buffer["action"]) == result["decisions"] and (buffer["label"] == -1).all()
    meta = read_meta(tmp_path / "last.pt", "navsac")
    assert meta["extra_config"] == {"collectors": 1} and meta["updates"] == result["updates"]
    log = pd.read_csv(tmp_path / "train.csv")
    assert (log["collector_steps_per_s"] > 0).all() and (log["collector_steps_per_cpu_s"] > 0).all()
    more = replace(run, max_env_steps=result["env_steps"] + 30)
    again = train_navsac(
        tmp_path, more, cfg, resume=True, progress=False, make_env=task, eval_scenes=scenes, collectors=1
    )
    assert again["env_steps"] >= result["env_steps"] + 30 and again["updates"] > result["updates"]
    assert again["weights_version"] > result["weights_version"]  # fresh collectors, the resumed weights sent
    with pytest.raises(CheckpointError, match="other hyperparameters"):  # its collector count is the run's
        train_navsac(tmp_path, more, cfg, resume=True, **given)
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    capsys.readouterr()
    assert main(["train", "navsac-p", "--resume", "--out", str(tmp_path), "--collectors", "3", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "hylear-sumo: error: --collectors 3: the run being resumed has 1 (a resumed run keeps its collectors)"
    ]


def _filled_buffer(cfg: NavSACConfig, n: int = 200) -> ReplayBuffer:
    rng = np.random.default_rng(0)
    buf = ReplayBuffer(n, cfg.image.shape, VECTOR_SIZE, seed=5)
    for _ in range(n):
        buf.add(
            _random_obs(rng, cfg),
            int(rng.integers(3)),
            float(rng.normal()),
            _random_obs(rng, cfg),
            bool(rng.random() < 0.1),
        )
    return buf


def test_the_same_seed_gives_the_same_first_updates():
    cfg = NavSACConfig(batch_size=16, buffer_size=200)
    runs = []
    for _ in range(2):
        algo, buf = NavSAC(cfg, seed=3), _filled_buffer(cfg)
        runs.append([algo.update(buf.sample(cfg.batch_size)) for _ in range(3)])
    assert runs[0] == runs[1]
    other, buf = NavSAC(cfg, seed=4), _filled_buffer(cfg)
    assert [other.update(buf.sample(cfg.batch_size)) for _ in range(3)] != runs[0]


def test_save_then_load_gives_the_same_actions(tmp_path):
    cfg = NavSACConfig(batch_size=16, buffer_size=200)
    algo, buf = NavSAC(cfg, seed=1), _filled_buffer(cfg)
    for _ in range(3):
        algo.update(buf.sample(cfg.batch_size))
    save_checkpoint(tmp_path / "p.pt", algo.policy_state_dict(), {"algorithm": "navsac", "config": cfg.to_dict()})
    policy = load_policy(tmp_path / "p.pt")
    rng = np.random.default_rng(2)
    obs = [_random_obs(rng, cfg) for _ in range(20)]
    assert [policy.net.greedy(o) for o in obs] == [algo.act(o, greedy=True) for o in obs]
    # the full training state round-trips too: the next update is the same
    save_checkpoint(tmp_path / "last.pt", algo.state_dict(), {"algorithm": "navsac", "config": cfg.to_dict()})
    again = NavSAC(cfg, seed=99)
    again.load_state_dict(load_state(tmp_path / "last.pt"))
    batch = buf.sample(cfg.batch_size)
    assert again.update(batch) == algo.update(batch)


@pytest.mark.slow
def test_bad_checkpoints_are_refused_with_one_line(tmp_path):
    good = _policy_file(tmp_path)
    data = good.read_bytes()
    cases = {}
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(data[: len(data) // 2])
    truncated.with_suffix(".json").write_text(good.with_suffix(".json").read_text())
    cases["truncated"] = truncated
    nometa = tmp_path / "nometa.pt"
    nometa.write_bytes(data)
    cases["nometa"] = nometa
    foreign = tmp_path / "foreign.pt"
    foreign.write_bytes(b"not a checkpoint")
    foreign.with_suffix(".json").write_text("{broken")
    cases["foreign"] = foreign
    garbage = tmp_path / "garbage.pt"  # metadata that vouches for bytes that are no torch file
    garbage.write_bytes(b"\x00" * 64)
    meta = json.loads(good.with_suffix(".json").read_text())
    meta["weights_sha256"] = hashlib.sha256(b"\x00" * 64).hexdigest()
    garbage.with_suffix(".json").write_text(json.dumps(meta))
    cases["garbage"] = garbage
    small = NavSACConfig(features=64)  # weights of another shape under a side file that claims the default
    (tmp_path / "small").mkdir()
    other = _policy_file(tmp_path / "small", small)
    meta = json.loads(other.with_suffix(".json").read_text())
    meta["config"] = NavSACConfig().to_dict()
    mismatched = tmp_path / "mismatched.pt"
    mismatched.write_bytes(other.read_bytes())
    mismatched.with_suffix(".json").write_text(json.dumps(meta))
    cases["mismatched"] = mismatched
    for name, path in cases.items():
        with pytest.raises(CheckpointError) as err:
            load_policy(path)
        assert str(path.with_suffix("")) in str(err.value) and "\n" not in str(err.value), name
    for argv in (
        [
            "run",
            "--scenario",
            "01",
            "--ped-speed",
            "1",
            "--trigger",
            "10",
            "--agent",
            f"navsac-p:checkpoint={truncated}",
        ],
        ["bench", "--methods", f"navsac-p:checkpoint={mismatched}", "--store", str(tmp_path / "s.sqlite")],
        ["train", "navsac-p", "--resume", "--out", str(tmp_path / "nowhere")],
    ):
        out = subprocess.run(CLI + argv, capture_output=True, text=True, timeout=120)
        assert out.returncode == 2, (argv, out.stderr)
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("hylear-sumo: error:") and "Traceback" not in out.stderr
    assert not (tmp_path / "s.sqlite").exists()


# --- training from the command line ---------------------------------------------------------------------------
@pytest.mark.slow
def test_kill_mid_training_then_resume_goes_on_from_the_checkpoint(tmp_path):
    out = tmp_path / "run"
    args = small_training_args("navsac-p", out, "--set", "warmup_decisions=40")
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        wait_for_checkpoint_with_updates(out, 120)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    before = read_meta(out / "last.pt", "navsac")
    steps = before["env_steps"]
    res = subprocess.run(
        args + ["--resume", "--max-steps", str(steps + 300)], capture_output=True, text=True, timeout=300
    )
    assert res.returncode == 0, res.stderr[-2000:]
    after = read_meta(out / "last.pt", "navsac")
    assert steps < after["env_steps"] <= steps + 300 + 5 * 5  # went on from the checkpoint, not from zero
    assert after["updates"] > before["updates"] and after["training_time_s"] > before["training_time_s"]
    assert after["seed"] == 0 and after["config"]["batch_size"] == 8
    assert (out / "best.pt").exists() and read_meta(out / "best.pt")["validation"]["episodes"] == 9
    again = subprocess.run(args, capture_output=True, text=True, timeout=60)  # not --resume: refused, run kept
    assert again.returncode == 2 and "--resume" in again.stderr


# --- the method in the benchmark --------------------------------------------------------------------------------
@pytest.mark.parametrize("method", ["navsac-p", "hylear"])
@pytest.mark.slow
def test_bench_with_a_learned_method_stores_rows_that_carry_the_checkpoint_hash(tmp_path, method):
    weights = _policy_file(tmp_path, favour=ACCELERATE)
    digest = read_meta(weights)["checkpoint_hash"]
    store = tmp_path / "s.sqlite"
    rows = bench_rows(f"{method}:checkpoint={weights}", store)
    assert len(rows) == 2
    for name, options, version, status, training in rows:
        assert name == method and status == "ok" and version == digest
        assert json.loads(options)["weights"] == digest and training == 12.5
    table = subprocess.run(
        CLI + ["table", "--store", str(store), "--format", "json"], capture_output=True, text=True, timeout=60
    )
    assert table.returncode == 0, table.stderr
    assert digest in table.stdout


@pytest.mark.slow
def test_perf_learner_and_perf_env_run_and_report_side_by_side():
    from hylear_sumo.perf.learner import format_learner, measure_learner

    r = measure_learner(repeats=10, rounds=2)
    assert r["update"]["n"] == 10 and r["decision"]["n"] == 100
    assert 0 < r["decision"]["p50_ms"] < r["update"]["p50_ms"]
    assert "greedy decision" in format_learner(r)
    out = subprocess.run(CLI + ["perf", "env", "--steps", "100", "--json"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "Traceback" not in out.stderr and json.loads(out.stdout)


@pytest.mark.slow
def test_sigterm_ends_a_training_with_a_checkpoint(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen(
        small_training_args("navsac-p", out, "--set", "warmup_decisions=40"),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_for_checkpoint_with_updates(out, 120)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr[-2000:]  # 128 + SIGTERM, after the checkpoint
    assert "interrupted" in stdout and "Traceback" not in stderr
    assert read_meta(out / "last.pt", "navsac")["env_steps"] > 0


def test_recovery_heavy_batches_hold_the_rare_standstill_transitions():
    """``recovery_fraction``: at least that share of a batch starts at a standstill (the ego slower than
    ``recovery_speed``) where uniform batches hold few; 0 keeps the uniform sample."""
    from hylear_sumo.training.train_navsac import recovery_sampler

    cfg = NavSACConfig(batch_size=64, buffer_size=1000, recovery_fraction=0.25)
    buf = ReplayBuffer(1000, cfg.image.shape, VECTOR_SIZE, seed=0)
    image = np.zeros(cfg.image.shape, np.uint8)
    for i in range(1000):  # 2 % of transitions at 0.2 m/s, the rest at 8 m/s
        v = np.zeros(VECTOR_SIZE, np.float32)
        v[1] = (0.2 if i % 50 == 0 else 8.0) / config.SPEED_LIMIT
        buf.add({"image": image, "vector": v}, 0, 0.0, {"image": image, "vector": v}, False)
    sample = recovery_sampler(buf, cfg)
    still = cfg.recovery_speed / config.SPEED_LIMIT
    shares = [np.mean(sample()["vector"][:, 1] < still) for _ in range(50)]
    assert min(shares) >= 0.25
    assert np.mean([np.mean(buf.sample(64)["vector"][:, 1] < still) for _ in range(50)]) < 0.1
    assert recovery_sampler(buf, NavSACConfig(batch_size=64, buffer_size=1000)) is None
    with pytest.raises(ValueError, match="recovery_fraction"):
        NavSACConfig(recovery_fraction=1.0)
