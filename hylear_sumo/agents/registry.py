"""The agents by name: each method's factory, one-line description and declared options, in one place.

This module imports only the standard library and the package's numpy-free modules (the option schemas
of ``agents/options.py``, the path-source names of ``planning/paths.py``, a checkpoint's metadata of
``learning/policy.py``): a command line checks a method's name, options and weights file here, and so
refuses a bad one at once (tests/test_cli_imports.py). Each factory imports its agent's module (numpy,
the planners, torch) only when an agent is built. ``hylear_sumo.agents`` re-exports all of it; the
agents' own modules take their schemas from ``agents/options.py`` too, and tests/test_cli_imports.py
checks that every built agent steers along the default path source its schema here declares.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from hylear_sumo.agents.options import (
    CONSTANT,
    TTC,
    AgentError,
    OptionError,
    OptionSchema,
    check_period,
    despot_schema,
    hyleap_schema,
    learned_schema,
)

if TYPE_CHECKING:
    from hylear_sumo.agents.base import Agent

__all__ = [
    "AGENTS",
    "AgentError",
    "check_options",
    "check_period",
    "default_path",
    "make_agent",
    "option_schema",
]


def _reference(cls_name: str, schema: OptionSchema):
    """The factory of a reference agent (``agents/reference.py``): the class, imported when first built."""

    def make(**options) -> Agent:
        from hylear_sumo.agents import reference

        return getattr(reference, cls_name)(**options)

    make.option_schema = schema
    return make


def _despot(name: str, default: str):
    """The factory of IS-DESPOT-p (``default`` path source ``astar``) or IS-DESPOT (``hybrid``)."""
    schema = despot_schema(default)

    def make(path: str | None = None, **options) -> Agent:
        from hylear_sumo.agents.despot import DespotAgent

        return DespotAgent(name, path or default, options)

    make.option_schema = schema
    return make


def _learned_identity(method: str, checkpoint=None, weights=None, options: dict | None = None) -> dict:
    """The options that identify learned ``method`` in the store: its weights' hash. The weights file, its
    metadata, the hash asked for and (HyLEAP) the period against the network's are checked from the
    metadata first (no torch: a refusal answers at once); then the weights are loaded, as every worker
    will load them (torch), so that weights that do not load are refused before any episode runs too."""
    from hylear_sumo.learning.policy import ALGORITHMS, checkpoint_meta, load_policy, resolve_checkpoint

    meta = checkpoint_meta(method, checkpoint, weights)
    if method == "hyleap" and "period" in (options or {}):
        from hylear_sumo.learning.configs import HyLEAPConfig

        period = hyleap_schema().check(method, {"period": options["period"]})["period"]
        try:
            cfg = HyLEAPConfig.from_dict(meta["config"])
        except (KeyError, TypeError, ValueError):
            cfg = None  # bad hyperparameters in the metadata: the load below names them
        if cfg is not None:
            check_period(cfg, period)
    policy = load_policy(resolve_checkpoint(method, checkpoint), ALGORITHMS[method])
    identity = {"weights": meta["checkpoint_hash"]}
    if "period" not in (options or {}) and policy.acting_period != policy.decision_period:
        identity["period"] = policy.acting_period  # weights that act at another period than trained say so
    return identity


def _learned(method: str, schema: OptionSchema):
    """The factory of a learned method (``agents/learned.py``), with its identity hook:
    ``identity_options(**options) -> dict`` gives the options the benchmark adds to a method's identity
    in the store (the weights' hash), checked when the command line is parsed."""
    default = schema.options["path"].default

    def make(path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **options) -> Agent:
        from hylear_sumo.agents.learned import make_learned

        return make_learned(method, path or default, checkpoint=checkpoint, weights=weights, **options)

    def identity(path: str | None = None, checkpoint: str | None = None, weights: str | None = None, **options):
        return _learned_identity(method, checkpoint, weights, options)

    make.identity_options = identity
    make.option_schema = schema
    return make


#: name -> (factory taking the path source name and keyword options, one-line description)
AGENTS: dict[str, tuple[Callable[..., Agent], str]] = {
    "constant": (_reference("ConstantAgent", CONSTANT), "accelerates to the speed limit, never brakes"),
    "ttc": (
        _reference("TTCAgent", TTC),
        "brakes when a visible road user's constant-velocity path meets the ego's within 3 s",
    ),
    "is-despot-p": (
        _despot("is-despot-p", "astar"),
        "IS-DESPOT speed planner on one hybrid A* path (path source astar)",
    ),
    "is-despot": (
        _despot("is-despot", "hybrid"),
        "IS-DESPOT speed planner on the hybrid planner's path (path source hybrid)",
    ),
    "navsac-p": (
        _learned("navsac-p", learned_schema("astar")),
        "NavSAC's greedy speed (trained weights) on one hybrid A* path (astar)",
    ),
    "hylear": (
        _learned("hylear", learned_schema("hybrid")),
        "HyLEAR: NavSAC's greedy speed (trained by interposed learning from IS-DESPOT) on "
        "the hybrid planner's path (path source hybrid)",
    ),
    "a2c-cadrl-p": (
        _learned("a2c-cadrl-p", learned_schema("astar")),
        "A2C with an LSTM on the image and CADRL pedestrian features (trained "
        "weights), greedy speed on one hybrid A* path (astar)",
    ),
    "hyleap": (
        _learned("hyleap", hyleap_schema()),
        "HyLEAP: IS-DESPOT with a learned upper bound and rollout policy (trained weights) on one "
        "hybrid A* path (astar); IS-DESPOT's options as for is-despot-p",
    ),
}


def option_schema(name: str) -> OptionSchema | None:
    """The declared options of agent ``name`` (agents/options.py), None for a plugin that declares none
    (its factory's signature is then all that is checked)."""
    return getattr(AGENTS[name][0], "option_schema", None)


def default_path(name: str) -> str | None:
    """The path source agent ``name`` steers along when none is given (its schema's ``path`` default;
    None for a plugin that declares no schema)."""
    schema = option_schema(name)
    return schema.options["path"].default if schema is not None and "path" in schema.options else None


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
    one, the agent's own default (:func:`default_path`: ``lane`` for the reference agents, ``astar`` for
    is-despot-p, navsac-p, a2c-cadrl-p and hyleap, ``hybrid`` for is-despot and hylear).
    The options are checked against the agent's schema first (``AgentError``, one line)."""
    given = dict(options) if path is None else {**options, "path": path}
    check_options(name, given)
    return AGENTS[name][0](**given)
