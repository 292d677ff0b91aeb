"""The agent interface: reset with the episode's context, act on each observation.

An agent returns a speed action (:mod:`hylear_sumo.actions`: accelerate, maintain, brake) and,
optionally, the path the ego should follow; without one the ego keeps to its lane centre line. The
episode's context is the simulation layer's (:class:`~hylear_sumo.sim.context.EpisodeContext`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from hylear_sumo.agents.options import AgentError
from hylear_sumo.geometry import Polyline
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import WorldState

__all__ = ["Agent", "AgentError", "Decision", "EpisodeContext"]


@dataclass(frozen=True)
class Decision:
    action: int
    path: Polyline | None = None
    info: dict = field(default_factory=dict)  # what the agent wants traced (risk, rule, ...)


class Agent(Protocol):
    name: str

    def reset(self, context: EpisodeContext) -> None: ...

    def act(self, observation: WorldState) -> Decision: ...
