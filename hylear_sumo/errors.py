"""The base of every error that is the user's to fix (bad input), so that the command line catches one class.

Each layer keeps its own error class (``ScenarioError``, ``StoreError``, ``ResultsError``, ...), which
subclasses :class:`UserError` and, where it did before, ``ValueError`` or ``RuntimeError`` (so existing
``except ValueError`` sites still catch it). The CLI reports a ``UserError`` as one line on stderr and
exit code 2; anything else is a bug and keeps its traceback.
"""

from __future__ import annotations


class UserError(Exception):
    """Bad input from the user (an argument, a file, a method, a store): one line, exit code 2."""


class OutputError(UserError, OSError):
    """An output file that cannot be written (checked up front, or failing when written after the work)."""


def interrupt_behind(exc: BaseException) -> KeyboardInterrupt | None:
    """The Ctrl-C (or SIGTERM, raised as one) behind ``exc``: ``exc`` itself, or the cause of the
    ``SystemError`` a compiled function (a numba kernel) returns when a signal handler's exception arrives
    while it runs ("returned a result with an exception set"); None for any other error."""
    seen: BaseException | None = exc
    while seen is not None:
        if isinstance(seen, KeyboardInterrupt):
            return seen
        if not isinstance(seen, SystemError):
            return None
        seen = seen.__cause__ or seen.__context__
    return None
