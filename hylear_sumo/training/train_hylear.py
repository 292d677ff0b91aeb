"""HyLEAR: NavSAC trained by interposed learning from IS-DESPOT on the hybrid planner's path
(methods.md section 4).

Each simulation step of a training episode the hybrid planner plans once (risk-aware alternative
paths + rulebook); that one plan is what the ego steers along, what the observation shows, and what
IS-DESPOT plans its speed on (its path source is handed the plan, it does not plan again). At each
decision (every ``decision_period`` steps) IS-DESPOT's speed action ``a_p`` is the label, and the
executed action is drawn from the mix

    p(a) = β · planner(a | a_p) + (1 − β) · π(a | s),    planner(· | a_p) = 0.8 on a_p, 0.1 on each other,

with the planner's share β annealed linearly from ``start`` to ``floor`` over ``anneal_steps``
simulation steps (:class:`MixSchedule`; the original fixed β = 1 for the whole run, so π never
acted). The replay buffer keeps the executed action and ``a_p``; NavSAC learns off policy, optionally
with an imitation term toward ``a_p``. Brake labels are rare (a few % of decisions), so each batch
holds at least ``brake_fraction`` of transitions labelled brake when the buffer has them (stratified
sampling; the rest uniform).

Collector and learner apart: IS-DESPOT labelling costs far more than an update, so episodes are
collected in ``collectors`` worker processes (:class:`~hylear_sumo.parallel.ProcessPool`; each runs its
own libsumo, one episode a job, the next asked for as soon as the learner takes one) and sent whole to
the learner process, which trains, validates, checkpoints, and publishes its policy weights every
``sync_every_updates`` updates (a collector takes the newest before its next episode). A collector
dies with the learner (a kill -9 of the learner leaves no collector behind). With ``executor="ray"``
the collectors are Ray actors on a cluster instead (:class:`~hylear_sumo.parallel.RayPool`, the same
setup and jobs; docs/cluster.md). The learner's loop is
:func:`~hylear_sumo.training.collectors.learn_from_collectors`, which NavSAC-p's collectors share.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import BRAKE
from hylear_sumo.learning.navsac import NavSACConfig, NavSACPolicy
from hylear_sumo.learning.policy_kernel import CompiledPolicy
from hylear_sumo.observation.encoder import N_ACTIONS, ObservationEncoder, ObservationFeed, ObservationSpec
from hylear_sumo.training.collectors import Episode, learn_from_collectors
from hylear_sumo.training.hylear_config import (  # noqa: F401 (re-exported)
    DEFAULT_HYLEAR,
    ORIGINAL_MIX,
    HyLEARConfig,
    MixSchedule,
)
from hylear_sumo.training.run import RunConfig, make_cts_env, validation_scenes
from hylear_sumo.training.train_navsac import DEFAULT_NAVSAC, navsac_run

#: The original code's mix: 0.8 / 0.1 / 0.1 around the planner's action for the whole run.


def choose_action(
    mix: MixSchedule, a_p: int, pi: Callable[[], np.ndarray], env_steps: int, rng: np.random.Generator
) -> int:
    """The executed action: a draw from the mix ``β · planner(· | a_p) + (1 − β) · π``, drawn as a mixture
    is: first who acts (the planner with probability β), then that one's action. ``pi`` is asked for
    π(· | s) only when the student acts, so a collector runs its network on a (1 − β) share of the
    decisions instead of all of them (docs/benchmarks.md, "Issue 20 item 2, session 13")."""
    if rng.random() < mix.beta(env_steps):
        return int(rng.choice(N_ACTIONS, p=mix.planner_policy(a_p)))
    p = np.asarray(pi(), dtype=float)
    return int(rng.choice(N_ACTIONS, p=p / p.sum()))


class GivenPlan:
    """A path source that hands out the plan it was given: IS-DESPOT plans its speed on the hybrid
    planner's plan of this step instead of planning a path of its own."""

    name = "given"

    def __init__(self) -> None:
        self.current = None

    def reset(self, context) -> None:
        self.current = None

    def plan(self, observation):
        if self.current is None:
            raise RuntimeError("GivenPlan.plan before a plan was given")
        return self.current


