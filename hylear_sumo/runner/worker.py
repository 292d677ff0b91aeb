"""What runs inside a worker process: one Session for all of its episodes, agents kept per method.

libsumo runs one simulation per process, so every worker (a local process of the pool, or a Ray actor)
owns one :class:`EpisodeWorker`, whose :class:`~hylear_sumo.sim.session.Session` is made on its first
episode and reused. Any exception of an episode (SUMO, the agent, the metrics) becomes an ``error``
result with its message; the session is then closed and made afresh for the next episode, so a
half-run episode cannot leak into the next. A worker that dies (a crash inside SUMO's C++) or overruns
its time is the executor's business.
"""

from __future__ import annotations

import os
import socket
import time
import traceback

from hylear_sumo.metrics.trace import PathRecorder, trace_frame
from hylear_sumo.runner.methods import MethodSpec, describe_agent, load_plugins, method_version


def _error_text(exc: BaseException) -> str:
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (at {os.path.basename(frames[-1].filename)}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{where}"


class EpisodeWorker:
    """A worker's simulation (CTS and live) and its agents, one per method and options."""

    def __init__(self, plugins: list[str] | tuple[str, ...] = ()) -> None:
        load_plugins(list(plugins))
        self.session = None
        self.seed: int | None = None
        self.live = None
        self.agents: dict = {}

    def _session(self, seed: int):
        from hylear_sumo.sim.session import Session

        if self.session is None or self.seed != seed:
            if self.session is not None:
                self.session.close()
            self.session = Session(seed=seed)
            self.seed = seed
        return self.session

    def _drop_sessions(self, live: bool) -> None:
        """After a failed episode: the CTS session (and the live one, after a live episode) closed."""
        dropped = [self.session] + ([self.live] if live else [])
        self.session = None
        if live:
            self.live = None
        for s in dropped:
            if s is not None:
                try:
                    s.close()
                except Exception:  # noqa: BLE001 - it is being thrown away
                    pass

    def _agent(self, spec: MethodSpec):
        key = (spec.name, spec.options_json)
        if key not in self.agents:
            agent = spec.make()
            self.agents[key] = (agent, describe_agent(agent))
        return self.agents[key]

    def execute(self, task: dict) -> dict:
        """Run one episode task; never raises. ``task``: method, options, scene (dict), seed, traces."""
        from hylear_sumo.runner.episode import run_episode
        from hylear_sumo.scenarios.scenes import Scene

        t0 = time.perf_counter()
        out: dict = {
            "status": "ok",
            "error": None,
            "metrics": None,
            "trace": None,
            "meta": None,
            "host": socket.gethostname(),
            "pid": os.getpid(),
        }
        try:
            spec = MethodSpec(task["method"], task["options"])
            agent, meta = self._agent(spec)
            out["meta"] = meta
            recorder = PathRecorder(agent) if task.get("traces") else None
            if "sumocfg" in task["scene"]:  # a live episode (bench --suite live, docs/live.md)
                from hylear_sumo.runner.live import execute_live, live_session

                self.live = live_session(self.live)
                execute_live(task, agent, out, self.live)
                out["wall_s"] = time.perf_counter() - t0
                out["method_version"] = method_version(meta)
                return out
            scene = Scene(**task["scene"])
            session = self._session(int(task["seed"]))
            result = run_episode(scene, recorder or agent, session, seed=int(task["seed"]))
            out["metrics"] = result.metrics.to_dict()
            if task.get("traces"):
                out["trace"] = trace_frame(result, recorder)
        except Exception as exc:  # noqa: BLE001 - every failure of an episode is a result
            out.update(status="error", error=_error_text(exc), metrics=None, trace=None)
            self._drop_sessions(live="sumocfg" in task.get("scene", {}))
        out["wall_s"] = time.perf_counter() - t0
        if out["meta"] is not None:
            out["method_version"] = method_version(out["meta"])
        return out


def run_task(worker: EpisodeWorker, task: dict) -> dict:
    """A pool job: one episode task on this process's worker."""
    return worker.execute(task)
