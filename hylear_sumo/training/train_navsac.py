"""Training NavSAC on the benchmark (``hylear-sumo train navsac-p``): the loop; the run's folder,
logs, validation and checkpoints are :class:`~hylear_sumo.training.run.TrainingRun`'s.

:func:`train_navsac` runs on the train split (every scenario), the ego steering along the single
hybrid A* path (path source ``astar``). By default its one env runs in this process, the loop stepping
it, adding each transition to the replay buffer and updating in turn. With ``collectors`` N >= 1, N
collector workers (local processes, or Ray actors with ``executor="ray"``; docs/cluster.md) each drive
whole episodes of that env with their copy of the learner's policy (:class:`NavSACCollector`) and send
them to the learner, which trains on them as HyLEAR's does
(:func:`~hylear_sumo.training.collectors.learn_from_collectors`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.learning.navsac import NavSAC, NavSACConfig, NavSACPolicy
from hylear_sumo.learning.policy_kernel import CompiledPolicy
from hylear_sumo.learning.replay import ReplayBuffer
from hylear_sumo.observation.encoder import N_ACTIONS, VECTOR_SIZE
from hylear_sumo.training.collectors import Episode, learn_from_collectors
from hylear_sumo.training.run import DEFAULT_RUN, RunConfig, TrainingRun, make_cts_env, validation_scenes

DEFAULT_NAVSAC = NavSACConfig()
#: the losses' columns of train.csv (NaN before the first update), as NavSAC.update returns them
LOSS_COLUMNS = ("q_loss", "v_loss", "policy_loss", "imitation_loss", "alpha", "entropy", "q_mean")


def recovery_sampler(buffer: ReplayBuffer, cfg: NavSACConfig) -> Callable[[], dict] | None:
    """The recovery-heavy batch (``cfg.recovery_fraction``): at least that share of each batch from the
    standstill transitions (the ego slower than ``recovery_speed`` where the transition starts), the rest
    uniform; None (the buffer's uniform sample) when the share is 0."""
    n_still = int(round(cfg.batch_size * cfg.recovery_fraction))
    if n_still == 0:
        return None
    below = np.float32(cfg.recovery_speed / config.SPEED_LIMIT)  # the vector's speed is speed / limit

    def sample() -> dict:
        return buffer.sample_from(np.flatnonzero(buffer.vector[: len(buffer), 1] < below), n_still, cfg.batch_size)

    return sample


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
    collectors: int = 0,
    executor: str = "local",
    address: str | None = None,
) -> dict:
    """Train (or resume) a NavSAC run in folder ``out``; returns the final counters and validation.

    ``make_env`` and ``eval_scenes`` replace the benchmark's env and validation scenes (tests use a
    small task); an env must follow the Gymnasium API, return ``info["metrics"]`` with crash,
    near_miss and goal at an episode's end, and accept ``reset(options={"scene": s})``.

    ``collectors`` 0 (the default): the env runs here. N >= 1: N collector workers drive the episodes,
    ``executor`` ``local`` processes or ``ray`` actors on the Ray cluster at ``address``
    (:func:`~hylear_sumo.parallel.make_pool`); ``make_env`` is then called in each of them (and here,
    for validation), so it must pickle (a module's function or class, a ``functools.partial`` of one).
    The count is kept in the checkpoint (``extra_config``): a run resumes with as many fresh collectors.
    """
    if isinstance(collectors, bool) or not isinstance(collectors, int) or not 0 <= collectors <= config.MAX_COLLECTORS:
        raise ValueError(f"collectors must be a whole number in [0, {config.MAX_COLLECTORS}], got {collectors!r}")
    if collectors:
        return _train_with_collectors(
            out,
            run,
            cfg,
            collectors=collectors,
            resume=resume,
            progress=progress,
            make_env=make_env,
            eval_scenes=eval_scenes,
            executor=executor,
            address=address,
        )
    if executor != "local" or address is not None:
        raise ValueError("an executor runs collectors: it needs collectors >= 1")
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
    sample = recovery_sampler(buffer, cfg)
    update_debt = 0.0
    clock = time.monotonic
    with tr.until_interrupted():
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
                tr.update(n, sample)
            tr.periodic(validate)
    result = tr.finish(lambda: tr.validate(env, eval_scenes))
    close = getattr(env, "close", None)
    if callable(close):
        close()
    return result


