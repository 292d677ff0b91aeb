"""Agents by name: the reference agents, IS-DESPOT and the learned methods.

The registry (:mod:`hylear_sumo.agents.registry`: ``AGENTS``, ``make_agent``, the option checks) imports
no numpy, planner or torch: importing this package to check a method costs nothing, and each agent's
module loads when an agent is built. ``Agent``, ``Decision`` and ``EpisodeContext`` (``agents/base.py``)
are importable from here as well, imported on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hylear_sumo.agents.registry import AGENTS, AgentError, check_options, default_path, make_agent, option_schema

if TYPE_CHECKING:
    from hylear_sumo.agents.base import Agent, Decision, EpisodeContext

__all__ = [
    "AGENTS",
    "Agent",
    "AgentError",
    "Decision",
    "EpisodeContext",
    "check_options",
    "default_path",
    "make_agent",
    "option_schema",
]


def __getattr__(name: str):
    if name in ("Agent", "Decision", "EpisodeContext"):
        from hylear_sumo.agents import base

        return getattr(base, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
