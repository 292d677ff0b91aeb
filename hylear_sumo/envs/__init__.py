"""Gymnasium environments of the benchmark (``hylear_sumo/CTS-v0``) and their vector envs.

Registration: see :mod:`hylear_sumo.gym_registration` (the ``gymnasium.envs`` entry point, called by
the installed start-up hook once gymnasium is imported). Importing this package registers as well.
"""

from __future__ import annotations

import functools
import signal
import time

from gymnasium.vector import AsyncVectorEnv
from gymnasium.vector.async_vector_env import AsyncState

from hylear_sumo.envs.cts_env import CTSEnv, SharedSimulationError
from hylear_sumo.gym_registration import ENV_ID, register_envs

#: Start method of the worker processes of vector envs: "spawn" starts each worker from a fresh
#: interpreter, so none inherits a parent's libsumo simulation.
VECTOR_CONTEXT = "spawn"


def make_vector_env(num_envs: int, *, vectorization: str = "async", context: str | None = VECTOR_CONTEXT, **env_kwargs):
    """``num_envs`` CTSEnvs, each in its own subprocess (``gymnasium.vector.AsyncVectorEnv``; a worker
    that dies raises :class:`VectorWorkerDied`, one line naming the worker and how it died).

    ``env_kwargs`` go to every :class:`CTSEnv`. ``vectorization="sync"`` is allowed for one env only:
    libsumo runs one simulation per process. Worker processes are started with ``context`` ("spawn" by
    default), so a script that builds vector envs needs the ``if __name__ == "__main__":`` guard.
    """
    import gymnasium

    num_envs = int(num_envs)
    if num_envs < 1:
        raise ValueError(f"num_envs must be at least 1, got {num_envs}")
    env_kwargs.pop("max_episode_steps", None)  # gymnasium.make_vec may pass the spec's (None)
    fns = [functools.partial(CTSEnv, **env_kwargs) for _ in range(num_envs)]
    if vectorization == "sync":
        if num_envs > 1:
            raise ValueError(
                "a SyncVectorEnv of CTSEnvs can hold one env only (one libsumo simulation per "
                "process): use vectorization='async'"
            )
        return gymnasium.vector.SyncVectorEnv(fns)
    if vectorization != "async":
        raise ValueError(f"vectorization must be 'async' or 'sync', got {vectorization!r}")
    return CTSVectorEnv(fns, context=context)


class VectorWorkerDied(RuntimeError):
    """A worker process of a vector env died (killed, out of memory, a crash inside SUMO)."""


class CTSVectorEnv(AsyncVectorEnv):
    """``gymnasium.vector.AsyncVectorEnv`` that says in one line which worker died and how, instead of
    the bare ``EOFError`` or ``BrokenPipeError`` of its pipe, and that closes without hanging on it."""

    def _died(self) -> VectorWorkerDied:
        deadline = time.monotonic() + 1.0  # a broken pipe can come a moment before the exit status
        while all(p.is_alive() for p in self.processes) and time.monotonic() < deadline:
            time.sleep(0.02)
        dead = []
        for i, p in enumerate(self.processes):
            if not p.is_alive():
                code = p.exitcode
                how = (
                    f"was killed by {signal.Signals(-code).name}"
                    if code is not None and code < 0
                    else (f"exited with code {code}")
                )
                dead.append(f"worker {i} (pid {p.pid}) {how}")
        self._state = AsyncState.DEFAULT
        what = "; ".join(dead) or "a worker closed its pipe"
        return VectorWorkerDied(f"vector env: {what}; it cannot go on: close it and make a new one")

    def _guard(self, call, *args, **kwargs):
        try:
            return call(*args, **kwargs)
        except (EOFError, BrokenPipeError, ConnectionResetError):
            raise self._died() from None

    def reset_async(self, *args, **kwargs):
        return self._guard(super().reset_async, *args, **kwargs)

    def reset_wait(self, *args, **kwargs):
        return self._guard(super().reset_wait, *args, **kwargs)

    def step_async(self, *args, **kwargs):
        return self._guard(super().step_async, *args, **kwargs)

    def step_wait(self, *args, **kwargs):
        return self._guard(super().step_wait, *args, **kwargs)

    def call_async(self, *args, **kwargs):
        return self._guard(super().call_async, *args, **kwargs)

    def call_wait(self, *args, **kwargs):
        return self._guard(super().call_wait, *args, **kwargs)

    def close_extras(self, timeout=None, terminate: bool = False) -> None:
        # a dead worker cannot answer "close": terminate the others instead of failing on its pipe
        dead = any(not p.is_alive() for p in self.processes)
        try:
            super().close_extras(timeout, terminate=terminate or dead)
        except (EOFError, BrokenPipeError, ConnectionResetError):
            for p in self.processes:
                if p.is_alive():
                    p.terminate()
                p.join()


register_envs()

__all__ = [
    "ENV_ID",
    "CTSEnv",
    "CTSVectorEnv",
    "SharedSimulationError",
    "VectorWorkerDied",
    "make_vector_env",
    "register_envs",
]
