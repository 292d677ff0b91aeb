"""The learner of a NavSAC trainer fed by collectors: HyLEAR's (always) and NavSAC-p's (with
``--collectors N``). One loop for both, :func:`learn_from_collectors`.

``collectors`` workers (local processes or Ray actors, :func:`~hylear_sumo.parallel.make_pool`) each run
whole training episodes and send them to the learner as an :class:`Episode` (decision-granular arrays);
the learner adds each to its replay buffer, counts its simulation steps, decisions and the episode, owes
``updates_per_decision`` updates for each of its decisions once past the warm-up, pays them off a few
at a time (:data:`~hylear_sumo.config.COLLECTOR_UPDATES_PER_LOOK`) and takes no new episode while it
owes more than ``max_update_backlog`` (the collectors wait), publishes its policy's weights every
``sync_every_updates`` updates (:class:`~hylear_sumo.parallel.Weights`, with its simulation steps and
decisions at that moment: a collector takes the newest before its next episode), and logs, validates
and checkpoints as every :class:`~hylear_sumo.training.run.TrainingRun` does.

The first worker's seed is ``run.seed * 1000 + 17 * episodes so far``, the others' the next ones: a
resumed run starts fresh collectors on seeds its earlier sessions did not use.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config


@dataclass
class Episode:
    """One collected episode at decision granularity (arrays, ready for the replay buffer)."""

    image: np.ndarray
    vector: np.ndarray
    action: np.ndarray
    label: np.ndarray
    """A second action per decision (HyLEAR: IS-DESPOT's); -1 where there is none (NavSAC-p)."""
    reward: np.ndarray
    next_image: np.ndarray
    next_vector: np.ndarray
    terminal: np.ndarray
    env_steps: int
    crash: bool
    goal: bool
    ret: float
    planner_s: float
    wall_s: float
    cpu_s: float
    """The collector process's CPU time over the episode (its share of a core; ``wall_s`` less the
    time the machine gave to other processes)."""
    weights_version: int


def add_episode(buffer, ep: Episode) -> None:
    """Every decision of ``ep`` into the replay buffer, in order."""
    for i in range(len(ep.action)):
        buffer.add(
            {"image": ep.image[i], "vector": ep.vector[i]},
            int(ep.action[i]),
            float(ep.reward[i]),
            {"image": ep.next_image[i], "vector": ep.next_vector[i]},
            bool(ep.terminal[i]),
            label=int(ep.label[i]),
        )


def learn_from_collectors(
    tr,
    *,
    who: str,
    executor: str,
    address: str | None,
    collectors: int,
    setup: Callable,
    setup_args: Callable[[int], tuple],
    load_weights: Callable,
    collect: Callable,
    validate: Callable[[], None],
    sync_every_updates: int,
    max_update_backlog: int,
    sample: Callable[[], dict] | None = None,
    taken: Callable[[Episode], None] | None = None,
    columns: Callable[[], dict] | None = None,
) -> None:
    """Run the learner of :class:`~hylear_sumo.training.run.TrainingRun` ``tr`` (a NavSAC learner with
    its replay buffer) on the episodes of ``collectors`` workers until ``tr.done()`` or Ctrl-C
    (``tr.stop_reason`` then says ``interrupted``); the pool is closed on the way out, and the caller
    finishes the run (``tr.finish``).

    Each worker's state is ``setup(*setup_args(seed))``, ``load_weights(state, weights)`` takes the
    published weights into it, and ``collect(state, None)`` is its next episode (an :class:`Episode`).
    ``who`` names the collectors in a failure (``a WHO collector failed: ...``) and in the pool's
    processes; ``sample`` draws a batch (default: the buffer's uniform sample); ``taken(ep)`` sees each
    episode the learner took; ``columns()`` the trainer's own train.csv columns, before the
    collectors' (their simulation steps per second of episode time and per second of their own CPU
    time — per core-second, whatever else the machine runs —, the planner's share of the episode time,
    the weights' version)."""
    from hylear_sumo.parallel import Weights, WorkerFailed, WorkerSettings, make_pool
    from hylear_sumo.sim.logs import default_log_file

    c, cfg, algo, buffer = tr.counters, tr.cfg, tr.algo, tr.buffer
    first_seed = tr.run.seed * 1000 + 17 * c["episodes"]
    pool = make_pool(
        executor,
        collectors,
        setup,
        lambda w: setup_args(first_seed + w),
        address=address,
        settings=WorkerSettings(log_file=str(default_log_file()), torch_threads=1),
        load_weights=load_weights,
        name=f"{who.lower()}-collector",
    )

    def sync() -> None:
        c["weights_version"] += 1
        state = algo.policy_state_dict()
        pool.publish(Weights.of(c["weights_version"], state, env_steps=c["env_steps"], decisions=c["decisions"]))

    sync()
    collecting = [pool.submit(collect, None, worker=w) for w in range(collectors)]
    update_debt, since_sync = 0.0, 0
    collector_steps, collector_wall, collector_cpu, collector_planner = 0, 0.0, 0.0, 0.0
    with contextlib.closing(pool), tr.until_interrupted():  # interrupted first, then the pool closed
        while not tr.done():
            ep = None
            if update_debt < max_update_backlog:
                done = pool.wait(collecting, timeout=0.05 if update_debt >= 1.0 else 1.0)
                if done:
                    job = done[0]
                    try:
                        ep = job.result()
                    except WorkerFailed as exc:
                        raise WorkerFailed(f"a {who} collector failed: {exc} (see the SUMO log)") from None
                    collecting[collecting.index(job)] = pool.submit(collect, None, worker=job.worker)
            if ep is not None:
                add_episode(buffer, ep)
                c["env_steps"] += ep.env_steps
                c["decisions"] += len(ep.action)
                tr.episode_ended(ep.ret, ep.crash, ep.goal)
                if taken is not None:
                    taken(ep)
                collector_steps += ep.env_steps
                collector_wall += ep.wall_s
                collector_cpu += ep.cpu_s
                collector_planner += ep.planner_s
                if c["decisions"] >= cfg.warmup_decisions and len(buffer) >= cfg.batch_size:
                    update_debt += cfg.updates_per_decision * len(ep.action)
            if update_debt >= 1.0:
                n = min(int(update_debt), config.COLLECTOR_UPDATES_PER_LOOK)
                update_debt -= n
                tr.update(n, sample)
                since_sync += n
                if since_sync >= sync_every_updates:
                    since_sync = 0
                    sync()
            extra = {
                **(columns() if columns is not None else {}),
                "collector_steps_per_s": round(collector_steps / max(collector_wall, 1e-9), 1),
                "collector_steps_per_cpu_s": round(collector_steps / max(collector_cpu, 1e-9), 1),
                "collector_planner_share": round(collector_planner / max(collector_wall, 1e-9), 3),
                "weights_version": c["weights_version"],
            }
            tr.periodic(validate, extra)
