"""Copies the finished parts of a background `scripts/run_parts.sh` (run with OUT outside the checkout) into
results/test, new files only, after checking each: every episode `ok` and as many episodes as the part's
constant row (the part's scenes). Prints what it copied or skipped; commit the copies.

    python scripts/collect_parts.py /work/bgruns/out [results/test]
"""

import shutil
import sys
from pathlib import Path

import pandas as pd

src = Path(sys.argv[1])
dst = Path(sys.argv[2]) if len(sys.argv) > 2 else Path(__file__).resolve().parent.parent / "results" / "test"
for part in sorted(src.glob("part-*-of-25")):
    for f in sorted(part.glob("*.parquet")):
        target = dst / part.name / f.name
        if target.exists():
            continue
        episodes = pd.read_parquet(f)
        not_ok = int((episodes["status"] != "ok").sum())
        reference = dst / part.name / "constant.parquet"
        n_scenes = len(pd.read_parquet(reference, columns=["scene_key"])) if reference.exists() else None
        if not_ok or (n_scenes is not None and len(episodes) != n_scenes):
            print(f"skipped {f}: {len(episodes)} episodes ({not_ok} not ok), the part has {n_scenes}")
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(f, target)
        print(f"copied {target} ({len(episodes)} episodes)")
