"""Which results files a ``--results`` argument names, found (and told from files that are no Parquet at
all) before pandas or pyarrow is imported, so that a command given a missing or wrong file answers at
once (tests/test_cli_imports.py)."""

from __future__ import annotations

import glob
import os
from collections.abc import Iterable
from pathlib import Path

from hylear_sumo.errors import UserError


class ResultsError(UserError, ValueError):
    """A results file that cannot be read, or a set of them that contradict each other."""


def results_files(paths: Iterable[str | os.PathLike]) -> list[Path]:
    """The Parquet files named by ``paths``: files, folders (every ``*.parquet`` below) or glob patterns."""
    found: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            found += sorted(q for q in p.rglob("*.parquet") if ".traces" not in q.parent.name and q.is_file())
        elif p.is_file():
            found.append(p)
        else:
            hits = sorted(Path(h) for h in glob.glob(str(raw), recursive=True))
            if not hits:
                raise ResultsError(f"no results file at {raw}")
            found += [h for h in hits if h.is_file()]
    if not found:
        raise ResultsError("no results files in " + ", ".join(map(str, paths)))
    return list(dict.fromkeys(found))


#: Every Parquet file starts and ends with these four bytes.
PARQUET_MAGIC = b"PAR1"


def check_parquet(files: Iterable[Path]) -> None:
    """``ResultsError`` (one line) for the first of ``files`` that cannot be a Parquet file: one that does
    not start and end with Parquet's magic bytes (a text file, a file cut short). Whether a Parquet file
    is a hylear-sumo results file is for :mod:`hylear_sumo.runner.results` to say."""
    for f in files:
        try:
            size = f.stat().st_size
            with open(f, "rb") as fh:
                head = fh.read(len(PARQUET_MAGIC))
                fh.seek(max(0, size - len(PARQUET_MAGIC)))
                tail = fh.read(len(PARQUET_MAGIC))
        except OSError as exc:
            raise ResultsError(f"{f} is not a readable Parquet file: {exc.strerror or exc}") from None
        if size < 3 * len(PARQUET_MAGIC) or head != PARQUET_MAGIC or tail != PARQUET_MAGIC:
            raise ResultsError(f"{f} is not a readable Parquet file: no Parquet magic bytes at its start and end")
