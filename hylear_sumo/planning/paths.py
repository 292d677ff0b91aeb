"""Path sources: where the ego steers. Agents ask their source for a plan every step.

``lane`` follows the lane centre line (:class:`~hylear_sumo.planning.plan.LanePath`). ``astar`` (one
hybrid A* path on the normal cost map, as the "-p" baselines use) and ``hybrid`` (three paths, their
risk and the rulebook's choice, as HyLEAR uses) are the hybrid planner's
(:mod:`hylear_sumo.planning.sources`). Each is imported when first made: this registry of names imports
only the standard library, so that the command line checks a method's ``path`` option without numpy
(tests/test_cli_imports.py). ``PathPlan``, ``PathSource``, ``must_hold`` and ``LanePath`` are
``planning.plan``'s, also importable from here.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from hylear_sumo.errors import UserError

if TYPE_CHECKING:
    from hylear_sumo.planning.plan import LanePath, PathPlan, PathSource, must_hold

__all__ = ["PATH_SOURCES", "LanePath", "PathPlan", "PathSource", "PathSourceError", "make_path_source", "must_hold"]

#: The names that ``planning.plan`` defines, imported from here as from there (on first use).
_FROM_PLAN = ("LanePath", "PathPlan", "PathSource", "must_hold")


class PathSourceError(UserError, ValueError):
    """An unknown path source."""


def _lane() -> PathSource:
    from hylear_sumo.planning.plan import LanePath

    return LanePath()


def _astar() -> PathSource:
    from hylear_sumo.planning.sources import AStarPath

    return AStarPath()


def _hybrid() -> PathSource:
    from hylear_sumo.planning.sources import HybridPath

    return HybridPath()


#: name -> factory of a new source; a plugin registers its own here
PATH_SOURCES: dict[str, Callable[[], PathSource]] = {"lane": _lane, "astar": _astar, "hybrid": _hybrid}


def make_path_source(name: str) -> PathSource:
    if name not in PATH_SOURCES:
        raise PathSourceError(f"unknown path source {name!r}: choose one of {', '.join(PATH_SOURCES)}")
    return PATH_SOURCES[name]()


def __getattr__(name: str):
    if name in _FROM_PLAN:
        from hylear_sumo.planning import plan

        return getattr(plan, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
