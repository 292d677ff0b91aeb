"""Agents by name: the reference agents now, the named methods as they are built."""

from __future__ import annotations

from collections.abc import Callable

from hylear_sumo.agents.base import Agent, AgentError, Decision, EpisodeContext
from hylear_sumo.agents.options import OptionError, OptionSchema, despot_schema, hyleap_schema, learned_schema
from hylear_sumo.agents.reference import ConstantAgent, TTCAgent


def _is_despot_p(path: str | None = None, **options) -> Agent:
    from hylear_sumo.agents.despot import make_is_despot_p

    return make_is_despot_p(path, **options)


def _is_despot(path: str | None = None, **options) -> Agent:
    from hylear_sumo.agents.despot import make_is_despot

    return make_is_despot(path, **options)


_is_despot_p.option_schema = despot_schema("astar")
_is_despot.option_schema = despot_schema("hybrid")


def _learned(method: str):
    """The factory of a learned method (``hylear_sumo.agents.learned``), with its identity hook:
    ``identity_options(**options) -> dict`` gives the options the benchmark adds to a method's identity
    in the store (the weights' hash), checked when the command line is parsed."""

    def make(path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **shield) -> Agent:
        from hylear_sumo.agents.learned import make_learned

        return make_learned(method, path, checkpoint=checkpoint, weights=weights, **shield)

    def identity(path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **_) -> dict:
        from hylear_sumo.agents.learned import learned_identity

        return learned_identity(method, path, checkpoint=checkpoint, weights=weights)

    make.identity_options = identity
    make.option_schema = learned_schema("hybrid" if method == "hylear" else "astar")
    return make


def _hyleap(path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **options) -> Agent:
    """HyLEAP: the learned method's weights options plus IS-DESPOT's options (K, D, trials, ...)."""
    from hylear_sumo.agents.learned import make_learned

    return make_learned("hyleap", path, checkpoint=checkpoint, weights=weights, **options)


def _hyleap_identity(
    path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **options
) -> dict:
    from hylear_sumo.agents.learned import learned_identity

    return learned_identity("hyleap", path, checkpoint=checkpoint, weights=weights, **options)


_hyleap.identity_options = _hyleap_identity
_hyleap.option_schema = hyleap_schema()


#: name -> (factory taking the path source name and keyword options, one-line description)
AGENTS: dict[str, tuple[Callable[..., Agent], str]] = {
    "constant": (ConstantAgent, "accelerates to the speed limit, never brakes"),
    "ttc": (TTCAgent, "brakes when a visible road user's constant-velocity path meets the ego's within 3 s"),
    "is-despot-p": (_is_despot_p, "IS-DESPOT speed planner on one hybrid A* path (path source astar)"),
    "is-despot": (_is_despot, "IS-DESPOT speed planner on the hybrid planner's path (path source hybrid)"),
    "navsac-p": (_learned("navsac-p"), "NavSAC's greedy speed (trained weights) on one hybrid A* path (astar)"),
    "hylear": (
        _learned("hylear"),
        "HyLEAR: NavSAC's greedy speed (trained by interposed learning from IS-DESPOT) on "
        "the hybrid planner's path (path source hybrid)",
    ),
    "a2c-cadrl-p": (
        _learned("a2c-cadrl-p"),
        "A2C with an LSTM on the image and CADRL pedestrian features (trained "
        "weights), greedy speed on one hybrid A* path (astar)",
    ),
    "hyleap": (
        _hyleap,
        "HyLEAP: IS-DESPOT with a learned upper bound and rollout policy (trained weights) on one "
        "hybrid A* path (astar); IS-DESPOT's options as for is-despot-p",
    ),
}


def option_schema(name: str) -> OptionSchema | None:
    """The declared options of agent ``name`` (agents/options.py), None for a plugin that declares none
    (its factory's signature is then all that is checked)."""
    return getattr(AGENTS[name][0], "option_schema", None)


def check_options(name: str, options: dict) -> dict:
    """``options`` of agent ``name`` checked against its schema (defaults filled in); ``AgentError``
    with one line for an unknown agent or a bad option. A plugin without a schema: returned as given."""
    if name not in AGENTS:
        raise AgentError(f"unknown agent {name!r}: choose one of {', '.join(AGENTS)}")
    schema = option_schema(name)
    if schema is None:
        return dict(options)
    try:
        return schema.check(name, options)
    except OptionError as exc:
        raise AgentError(str(exc)) from None


def make_agent(name: str, path: str | None = None, **options) -> Agent:
    """An agent by name, steering along the path source ``path`` ("lane", "astar", "hybrid"); without
    one, the agent's own default (``lane`` for the reference agents, ``astar`` for is-despot-p,
    ``hybrid`` for is-despot and the learned methods on it, ``astar`` for navsac-p, a2c-cadrl-p and hyleap,
    ``hybrid`` for hylear).
    The options are checked against the agent's schema first (``AgentError``, one line)."""
    given = dict(options) if path is None else {**options, "path": path}
    check_options(name, given)
    return AGENTS[name][0](**given)


__all__ = [
    "AGENTS",
    "Agent",
    "AgentError",
    "Decision",
    "EpisodeContext",
    "check_options",
    "make_agent",
    "option_schema",
]