# --- collectors (``collectors`` >= 1) ---------------------------------------------------------------------
class NavSACCollector:
    """A NavSAC-p collector's state (a pool worker's): its env (the run's: its split, its path source,
    the observation and decision period of the config; ``make_env()`` instead where given), its copy of
    the learner's policy, the RNG that draws its actions and its episodes' seeds (one seed, one sequence
    of episodes for given weights), and the decisions it counts toward the warm-up: the learner's when
    it sent its last weights, plus its own since."""

    def __init__(
        self, seed: int, split: str, path: str, cfg_dict: dict, make_env: Callable[[], object] | None = None
    ) -> None:
        self.cfg = cfg = NavSACConfig.from_dict(cfg_dict)
        self.env = make_env() if make_env is not None else make_cts_env(RunConfig(split=split, path=path), cfg)
        self.net = NavSACPolicy(cfg).eval()
        self.policy = CompiledPolicy(self.net)  # π for the draws (learning/policy_kernel.py: why not torch)
        self.rng = np.random.default_rng(seed)
        self.decisions = 0
        self.weights_version = 0

    def load_weights(self, weights) -> None:
        """The learner's policy (:class:`~hylear_sumo.parallel.Weights`) and its decisions then."""
        state = weights.state_dict()
        self.net.trunk.load_state_dict(state["trunk"])
        self.net.policy.load_state_dict(state["policy"])
        self.policy.load(self.net)
        self.weights_version = weights.version
        self.decisions = int(weights.extra["decisions"])

    def act(self, obs: dict) -> int:
        """SAC's exploration: an action drawn from π with this collector's RNG; from the config's
        ``warmup_probabilities`` while fewer than ``warmup_decisions`` decisions were made."""
        if self.decisions < self.cfg.warmup_decisions:
            p = self.cfg.warmup_probabilities
            return int(self.rng.choice(len(p), p=p))
        pi = self.policy.probabilities(obs["image"], obs["vector"])
        return int(self.rng.choice(N_ACTIONS, p=pi))

    def episode(self) -> Episode:
        """One whole training episode, on a scene the env draws with a seed of this collector's RNG."""
        t_start, cpu_start = time.monotonic(), time.process_time()
        env = self.env
        obs = env.reset(seed=int(self.rng.integers(config.SEED_MAX)))[0]
        seen, actions, rewards, terminals = [obs], [], [], []
        step, planner_s = 0, 0.0
        while True:
            action = self.act(obs)
            obs, reward, terminated, truncated, info = env.step(action)
            self.decisions += 1
            planner_s += getattr(env, "step_plan_ms", 0.0) / 1e3
            step = int(info.get("step", step + 1))
            seen.append(obs)
            actions.append(action)
            rewards.append(reward)
            terminals.append(terminated)
            if terminated or truncated:
                break
        n = len(actions)
        return Episode(
            image=np.stack([o["image"] for o in seen[:-1]]),
            vector=np.stack([o["vector"] for o in seen[:-1]]),
            action=np.asarray(actions, dtype=np.int64),
            label=np.full(n, -1, dtype=np.int64),
            reward=np.asarray(rewards, dtype=np.float32),
            next_image=np.stack([o["image"] for o in seen[1:]]),
            next_vector=np.stack([o["vector"] for o in seen[1:]]),
            terminal=np.asarray(terminals, dtype=np.float32),
            env_steps=step,
            crash=bool(info.get("crash")),
            goal=bool(info.get("goal")),
            ret=float(sum(rewards)),
            planner_s=planner_s,
            wall_s=time.monotonic() - t_start,
            cpu_s=time.process_time() - cpu_start,
            weights_version=self.weights_version,
        )


def navsac_collector_weights(worker: NavSACCollector, weights) -> None:
    """The pool's weights into a collector."""
    worker.load_weights(weights)


def navsac_collect_episode(worker: NavSACCollector, job) -> Episode:
    """A pool job: the collector's next training episode."""
    return worker.episode()


def _train_with_collectors(
    out,
    run: RunConfig,
    cfg: NavSACConfig,
    *,
    collectors: int,
    resume,
    progress,
    make_env,
    eval_scenes,
    executor,
    address,
) -> dict:
    """NavSAC-p's learner here, its ``collectors`` collectors on ``executor``'s pool."""
    tr = navsac_run(out, run, cfg, resume=resume, progress=progress, extra_config={"collectors": collectors})
    env = None

    def validate() -> None:
        nonlocal env
        if env is None:
            env = make_env() if make_env is not None else make_cts_env(run, cfg)  # its scenes are given
        tr.validate(env, eval_scenes)

    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)
    learn_from_collectors(
        tr,
        who="NavSAC-p",
        executor=executor,
        address=address,
        collectors=collectors,
        setup=NavSACCollector,
        setup_args=lambda seed: (seed, run.split, run.path, cfg.to_dict(), make_env),
        load_weights=navsac_collector_weights,
        collect=navsac_collect_episode,
        validate=validate,
        sample=recovery_sampler(tr.buffer, cfg),
        sync_every_updates=config.COLLECTOR_SYNC_EVERY_UPDATES,
        max_update_backlog=config.COLLECTOR_MAX_UPDATE_BACKLOG,
    )
    result = tr.finish(validate)
    close = getattr(env, "close", None)
    if callable(close):
        close()
    return result
