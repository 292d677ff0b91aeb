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
