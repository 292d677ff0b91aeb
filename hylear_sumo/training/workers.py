"""Episodes in parallel processes, for the learners that collect with a policy or a planner.

On this 2-core machine a step-synchronous vector env is slower than one process
(shared/spec/cpu-learning.md), so A2C-CADRL-p and HyLEAP hand *whole rollouts* to worker processes: a
job is one episode, or (A2C-CADRL-p) the next segment of the episode the worker drives, with the
weights to act with as numpy arrays; the answer its arrays. Each worker is ``spawn``ed with its own
libsumo, keeps what ``setup`` built (its simulation, its agents) between jobs, uses one torch thread,
writes SUMO's messages to the SUMO log, ignores SIGINT (the learner handles Ctrl-C and ends the pool),
and dies with the learner (Linux's parent-death signal), so a kill -9 of the learner leaves no worker
behind.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import signal
from collections.abc import Callable, Iterable
from concurrent.futures import Future, ProcessPoolExecutor

_STATE: dict = {}


def _die_with_parent() -> None:
    """Linux: SIGTERM this process when its parent dies, even in the middle of a job."""
    import ctypes
    import sys

    if not sys.platform.startswith("linux"):
        return
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _init(setup: Callable, args: tuple) -> None:
    import torch

    from hylear_sumo.sim.logs import default_log_file, native_stderr_to

    _die_with_parent()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    torch.set_num_threads(1)
    stack = contextlib.ExitStack()
    stack.enter_context(native_stderr_to(default_log_file()))
    _STATE["stack"] = stack
    _STATE["worker"] = setup(*args)


def _call(fn: Callable, job):
    return fn(_STATE["worker"], job)


class EpisodePool:
    """``workers`` processes; ``setup(*setup_args)`` builds each one's state, ``fn(state, job)`` runs a job."""

    def __init__(self, workers: int, setup: Callable, setup_args: tuple = ()) -> None:
        self.workers = int(workers)
        self.executor = ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=mp.get_context("spawn"),
            initializer=_init,
            initargs=(setup, setup_args),
        )

    def submit(self, fn: Callable, job) -> Future:
        return self.executor.submit(_call, fn, job)

    def map(self, fn: Callable, jobs: Iterable) -> list:
        """Every job's answer, in the jobs' order."""
        return [f.result() for f in [self.submit(fn, job) for job in jobs]]

    def close(self) -> None:
        self.executor.shutdown(wait=True, cancel_futures=True)

    def __enter__(self) -> EpisodePool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def to_numpy(state: dict) -> dict:
    """A state dict (nested dicts of tensors) as numpy arrays: what a job carries to a worker."""
    return {k: to_numpy(v) if isinstance(v, dict) else v.detach().cpu().numpy().copy() for k, v in state.items()}


def from_numpy(state: dict) -> dict:
    import torch

    return {k: from_numpy(v) if isinstance(v, dict) else torch.from_numpy(v) for k, v in state.items()}
