"""One episode: scene → session → observation → agent → action → session, with its trace and metrics."""

from __future__ import annotations

import time
from dataclasses import dataclass

from hylear_sumo.agents.base import Agent
from hylear_sumo.metrics import perceived_risk
from hylear_sumo.metrics.episode import EpisodeMetrics, episode_metrics
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.base import SimSession
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.live_config import LiveScene
from hylear_sumo.sim.world import WorldState


@dataclass
class EpisodeResult:
    scene: Scene | LiveScene
    agent: str
    seed: int
    metrics: EpisodeMetrics
    trace: Trace


def run_episode(scene: Scene | LiveScene, agent: Agent, session: SimSession, seed: int = 0) -> EpisodeResult:
    """Run ``agent`` on ``scene`` in ``session`` (CTS or live) until goal, crash or the step limit (or,
    live, until SUMO removes the ego). The trace has per-actor columns where the actors are fixed."""
    state = session.reset(scene)
    context = EpisodeContext.of(session, seed)
    agent.reset(context)
    actor_ids = state.actors.ids if session.fixed_actors else ()
    trace = Trace(actor_ids=actor_ids, static_risk=perceived_risk.static_points(context))
    trace = drive(agent, session, state, trace)
    return EpisodeResult(scene=scene, agent=agent.name, seed=seed, metrics=episode_metrics(trace), trace=trace)


def drive(agent: Agent, session: SimSession, state: WorldState, trace: Trace) -> Trace:
    """The control loop of an episode: observe, decide (timed), step, record, until the session is done."""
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