class InterposedCollector:
    """Runs training episodes of HyLEAR in this process (one libsumo simulation)."""

    def __init__(self, cfg: NavSACConfig, hcfg: HyLEARConfig, path: str = "hybrid", seed: int = 0) -> None:
        from hylear_sumo.agents.despot import make_is_despot
        from hylear_sumo.planning.paths import make_path_source
        from hylear_sumo.sim.session import Session

        self.cfg, self.hcfg = cfg, hcfg
        self.net = NavSACPolicy(cfg).eval()
        self.policy = CompiledPolicy(self.net)  # π for the draws (learning/policy_kernel.py: why not torch)
        self.weights_version = 0
        self.paths = make_path_source(path)
        # the collector reads only the plan's path, blocked and stop_s (the feed's picture, the ego's move,
        # the teacher's model): what only traces read is not computed (the followed path's risk between
        # replans, the candidates' drawn points)
        self.paths.for_traces = False
        self.given = GivenPlan()
        self.teacher = make_is_despot("lane", **{**hcfg.despot_options, "period": cfg.decision_period})
        self.teacher.paths = self.given
        self.feed = ObservationFeed(ObservationEncoder(ObservationSpec(image=cfg.image)))
        self.session = Session(seed=seed % (config.SEED_MAX + 1))  # SUMO's seed is 32-bit; a collector's is larger
        self.rng = np.random.default_rng(seed)

    def load_weights(self, state: dict, version: int) -> None:
        self.net.trunk.load_state_dict(state["trunk"])
        self.net.policy.load_state_dict(state["policy"])
        self.policy.load(self.net)
        self.weights_version = version

    def _pi(self, obs: dict) -> np.ndarray:
        return self.policy.probabilities(obs["image"], obs["vector"])

    def episode(self, scene, env_steps_so_far: int) -> Episode:
        """One training episode (``env_steps_so_far``: the simulation steps that set β at its start)."""
        from hylear_sumo.sim.context import EpisodeContext

        t_start, cpu_start = time.monotonic(), time.process_time()
        session, k = self.session, self.cfg.decision_period
        state = session.reset(scene)
        ctx = EpisodeContext.of(session, 0)
        self.paths.reset(ctx)
        self.teacher.reset(ctx)
        self.feed.reset(ctx.network.road_map)
        obs_seen, actions, labels, rewards = [], [], [], []
        planner_s, step, reward_sum, action, plan = 0.0, 0, 0.0, 0, None
        while True:
            ob = state.observed()
            if session.done:  # the final state, shown with the last plan (as the env does)
                self.feed.see(ob, plan.path)
                reward_sum += self.feed.last_reward
                break
            t0 = time.monotonic()
            plan = self.paths.plan(ob)
            self.feed.see(ob, plan.path)
            if step > 0:
                reward_sum += self.feed.last_reward
            self.given.current = plan
            label = self.teacher.act(ob).action  # every step: its belief follows the real 0.05 s steps
            planner_s += time.monotonic() - t0
            if step % k == 0:
                if step > 0:
                    rewards.append(reward_sum)
                    reward_sum = 0.0
                obs = self.feed.encoder.encode()
                obs_seen.append(obs)
                action = choose_action(
                    self.hcfg.mix, label, functools.partial(self._pi, obs), env_steps_so_far + step, self.rng
                )
                self.teacher.executed(action)  # its next label starts from what the ego did, not its own label
                actions.append(action)
                labels.append(label)
            self.feed.acted(action)
            state = session.step(action, plan.path)
            step += 1
        rewards.append(reward_sum)
        final = self.feed.encoder.encode()
        n = len(actions)
        nxt = obs_seen[1:] + [final]
        terminal = np.zeros(n, dtype=np.float32)
        terminal[-1] = float(state.safety.crash or state.goal)
        return Episode(
            image=np.stack([o["image"] for o in obs_seen]),
            vector=np.stack([o["vector"] for o in obs_seen]),
            action=np.asarray(actions, dtype=np.int64),
            label=np.asarray(labels, dtype=np.int64),
            reward=np.asarray(rewards, dtype=np.float32),
            next_image=np.stack([o["image"] for o in nxt]),
            next_vector=np.stack([o["vector"] for o in nxt]),
            terminal=terminal,
            env_steps=step,
            crash=bool(state.safety.crash),
            goal=bool(state.goal),
            ret=float(np.sum(rewards)),
            planner_s=planner_s,
            wall_s=time.monotonic() - t_start,
            cpu_s=time.process_time() - cpu_start,
            weights_version=self.weights_version,
        )


