"""Executors: run episode tasks on worker processes and hand each result back to the driver.

Both executors keep one task in flight per worker and yield ``(task, result)`` pairs as episodes
finish, in finishing order; the driver writes the store. A worker that dies mid-episode (a segfault
inside SUMO, the OOM killer) or overruns the per-episode timeout is killed if need be, its episode
becomes an ``error`` result, and a fresh worker takes its place; the batch goes on.

* :class:`LocalExecutor`: ``spawn``-started processes on this machine, talking over pipes.
* :class:`RayExecutor`: one Ray actor per worker (``num_cpus=1`` each) on a local or remote Ray
  cluster (``pip install 'hylear-sumo[ray]'``; docs/cluster.md).
"""

from __future__ import annotations

import socket
import time
from collections import deque
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from hylear_sumo import config
from hylear_sumo.parallel.ray_pool import ExecutorError, connect_ray, disconnect_ray, import_ray

__all__ = ["ExecutorError", "LocalExecutor", "RayExecutor", "WorkerInit"]


@dataclass(frozen=True)
class WorkerInit:
    """What every worker needs before its first episode."""

    log_file: str | None
    verbose: bool
    plugins: tuple[str, ...]


def _failure(task: dict, message: str, started: float) -> dict:
    return {
        "status": "error",
        "error": message,
        "metrics": None,
        "trace": None,
        "meta": None,
        "host": socket.gethostname(),
        "pid": None,
        "wall_s": time.monotonic() - started,
    }


# --- local processes ---------------------------------------------------------------------------------
class LocalExecutor:
    """Worker processes on this machine: a :class:`~hylear_sumo.parallel.ProcessPool` (``spawn``: no SUMO
    state is inherited; a worker dies with the driver)."""

    name = "local"

    def __init__(self, workers: int, init: WorkerInit, timeout_s: float | None = None) -> None:
        self.workers = max(1, workers)
        self.init = init
        self.timeout_s = timeout_s or None
        self.replaced = 0

    def start(self) -> None:
        """Nothing to connect to: the workers start with the first tasks."""

    def close(self) -> None:
        """Nothing to leave: ``run`` stops its workers when it ends."""

    def run(self, tasks: Iterable[dict]) -> Iterator[tuple[dict, dict]]:
        from hylear_sumo.parallel import ProcessPool, WorkerSettings
        from hylear_sumo.runner.worker import EpisodeWorker, run_task

        tasks = list(tasks)
        if not tasks:
            return
        settings = WorkerSettings(log_file=None if self.init.verbose else self.init.log_file)
        pool = ProcessPool(
            min(self.workers, len(tasks)),
            EpisodeWorker,
            (tuple(self.init.plugins),),
            settings=settings,
            timeout_s=self.timeout_s,
            name="hylear-sumo-worker",
            job_name="episode",
        )
        try:
            jobs = [pool.submit(run_task, task) for task in tasks]
            for job in pool.as_completed(jobs):
                self.replaced = pool.replaced
                if job.failure is None:
                    yield job.payload, job.answer
                else:
                    yield job.payload, _failure(job.payload, job.failure, job.started)
        finally:
            pool.close()
            self.replaced = pool.replaced


# --- Ray ---------------------------------------------------------------------------------------------
class _EpisodeActor:  # pragma: no cover - runs inside Ray workers
    def __init__(self, init: WorkerInit) -> None:
        from hylear_sumo.parallel.pool import redirect_stderr
        from hylear_sumo.runner.worker import EpisodeWorker

        redirect_stderr(None if init.verbose else init.log_file)
        self.worker = EpisodeWorker(init.plugins)

    def execute(self, task: dict) -> dict:
        return self.worker.execute(task)

    def node(self) -> str:
        return socket.gethostname()


