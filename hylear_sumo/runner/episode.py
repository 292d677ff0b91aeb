"""One episode: scene → session → observation → agent → action → session, with its trace and metrics."""

from __future__ import annotations

import time
from dataclasses import dataclass

from hylear_sumo.agents.base import Agent
from hylear_sumo.metrics import perceived_risk
from hylear_sumo.metrics.episode import EpisodeMetrics, episode_metrics
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.session import Session
from hylear_sumo.sim.world import WorldState


@dataclass
class EpisodeResult:
    scene: Scene
    agent: str
    seed: int
    metrics: EpisodeMetrics
    trace: Trace


def run_episode(scene: Scene, agent: Agent, session: Session, seed: int = 0) -> EpisodeResult:
    """Run ``agent`` on ``scene`` until goal, crash or the step limit."""
    state = session.reset(scene)
    context = EpisodeContext.of(session, seed)
    agent.reset(context)
    trace = Trace(actor_ids=state.actors.ids, static_risk=perceived_risk.static_points(context))
    trace = drive(agent, session, state, trace)
    return EpisodeResult(scene=scene, agent=agent.name, seed=seed, metrics=episode_metrics(trace), trace=trace)


def drive(agent: Agent, session, state: WorldState, trace: Trace) -> Trace:
    """The control loop of an episode: observe, decide (timed), step, record, until the session is done.
    ``session`` is any session with ``step``, ``done`` and ``last_executed_action`` (CTS or live)."""
    trace.record(state, state.ego.speed, -1, -1, 0.0)
    clock = time.perf_counter
    while not session.done:
        observation = state.observed()
        t0 = clock()
        decision = agent.act(observation)
        exec_ms = (clock() - t0) * 1e3
        speed_before = state.ego.speed
        state = session.step(decision.action, decision.path)
        trace.record(state, speed_before, decision.action, session.last_executed_action, exec_ms, decision.info)
    return trace
