"""Agents by name: the reference agents now, the named methods as they are built."""

from __future__ import annotations

from collections.abc import Callable

from hylear_sumo.agents.base import Agent, Decision, EpisodeContext
from hylear_sumo.agents.reference import ConstantAgent, TTCAgent


def _is_despot_p(path: str | None = None, **options) -> Agent:
    from hylear_sumo.agents.despot import make_is_despot_p

    return make_is_despot_p(path, **options)


def _is_despot(path: str | None = None, **options) -> Agent:
    from hylear_sumo.agents.despot import make_is_despot

    return make_is_despot(path, **options)


class AgentError(ValueError):
    """An unknown agent or a bad agent option."""


#: name -> (factory taking the path source name and keyword options, one-line description)
AGENTS: dict[str, tuple[Callable[..., Agent], str]] = {
    "constant": (ConstantAgent, "accelerates to the speed limit, never brakes"),
    "ttc": (TTCAgent, "brakes when a visible road user's constant-velocity path meets the ego's within 3 s"),
    "is-despot-p": (_is_despot_p, "IS-DESPOT speed planner on one hybrid A* path (path source astar)"),
    "is-despot": (_is_despot, "IS-DESPOT speed planner on the hybrid planner's path (path source hybrid)"),
}


def make_agent(name: str, path: str | None = None, **options) -> Agent:
    """An agent by name, steering along the path source ``path`` ("lane", "astar", "hybrid"); without
    one, the agent's own default (``lane`` for the reference agents, ``astar`` for is-despot-p,
    ``hybrid`` for is-despot)."""
    if name not in AGENTS:
        raise AgentError(f"unknown agent {name!r}: choose one of {', '.join(AGENTS)}")
    if path is None:
        return AGENTS[name][0](**options)
    return AGENTS[name][0](path=path, **options)


__all__ = ["AGENTS", "Agent", "AgentError", "Decision", "EpisodeContext", "make_agent"]
