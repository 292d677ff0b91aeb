"""Live episodes (docs/live.md): a SUMO scenario with SUMO's own traffic, the ego driven by an agent.

``run_live_episode`` is :func:`hylear_sumo.runner.episode.run_episode` for a
:class:`~hylear_sumo.sim.live.LiveSession`, with the scene's seed as the agent's: the same agents, the
same trace (without per-actor columns: the actors near the ego change from step to step) and the same
metrics. ``live_tasks`` and
``execute_live`` are the live suite of ``hylear-sumo bench``: N seeded episodes of a scenario into the
same results store and the same Table 1.
"""

from __future__ import annotations

from hylear_sumo.agents.base import Agent
from hylear_sumo.runner.episode import EpisodeResult, run_episode
from hylear_sumo.sim.base import SimSession
from hylear_sumo.sim.live import LiveScene, LiveSession

#: The ``split`` recorded with live bench runs and their episodes.
LIVE_SPLIT = "live"


def run_live_episode(scene: LiveScene, agent: Agent, session: SimSession, seed: int | None = None) -> EpisodeResult:
    """Run ``agent`` on the live ``scene`` (its seed is SUMO's and the agent's) until goal, crash or the
    step limit, or until SUMO removes the ego."""
    return run_episode(scene, agent, session, scene.seed if seed is None else seed)


def live_session(session: LiveSession | None) -> LiveSession:
    """``session`` if it can run the next live episode, else a new one (a worker keeps it between episodes)."""
    return session if session is not None and session._started else LiveSession()


def execute_live(task: dict, agent, out: dict, session: LiveSession) -> None:
    """The live part of :meth:`~hylear_sumo.runner.worker.EpisodeWorker.execute`: fills ``out``."""
    scene = LiveScene(**{k: v for k, v in task["scene"].items() if k != "scenario"})
    result = run_live_episode(scene, agent, session)
    out["metrics"] = result.metrics.to_dict()
    out["in_radius_max"] = max(session.in_radius, default=0)
    if task.get("traces"):
        out["trace"] = result.trace.to_frame()


def live_scenes(sumocfg: str, ego: str | None, ego_type: str | None, episodes: int, seed: int = 0) -> list[LiveScene]:
    """``episodes`` live scenes with seeds ``seed`` .. ``seed + episodes - 1``."""
    return [LiveScene(str(sumocfg), ego, ego_type, seed + i) for i in range(episodes)]
