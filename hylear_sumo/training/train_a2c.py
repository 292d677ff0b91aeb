"""A2C-CADRL-p's training loop: every worker process drives its own episode and hands over segments of
it with the weights being updated, one update of :class:`~hylear_sumo.learning.a2c.A2C` per round over
every worker's segment (or, with ``rollout_decisions = 0``, whole episodes); the algorithm, its network
and its losses are in :mod:`hylear_sumo.learning.a2c`.

A validation episode resets the worker's simulation, so the training episodes in progress are dropped
then (their segments have already been learned from; they do not count as episodes)."""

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
    env = CTSEnv(
        split="train", path=path, observation=OBSERVATION, image=cfg.image, decision_period=cfg.decision_period
    )
    return {"cfg": cfg, "env": env, "net": A2CNet(cfg).eval(), "version": None, "episode": None}


def load_weights(worker: dict, weights) -> None:
    """The pool's weights (:class:`~hylear_sumo.parallel.Weights`) into the worker's network."""
    worker["net"].load_state_dict(weights.state_dict())
    worker["version"] = weights.version


def _drive(env, net, obs: dict, state, gen: torch.Generator | None, decisions: int | None = None) -> dict:
    """Decisions from ``obs`` and LSTM ``state`` until the episode ends or after ``decisions`` of them:
    actions sampled with ``gen``, greedy without. Returns the observations seen (``obs`` first), the
    actions and rewards, the LSTM state after them, whether the episode terminated or ended (terminated
    or truncated), the last step's ``info`` and the planner's time."""
    seen, actions, rewards, plan_ms = [obs], [], [], 0.0
    while decisions is None or len(actions) < decisions:
        logits, _, state = net.step(obs, state)
        if gen is None:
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
    return {
        "seen": seen,
        "action": actions,
        "reward": rewards,
        "state": state,
        "terminal": bool(terminated),
        "ended": bool(terminated or truncated),
        "info": info,
        "planner_s": plan_ms / 1e3,
    }


def worker_segment(worker: dict, job: dict) -> dict:
    """The next ``job["decisions"]`` decisions (sampled actions, with the weights the pool published last)
    of the worker's episode, fewer where it
    ends; with ``job["new"]`` a new episode of ``job["scene"]`` first, its LSTM state zero. Returns the
    arrays of :func:`pad_episodes` with the LSTM state at the segment's start (``h0``, ``c0``), and the
    episode's metrics and return where it ended."""
    t0 = time.monotonic()
    env, net = worker["env"], worker["net"]
    if job["new"]:
        obs, _ = env.reset(seed=int(job["seed"]), options={"scene": job["scene"]})
        zeros = torch.zeros(1, 1, worker["cfg"].lstm_hidden)
        worker["episode"] = {
            "obs": obs,
            "state": (zeros, zeros.clone()),
            "return": 0.0,
            "step": 0,
            "scenario": job["scene"].scenario,
            "gen": torch.Generator().manual_seed(int(job["seed"])),
        }
    episode = worker["episode"]
    if episode is None:
        raise RuntimeError("worker_segment: no episode in progress (a validation ended it); send new=True")
    obs, state = episode["obs"], episode["state"]
    h0, c0 = state[0][0, 0].numpy().copy(), state[1][0, 0].numpy().copy()
    d = _drive(env, net, obs, state, episode["gen"], job["decisions"])
    step = int(d["info"]["step"])
    out = {
        **{k: np.stack([o[k] for o in d["seen"]]) for k in OBSERVATION},
        "h0": h0,
        "c0": c0,
        "action": np.asarray(d["action"], dtype=np.int64),
        "reward": np.asarray(d["reward"], dtype=np.float32),
        "terminal": d["terminal"],
        "ended": d["ended"],
        "env_steps": step - episode["step"],
        "wall_s": time.monotonic() - t0,
        "planner_s": d["planner_s"],
        "scenario": episode["scenario"],
    }
    episode.update(obs=d["seen"][-1], state=d["state"], step=step)
    episode["return"] += float(sum(d["reward"]))
    if d["ended"]:
        out.update(metrics=d["info"]["metrics"], episode_return=episode["return"])
        worker["episode"] = None
    return out


def worker_episode(worker: dict, job: dict) -> dict:
    """One whole episode of ``job["scene"]`` with the published weights: sampled actions (greedy ones with
    ``job["greedy"]``), the LSTM state zero at the start. Returns the arrays of :func:`pad_episodes`,
    the metrics and the time spent."""
    t0 = time.monotonic()
    worker["episode"] = None  # the reset below ends any training episode in progress
    env, net = worker["env"], worker["net"]
    gen = torch.Generator().manual_seed(int(job["seed"]))
    obs, _ = env.reset(seed=int(job["seed"]), options={"scene": job["scene"]})
    d = _drive(env, net, obs, None, None if job["greedy"] else gen)
    out = {
        "metrics": d["info"]["metrics"],
        "scenario": job["scene"].scenario,
        "env_steps": int(d["info"]["step"]),
        "terminal": d["terminal"],
        "return": float(sum(d["reward"])),
        "wall_s": time.monotonic() - t0,
        "planner_s": d["planner_s"],
    }
    if not job["greedy"]:
        out.update({k: np.stack([o[k] for o in d["seen"]]) for k in OBSERVATION})
        out.update(action=np.asarray(d["action"], dtype=np.int64), reward=np.asarray(d["reward"], dtype=np.float32))
    return out


