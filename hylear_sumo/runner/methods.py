"""Methods of a batch: a name from :data:`hylear_sumo.agents.AGENTS` plus keyword options.

On the command line ``--methods constant,ttc:path=hybrid,is-despot-p:K=100;path=astar``: methods are
separated by commas, a method's options follow a colon as ``key=value`` pairs separated by
semicolons. Values are read as JSON where they parse (``100``, ``2.5``, ``true``, ``null``), else
taken as text. The options go to ``make_agent(name, **options)``; ``path`` (the path source) is one of
them, and without it the agent uses its own default. :func:`parse_methods` checks them against the
agent's declared schema (:mod:`hylear_sumo.agents.options`: unknown option, type, range, NaN and
infinity) when the command line is parsed, so a bad one is one line before any episode runs.

A method is identified in the store by its name and the canonical JSON text of its options (sorted
keys, no spaces) exactly as given: ``ttc:path=lane;horizon=3`` and ``ttc:horizon=3;path=lane`` are
the same method, while ``ttc`` and ``ttc:path=lane`` are stored apart even though they drive alike
(write a method the same way on every run to resume it). The path source an agent actually used is
recorded in ``method_meta`` when the agent exposes it.

The version hook
----------------
An agent object may have a method ``describe() -> dict``; the batch calls it once per worker and
records the dict as the episode's ``method_meta``. Keys it reads:

* ``checkpoint_hash``: a hash of the learned weights (recorded as ``method_version`` when present);
* ``version``: the method's own version text (``method_version`` when there is no checkpoint hash);
* ``training_time_s``: seconds of training behind the checkpoint (Table 1's training-time column).

Other keys are kept as they are (JSON-serialisable values only). Without ``describe()`` the method
version is the hylear-sumo package version.

Plugins
-------
Agents that live outside the package register themselves in ``AGENTS`` when their module is imported;
name such modules in the environment variable ``HYLEAR_SUMO_PLUGINS`` (comma-separated module names),
and the command line, every local worker and every Ray worker import them before making agents.
"""

from __future__ import annotations

import importlib
import inspect
import json
import os
from dataclasses import dataclass, field

from hylear_sumo.errors import UserError


def options_json(options: dict) -> str:
    """The canonical text of a method's options (its identity in the store): sorted keys, no spaces."""
    return json.dumps(options, sort_keys=True, separators=(",", ":"))


PLUGINS_ENV = "HYLEAR_SUMO_PLUGINS"


class MethodError(UserError, ValueError):
    """A bad ``--methods`` text: unknown method, malformed or unknown option."""


def plugin_modules() -> list[str]:
    return [m.strip() for m in os.environ.get(PLUGINS_ENV, "").split(",") if m.strip()]


def load_plugins(modules: list[str] | None = None) -> None:
    for name in plugin_modules() if modules is None else modules:
        try:
            importlib.import_module(name)
        except ImportError as exc:
            raise MethodError(f"cannot import plugin module {name!r} (from ${PLUGINS_ENV}): {exc}") from exc


@dataclass(frozen=True)
class MethodSpec:
    name: str
    options: dict = field(default_factory=dict, hash=False)

    @property
    def options_json(self) -> str:
        return options_json(self.options)

    @property
    def label(self) -> str:
        """Name for tables: the name, plus its options in canonical order (``ttc:path=hybrid``)."""
        if not self.options:
            return self.name
        return self.name + ":" + ";".join(f"{k}={_text(v)}" for k, v in sorted(self.options.items()))

    def make(self):
        from hylear_sumo.agents import make_agent

        return make_agent(self.name, **self.options)


def _text(value) -> str:
    return value if isinstance(value, str) else json.dumps(value)


def _value(text: str):
    try:
        return json.loads(text)
    except ValueError:
        return text


def parse_method(text: str) -> MethodSpec:
    name, _, rest = text.strip().partition(":")
    name = name.strip()
    if not name:
        raise MethodError(f"empty method name in {text!r}")
    options: dict = {}
    for pair in filter(None, (p.strip() for p in rest.split(";"))):
        key, eq, value = pair.partition("=")
        if not eq or not key.strip():
            raise MethodError(f"bad option {pair!r} of method {name!r}: write key=value")
        if key.strip() in options:
            raise MethodError(f"option {key.strip()!r} given twice for method {name!r}")
        options[key.strip()] = _value(value.strip())
    return MethodSpec(name, options)


