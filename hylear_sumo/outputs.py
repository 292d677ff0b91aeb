"""Output files: checked before the work starts, written whole or not at all.

A command that writes a file after its work (a trace, a results file, a replay) checks the target up front
(:func:`output_problem`: not a folder, not a device, pipe or kernel file, in a folder that exists and takes
a new file) and writes it through :func:`atomic_output`: to a temporary file beside the target, renamed over
it only once complete, so a write that still fails (a full device) leaves no partial file and the old one,
if any, whole. Either failure is an :class:`~hylear_sumo.errors.OutputError` with one line naming the file.
``/dev/null`` is accepted everywhere and written directly (output thrown away).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from hylear_sumo.errors import OutputError

#: Kernel interfaces that look like folders of files but are no place for a command's output.
VIRTUAL_ROOTS = (Path("/proc"), Path("/sys"))


def is_devnull(path: Path) -> bool:
    return os.path.abspath(path) == os.devnull


def special_problem(path: Path) -> str | None:
    """Why ``path`` is no file to write (a device, pipe or socket; a kernel interface), or None."""
    try:
        resolved = path.resolve()
    except (OSError, RuntimeError):  # a symlink loop
        return "is a symlink loop"
    for root in VIRTUAL_ROOTS:
        if resolved == root or root in resolved.parents:
            return f"is under {root}, a kernel interface, not a place for files"
    if path.exists() and not path.is_file() and not path.is_dir():
        return "is not a regular file (a device, pipe or socket)"
    return None


def output_problem(path: Path) -> str | None:
    """Why ``path`` cannot be written as a file, or None. Probes the folder by creating (and removing) a
    temporary file, since permission bits alone say nothing when running as root."""
    if is_devnull(path):
        return None
    if path.is_dir():
        return "is a folder"
    special = special_problem(path)
    if special:
        return special
    if path.exists():
        if not os.access(path, os.W_OK):
            return "is not writable"
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        return f"folder {parent} does not exist"
    if not os.access(parent, os.W_OK | os.X_OK):
        return f"folder {parent} is not writable"
    try:
        fd, probe = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".probe", dir=parent)
    except OSError as exc:
        return f"folder {parent} takes no new file ({exc.strerror or exc})"
    os.close(fd)
    os.unlink(probe)
    return None


def check_output(path: Path) -> Path:
    """``path``, or :class:`OutputError` (one line) when it cannot be written."""
    problem = output_problem(path)
    if problem:
        raise OutputError(f"{path}: {problem}")
    return path


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` to write; rename it over ``path`` when the block ends
    without error. An ``OSError`` of the write or the rename removes the temporary file and becomes an
    :class:`OutputError` naming ``path``; nothing partial is left behind."""
    path = Path(path)
    if is_devnull(path):
        yield path
        return
    check_output(path)
    folder = path.parent if str(path.parent) else Path(".")
    try:  # the suffix kept: writers that choose the format by the name (a .gif) still see it
        fd, tmp_name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}", dir=folder)
    except OSError as exc:
        raise OutputError(f"{path}: cannot be written ({exc.strerror or exc}); nothing written") from None
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        with open(tmp, "rb+") as f:
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OutputError(f"{path}: cannot be written ({exc.strerror or exc}); nothing written") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
