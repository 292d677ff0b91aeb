"""The options each agent takes: one declared, typed, ranged schema per agent, in one place.

A method on the command line (``is-despot-p:K=100;path=astar``) is checked against its agent's schema
when the command is parsed (``bench``, ``run``, ``demo``, ``perf decision``, ``perf despot``), so an
unknown option, a wrong type, a value out of range, NaN or infinity is one line and exit code 2 before
any episode runs; the agent's constructor checks the same schema, so the Python API refuses the same
values. Values may come as JSON (``100``, ``2.5``, ``true``) or as text (``"100"``, ``"on"``).

Checking never changes a method's identity in the results store: the options are stored as given
(runner/methods.py); the schema only says whether they are acceptable.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from hylear_sumo import config
from hylear_sumo.errors import UserError

_TRUE = {"1", "true", "yes", "on"}
_FALSE = {"0", "false", "no", "off"}


class OptionError(UserError, ValueError):
    """A bad agent option: unknown, of the wrong type, out of range, not finite."""


class AgentError(UserError, ValueError):
    """An unknown agent or a bad agent option (``hylear_sumo.agents``' error, defined here, below every
    agent's module and the registry)."""


@dataclass(frozen=True)
class Option:
    """One option: its type (``int``, ``float``, ``bool``, ``str``), default, range and help line.

    ``lo``/``hi`` bound numbers (``lo_open``: ``lo`` itself is excluded); ``choices`` is a callable
    giving the allowed texts (called when checking, so path sources registered later count);
    ``nullable`` lets ``null`` stand for the default.
    """

    kind: type
    default: object
    help: str
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    choices: Callable[[], Iterable[str]] | None = None
    nullable: bool = False

    def parse(self, value):
        """The option's value as its type; ``OptionError`` (one line) when it is not acceptable."""
        if value is None:
            if self.nullable:
                return None
            raise OptionError("needs a value, got null")
        if self.kind is bool:
            return _boolean(value)
        if self.kind is int:
            return self._ranged(_integer(value))
        if self.kind is float:
            return self._ranged(_number(value))
        if isinstance(value, int) and not isinstance(value, bool):
            value = str(value)  # digits that the command line read as JSON (a file name, a hash)
        if not isinstance(value, str):
            raise OptionError(f"expected text, got {value!r}")
        if self.choices is not None:
            allowed = list(self.choices())
            if value not in allowed:
                raise OptionError(f"{value!r} is not one of {', '.join(allowed)}")
        return value

    def _ranged(self, v):
        lo_bad = self.lo is not None and (v < self.lo or (self.lo_open and v == self.lo))
        hi_bad = self.hi is not None and v > self.hi
        if lo_bad or hi_bad:
            raise OptionError(f"must be in {self.range_text()}, got {v}")
        return v

    def range_text(self) -> str:
        lo = "-inf" if self.lo is None else _fmt(self.lo)
        hi = "inf" if self.hi is None else _fmt(self.hi)
        return f"{'(' if self.lo_open or self.lo is None else '['}{lo}, {hi}{')' if self.hi is None else ']'}"


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def _boolean(value) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, int) and value in (0, 1):
        return bool(value)
    text = str(value).strip().lower() if isinstance(value, str) else None
    if text in _TRUE:
        return True
    if text in _FALSE:
        return False
    raise OptionError(f"expected on/off (true/false), got {value!r}")


def _integer(value) -> int:
    if isinstance(value, bool):
        raise OptionError(f"expected a whole number, got {value!r}")
    if isinstance(value, int):
        return value
    try:
        f = float(value)
    except (TypeError, ValueError):
        raise OptionError(f"expected a whole number, got {value!r}") from None
    if not math.isfinite(f) or f != int(f):
        raise OptionError(f"expected a whole number, got {value!r}")
    return int(f)


def _number(value) -> float:
    if isinstance(value, bool):
        raise OptionError(f"expected a number, got {value!r}")
    try:
        f = float(value)
    except (TypeError, ValueError):
        raise OptionError(f"expected a number, got {value!r}") from None
    if not math.isfinite(f):
        raise OptionError(f"expected a finite number, got {value!r}")
    return f


class OptionSchema:
    """The options of one agent: name -> :class:`Option`, plus aliases (old or short names)."""

    def __init__(self, options: Mapping[str, Option], aliases: Mapping[str, str] | None = None) -> None:
        self.options = dict(options)
        self.aliases = dict(aliases or {})

    def __contains__(self, name: str) -> bool:
        return self.aliases.get(name, name) in self.options

    def defaults(self) -> dict:
        return {name: o.default for name, o in self.options.items()}

    def check(self, agent: str, given: Mapping) -> dict:
        """Every option of ``agent`` with its value (defaults where not given), each checked.

        Raises :class:`OptionError` naming the agent and the option (one line)."""
        out = self.defaults()
        seen: dict[str, str] = {}
        for key, raw in given.items():
            name = self.aliases.get(key, key)
            if name not in self.options:
                raise OptionError(f"{agent}: unknown option {key!r}: choose from {', '.join(self.options)}")
            if name in seen:
                raise OptionError(f"{agent}: option {name!r} given twice (as {seen[name]!r} and {key!r})")
            seen[name] = key
            try:
                value = self.options[name].parse(raw)
            except OptionError as exc:
                raise OptionError(f"{agent}: option {key}: {exc}") from None
            out[name] = self.options[name].default if value is None else value
        return out