class RayExecutor:
    """One Ray actor per worker, each owning a SUMO session; the driver keeps the store.

    Connects to ``address`` (``auto``, ``ray://head:10001`` …) or to ``$RAY_ADDRESS``; with neither it
    starts a local Ray instance. ``workers`` defaults to the cluster's CPU count. A Ray instance
    that was already initialised in this process (a test, a notebook) is used as it is.
    """

    name = "ray"

    def __init__(
        self,
        workers: int | None,
        init: WorkerInit,
        timeout_s: float | None = None,
        address: str | None = None,
        num_cpus: int | None = None,
        connect_timeout_s: float = config.RAY_CONNECT_TIMEOUT_S,
    ) -> None:
        self.ray = import_ray("the Ray executor")
        self.address = address
        self.num_cpus = num_cpus
        self.init = init
        self.timeout_s = timeout_s or None
        self.workers = workers
        self.replaced = 0
        self.connect_timeout_s = connect_timeout_s
        self._owns_ray = False

    def start(self) -> None:
        """Connect to the cluster (before the batch records a run): an address that cannot be reached is
        an :class:`ExecutorError` within about twice ``connect_timeout_s``, Ray's own messages in the log
        (:func:`~hylear_sumo.parallel.ray_pool.connect_ray`)."""
        log = None if self.init.verbose else self.init.log_file
        if connect_ray(self.address, num_cpus=self.num_cpus, log_file=log, connect_timeout_s=self.connect_timeout_s):
            self._owns_ray = True

    def run(self, tasks: Iterable[dict]) -> Iterator[tuple[dict, dict]]:
        ray = self.ray
        pending = deque(tasks)
        if not pending:
            return
        self.start()
        n = self.workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
        options = {"num_cpus": config.RAY_WORKER_CPUS, "max_restarts": 0, "max_task_retries": 0}
        actor_cls = ray.remote(**options)(_EpisodeActor)
        actors = [actor_cls.remote(self.init) for _ in range(min(n, len(pending)))]
        inflight: dict = {}  # ObjectRef -> (actor index, task, started)

        def give(i: int) -> None:
            task = pending.popleft()
            inflight[actors[i].execute.remote(task)] = (i, task, time.monotonic())

        try:
            for i in range(len(actors)):
                give(i)
            while inflight:
                timeout = None
                if self.timeout_s:
                    timeout = max(0.0, min(s + self.timeout_s for _, _, s in inflight.values()) - time.monotonic())
                ready, _ = ray.wait(list(inflight), num_returns=1, timeout=timeout)
                finished = []
                for ref in ready:
                    i, task, started = inflight.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayActorError as exc:
                        result = _failure(task, f"WorkerDied: the Ray actor died during the episode ({exc})", started)
                        actors[i] = self._replace(actors[i], actor_cls)
                    except ray.exceptions.RayError as exc:
                        result = _failure(task, f"RayError: {exc}", started)
                    finished.append((i, task, result))
                if self.timeout_s:
                    now = time.monotonic()
                    for ref, (i, task, started) in list(inflight.items()):
                        if now - started > self.timeout_s:
                            del inflight[ref]
                            msg = f"Timeout: no result after {self.timeout_s:g} s; worker killed"
                            finished.append((i, task, _failure(task, msg, started)))
                            actors[i] = self._replace(actors[i], actor_cls)
                for i, task, result in finished:
                    if pending:
                        give(i)
                    yield task, result
        finally:
            for actor in actors:
                try:
                    ray.kill(actor)
                except Exception:  # noqa: BLE001 - already gone
                    pass
            if self._owns_ray:
                disconnect_ray()
                self._owns_ray = False

    def close(self) -> None:
        """Leave the cluster if this executor joined it (``run`` does so at its end; this is for a batch
        that stopped before running)."""
        if self._owns_ray:
            disconnect_ray()
            self._owns_ray = False

    def _replace(self, actor, actor_cls):
        try:
            self.ray.kill(actor)
        except Exception:  # noqa: BLE001
            pass
        self.replaced += 1
        return actor_cls.remote(self.init)
