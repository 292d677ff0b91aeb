"""What runs inside a worker process: one Session for all of its episodes, agents kept per method.

libsumo runs one simulation per process, so every worker (a local process or a Ray actor) owns one
:class:`~hylear_sumo.sim.session.Session`, made on its first episode and reused. Any exception of an
episode (SUMO, the agent, the metrics) becomes an ``error`` result with its message; the session is
then closed and made afresh for the next episode, so a half-run episode cannot leak into the next.
A worker that dies (a crash inside SUMO's C++) or overruns its time is the executor's business.
"""

from __future__ import annotations

import os
import socket
import sys
import time
import traceback

from hylear_sumo.metrics.trace import PathRecorder, trace_frame
from hylear_sumo.runner.methods import MethodSpec, describe_agent, load_plugins, method_version

_state: dict = {"session": None, "seed": None, "agents": {}}


def init_worker(log_file: str | None, verbose: bool, plugins: list[str]) -> None:
    """Once per worker: SUMO's messages to the log file (unless verbose), plugin agents imported."""
    if not verbose and log_file:
        from pathlib import Path

        Path(log_file).parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(log_file, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        sys.stderr.flush()
        os.dup2(fd, 2)
        os.close(fd)
    load_plugins(plugins)


def _session(seed: int):
    from hylear_sumo.sim.session import Session

    if _state["session"] is None or _state["seed"] != seed:
        if _state["session"] is not None:
            _state["session"].close()
        _state["session"] = Session(seed=seed)
        _state["seed"] = seed
    return _state["session"]


def _drop_session() -> None:
    session = _state["session"]
    _state["session"] = None
    if session is not None:
        try:
            session.close()
        except Exception:  # noqa: BLE001 - it is being thrown away
            pass


def _agent(spec: MethodSpec):
    key = (spec.name, spec.options_json)
    if key not in _state["agents"]:
        agent = spec.make()
        meta = describe_agent(agent)
        _state["agents"][key] = (agent, meta)
    return _state["agents"][key]


def _error_text(exc: BaseException) -> str:
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (at {os.path.basename(frames[-1].filename)}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {exc}{where}"


def execute(task: dict) -> dict:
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
        agent, meta = _agent(spec)
        out["meta"] = meta
        recorder = PathRecorder(agent) if task.get("traces") else None
        if "sumocfg" in task["scene"]:  # a live episode (bench --suite live, docs/live.md)
            from hylear_sumo.runner.live import execute_live

            execute_live(task, agent, out)
            out["wall_s"] = time.perf_counter() - t0
            out["method_version"] = method_version(meta)
            return out
        scene = Scene(**task["scene"])
        session = _session(int(task["seed"]))
        result = run_episode(scene, recorder or agent, session, seed=int(task["seed"]))
        out["metrics"] = result.metrics.to_dict()
        if task.get("traces"):
            out["trace"] = trace_frame(result, recorder)
    except Exception as exc:  # noqa: BLE001 - every failure of an episode is a result
        out.update(status="error", error=_error_text(exc), metrics=None, trace=None)
        _drop_session()
        if "sumocfg" in task.get("scene", {}):
            from hylear_sumo.runner.live import drop_live_session

            drop_live_session()
    out["wall_s"] = time.perf_counter() - t0
    if out["meta"] is not None:
        out["method_version"] = method_version(out["meta"])
    return out
