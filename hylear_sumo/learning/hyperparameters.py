"""Every trainer's hyperparameters checked one way: a type and a range per field, declared beside the
fields, checked when the config is made (so a config that exists is a valid one, whichever trainer,
collector or resumed checkpoint made it).

A config dataclass subclasses :class:`Hyperparameters` and declares ``RANGES`` (field -> :class:`Range`,
every number field; a tuple field's range holds for each element) and ``CHOICES`` (field -> allowed
texts, every text field); ``check_more`` adds what relates two fields. The type of a field is its
default's: a whole number for an int, a finite number for a float (an int is taken as a float), true or
false for a bool, a list of finite numbers for a tuple (of the default's length), text for a str. Every
range is finite at both ends: a width, a buffer or a batch that could allocate without limit is bounded
(the bounds of the sizes are in :mod:`hylear_sumo.config`).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, fields
from typing import ClassVar


class HyperparameterError(ValueError):
    """A hyperparameter that is unknown, of the wrong type or out of its range (one line)."""


@dataclass(frozen=True)
class Range:
    """A closed interval ``[lo, hi]``; ``lo_open`` / ``hi_open`` exclude an end."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def __contains__(self, v: float) -> bool:
        above = v > self.lo if self.lo_open else v >= self.lo
        below = v < self.hi if self.hi_open else v <= self.hi
        return above and below

    def __str__(self) -> str:
        return f"{'(' if self.lo_open else '['}{_fmt(self.lo)}, {_fmt(self.hi)}{')' if self.hi_open else ']'}"


def _fmt(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e7 else f"{x:g}"


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class Hyperparameters:
    """The checks, the JSON round trip and the ``KEY=VALUE`` texts every trainer's config shares."""

    #: what the config's fields are called in an error
    KIND: ClassVar[str] = "hyperparameters"
    #: field -> its range (every int, float and tuple field)
    RANGES: ClassVar[dict[str, Range]] = {}
    #: field -> the texts it may hold (every str field)
    CHOICES: ClassVar[dict[str, tuple[str, ...]]] = {}

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(self, f.name, self._checked(f.name, getattr(self, f.name), f.default))
        self.check_more()

    def check_more(self) -> None:
        """What relates two fields (``HyperparameterError``); nothing by default."""

    def refuse(self, name: str, why: str) -> None:
        raise HyperparameterError(f"{type(self).__name__}: {name}={getattr(self, name)!r} {why}")

    def _checked(self, name: str, value, default):
        """``value`` as the field's type, in its range; ``HyperparameterError`` otherwise."""
        cls = type(self).__name__
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise HyperparameterError(f"{cls}: {name} must be true or false, got {value!r}")
            return value
        if isinstance(default, str):
            allowed = self.CHOICES[name]
            if value not in allowed:
                raise HyperparameterError(f"{cls}: {name} must be one of {', '.join(allowed)}, got {value!r}")
            return value
        if isinstance(default, (int, float)):
            whole = isinstance(default, int)
            if whole and not (isinstance(value, int) and not isinstance(value, bool)):
                raise HyperparameterError(f"{cls}: {name} must be a whole number, got {value!r}")
            if not _finite(value):
                raise HyperparameterError(f"{cls}: {name} must be a finite number, got {value!r}")
            value = value if whole else float(value)
            if value not in self.RANGES[name]:
                raise HyperparameterError(f"{cls}: {name}={value!r} is out of its range {self.RANGES[name]}")
            return value
        if isinstance(default, tuple):
            if not (isinstance(value, (list, tuple)) and len(value) == len(default) and all(map(_finite, value))):
                n = len(default)
                raise HyperparameterError(f"{cls}: {name} must be a list of {n} finite numbers, got {value!r}")
            value = tuple(float(v) for v in value)
            if not all(v in self.RANGES[name] for v in value):
                raise HyperparameterError(f"{cls}: {name}={value!r}: each must be in {self.RANGES[name]}")
            return value
        return value  # a nested config or a dict: its own class checks it

    # --- JSON and the command line --------------------------------------------------------------------------
    def to_dict(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, data: dict):
        """The config of ``data`` (a checkpoint's or a JSON file's); unknown keys are refused."""
        if not isinstance(data, dict):
            raise HyperparameterError(f"{cls.KIND}: expected a mapping, got {type(data).__name__}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise HyperparameterError(f"unknown {cls.KIND}: {', '.join(unknown)}")
        return cls(**data)

    @classmethod
    def parse_pairs(cls, pairs: list[str], base: dict | None = None):
        """The config of ``KEY=VALUE`` texts (``--set``) over ``base`` (default: the defaults). A value is
        read as JSON where it parses (``0.99``, ``[0.6, 0.3, 0.1]``, ``true``), as text for a text field
        (``rollout_leaf=value``); every value is then checked as the config checks it."""
        known = {f.name: f for f in fields(cls)}
        values = dict(base or {})
        for pair in pairs:
            key, eq, text = pair.partition("=")
            key, text = key.strip(), text.strip()
            if not eq or key not in known:
                raise HyperparameterError(f"--set {pair!r}: write KEY=VALUE with KEY one of {', '.join(known)}")
            try:
                value = json.loads(text)
            except ValueError:
                if not isinstance(known[key].default, str):
                    raise HyperparameterError(f"--set {pair!r}: {text!r} is not a number, list or true/false") from None
                value = text
            values[key] = value
        try:
            return cls(**values)
        except TypeError as exc:
            raise HyperparameterError(f"{cls.KIND}: {exc}") from None
