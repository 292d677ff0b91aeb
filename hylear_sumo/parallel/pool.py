"""A pool of ``spawn``ed worker processes that run jobs, one at a time each, and hand back their answers.

Every worker process, whoever uses it:

* dies with the process that made it (Linux's parent-death signal, SIGTERM): a kill -9 of a learner or
  a batch driver leaves no worker behind;
* ignores SIGINT (Ctrl-C reaches the whole process group; the parent handles it and ends the pool) and
  ends at SIGTERM;
* writes its file descriptor 2 (SUMO's C++ messages, and anything else printed there) to a log file;
* optionally runs torch with a given number of threads (one per core: the workers share the cores);
* builds its state once (``setup(*args)``, its simulation, its agents), keeps it between jobs, and
  answers each job with ``fn(state, job)``: any exception comes back as a :class:`WorkerFailed`.

Weights travel one way (:meth:`ProcessPool.publish`): the newest :class:`Weights` go to a worker before
its next job, once per version, to ``load_weights(state, weights)`` in the worker; a job never carries
them. A job can be given to any free worker or to one (a job that continues that worker's episode).

A worker that dies during a job (a segfault inside SUMO, the OOM killer) or overruns ``timeout_s`` (from
the moment it started the job: a fresh worker's start-up does not count, it has
:data:`~hylear_sumo.config.WORKER_START_TIMEOUT_S` of its own) is killed if need be and replaced by a
fresh one; its job fails with a one-line reason. The parent's side is single-threaded: answers arrive while it waits
(:meth:`~ProcessPool.wait`, :meth:`~ProcessPool.as_completed`, :meth:`Job.result`).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import sys
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from multiprocessing.connection import wait as wait_for_ready

from hylear_sumo import config

#: How long a worker gets to exit after being told to stop, before it is killed.
STOP_GRACE_S = 5.0
#: Linux's prctl option that sends a signal to a process when its parent dies.
PR_SET_PDEATHSIG = 1


class WorkerFailed(RuntimeError):
    """A job that got no answer: its worker died, overran its time, or its function raised."""


@dataclass(frozen=True)
class WorkerSettings:
    """What every worker process does first, whatever its jobs."""

    log_file: str | None = None
    """File descriptor 2 appended to this file (SUMO's messages); None: the parent's stderr."""
    torch_threads: int | None = None
    """torch's threads in the worker; None: torch is not touched (nor imported)."""


@dataclass(frozen=True)
class Weights:
    """A policy's weights as numpy arrays (nested dicts), with the version that names them and what
    the worker should know with them (``extra``). ``arrays`` None: no network (a planner's defaults)."""

    version: object
    arrays: dict | None
    extra: dict = field(default_factory=dict)

    @classmethod
    def of(cls, version, state_dict: dict | None, **extra) -> Weights:
        """From a torch state dict (nested dicts of tensors), copied."""
        return cls(version, None if state_dict is None else _to_numpy(state_dict), extra)

    def state_dict(self) -> dict | None:
        """The arrays as torch tensors again (in the worker)."""
        return None if self.arrays is None else _from_numpy(self.arrays)


def _to_numpy(state: dict) -> dict:
    return {k: _to_numpy(v) if isinstance(v, dict) else v.detach().cpu().numpy().copy() for k, v in state.items()}


def _from_numpy(state: dict) -> dict:
    import torch

    return {k: _from_numpy(v) if isinstance(v, dict) else torch.from_numpy(v) for k, v in state.items()}


# --- the worker's side -----------------------------------------------------------------------------------
def _die_with_parent() -> None:
    """Linux: SIGTERM this process when its parent dies, even in the middle of a job."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    except (OSError, AttributeError):
        pass


def redirect_stderr(log_file: str | None) -> None:
    """File descriptor 2 of this process appended to ``log_file`` from now on (None: left alone)."""
    if not log_file:
        return
    from pathlib import Path

    Path(log_file).parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(log_file, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    sys.stderr.flush()
    os.dup2(fd, 2)
    os.close(fd)


def prepare_worker(settings: WorkerSettings) -> None:
    """What a worker process does before its state is built (see the module docstring)."""
    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if os.getppid() == 1:  # the parent died before the death signal was armed
        os._exit(0)
    redirect_stderr(settings.log_file)
    if settings.torch_threads is not None:
        import torch

        torch.set_num_threads(settings.torch_threads)


def error_text(exc: BaseException) -> str:
    """An exception as one line: its type, its message and where it was raised (file:line)."""
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (at {os.path.basename(frames[-1].filename)}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{where}"


def _worker_main(conn, settings: WorkerSettings, setup: Callable, args: tuple, load_weights) -> None:
    prepare_worker(settings)
    state, broken = None, None
    try:
        state = setup(*args)
    except Exception as exc:  # noqa: BLE001 - every job is then answered with the reason
        broken = f"the worker could not start: {error_text(exc)}"
    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):  # the parent is gone
            return
        if message is None:
            return
        try:
            kind, payload = message
            if kind == "weights":
                if broken is None and load_weights is not None:
                    load_weights(state, payload)
                continue
            fn, job = payload
            conn.send(("started", None))  # the job's clock starts now, not at the worker's start-up
            if broken is not None:
                conn.send(("error", broken))
                continue
            try:
                answer = ("ok", fn(state, job))
            except Exception as exc:  # noqa: BLE001 - the parent decides what a failed job means
                answer = ("error", error_text(exc))
            conn.send(answer)
        except (BrokenPipeError, OSError):
            return


# --- the parent's side -----------------------------------------------------------------------------------
class Job:
    """One job of a pool (:class:`ProcessPool`, :class:`JobPool`): done with an answer or a failure (one line)."""

    def __init__(self, pool: JobPool, fn: Callable, payload, worker: int | None) -> None:
        self.pool, self.fn, self.payload, self.worker = pool, fn, payload, worker
        self.slot: int | None = None
        self.started = 0.0
        self.running_since: float | None = None  # when the worker said it started the job
        self.done = False
        self.answer = None
        self.failure: str | None = None

    @property
    def running(self) -> bool:
        return self.slot is not None and not self.done

    def deadline(self, timeout_s: float | None) -> float | None:
        """When the job fails for want of an answer: ``timeout_s`` after its worker started it, or
        :data:`~hylear_sumo.config.WORKER_START_TIMEOUT_S` after it was given where the worker has not
        started it yet (a fresh worker still starting up)."""
        if self.running_since is None:
            return self.started + max(config.WORKER_START_TIMEOUT_S, timeout_s or 0.0)
        return None if timeout_s is None else self.running_since + timeout_s

    def result(self):
        """The answer (waiting for it); :class:`WorkerFailed` if the job got none."""
        while not self.done:
            self.pool.wait([self])
        if self.failure is not None:
            raise WorkerFailed(self.failure)
        return self.answer

    def cancel(self) -> bool:
        """Drop the job if no worker has it yet."""
        if self.slot is None and not self.done:
            self.pool.queue.remove(self)
            self.done, self.failure = True, "cancelled"
            return True
        return False


class _Slot:
    """One worker process and the job it runs."""

    def __init__(self, pool: ProcessPool, index: int) -> None:
        self.conn, child = pool.ctx.Pipe(duplex=True)
        args = pool.setup_args(index) if callable(pool.setup_args) else pool.setup_args
        self.proc = pool.ctx.Process(
            target=_worker_main,
            args=(child, pool.settings, pool.setup, args, pool.load_weights),
            daemon=True,
            name=f"{pool.name}-{index}",
        )
        self.proc.start()
        child.close()
        self.job: Job | None = None
        self.weights_version = None
        self.has_weights = False

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(STOP_GRACE_S)
        self.conn.close()

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        self.proc.join(STOP_GRACE_S)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join(STOP_GRACE_S)
        self.conn.close()


def _death_text(exitcode: int | None, job_name: str) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"WorkerDied: the worker process was killed by {name} during the {job_name}"
    return f"WorkerDied: the worker process exited with code {exitcode} during the {job_name}"


class JobPool:
    """What every pool shares: the queue of jobs, the published weights, giving a job to a free worker (or
    to the one it is for) and waiting for answers. A pool keeps ``slots`` (each with the ``job`` it runs,
    None when idle) and implements ``_give(i, job)`` (send ``job`` to worker ``i``), ``_pump(timeout)``
    (read the answers that arrive within ``timeout`` s; the jobs that finished) and ``close()``:
    :class:`ProcessPool` here, :class:`~hylear_sumo.parallel.ray_pool.RayPool` on a Ray cluster."""

    queue: deque
    slots: list
    weights: Weights | None

    # --- giving out work ---------------------------------------------------------------------------------
    def publish(self, weights: Weights) -> None:
        """The weights every worker acts with from its next job on."""
        self.weights = weights

    def submit(self, fn: Callable, job, worker: int | None = None) -> Job:
        """Queue ``fn(state, job)`` for the next free worker (``worker``: for that one only)."""
        if worker is not None and not 0 <= worker < len(self.slots):
            raise ValueError(f"no worker {worker} in a pool of {len(self.slots)}")
        j = Job(self, fn, job, worker)
        self.queue.append(j)
        self._dispatch()
        return j

    def map(self, fn: Callable, jobs: Iterable) -> list:
        """Every job's answer, in the jobs' order (:class:`WorkerFailed` for the first that got none)."""
        return [j.result() for j in [self.submit(fn, job) for job in jobs]]

    def _dispatch(self) -> None:
        for i, slot in enumerate(self.slots):
            if slot.job is None:
                job = next((j for j in self.queue if j.worker in (None, i)), None)
                if job is not None:
                    self.queue.remove(job)
                    self._give(i, job)

    # --- taking answers ----------------------------------------------------------------------------------
    def _pump_timeout(self, busy: list, timeout: float | None) -> float | None:
        """``timeout`` cut short at the first deadline of the jobs in the ``busy`` slots."""
        deadlines = [d for d in (s.job.deadline(self.timeout_s) for s in busy) if d is not None]
        if deadlines:
            first = min(deadlines) - time.monotonic()
            timeout = max(0.0, first if timeout is None else min(timeout, first))
        return timeout

    def _overrun(self, job: Job, now: float, starter: str = "the worker", start_hint: str = "") -> str | None:
        """The failure text of a job past its deadline (``starter``: what failed to start, ``start_hint``:
        what follows a start-up timeout), None while it has time left."""
        deadline = job.deadline(self.timeout_s)
        if deadline is None or now <= deadline:
            return None
        if job.running_since is None:
            return f"Timeout: {starter} did not start within {config.WORKER_START_TIMEOUT_S:g} s{start_hint}"
        return f"Timeout: no result after {self.timeout_s:g} s; worker killed"

    def _finish(self, i: int, job: Job, finished: list) -> None:
        """Worker ``i`` is done with ``job``: free its slot and give it the next job."""
        job.done = True
        self.slots[i].job = None
        finished.append(job)
        self._dispatch()

    def wait(self, jobs: Iterable[Job] | None = None, timeout: float | None = None) -> list[Job]:
        """Wait until one of ``jobs`` (default: every job given out or queued) is done or ``timeout``
        seconds pass; the done ones, in the order they finished (jobs done earlier first)."""
        jobs = list(jobs) if jobs is not None else [s.job for s in self.slots if s.job is not None] + list(self.queue)
        deadline = None if timeout is None else time.monotonic() + timeout
        while jobs and not any(j.done for j in jobs):
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                break
            self._pump(left)
        return [j for j in jobs if j.done]

    def as_completed(self, jobs: Iterable[Job]) -> Iterator[Job]:
        """``jobs`` as they finish (each worker gets its next job before its last one is handed back)."""
        pending = list(jobs)
        while pending:
            done = [j for j in pending if j.done] or self._pump(None)
            for j in done:
                if j in pending:
                    pending.remove(j)
                    yield j

    def _give(self, i: int, job: Job) -> None:
        raise NotImplementedError

    def _pump(self, timeout: float | None) -> list[Job]:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError

    def __enter__(self) -> JobPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class ProcessPool(JobPool):
    """``workers`` worker processes; ``setup(*setup_args)`` builds each one's state (``setup_args`` may be a
    function of the worker's index), ``fn(state, job)`` answers a job, ``load_weights(state, weights)``
    takes the published :class:`Weights`. ``fn``, ``setup`` and ``load_weights`` are module-level
    functions (they are pickled by name). ``job_name`` names a job in the failures' reasons."""

    def __init__(
        self,
        workers: int,
        setup: Callable,
        setup_args: tuple | Callable[[int], tuple] = (),
        *,
        settings: WorkerSettings = WorkerSettings(),
        load_weights: Callable | None = None,
        timeout_s: float | None = None,
        name: str = "worker",
        job_name: str = "job",
    ) -> None:
        self.ctx = mp.get_context("spawn")
        self.setup, self.setup_args, self.settings = setup, setup_args, settings
        self.load_weights = load_weights
        self.timeout_s = timeout_s or None
        self.name, self.job_name = name, job_name
        self.queue: deque[Job] = deque()
        self.weights: Weights | None = None
        self.replaced = 0
        self.slots: list[_Slot] = []
        try:
            for i in range(max(1, int(workers))):
                self.slots.append(_Slot(self, i))
        except BaseException:
            self.close()
            raise

    def _give(self, i: int, job: Job) -> None:
        """Send ``job`` (and the newest weights, if the worker lacks them) to worker ``i``; a worker that
        died while idle is replaced first."""
        for attempt in (0, 1):
            slot = self.slots[i]
            w = self.weights
            try:
                if w is not None and (not slot.has_weights or slot.weights_version != w.version):
                    slot.conn.send(("weights", w))
                    slot.weights_version, slot.has_weights = w.version, True
                slot.conn.send(("job", (job.fn, job.payload)))
            except (BrokenPipeError, OSError):
                if attempt:
                    raise
                self._replace(i)
                continue
            job.slot, job.started = i, time.monotonic()
            slot.job = job
            return

    # --- taking answers ----------------------------------------------------------------------------------
    def _pump(self, timeout: float | None) -> list[Job]:
        """Read what the workers sent within ``timeout`` s; the jobs that finished, in the slots' order."""
        busy = [s for s in self.slots if s.job is not None]
        if not busy:
            return []
        timeout = self._pump_timeout(busy, timeout)
        wait_for_ready([s.conn for s in busy] + [s.proc.sentinel for s in busy], timeout)
        finished = []
        for i, slot in enumerate(self.slots):
            job = slot.job
            if job is None:
                continue
            got = False
            while not got and slot.conn.poll():
                try:
                    kind, payload = slot.conn.recv()
                except (EOFError, OSError):
                    break
                if kind == "started":
                    job.started = job.running_since = time.monotonic()
                else:
                    got = True
                    job.answer, job.failure = (payload, None) if kind == "ok" else (None, payload)
            if not got and not slot.proc.is_alive():
                slot.proc.join()
                job.failure = _death_text(slot.proc.exitcode, self.job_name)
                self._replace(i)
                got = True
            elif not got and (overrun := self._overrun(job, time.monotonic())) is not None:
                job.failure = overrun
                self._replace(i)
                got = True
            if got:
                self._finish(i, job, finished)
        return finished

    def _replace(self, i: int) -> None:
        self.slots[i].kill()
        self.replaced += 1
        self.slots[i] = _Slot(self, i)

    # --- the end -----------------------------------------------------------------------------------------
    def close(self) -> None:
        """Queued jobs dropped, idle workers told to stop, busy ones killed."""
        for job in list(self.queue):
            job.cancel()
        for slot in self.slots:
            if slot.job is None:
                slot.stop()
            else:
                slot.job.done, slot.job.failure = True, "cancelled: the pool was closed"
                slot.kill()
        self.slots = []