def parse_methods(text: str) -> list[MethodSpec]:
    """Parse and check a ``--methods`` text: names known, options accepted by the agent's declared schema
    (or, for a plugin without one, its factory's signature), each method once."""
    specs = [parse_method(part) for part in text.split(",") if part.strip()]
    if not specs:
        raise MethodError("no methods given")
    return check_methods(specs)


def parse_agent(text: str, path: str | None = None) -> MethodSpec:
    """One method as ``run --agent`` takes it (a method as for ``--methods``), with ``path`` (``--path``)
    added to its options, checked by :func:`check_methods` exactly as each of ``bench``'s methods."""
    parts = [part for part in text.split(",") if part.strip()]
    if len(parts) != 1:
        raise MethodError(f"--agent takes one method, got {len(parts)}")
    spec = parse_method(parts[0])
    if path is not None:
        if "path" in spec.options:
            raise MethodError("give the path source once: --path or the agent's path= option")
        spec = MethodSpec(spec.name, {**spec.options, "path": path})
    return check_methods([spec])[0]


def check_methods(specs: list[MethodSpec]) -> list[MethodSpec]:
    """``specs`` checked (names known, options accepted, each method once) and given their identity
    options (a learned method's weights hash): the one check of a method for every command."""
    from hylear_sumo.agents import AGENTS

    load_plugins()
    for spec in specs:
        if spec.name not in AGENTS:
            raise MethodError(f"unknown method {spec.name!r}: choose one of {', '.join(AGENTS)}")
        check_method_options(spec.name, spec.options)
    seen = set()
    specs = [_with_identity(spec, AGENTS) for spec in specs]
    for spec in specs:
        key = (spec.name, spec.options_json)
        if key in seen:
            raise MethodError(f"method {spec.label!r} given twice")
        seen.add(key)
    return specs


def check_method_options(name: str, options: dict) -> None:
    """``MethodError`` (one line) unless agent ``name`` takes ``options``: against its declared schema
    (agents/options.py: unknown option, wrong type, out of range, NaN or infinity), or for a plugin
    agent without one, against its factory's signature."""
    from hylear_sumo.agents import AGENTS, AgentError, check_options, option_schema

    if option_schema(name) is not None:
        try:
            check_options(name, options)
        except AgentError as exc:
            raise MethodError(f"method {exc}") from None
        return
    try:
        inspect.signature(AGENTS[name][0]).bind(**options)
    except TypeError as exc:
        raise MethodError(f"method {name!r} does not take options {sorted(options)}: {exc}") from None
    except ValueError:  # pragma: no cover - a factory without a signature: trust it
        pass


def _with_identity(spec: MethodSpec, agents: dict) -> MethodSpec:
    """``spec`` with the options its factory adds to the method's identity (a learned method's weights
    hash), so that two sets of weights are two methods in the store."""
    if spec.name not in agents:
        return spec
    identity = getattr(agents[spec.name][0], "identity_options", None)
    if identity is None:
        return spec
    from hylear_sumo.agents import AgentError
    from hylear_sumo.checkpoint import CheckpointError

    try:
        extra = identity(**spec.options)
    except TypeError as exc:
        raise MethodError(f"method {spec.name!r} does not take options {sorted(spec.options)}: {exc}") from None
    except CheckpointError as exc:
        raise MethodError(f"method {spec.name!r}: {exc}") from None
    except AgentError as exc:
        raise MethodError(f"method {exc}") from None
    return MethodSpec(spec.name, {**spec.options, **extra})


def describe_agent(agent) -> dict:
    """The agent's ``describe()`` dict (JSON-safe), with ``package_version`` added."""
    from hylear_sumo.runner.store import package_version

    meta: dict = {}
    describe = getattr(agent, "describe", None)
    if callable(describe):
        meta = dict(describe() or {})
    meta.setdefault("package_version", package_version())
    source = getattr(getattr(agent, "paths", None), "name", None)
    if isinstance(source, str):
        meta.setdefault("path", source)
    return json.loads(json.dumps(meta, default=str))


def method_version(meta: dict) -> str:
    return str(meta.get("checkpoint_hash") or meta.get("version") or meta["package_version"])
