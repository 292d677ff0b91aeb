"""Module-level jobs for tests/test_parallel.py (a spawned worker imports them by name)."""

from __future__ import annotations

import os
import signal
import time


class Counter:
    """A worker's state: what it was built with, the weights it got, the jobs it ran."""

    def __init__(self, tag: str) -> None:
        self.tag, self.loads, self.jobs, self.version = tag, [], 0, None


class SlowCounter(Counter):
    """A state that takes 1.5 s to build (a worker's imports and simulation on a loaded machine)."""

    def __init__(self, tag: str) -> None:
        time.sleep(1.5)
        super().__init__(tag)


def load(state: Counter, weights) -> None:
    state.loads.append(weights.version)
    state.version = weights.version


def echo(state: Counter, job):
    state.jobs += 1
    return {"tag": state.tag, "job": job, "pid": os.getpid(), "jobs": state.jobs, "version": state.version}


def stats(state: Counter, job):
    return {"loads": list(state.loads), "pid": os.getpid()}


def weights_sum(state: Counter, job):
    return state.version


def fail(state, job):
    raise ValueError(f"bad job {job}")


def crash(state, job):
    os.kill(os.getpid(), signal.SIGSEGV)


def sleep(state, job):
    time.sleep(job)
    return job


def sigint_ignored(state, job):
    return signal.getsignal(signal.SIGINT) == signal.SIG_IGN


def stderr_line(state, job):
    os.write(2, f"{job}\n".encode())
    return True


def broken_setup(tag: str):
    raise RuntimeError(f"cannot build {tag}")


def pool_then_wait() -> None:  # pragma: no cover - the parent process that test_parallel kills
    """A process with a 2-worker pool whose workers are busy in long jobs (so only the parent-death
    signal can end them, not the end of their pipe): prints the workers' pids, waits to be killed."""
    from hylear_sumo.parallel import ProcessPool

    pool = ProcessPool(2, Counter, ("orphan",))
    busy = [pool.submit(sleep, 600, worker=w) for w in (0, 1)]
    while not all(job.running for job in busy):
        pool.wait(busy, timeout=0.1)
    pool.wait(busy, timeout=2.0)  # the "started" messages read: both are inside their job
    print(" ".join(str(s.proc.pid) for s in pool.slots), flush=True)
    time.sleep(600)


if __name__ == "__main__":
    pool_then_wait()
