"""Path sources: where the ego steers. Agents ask their source for a plan every step.

``lane`` follows the lane centre line. ``astar`` (one hybrid A* path on the normal cost map, as the
"-p" baselines use) and ``hybrid`` (three paths, their risk and the rulebook's choice, as HyLEAR
uses) are the hybrid planner's (:mod:`hylear_sumo.planning.sources`), imported when first made.
"""

from __future__ import annotations

from collections.abc import Callable

from hylear_sumo.errors import UserError
from hylear_sumo.planning.plan import PathPlan, PathSource, must_hold
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import WorldState

__all__ = ["PATH_SOURCES", "LanePath", "PathPlan", "PathSource", "PathSourceError", "make_path_source", "must_hold"]


class PathSourceError(UserError, ValueError):
    """An unknown path source."""


class LanePath:
    """The ego's lane centre line, every step."""

    name = "lane"

    def reset(self, context: EpisodeContext) -> None:
        self._plan = PathPlan(context.route)

    def plan(self, observation: WorldState) -> PathPlan:
        return self._plan


def _astar() -> PathSource:
    from hylear_sumo.planning.sources import AStarPath

    return AStarPath()


def _hybrid() -> PathSource:
    from hylear_sumo.planning.sources import HybridPath

    return HybridPath()


PATH_SOURCES: dict[str, Callable[[], PathSource]] = {"lane": LanePath, "astar": _astar, "hybrid": _hybrid}


def make_path_source(name: str) -> PathSource:
    if name not in PATH_SOURCES:
        raise PathSourceError(f"unknown path source {name!r}: choose one of {', '.join(PATH_SOURCES)}")
    return PATH_SOURCES[name]()
