"""Training NavSAC on the benchmark (``hylear-sumo train navsac-p``): the loop; the run's folder,
logs, validation and checkpoints are :class:`~hylear_sumo.training.run.TrainingRun`'s.

:func:`train_navsac` runs on the train split (every scenario), the ego steering along the single
hybrid A* path (path source ``astar``).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from hylear_sumo.learning.navsac import NavSAC, NavSACConfig
from hylear_sumo.learning.replay import ReplayBuffer
from hylear_sumo.observation.encoder import VECTOR_SIZE
from hylear_sumo.training.run import DEFAULT_RUN, RunConfig, TrainingRun, make_cts_env, validation_scenes

DEFAULT_NAVSAC = NavSACConfig()
#: the losses' columns of train.csv (NaN before the first update), as NavSAC.update returns them
LOSS_COLUMNS = ("q_loss", "v_loss", "policy_loss", "imitation_loss", "alpha", "entropy", "q_mean")


def navsac_run(
    out: str | Path,
    run: RunConfig,
    cfg: NavSACConfig,
    *,
    resume: bool,
    progress: bool,
    extra_config: dict | None = None,
) -> TrainingRun:
    """A :class:`TrainingRun` of a NavSAC learner with its replay buffer (NavSAC-p's and HyLEAR's)."""
    algo = NavSAC(cfg, seed=run.seed)
    buffer = ReplayBuffer(cfg.buffer_size, cfg.image.shape, VECTOR_SIZE, seed=run.seed)
    return TrainingRun(
        out,
        run,
        cfg,
        algorithm="navsac",
        resume=resume,
        progress=progress,
        algo=algo,
        buffer=buffer,
        loss_columns=LOSS_COLUMNS,
        extra_config=extra_config,
    )


def train_navsac(
    out: str | Path,
    run: RunConfig = DEFAULT_RUN,
    cfg: NavSACConfig = DEFAULT_NAVSAC,
    *,
    resume: bool = False,
    progress: bool = True,
    make_env: Callable[[], object] | None = None,
    eval_scenes: Sequence | None = None,
) -> dict:
    """Train (or resume) a NavSAC run in folder ``out``; returns the final counters and validation.

    ``make_env`` and ``eval_scenes`` replace the benchmark's env and validation scenes (tests use a
    small task); an env must follow the Gymnasium API, return ``info["metrics"]`` with crash,
    near_miss and goal at an episode's end, and accept ``reset(options={"scene": s})``.
    """
    tr = navsac_run(out, run, cfg, resume=resume, progress=progress)
    c, algo, buffer = tr.counters, tr.algo, tr.buffer
    env = make_env() if make_env is not None else make_cts_env(run, cfg)
    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)

    def new_episode(offset: int = 0):
        return env.reset(seed=run.seed * 1_000_003 + c["episodes"] + offset)[0]

    def validate() -> None:
        nonlocal obs, ep_return, ep_step
        tr.validate(env, eval_scenes)
        obs, ep_return, ep_step = new_episode(500_000), 0.0, 0  # validation used the env: a fresh episode

    obs, ep_return, ep_step = new_episode(), 0.0, 0
    update_debt = 0.0
    clock = time.monotonic
    try:
        while not tr.done():
            t0 = clock()
            if c["decisions"] < cfg.warmup_decisions:
                action = int(tr.rng.choice(len(cfg.warmup_probabilities), p=cfg.warmup_probabilities))
            else:
                action = algo.act(obs)
            t1 = clock()
            next_obs, reward, terminated, truncated, info = env.step(action)
            t2 = clock()
            c["time_act_s"] += t1 - t0
            c["time_env_s"] += t2 - t1
            c["time_plan_s"] += getattr(env, "step_plan_ms", 0.0) / 1e3
            buffer.add(obs, action, reward, next_obs, terminated)
            step = int(info.get("step", ep_step + 1))
            c["decisions"] += 1
            c["env_steps"] += step - ep_step
            ep_step = step
            ep_return += reward
            obs = next_obs
            if terminated or truncated:
                tr.episode_ended(ep_return, info.get("crash"), info.get("goal"))
                obs, ep_return, ep_step = new_episode(), 0.0, 0
            if c["decisions"] >= cfg.warmup_decisions and len(buffer) >= cfg.batch_size:
                update_debt += cfg.updates_per_decision
                n = int(update_debt)
                update_debt -= n
                tr.update(n)
            tr.periodic(validate)
    except KeyboardInterrupt:
        tr.stop_reason = "interrupted"
    result = tr.finish(lambda: tr.validate(env, eval_scenes))
    close = getattr(env, "close", None)
    if callable(close):
        close()
    return result