def train_a2c(
    out: str | Path,
    run,
    cfg: A2CConfig | None = None,
    *,
    resume: bool = False,
    progress: bool = True,
    eval_scenes=None,
    executor: str = "local",
    address: str | None = None,
) -> dict:
    """Train (or resume) A2C-CADRL-p in folder ``out``; returns the final counters and validation.
    ``executor``: where the collectors run, ``local`` processes or ``ray`` actors on the Ray cluster at
    ``address`` (:func:`~hylear_sumo.parallel.make_pool`)."""
    cfg = cfg if cfg is not None else A2CConfig()
    from hylear_sumo.parallel import Weights, WorkerSettings, make_pool
    from hylear_sumo.scenarios.scenes import split_scenes
    from hylear_sumo.sim.logs import default_log_file
    from hylear_sumo.training.run import TrainingRun, summarise, validation_scenes

    algo = A2C(cfg, seed=run.seed)
    tr = TrainingRun(
        out,
        run,
        cfg,
        algorithm="a2c",
        resume=resume,
        progress=progress,
        algo=algo,
        buffer=None,
        loss_columns=LOSS_COLUMNS,
    )
    c = tr.counters
    scenes = split_scenes(run.split)
    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)
    settings = WorkerSettings(log_file=str(default_log_file()), torch_threads=1)
    pool = make_pool(
        executor,
        cfg.collectors,
        worker_setup,
        (cfg.to_dict(), run.path),
        address=address,
        settings=settings,
        load_weights=load_weights,
        name="a2c-collector",
    )

    def publish() -> None:
        """The weights being updated, to every collector before its next job (once per update)."""
        if pool.weights is None or pool.weights.version != algo.updates:
            pool.publish(Weights.of(algo.updates, algo.policy_state_dict()["net"]))

    def on_all(fn, jobs: list[dict]) -> list:
        """``jobs`` spread over the collectors in turn (a segment goes to the worker whose episode it
        continues); the answers in the jobs' order."""
        publish()
        handles = [pool.submit(fn, job, worker=i % cfg.collectors) for i, job in enumerate(jobs)]
        return [h.result() for h in handles]

    live = [False] * cfg.collectors  # does collector w have an episode in progress?

    def validate() -> None:
        t0 = time.monotonic()
        results = on_all(
            worker_episode, [{"scene": s, "seed": 10**9 + i, "greedy": True} for i, s in enumerate(eval_scenes)]
        )
        live[:] = [False] * cfg.collectors
        tr.record_validation(summarise([(r["scenario"], r["metrics"]) for r in results]), time.monotonic() - t0)

    def draw() -> object:
        return scenes[int(tr.rng.integers(len(scenes)))]

    def segment_round() -> list[dict]:
        """One segment of every collector's episode (a new episode where the last one ended)."""
        jobs = []
        for i in range(cfg.collectors):
            job = {"decisions": cfg.rollout_decisions, "new": not live[i]}
            if not live[i]:
                job.update(scene=draw(), seed=run.seed * 1_000_003 + c["updates"] * cfg.collectors + i)
            jobs.append(job)
        segments = on_all(worker_segment, jobs)  # job i to collector i
        for i, seg in enumerate(segments):
            live[i] = not seg["ended"]
            if seg["ended"]:
                tr.episode_ended(seg["episode_return"], seg["metrics"]["crash"], seg["metrics"]["goal"])
        return segments

    def episode_round() -> list[dict]:
        """``episodes_per_update`` whole episodes (the first design)."""
        first, n = run.seed * 1_000_003 + c["episodes"], cfg.episodes_per_update
        episodes = on_all(worker_episode, [{"scene": draw(), "seed": first + i, "greedy": False} for i in range(n)])
        for e in episodes:
            tr.episode_ended(e["return"], e["metrics"]["crash"], e["metrics"]["goal"])
        return episodes

    wall = planner = 0.0
    with tr.until_interrupted():
        while not tr.done():
            t0 = time.monotonic()
            batch = segment_round() if cfg.rollout_decisions > 0 else episode_round()
            c["time_env_s"] += time.monotonic() - t0
            for e in batch:
                c["env_steps"] += e["env_steps"]
                c["decisions"] += len(e["action"])
                wall += e["wall_s"]
                planner += e["planner_s"]
            tr.update(1, lambda batch=batch: pad_episodes(batch))
            extra = {
                "segment_len": round(float(np.mean([len(e["action"]) for e in batch])), 1),
                "collector_planner_share": round(planner / max(wall, 1e-9), 3),
            }
            tr.periodic(validate, extra)
    try:
        result = tr.finish(validate)
    finally:
        pool.close()
    return result
