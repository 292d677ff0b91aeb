"""Which results files a ``--results`` argument names, found before pandas or pyarrow is imported, so
that a command given a missing file answers at once (tests/test_cli_imports.py)."""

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
