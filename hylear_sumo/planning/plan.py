"""What a path source gives every step (:class:`PathPlan`), the path-source interface, the hold check
that agents apply to a blocked plan, and the ``lane`` source (:class:`LanePath`). The registry of the
sources by name is :mod:`hylear_sumo.planning.paths`; ``astar`` and ``hybrid`` are in
:mod:`hylear_sumo.planning.sources`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.ego import braking_distance
from hylear_sumo.sim.world import WorldState


@dataclass(frozen=True)
class PathPlan:
    path: Polyline
    risk: float | None = None  # normalised perceived risk of the selected path, when known
    rule: str | None = None  # the rule that decided the choice, when a rulebook chose
    blocked: bool = False  # no free path was found; ``path`` is the last good one or the lane
    candidates: tuple[Polyline, ...] = ()
    info: dict = field(default_factory=dict)

    def trace_info(self) -> dict:
        return {"risk": self.risk, "rule": self.rule, "blocked": self.blocked, **self.info}


def must_hold(plan: PathPlan, ego_s: float, speed: float) -> bool:
    """True when a blocked plan asks the ego to hold at ``info["stop_s"]`` (route arc) and braking
    now is needed to stop there (the planner's hold point, from where it can still pull out)."""
    stop_s = plan.info.get("stop_s") if plan.blocked else None
    if stop_s is None:
        return False
    return stop_s - ego_s <= braking_distance(speed) + config.HOLD_MARGIN


class PathSource(Protocol):
    name: str

    def reset(self, context: EpisodeContext) -> None: ...

    def plan(self, observation: WorldState) -> PathPlan: ...


class LanePath:
    """The ego's lane centre line, every step (the ``lane`` path source)."""

    name = "lane"

    def reset(self, context: EpisodeContext) -> None:
        self._plan = PathPlan(context.route)

    def plan(self, observation: WorldState) -> PathPlan:
        return self._plan
