"""A2C-CADRL-p's training loop: whole episodes collected in worker processes with the weights being
updated, then one update of :class:`~hylear_sumo.learning.a2c.A2C` per batch (the algorithm, its
network and its losses are in :mod:`hylear_sumo.learning.a2c`)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from hylear_sumo.learning.a2c import A2C, LOSS_COLUMNS, OBSERVATION, A2CConfig, A2CNet, pad_episodes


# --- collection in worker processes ------------------------------------------------------------------------
def worker_setup(cfg_dict: dict, path: str) -> dict:
    """A worker's state: its env (one libsumo per process) and its copy of the network."""
    from hylear_sumo.envs import CTSEnv

    cfg = A2CConfig.from_dict(cfg_dict)
    env = CTSEnv(split="train", path=path, observation=OBSERVATION, image=cfg.image,
                 decision_period=cfg.decision_period)  # fmt: skip
    return {"cfg": cfg, "env": env, "net": A2CNet(cfg).eval(), "version": None}


def worker_episode(worker: dict, job: dict) -> dict:
    """One whole episode of ``job["scene"]`` with the job's weights: sampled actions (greedy ones with
    ``job["greedy"]``), the LSTM state zero at the start. Returns the arrays of :func:`pad_episodes`,
    the metrics and the time spent."""
    from hylear_sumo.learning.workers import from_numpy

    t0 = time.monotonic()
    if job["version"] != worker["version"]:
        worker["net"].load_state_dict(from_numpy(job["weights"]))
        worker["version"] = job["version"]
    env, net = worker["env"], worker["net"]
    gen = torch.Generator().manual_seed(int(job["seed"]))
    obs, _ = env.reset(seed=int(job["seed"]), options={"scene": job["scene"]})
    seen, actions, rewards, state = [obs], [], [], None
    plan_ms = 0.0
    while True:
        logits, _, state = net.step(obs, state)
        if job["greedy"]:
            action = int(logits.argmax())
        else:
            action = int(torch.multinomial(F.softmax(logits, dim=0), 1, generator=gen))
        obs, reward, terminated, truncated, info = env.step(action)
        plan_ms += env.step_plan_ms
        actions.append(action)
        rewards.append(reward)
        seen.append(obs)
        if terminated or truncated:
            break
    out = {"metrics": info["metrics"], "scenario": job["scene"].scenario, "env_steps": int(info["step"]),
           "terminal": bool(terminated), "return": float(sum(rewards)), "wall_s": time.monotonic() - t0,
           "planner_s": plan_ms / 1e3}  # fmt: skip
    if not job["greedy"]:
        out.update({k: np.stack([o[k] for o in seen]) for k in OBSERVATION})
        out.update(action=np.asarray(actions, dtype=np.int64), reward=np.asarray(rewards, dtype=np.float32))
    return out


def train_a2c(out: str | Path, run, cfg: A2CConfig | None = None, *, resume: bool = False, progress: bool = True,
              eval_scenes=None) -> dict:  # fmt: skip
    """Train (or resume) A2C-CADRL-p in folder ``out``; returns the final counters and validation."""
    cfg = cfg if cfg is not None else A2CConfig()
    from hylear_sumo.learning.train import TrainingRun, summarise, validation_scenes
    from hylear_sumo.learning.workers import EpisodePool, to_numpy
    from hylear_sumo.scenarios.scenes import split_scenes

    algo = A2C(cfg, seed=run.seed)
    tr = TrainingRun(out, run, cfg, algorithm="a2c", resume=resume, progress=progress, algo=algo, buffer=None,
                     loss_columns=LOSS_COLUMNS)  # fmt: skip
    c = tr.counters
    scenes = split_scenes(run.split)
    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)
    pool = EpisodePool(cfg.collectors, worker_setup, (cfg.to_dict(), run.path))

    def jobs(scene_list, greedy: bool, first_seed: int) -> list[dict]:
        weights = to_numpy(algo.policy_state_dict()["net"])
        return [{"scene": s, "seed": first_seed + i, "greedy": greedy, "weights": weights, "version": algo.updates}
                for i, s in enumerate(scene_list)]  # fmt: skip

    def validate() -> None:
        t0 = time.monotonic()
        results = pool.map(worker_episode, jobs(eval_scenes, True, 10**9))
        tr.record_validation(summarise([(r["scenario"], r["metrics"]) for r in results]), time.monotonic() - t0)

    wall = planner = 0.0
    try:
        while not tr.done():
            t0 = time.monotonic()
            drawn = [scenes[int(tr.rng.integers(len(scenes)))] for _ in range(cfg.episodes_per_update)]
            episodes = pool.map(worker_episode, jobs(drawn, False, run.seed * 1_000_003 + c["episodes"]))
            c["time_env_s"] += time.monotonic() - t0
            for e in episodes:
                c["env_steps"] += e["env_steps"]
                c["decisions"] += len(e["action"])
                tr.episode_ended(e["return"], e["metrics"]["crash"], e["metrics"]["goal"])
                wall += e["wall_s"]
                planner += e["planner_s"]
            tr.update(1, lambda episodes=episodes: pad_episodes(episodes))
            extra = {"episode_len": round(float(np.mean([len(e["action"]) for e in episodes])), 1),
                     "collector_planner_share": round(planner / max(wall, 1e-9), 3)}  # fmt: skip
            tr.periodic(validate, extra)
    except KeyboardInterrupt:
        tr.stop_reason = "interrupted"
    try:
        result = tr.finish(validate)
    finally:
        pool.close()
    return result
