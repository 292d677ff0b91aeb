"""Keeps SUMO's own messages off the user's terminal.

libsumo writes warnings straight to file descriptor 2 from C++. ``native_stderr_to`` points that
descriptor at a log file while Python's ``sys.stderr`` keeps writing to the terminal, so the
project's own one-line errors still reach the user.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from pathlib import Path


def default_log_file() -> Path:
    state = Path(os.environ.get("XDG_STATE_HOME", Path.home() / ".local" / "state"))
    return state / "hylear-sumo" / "sumo.log"


@contextlib.contextmanager
def native_stderr_to(path: Path) -> Iterator[Path]:
    path.parent.mkdir(parents=True, exist_ok=True)
    sys.stderr.flush()
    saved = os.dup(2)
    log_fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    python_stderr = sys.stderr
    try:
        sys.stderr = os.fdopen(os.dup(saved), "w", buffering=1)
        os.dup2(log_fd, 2)
        yield path
    finally:
        sys.stderr.flush()
        os.dup2(saved, 2)
        sys.stderr.close()
        sys.stderr = python_stderr
        os.close(saved)
        os.close(log_fd)


class NativeStderrWhile:
    """File descriptor 2 pointed at a log file only inside its ``with`` blocks (re-entrant), for the
    Gymnasium envs: wrapped around each call into libsumo, SUMO's warnings go to the log (appended, as
    the command line's), while the program that uses the env keeps its own stderr at every other moment.

    ``path=None`` leaves fd 2 alone (``verbose``). A log that cannot be opened (a read-only home) leaves
    it alone too: SUMO's warnings on the terminal are better than an env that cannot start."""

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self._fd: int | None = None
        self._pid: int | None = None
        self._depth = 0
        self._saved: int | None = None

    def _log_fd(self) -> int | None:
        if self.path is None:
            return None
        if self._fd is None or self._pid != os.getpid():  # a forked child opens its own
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
            except OSError:
                self.path = None
                return None
            self._pid = os.getpid()
        return self._fd

    def __enter__(self) -> NativeStderrWhile:
        self._depth += 1
        if self._depth == 1:
            fd = self._log_fd()
            if fd is not None:
                sys.stderr.flush()
                self._saved = os.dup(2)
                os.dup2(fd, 2)
        return self

    def __exit__(self, *exc) -> None:
        self._depth -= 1
        if self._depth == 0 and self._saved is not None:
            os.dup2(self._saved, 2)
            os.close(self._saved)
            self._saved = None

    def close(self) -> None:
        if self._fd is not None and self._pid == os.getpid():
            os.close(self._fd)
        self._fd = None
