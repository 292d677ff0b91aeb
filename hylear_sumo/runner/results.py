"""Committed results files: a store's finished episodes as compact Parquet, one row per episode.

A batch's SQLite store lives on the machine that ran it; a results file under ``results/`` is what
survives that machine and is committed (docs/results.md). ``export_results`` writes the ``ok`` and
``error`` episodes of a store (optionally one split, some methods, one stratified part) with their
identity (method, options, label, version, training time), scene (scenario, key, parameters, seed) and
every metric of ``store.METRIC_COLUMNS``; zstd-compressed, rows sorted, so the same episodes give
the same file. ``read_results`` reads a set of them back as the frame ``Store.episodes()`` gives, so
``reporting.table`` treats both alike.
"""

from __future__ import annotations

import glob
import json
import os
from collections.abc import Iterable
from pathlib import Path

import pandas as pd

from hylear_sumo.errors import UserError
from hylear_sumo.runner.store import METRIC_COLUMNS, Store

#: Version of the results-file layout (kept in the file's Parquet metadata under ``hylear_results``).
RESULTS_VERSION = 1
META_KEY = b"hylear_results"
#: The columns of a results file, in order: identity, scene, outcome, metrics, cost.
IDENTITY_COLUMNS = ("method", "options", "method_label", "method_version", "method_meta", "training_time_s")
SCENE_COLUMNS = ("scenario", "scene_key", "ped_speed", "trigger", "car_speed_kmh", "split", "seed")
RESULT_COLUMNS = (*IDENTITY_COLUMNS, *SCENE_COLUMNS, "status", "error", *METRIC_COLUMNS, "wall_s")
BOOL_COLUMNS = ("crash", "near_miss", "goal", "sumo_collision")
_TEXT = (
    "method",
    "options",
    "method_label",
    "method_version",
    "method_meta",
    "scenario",
    "scene_key",
    "split",
    "status",
    "error",
    "crash_with",
)


class ResultsError(UserError, ValueError):
    """A results file that cannot be read, or a set of them that contradict each other."""


def typed_frame(df: pd.DataFrame) -> pd.DataFrame:
    """The columns of ``RESULT_COLUMNS`` with one dtype each, whatever the source (SQLite or Parquet)."""
    df = df.copy()
    for name in RESULT_COLUMNS:
        if name not in df:
            df[name] = None
    df = df[list(RESULT_COLUMNS)]
    for name in BOOL_COLUMNS:
        df[name] = df[name].astype("boolean")
    for name in _TEXT:
        df[name] = df[name].astype("string")
    df["seed"] = df["seed"].astype("int64")
    for name in RESULT_COLUMNS:  # numbers (steps too: NULL for an error) as float64
        if name not in BOOL_COLUMNS and name not in _TEXT and name != "seed":
            df[name] = pd.to_numeric(df[name], errors="coerce").astype("float64")
    return df


def export_results(
    store: str | os.PathLike,
    out: str | os.PathLike,
    scene_keys: Iterable[str] | None = None,
    methods: list[str] | None = None,
    note: dict | None = None,
) -> int:
    """Write the store's episodes (only ``scene_keys`` and ``methods`` when given) to the Parquet file
    ``out`` (temporary name, then renamed); returns the number of rows. ``note`` (JSON-ready) goes into
    the file's metadata beside the layout version, e.g. the split and part it holds."""
    with Store(store, readonly=True) as s:
        df = s.episodes()
    if scene_keys is not None:
        keys = set(scene_keys)
        df = df[df["scene_key"].isin(keys)]
    if methods:
        df = df[df["method_label"].isin(methods) | df["method"].isin(methods)]
    if df.empty:
        raise ResultsError(
            f"nothing to export from {store}" + (" for those methods/scenes" if methods or scene_keys else "")
        )
    return write_results(df, out, note)


def write_results(df: pd.DataFrame, out: str | os.PathLike, note: dict | None = None) -> int:
    """Write episode rows (a store's, or constructed ones) as a results file; returns the row count."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    df = typed_frame(df).sort_values(["method", "options", "scene_key", "seed"], kind="stable").reset_index(drop=True)
    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = {"version": RESULTS_VERSION, "episodes": len(df), "methods": sorted(set(df["method_label"])), **(note or {})}
    table = table.replace_schema_metadata({**(table.schema.metadata or {}), META_KEY: json.dumps(meta).encode()})
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    pq.write_table(table, tmp, compression="zstd", compression_level=9)
    os.replace(tmp, out)
    return len(df)


def results_files(paths: Iterable[str | os.PathLike]) -> list[Path]:
    """The Parquet files named by ``paths``: files, folders (every ``*.parquet`` below) or glob patterns."""
    found: list[Path] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            found += sorted(q for q in p.rglob("*.parquet") if ".traces" not in q.parent.name)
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


def read_results(paths: Iterable[str | os.PathLike]) -> pd.DataFrame:
    """The episodes of a set of results files, one frame; the same episode in two files must agree."""
    import pyarrow.parquet as pq

    frames = []
    for f in results_files(paths):
        try:
            meta = pq.read_schema(f).metadata or {}
        except (OSError, ValueError) as exc:
            raise ResultsError(f"{f} is not a readable Parquet file: {exc}") from None
        if META_KEY not in meta:
            raise ResultsError(f"{f} is not a hylear-sumo results file (no {META_KEY.decode()} metadata)")
        frames.append(typed_frame(pq.read_table(f).to_pandas()))
    df = pd.concat(frames, ignore_index=True)
    identity = ["method", "options", "scene_key", "seed"]
    dup = df.duplicated(identity, keep=False)
    if dup.any():
        outcome = ["status", "crash", "near_miss", "goal", "steps"]
        clash = df[dup].astype({c: "string" for c in outcome}).groupby(identity)[outcome].nunique(dropna=False)
        if (clash > 1).any(axis=None):
            key = clash[(clash > 1).any(axis=1)].index[0]
            raise ResultsError(f"results files disagree on episode {key[0]} {key[1]} {key[2]} seed {key[3]}")
        df = df.drop_duplicates(identity, keep="first").reset_index(drop=True)
    return df


def store_frame(store: str | os.PathLike) -> pd.DataFrame:
    """A store's episodes in the layout of a results file (what :func:`read_results` gives)."""
    with Store(store, readonly=True) as s:
        return typed_frame(s.episodes())
