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
