"""Agents by name: the reference agents now, the named methods as they are built."""

from __future__ import annotations

from collections.abc import Callable

from hylear_sumo.agents.base import Agent, Decision, EpisodeContext
from hylear_sumo.agents.reference import ConstantAgent, TTCAgent


class AgentError(ValueError):
    """An unknown agent or a bad agent option."""


#: name -> (factory taking the path source name and keyword options, one-line description)
AGENTS: dict[str, tuple[Callable[..., Agent], str]] = {
    "constant": (ConstantAgent, "accelerates to the speed limit, never brakes"),
    "ttc": (TTCAgent, "brakes when a visible road user's constant-velocity path meets the ego's within 3 s"),
}


def make_agent(name: str, path: str = "lane", **options) -> Agent:
    """An agent by name, steering along the path source ``path`` ("lane", "astar", "hybrid")."""
    if name not in AGENTS:
        raise AgentError(f"unknown agent {name!r}: choose one of {', '.join(AGENTS)}")
    return AGENTS[name][0](path=path, **options)


__all__ = ["AGENTS", "Agent", "AgentError", "Decision", "EpisodeContext", "make_agent"]