def _path_sources() -> list[str]:
    from hylear_sumo.planning.paths import PATH_SOURCES

    return list(PATH_SOURCES)


def path_option(default: str | None) -> Option:
    """The path source an agent steers along (``lane``, ``astar``, ``hybrid`` or a registered one)."""
    return Option(str, default, "path source", choices=_path_sources, nullable=True)


#: The longest any episode can last (s): the limit of the TTC agent's look-ahead.
EPISODE_S = config.MAX_STEPS * config.STEP_LENGTH

CONSTANT = OptionSchema({"path": path_option("lane")})
TTC = OptionSchema(
    {
        "path": path_option("lane"),
        "horizon": Option(
            float,
            config.TTC_HORIZON,
            "brake when a conflict is this near in time, s",
            lo=0.0,
            hi=EPISODE_S,
            lo_open=True,
        ),
    }
)

#: IS-DESPOT's trial cap by default: a cap, not a clock, so that the same scene, method and seed give
#: the same trajectory on any machine (about the 15 ms budget's worth on the 2-core developer machine);
#: ``trials=0`` gives the anytime mode, stopped by ``budget_ms``.
DESPOT_DEFAULT_TRIALS = 5


def despot_schema(default_path: str) -> OptionSchema:
    """IS-DESPOT-p (default path ``astar``) and IS-DESPOT (``hybrid``): agents/despot.py. The defaults
    are the model's and the search's (``ModelParams``, ``DespotParams``: ``pomdp/params.py``), defined once there."""
    from hylear_sumo.pomdp.params import DespotParams, ModelParams

    model, search = ModelParams(), DespotParams()
    return OptionSchema(
        {
            "path": path_option(default_path),
            "K": Option(int, search.scenarios, "scenarios", lo=1, hi=10_000),
            "D": Option(int, model.depth, "depth in model steps of 0.25 s", lo=1, hi=100),
            "lambda": Option(float, search.lam, "regularisation per action node", lo=0.0, hi=10.0),
            "budget_ms": Option(
                float, search.budget_ms, "time budget per decision, ms", lo=0.0, hi=60_000.0, lo_open=True
            ),
            "is": Option(bool, search.importance, "importance sampling on/off"),
            "trials": Option(
                int,
                DESPOT_DEFAULT_TRIALS,
                "trial cap per decision (0: none, the time budget decides)",
                lo=0,
                hi=1_000_000,
            ),
            "discount": Option(float, model.discount, "discount per model step", lo=0.0, hi=1.0, lo_open=True),
            "alpha": Option(float, search.alpha, "proposal mass on critical hypotheses", lo=0.0, hi=0.99),
            "period": Option(int, 1, "environment steps between decisions", lo=1, hi=config.MAX_STEPS),
            "lat_acc": Option(
                float, model.lat_acc, "lateral acceleration allowed in turns, m/s²", lo=0.0, hi=100.0, lo_open=True
            ),
        },
        aliases={
            "k": "K",
            "d": "D",
            "lam": "lambda",
            "importance": "is",
            "max_trials": "trials",
            "budget": "budget_ms",
            "gamma": "discount",
        },
    )


def learned_schema(default_path: str) -> OptionSchema:
    """navsac-p (default path ``astar``) and hylear (``hybrid``): agents/learned.py. ``checkpoint`` is
    checked (exists, loads, matches its metadata) when the method's identity is taken."""
    return OptionSchema(
        {
            "path": path_option(default_path),
            "checkpoint": Option(str, None, "weights file (default: the shipped one)", nullable=True),
            "weights": Option(str, None, "the checkpoint hash expected (added by the benchmark)", nullable=True),
            "shield": Option(str, "none", "test-time safety shield (beyond the paper)", choices=lambda: SHIELDS),
            "period": Option(
                int,
                None,
                "environment steps between the policy's decisions (default: the acting period its weights name)",
                lo=1,
                hi=config.MAX_STEPS,
                nullable=True,
            ),
            "shield_horizon": Option(
                float,
                config.SHIELD_TTC_HORIZON,
                "the shield brakes for a conflict this near in time, s",
                lo=0.0,
                hi=EPISODE_S,
                lo_open=True,
            ),
        }
    )


#: The test-time shields of the learned policy methods: none (the paper's method), or ttc (brake in place
#: of the policy's action when the ttc agent's conflict test fires within ``shield_horizon``).
SHIELDS = ("none", "ttc")


def hyleap_schema() -> OptionSchema:
    """HyLEAP (agents/hyleap.py): IS-DESPOT-p's options (default path ``astar``) and the learned methods'
    ``checkpoint`` and ``weights``."""
    despot, learned = despot_schema("astar"), learned_schema("astar")
    return OptionSchema(
        {**despot.options, "checkpoint": learned.options["checkpoint"], "weights": learned.options["weights"]},
        aliases=despot.aliases,
    )


def check_period(cfg, period) -> None:
    """``AgentError`` unless HyLEAP's decision ``period`` divides the network's context period (the agent
    feeds the network at context steps, which must be decision steps); ``cfg``: a HyLEAPConfig. Checked
    where the method's identity is taken (``agents/registry.py``), so ``bench`` refuses it up front as
    ``run`` does, and by the agent itself (``agents/hyleap.py``)."""
    if cfg.context_period % int(period):
        raise AgentError(
            f"hyleap: option period: must divide the network's context period ({cfg.context_period}), got {period}"
        )
