"""Argument types of the command line: each number and path is checked where it is parsed.

An argparse ``type=`` that raises ``argparse.ArgumentTypeError`` becomes one line and exit code 2
(``hylear_sumo.cli.main``), before any simulation, training or recording starts. The rules:

* a whole number is a whole number (``5``, not ``5.0`` or ``five``) inside its range;
* a number is finite (no ``nan``, ``inf``, ``1e999``) and inside its range;
* a seed is a whole number in [0, ``config.SEED_MAX``]: SUMO's ``--seed`` is a signed 32-bit integer
  and the seeds also seed numpy generators, which take no negative seed;
* an id in the results store fits SQLite's 64-bit integer;
* an output file names no folder, no device, pipe or socket (``/dev/null`` excepted) and nothing under
  ``/proc`` or ``/sys``, sits in a folder that exists and takes a new file (tried, not read from the
  permission bits, which say nothing to root), and can itself be written where it exists
  (:mod:`hylear_sumo.outputs`, which also writes such files whole or not at all); an input file exists,
  is a regular file and can be read.
"""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path

from hylear_sumo import config, outputs

#: SQLite's INTEGER: an episode id fits in 64 bits.
STORE_INT_MAX = 2**63 - 1


def integer(lo: int | None = None, hi: int | None = None):
    """An argparse type: a whole number in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"must be {_range(lo, hi)}, got {text}")
        return value

    parse.__name__ = "integer"
    return parse


def number(lo: float | None = None, hi: float | None = None, lo_open: bool = False):
    """An argparse type: a finite number in [lo, hi] (``(lo, hi]`` with ``lo_open``)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be a finite number, got {text}")
        if (lo is not None and (value < lo or (lo_open and value == lo))) or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"must be {_range(lo, hi, lo_open)}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def _range(lo, hi, lo_open: bool = False) -> str:
    if hi is None:
        return f"{'more than' if lo_open else 'at least'} {_num(lo)}" if lo is not None else "a number"
    if lo is None:
        return f"at most {_num(hi)}"
    return f"in {'(' if lo_open else '['}{_num(lo)}, {_num(hi)}]"


def _num(x) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


#: A seed, for every subcommand that takes one.
seed = integer(0, config.SEED_MAX)
positive_int = integer(1, None)
nonnegative_number = number(0.0, None)
positive_number = number(0.0, None, lo_open=True)
unit_number = number(0.0, 1.0)


def output_file(text: str) -> Path:
    """A file the command will write: not a folder, in a writable folder that exists, writable if it
    exists already. Checked before the work starts, so that an hour's run cannot fail at its end."""
    path = Path(text).expanduser()
    problem = output_problem(path)
    if problem:
        raise argparse.ArgumentTypeError(f"{path}: {problem}")
    return path


def output_problem(path: Path) -> str | None:
    """Why ``path`` cannot be written as a file, or None (:func:`hylear_sumo.outputs.output_problem`)."""
    return outputs.output_problem(path)


def creatable_file(text: str) -> Path:
    """Like :func:`output_file`, but missing folders may be created (the results store): the nearest
    folder that exists must be writable."""
    path = Path(text).expanduser()
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: is a folder")
    special = outputs.special_problem(path)
    if special:
        raise argparse.ArgumentTypeError(f"{path}: {special}")
    if path.exists():
        if not os.access(path, os.W_OK):
            raise argparse.ArgumentTypeError(f"{path}: is not writable")
        return path
    folder = path.parent if str(path.parent) else Path(".")
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{path}: folder {folder} is not writable")
    return path


def input_file(text: str) -> Path:
    """A file the command will read: it exists, is a file and is readable."""
    path = Path(text).expanduser()
    if not path.exists():
        raise argparse.ArgumentTypeError(f"{path}: no such file")
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: is a folder, not a file")
    if not path.is_file():  # a pipe would block the read forever, a device never end
        raise argparse.ArgumentTypeError(f"{path}: is not a regular file (a device, pipe or socket)")
    if not os.access(path, os.R_OK):
        raise argparse.ArgumentTypeError(f"{path}: is not readable")
    return path