class CollectorWorker:
    """A collector process's state (a pool worker's): its collector, the split's scenes, the RNG that
    draws them, and the simulation steps it counts toward β (the learner's count at the last weights,
    plus its own episodes since)."""

    def __init__(self, seed: int, split: str, cfg_dict: dict, hcfg_dict: dict) -> None:
        from hylear_sumo.scenarios.scenes import training_scenes

        cfg, hcfg = NavSACConfig.from_dict(cfg_dict), HyLEARConfig.from_dict(hcfg_dict)
        self.collector = InterposedCollector(cfg, hcfg, seed=seed)
        self.scenes = training_scenes(split)
        self.rng = np.random.default_rng(seed)
        self.env_steps = 0


def collector_weights(worker: CollectorWorker, weights) -> None:
    """The learner's policy weights, and its simulation steps when it sent them."""
    worker.collector.load_weights(weights.state_dict(), weights.version)
    worker.env_steps = int(weights.extra["env_steps"])


def collect_episode(worker: CollectorWorker, job) -> Episode:
    """A pool job: the collector's next training episode, on a scene its RNG draws."""
    ep = worker.collector.episode(worker.scenes[int(worker.rng.integers(len(worker.scenes)))], worker.env_steps)
    worker.env_steps += ep.env_steps
    return ep


def stratified_sample(buffer, batch_size: int, fraction: float, label: int = BRAKE) -> dict:
    """A batch with at least ``fraction`` of transitions labelled ``label`` (where the buffer has any)."""
    n_label = int(round(batch_size * fraction))
    if n_label == 0:
        return buffer.sample(batch_size)
    return buffer.sample_from(np.flatnonzero(buffer.label[: len(buffer)] == label), n_label, batch_size)


def train_hylear(
    out: str | Path,
    run: RunConfig,
    cfg: NavSACConfig = DEFAULT_NAVSAC,
    hcfg: HyLEARConfig = DEFAULT_HYLEAR,
    *,
    resume: bool = False,
    progress: bool = True,
    eval_scenes=None,
    executor: str = "local",
    address: str | None = None,
) -> dict:
    """Train (or resume) HyLEAR in folder ``out``: collectors in their own processes, the learner here.
    ``executor``: where the collectors run, ``local`` processes or ``ray`` actors on the Ray cluster at
    ``address`` (:func:`~hylear_sumo.parallel.make_pool`; docs/cluster.md)."""
    if cfg.recovery_fraction:
        raise ValueError("recovery_fraction is NavSAC-p's option; HyLEAR's batches are stratified by brake labels")
    tr = navsac_run(out, run, cfg, resume=resume, progress=progress, extra_config={"hylear": hcfg.to_dict()})
    c, buffer = tr.counters, tr.buffer
    env = None

    def validate() -> None:
        nonlocal env
        if env is None:
            env = make_cts_env(RunConfig(path="hybrid"), cfg)  # validation: its scenes are given
        tr.validate(env, eval_scenes)

    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)
    labels_seen, brakes_seen = 0, 0

    def taken(ep: Episode) -> None:
        nonlocal labels_seen, brakes_seen
        labels_seen += len(ep.label)
        brakes_seen += int((ep.label == BRAKE).sum())

    def columns() -> dict:
        return {
            "beta": round(hcfg.mix.beta(c["env_steps"]), 4),
            "brake_label_pct": round(100.0 * brakes_seen / max(labels_seen, 1), 2),
        }

    learn_from_collectors(
        tr,
        who="HyLEAR",
        executor=executor,
        address=address,
        collectors=hcfg.collectors,
        setup=CollectorWorker,
        setup_args=lambda seed: (seed, run.split, cfg.to_dict(), hcfg.to_dict()),
        load_weights=collector_weights,
        collect=collect_episode,
        validate=validate,
        sync_every_updates=hcfg.sync_every_updates,
        max_update_backlog=hcfg.max_update_backlog,
        sample=lambda: stratified_sample(buffer, cfg.batch_size, hcfg.brake_fraction),
        taken=taken,
        columns=columns,
    )
    result = tr.finish(validate)
    if env is not None:
        env.close()
    return result
