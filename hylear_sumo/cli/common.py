"""What every subcommand module shares: the usage error, SUMO's log options and log file, the
scene-set check (the typed argument parsers are in ``cli.args``).

The command modules (``cli.bench``, ``cli.live``, ...) import these from here and ``cli.main``
imports the command modules, so the imports point one way.
"""

from __future__ import annotations

import argparse
import contextlib
from pathlib import Path

from hylear_sumo.cli import args as types
from hylear_sumo.errors import UserError


class UsageError(UserError):
    """Bad input from the user: reported as one line, exit code 2."""


def usage_error(exc: Exception) -> UsageError:
    """``exc``'s message as a usage error (one line, exit code 2)."""
    return UsageError(str(exc))


def add_log_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--verbose", action="store_true", help="show SUMO's own messages")
    p.add_argument(
        "--log", type=types.output_file, help="file for SUMO's messages (default: ~/.local/state/hylear-sumo/sumo.log)"
    )


def log_file(args) -> Path:
    """The file for SUMO's messages (``--log``, else the default), checked writable before any work:
    its folder is created if need be (``UsageError``, one line, when it cannot be)."""
    from hylear_sumo.sim.logs import default_log_file

    path = getattr(args, "log", None) or default_log_file()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(
            f"SUMO's log {path}: cannot create its folder ({exc.strerror}); choose another with "
            "--log, or pass --verbose"
        ) from None
    problem = types.output_problem(path)
    if problem:
        raise UsageError(f"SUMO's log {path}: {problem}; choose another with --log, or pass --verbose")
    return path


@contextlib.contextmanager
def sumo_messages(args):
    from hylear_sumo.sim.logs import native_stderr_to

    if getattr(args, "verbose", False):
        yield None
        return
    with native_stderr_to(log_file(args)) as path:
        yield path


def same_scene_sets(df) -> bool:
    """Whether every method of a batch frame ran the same scenes (then Table 1 is fair)."""
    from hylear_sumo.reporting.table import TableError, check_scene_sets

    try:
        check_scene_sets(df)
    except TableError:
        return False
    return True


def batch_config(args, methods, scenes, split: str):
    """The batch that ``bench`` runs (CTS scenes or a live suite's seeded episodes) from its options."""
    import os

    from hylear_sumo.runner.batch import BatchConfig

    return BatchConfig(
        methods=methods,
        scenes=scenes,
        store=args.store,
        seed=args.seed,
        workers=args.workers or (None if args.executor == "ray" else (os.cpu_count() or 1)),
        executor=args.executor,
        address=args.address,
        traces=args.traces,
        timeout_s=args.timeout or None,
        retry_errors=args.retry_errors,
        split=split,
        log_file=None if args.verbose else log_file(args),
        verbose=args.verbose,
    )
