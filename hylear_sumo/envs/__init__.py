"""Gymnasium environments of the benchmark (``hylear_sumo/CTS-v0``) and their vector envs.

Registration: see :mod:`hylear_sumo.gym_registration` (the ``gymnasium.envs`` entry point, called by
the installed start-up hook once gymnasium is imported). Importing this package registers as well.
"""

from __future__ import annotations

import functools

from hylear_sumo.envs.cts_env import CTSEnv, SharedSimulationError
from hylear_sumo.gym_registration import ENV_ID, register_envs

#: Start method of the worker processes of vector envs: "spawn" starts each worker from a fresh
#: interpreter, so none inherits a parent's libsumo simulation.
VECTOR_CONTEXT = "spawn"


def make_vector_env(num_envs: int, *, vectorization: str = "async", context: str | None = VECTOR_CONTEXT, **env_kwargs):
    """``num_envs`` CTSEnvs, each in its own subprocess (``gymnasium.vector.AsyncVectorEnv``).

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
            raise ValueError("a SyncVectorEnv of CTSEnvs can hold one env only (one libsumo simulation per "
                             "process): use vectorization='async'")  # fmt: skip
        return gymnasium.vector.SyncVectorEnv(fns)
    if vectorization != "async":
        raise ValueError(f"vectorization must be 'async' or 'sync', got {vectorization!r}")
    return gymnasium.vector.AsyncVectorEnv(fns, context=context)


register_envs()

__all__ = ["ENV_ID", "CTSEnv", "SharedSimulationError", "make_vector_env", "register_envs"]
