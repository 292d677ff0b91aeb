"""The two cheap reference agents that keep the table honest (methods.md, introduction)."""

from __future__ import annotations

from hylear_sumo import config
from hylear_sumo.agents.base import Decision, EpisodeContext
from hylear_sumo.sim import safety
from hylear_sumo.sim.world import WorldState

ACCELERATE, MAINTAIN, BRAKE = 0, 1, 2


class ConstantAgent:
    """Keeps accelerating to the speed limit and never brakes."""

    name = "constant"

    def reset(self, context: EpisodeContext) -> None:
        pass

    def act(self, observation: WorldState) -> Decision:
        return Decision(ACCELERATE)


class TTCAgent:
    """Brakes when a visible road user's constant-velocity path meets the ego's within the horizon.

    Pedestrians are discs, vehicles are covered by discs along their length; the ego is predicted
    along its path (the lane centre line) at its current speed. Otherwise it accelerates to the limit.
    """

    name = "ttc"

    def __init__(self, horizon: float = config.TTC_HORIZON) -> None:
        self.horizon = horizon

    def reset(self, context: EpisodeContext) -> None:
        self.path = context.route

    def act(self, observation: WorldState) -> Decision:
        e = observation.ego
        centres, velocities, radii, _ = safety.cover_discs(observation.actors)
        s0, _ = self.path.project(e.x, e.y)
        soonest = safety.path_conflict_time(self.path, s0, e.speed, centres, velocities, radii, self.horizon)
        return Decision(BRAKE if soonest <= self.horizon else ACCELERATE, info={"ttc": soonest})
