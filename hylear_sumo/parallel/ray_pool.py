"""Workers on a Ray cluster: joining the cluster (the batch runner's Ray executor and the trainers share
it) and :class:`RayPool`, a pool of Ray actors that works as :class:`~hylear_sumo.parallel.pool.ProcessPool`
does, for the trainers' collectors (``hylear-sumo train hylear --executor ray``; docs/cluster.md).

A :class:`RayPool` worker is one Ray actor (``config.RAY_WORKER_CPUS`` CPU each) that builds its state
once with the same ``setup(*args)`` a pool process runs (its simulation, its collector), keeps it
between jobs, and answers each job with ``fn(state, job)``, one job at a time; the jobs beyond one per
actor wait in the driver's queue, and a job can be for any free actor or for one. Published
:class:`~hylear_sumo.parallel.pool.Weights` go into Ray's object store once per version and reach an
actor with its first job after they were published, to ``load_weights(state, weights)``; a job never
carries them.

Failures are the process pool's: a function that raises fails its job with the same one-line reason
(``ValueError: ... (at file.py:line)``), an actor that could not build its state fails each of its jobs
with ``the worker could not start: ...``; an actor that dies (a crash inside SUMO, a lost node) or
overruns ``timeout_s`` (from the moment it started the job; a fresh actor's start-up, its placement on
the cluster included, has :data:`~hylear_sumo.config.WORKER_START_TIMEOUT_S`) fails its job and is
replaced by a fresh one. :meth:`Job.result() <hylear_sumo.parallel.pool.Job.result>` raises
:class:`~hylear_sumo.parallel.pool.WorkerFailed`. Actors belong to the driver that made them: Ray ends
them when it goes, even after a kill -9.

Ray missing, or a cluster that cannot be reached, is an :class:`ExecutorError` (one line) before any
actor starts; Ray's own retry messages go to the log file, not the terminal.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import time
from collections import deque
from collections.abc import Callable

from hylear_sumo import config
from hylear_sumo.errors import UserError
from hylear_sumo.parallel.pool import Job, JobPool, Weights, WorkerSettings, error_text, redirect_stderr

#: What to install where Ray is missing.
RAY_MISSING = "needs Ray: pip install 'hylear-sumo[ray]'"


#: What follows a Ray actor's start-up timeout: the usual cause.
RAY_START_HINT = " (does the cluster have a free CPU for each worker?)"


class ExecutorError(UserError, RuntimeError):
    """The executor cannot start: Ray missing, or its cluster unreachable (one line, before any run)."""


def import_ray(who: str = "the Ray executor"):
    """The ``ray`` module; :class:`ExecutorError` naming ``who`` needs it if it is not installed."""
    try:
        import ray
    except ImportError:
        raise ExecutorError(f"{who} {RAY_MISSING}") from None
    return ray


def connect_ray(
    address: str | None,
    *,
    num_cpus: int | None = None,
    log_file: str | None = None,
    connect_timeout_s: float = config.RAY_CONNECT_TIMEOUT_S,
) -> bool:
    """Join the Ray cluster at ``address`` (``auto``, ``ray://head:10001``, ``head:6379``), else at
    ``$RAY_ADDRESS``, else start a local Ray instance (of ``num_cpus`` CPUs; default all). Whether this
    call initialised Ray (then the caller leaves with :func:`disconnect_ray`): a Ray instance already
    initialised in this process (a test, a notebook) is used as it is.

    An address that cannot be reached is an :class:`ExecutorError` within about twice
    ``connect_timeout_s`` (a TCP connection first, then Ray's own handshake); Ray's messages meanwhile go
    to ``log_file`` (None: the terminal). The workers get this process's ``HYLEAR_SUMO*`` variables."""
    ray = import_ray()
    if ray.is_initialized():
        return False
    env = {"env_vars": {k: v for k, v in os.environ.items() if k.startswith("HYLEAR_SUMO")}}
    address = address or os.environ.get("RAY_ADDRESS") or None
    if address not in (None, "auto", "local"):
        reachable(address, connect_timeout_s)
    kwargs = {"address": address, "runtime_env": env, "include_dashboard": False, "log_to_driver": False}
    if address is None and num_cpus:
        kwargs["num_cpus"] = num_cpus
    remote = address not in (None, "local")
    where = f"the Ray cluster at {address}" if remote else "a local Ray instance"
    # a local start may take a while on a busy machine; only joining a cluster has a deadline
    deadline = _deadline(connect_timeout_s, where) if remote else contextlib.nullcontext()
    try:
        with _quiet(log_file), deadline:
            ray.init(**kwargs)
    except ExecutorError:
        _shutdown_quietly(ray)
        raise
    except Exception as exc:  # noqa: BLE001 - Ray raises many types for one meaning: no cluster
        _shutdown_quietly(ray)
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise ExecutorError(f"cannot connect to {where}: {first[:200]}") from None
    return True


def disconnect_ray() -> None:
    """Leave the Ray cluster (or stop the local instance) that :func:`connect_ray` joined."""
    import ray

    _shutdown_quietly(ray)


def reachable(address: str, timeout_s: float) -> None:
    """``ExecutorError`` unless a TCP connection to ``address`` (``host:port`` or ``ray://host:port``)
    opens within ``timeout_s``: Ray itself would retry an unreachable address for minutes."""
    text = address.removeprefix("ray://")
    host, sep, port_text = text.rpartition(":")
    if not sep:
        host, port_text = text, "10001" if address.startswith("ray://") else "6379"
    host = host.strip("[]")
    try:
        port = int(port_text)
        if not 0 < port < 65536:
            raise ValueError
    except ValueError:
        raise ExecutorError(f"bad Ray address {address!r}: write host:port, ray://host:port or auto") from None
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            pass
    except OSError as exc:
        reason = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or type(exc).__name__)
        raise ExecutorError(
            f"cannot reach the Ray cluster at {address} ({reason}, waited up to {timeout_s:g} s)"
        ) from None


@contextlib.contextmanager
def _deadline(seconds: float, where: str):
    """Raise ``ExecutorError`` in the main thread if the block runs longer than ``seconds`` (SIGALRM; a
    no-op elsewhere)."""

    def expired(signum, frame):
        raise ExecutorError(f"cannot connect to {where}: no answer within {seconds:g} s")

    try:
        previous = signal.signal(signal.SIGALRM, expired)
    except (ValueError, AttributeError):  # not the main thread, or no SIGALRM
        yield
        return
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@contextlib.contextmanager
def _quiet(log_file: str | None):
    """Ray's C++ client logs its retries to file descriptor 2: into the SUMO log file instead."""
    if not log_file:
        yield
        return
    from pathlib import Path

    from hylear_sumo.sim.logs import native_stderr_to

    with native_stderr_to(Path(log_file)):
        yield


def _shutdown_quietly(ray) -> None:
    try:
        ray.shutdown()
    except Exception:  # noqa: BLE001 - it never started
        pass


# --- the actor's side ------------------------------------------------------------------------------------
class PoolActor:  # pragma: no cover - runs inside Ray workers
    """One :class:`RayPool` worker: the state ``setup(*args)`` built, and the jobs it answers."""

    def __init__(self, settings: WorkerSettings, setup: Callable, args: tuple, load_weights) -> None:
        self.state, self.broken, self.load_weights = None, None, load_weights
        try:
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's to handle
        except ValueError:  # not the main thread
            pass
        try:
            redirect_stderr(settings.log_file)
            if settings.torch_threads is not None:
                import torch

                torch.set_num_threads(settings.torch_threads)
            self.state = setup(*args)
        except Exception as exc:  # noqa: BLE001 - every job is then answered with the reason
            self.broken = f"the worker could not start: {error_text(exc)}"

    def ready(self) -> bool:
        """Answered once the state is built (or could not be): the actor's first job starts now."""
        return self.broken is None

    def run(self, fn: Callable, job, weights: Weights | None) -> tuple[str, object]:
        """``("ok", fn(state, job))`` after taking ``weights`` (None: keep the last), or ``("error", why)``."""
        if self.broken is not None:
            return "error", self.broken
        try:
            if weights is not None and self.load_weights is not None:
                self.load_weights(self.state, weights)
            return "ok", fn(self.state, job)
        except Exception as exc:  # noqa: BLE001 - the driver decides what a failed job means
            return "error", error_text(exc)


# --- the driver's side -----------------------------------------------------------------------------------
class _ActorSlot:
    """One actor, the job it runs and the reference its answer will come back as."""

    def __init__(self, pool: RayPool, index: int) -> None:
        args = pool.setup_args(index) if callable(pool.setup_args) else pool.setup_args
        self.actor = pool.actor_class.remote(pool.settings, pool.setup, args, pool.load_weights)
        self.ready_ref = self.actor.ready.remote()
        self.started_up = False
        self.job: Job | None = None
        self.ref = None
        self.weights_version = None
        self.has_weights = False


class RayPool(JobPool):
    """``workers`` Ray actors with :class:`~hylear_sumo.parallel.pool.ProcessPool`'s arguments and the
    same ``submit`` / ``map`` / ``publish`` / ``wait`` / ``as_completed`` / ``close``; ``address`` is
    the cluster's (:func:`connect_ray`; Ray already initialised in this process: used as it is).
    ``settings.log_file`` is each actor's file descriptor 2 on its own node. The pool leaves the
    cluster at :meth:`close` if it joined it."""

    def __init__(
        self,
        workers: int,
        setup: Callable,
        setup_args: tuple | Callable[[int], tuple] = (),
        *,
        settings: WorkerSettings | None = None,
        load_weights: Callable | None = None,
        timeout_s: float | None = None,
        name: str = "worker",
        job_name: str = "job",
        address: str | None = None,
        connect_timeout_s: float = config.RAY_CONNECT_TIMEOUT_S,
    ) -> None:
        self.ray = import_ray("--executor ray")
        self.setup, self.setup_args, self.settings = setup, setup_args, settings or WorkerSettings()
        self.load_weights = load_weights
        self.timeout_s = timeout_s or None
        self.name, self.job_name = name, job_name
        self.queue: deque[Job] = deque()
        self.weights: Weights | None = None
        self._put: tuple[Weights, object] | None = None  # the published weights and their object ref
        self.replaced = 0
        self.slots: list[_ActorSlot] = []
        self._owns_ray = connect_ray(address, log_file=self.settings.log_file, connect_timeout_s=connect_timeout_s)
        try:
            options = {"num_cpus": config.RAY_WORKER_CPUS, "max_restarts": 0, "max_task_retries": 0}
            self.actor_class = self.ray.remote(**options)(PoolActor)
            for i in range(max(1, int(workers))):
                self.slots.append(_ActorSlot(self, i))
        except BaseException:
            self.close()
            raise

    def _weights_ref(self):
        """The published weights in the object store: put there once per :meth:`publish`."""
        if self._put is None or self._put[0] is not self.weights:
            self._put = (self.weights, self.ray.put(self.weights))
        return self._put[1]

    def _give(self, i: int, job: Job) -> None:
        slot = self.slots[i]
        w, ref = self.weights, None
        if w is not None and (not slot.has_weights or slot.weights_version != w.version):
            ref = self._weights_ref()
            slot.weights_version, slot.has_weights = w.version, True
        slot.ref = slot.actor.run.remote(job.fn, job.payload, ref)
        job.slot, job.started = i, time.monotonic()
        if slot.started_up:
            job.running_since = job.started
        slot.job = job

    def _pump(self, timeout: float | None) -> list[Job]:
        """Take the answers that arrive within ``timeout`` s; the jobs that finished, in the slots' order."""
        ray = self.ray
        busy = [s for s in self.slots if s.job is not None]
        if not busy:
            return []
        timeout = self._pump_timeout(busy, timeout)
        refs = [s.ref for s in busy] + [s.ready_ref for s in busy if not s.started_up]
        ray.wait(refs, num_returns=1, timeout=timeout)
        ready, _ = ray.wait(refs, num_returns=len(refs), timeout=0)
        ready = set(ready)
        now = time.monotonic()
        finished = []
        for i, slot in enumerate(self.slots):
            job = slot.job
            if job is None:
                continue
            if not slot.started_up and slot.ready_ref in ready:
                slot.started_up = True
                if job.running_since is None:
                    job.started = job.running_since = now
            got = slot.ref in ready
            if got:
                try:
                    kind, payload = ray.get(slot.ref)
                    job.answer, job.failure = (payload, None) if kind == "ok" else (None, payload)
                except ray.exceptions.RayActorError as exc:
                    job.failure = f"WorkerDied: the Ray actor died during the {self.job_name} ({_first_line(exc)})"
                    self._replace(i)
                except ray.exceptions.RayError as exc:
                    job.failure = f"RayError: {_first_line(exc)}"
            elif (overrun := self._overrun(job, now, "the Ray actor", RAY_START_HINT)) is not None:
                job.failure = overrun
                self._replace(i)
                got = True
            if got:
                self._finish(i, job, finished)
        return finished

    def _kill(self, slot: _ActorSlot) -> None:
        try:
            self.ray.kill(slot.actor, no_restart=True)
        except Exception:  # noqa: BLE001 - already gone
            pass

    def _replace(self, i: int) -> None:
        self._kill(self.slots[i])
        self.replaced += 1
        self.slots[i] = _ActorSlot(self, i)

    def close(self) -> None:
        """Queued jobs dropped, every actor ended (busy ones' jobs cancelled); the cluster left if this
        pool joined it."""
        for job in list(self.queue):
            job.cancel()
        for slot in self.slots:
            if slot.job is not None:
                slot.job.done, slot.job.failure = True, "cancelled: the pool was closed"
            self._kill(slot)
        self.slots = []
        self._put = None
        if self._owns_ray:
            self._owns_ray = False
            _shutdown_quietly(self.ray)


def _first_line(exc: BaseException) -> str:
    lines = [line.strip() for line in str(exc).strip().splitlines() if line.strip()]
    return (lines[0] if lines else type(exc).__name__)[:200]


# --- choosing ----------------------------------------------------------------------------------------------
EXECUTORS = ("local", "ray")


def make_pool(
    executor: str,
    workers: int,
    setup: Callable,
    setup_args: tuple | Callable[[int], tuple] = (),
    *,
    address: str | None = None,
    **options,
) -> JobPool:
    """The pool a trainer's collectors run on: ``local``, a
    :class:`~hylear_sumo.parallel.pool.ProcessPool` on this machine (``address`` must be None), or
    ``ray``, a :class:`RayPool` on the Ray cluster at ``address``; ``options`` are the pools' own
    (``settings``, ``load_weights``, ``timeout_s``, ``name``, ``job_name``)."""
    from hylear_sumo.parallel.pool import ProcessPool

    if executor == "local":
        if address is not None:
            raise ValueError("an address names a Ray cluster: it goes with the ray executor")
        return ProcessPool(workers, setup, setup_args, **options)
    if executor == "ray":
        return RayPool(workers, setup, setup_args, address=address, **options)
    raise ValueError(f"unknown executor {executor!r}: choose {' or '.join(EXECUTORS)}")
