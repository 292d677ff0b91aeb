"""The two cheap reference agents that keep the table honest (methods.md, introduction)."""

from __future__ import annotations

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE
from hylear_sumo.agents.base import AgentError, Decision, EpisodeContext
from hylear_sumo.agents.options import CONSTANT, TTC, OptionError
from hylear_sumo.planning.paths import make_path_source
from hylear_sumo.planning.plan import must_hold
from hylear_sumo.sim import safety
from hylear_sumo.sim.world import WorldState


def _checked(agent, options: dict) -> dict:
    """The agent's options checked against its schema (``AgentError``, one line)."""
    try:
        return agent.option_schema.check(agent.name, options)
    except OptionError as exc:
        raise AgentError(str(exc)) from None


def conflict_time(observation: WorldState, path, horizon: float) -> float:
    """First time within ``horizon`` at which a road user of ``observation`` (pedestrians as discs,
    vehicles covered by discs) on its constant-velocity path meets the ego driving ``path`` at its
    current speed; inf if none. The ttc agent's test, and the learned methods' shield."""
    e = observation.ego
    centres, velocities, radii, _ = safety.cover_discs(observation.actors)
    s0, _ = path.project(e.x, e.y)
    return safety.path_conflict_time(path, s0, e.speed, centres, velocities, radii, horizon)


class ConstantAgent:
    """Keeps accelerating to the speed limit and never brakes."""

    name = "constant"
    option_schema = CONSTANT

    def __init__(self, path: str = "lane") -> None:
        o = _checked(self, {"path": path})
        self.paths = make_path_source(o["path"])

    def reset(self, context: EpisodeContext) -> None:
        self.paths.reset(context)

    def act(self, observation: WorldState) -> Decision:
        plan = self.paths.plan(observation)
        return Decision(ACCELERATE, path=plan.path, info=plan.trace_info())


class TTCAgent:
    """Brakes when a visible road user's constant-velocity path meets the ego's within the horizon.

    Pedestrians are discs, vehicles are covered by discs along their length; the ego is predicted
    along its path (the lane centre line) at its current speed. Otherwise it accelerates to the limit.
    """

    name = "ttc"
    option_schema = TTC

    def __init__(self, path: str = "lane", horizon: float = config.TTC_HORIZON) -> None:
        o = _checked(self, {"path": path, "horizon": horizon})
        self.paths = make_path_source(o["path"])
        self.horizon = o["horizon"]

    def reset(self, context: EpisodeContext) -> None:
        self.paths.reset(context)

    def act(self, observation: WorldState) -> Decision:
        plan = self.paths.plan(observation)
        e = observation.ego
        soonest = conflict_time(observation, plan.path, self.horizon)
        action = BRAKE if soonest <= self.horizon or must_hold(plan, e.s, e.speed) else ACCELERATE
        return Decision(action, path=plan.path, info={"ttc": soonest, **plan.trace_info()})
