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

import json
import math
import os
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from hylear_sumo import config
from hylear_sumo.errors import OutputError
from hylear_sumo.outputs import atomic_output
from hylear_sumo.runner.methods import parse_method
from hylear_sumo.runner.result_files import ResultsError, check_parquet, results_files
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


def _label_has(label: str, spec) -> bool:
    """Whether a row's label is method ``spec`` (:class:`~hylear_sumo.runner.methods.MethodSpec`) with
    at least its options (the label also names what the agent added: its weights' hash, a period that
    differs from the trained one)."""
    own = parse_method(label)
    return own.name == spec.name and all(k in own.options and own.options[k] == v for k, v in spec.options.items())


def labels_with_options(labels, text: str) -> set[str]:
    """The labels of method ``text``'s name that carry its options (none for a text without options)."""
    if ":" not in text:
        return set()
    spec = parse_method(text)
    return {lab for lab in labels if _label_has(lab, spec)}


def select_methods(df: pd.DataFrame, methods: list[str]):
    """The rows of ``methods``: a text that is some row's label picks that label alone (``ttc`` is the
    row ``ttc``, not ``ttc:path=hybrid`` too); a name without options picks every label of that method
    (``a2c-cadrl-p`` picks ``a2c-cadrl-p:weights=<hash>``); a name with options, as given to ``bench``,
    picks the labels that carry those options (``hylear:checkpoint=X`` picks
    ``hylear:checkpoint=X;period=1;weights=<hash>``)."""
    labels = set(df["method_label"])
    exact = [m for m in methods if m in labels]
    by_name = [m for m in methods if m not in labels and ":" not in m]
    with_options = set().union(*(labels_with_options(labels, m) for m in methods if m not in labels))
    return df["method_label"].isin(exact) | df["method"].isin(by_name) | df["method_label"].isin(with_options)


#: Kinds of the layout's columns: text, boolean, whole number, number (every other column).
_INT = ("seed",)
_NUMBERS = tuple(c for c in RESULT_COLUMNS if c not in BOOL_COLUMNS and c not in _TEXT and c not in _INT)
#: Columns that every episode row has a value in, and those every finished (``ok``) row has.
NOT_NULL = ("method", "options", "method_label", "scenario", "scene_key", "status", "seed")
OK_NOT_NULL = ("crash", "near_miss", "goal")
#: Numbers that are never negative (all of them: times, speeds, distances, counts, rates, costs).
NONNEGATIVE = _NUMBERS
#: Numbers that are ratios in [0, 1].
UNIT = ("jerk_norm",)
#: Columns a store made before they were added lacks (the writer adds them; a reader takes them as NULL).
LATER_STORE_COLUMNS = ("agent_risk",)
_KIND_NAMES = {"text": "text", "bool": "a boolean", "int": "a whole number", "number": "a number"}


def _kind(name: str) -> str:
    if name in BOOL_COLUMNS:
        return "bool"
    if name in _TEXT:
        return "text"
    return "int" if name in _INT else "number"


def _bad_value(value, kind: str) -> bool:
    """Whether one non-null raw value is not of ``kind`` (booleans may come as 0/1, SQLite's INTEGER)."""
    is_bool = isinstance(value, bool | np.bool_)
    is_number = isinstance(value, int | float | np.integer | np.floating) and not is_bool
    if kind == "text":
        return not isinstance(value, str)
    if kind == "bool":
        return not (is_bool or (is_number and value in (0, 1)))
    if kind == "int":
        return not (is_number and math.isfinite(value) and float(value).is_integer())
    return not is_number


#: For each kind, what ``pandas.api.types.infer_dtype`` says of a column whose values are all of it.
_FAST = {"text": ("string",), "bool": ("boolean",), "int": ("integer",), "number": ("integer", "floating")}


def wrong_type(series: pd.Series, kind: str) -> pd.Series:
    """Which values of a raw column (as pandas read it from Parquet or SQLite) are not of ``kind``."""
    values = series.dropna()
    if values.empty or pd.api.types.infer_dtype(values, skipna=True) in _FAST[kind]:
        return pd.Series(False, index=series.index)
    if pd.api.types.is_numeric_dtype(series.dtype) and not pd.api.types.is_bool_dtype(series.dtype):
        if kind == "bool":  # SQLite's INTEGER 0/1
            return series.notna() & ~series.isin((0, 1))
        if kind == "int":
            return series.notna() & (series != np.round(series))
    return series.notna() & series.map(lambda v: v is not None and _bad_value(v, kind))


def _example(df: pd.DataFrame, bad: pd.Series, name: str) -> str:
    row = df[bad].iloc[0]
    value = row[name]
    shown = repr(value.item() if isinstance(value, np.generic) else value)
    if "scene_key" in df and "method_label" in df and isinstance(row["scene_key"], str):
        return f"{shown} ({row['method_label']} on {row['scene_key']})"
    return shown


def check_columns(names: Iterable[str], source: str, optional: tuple[str, ...] = ()) -> None:
    """``ResultsError`` naming ``source`` unless every column of the layout (but ``optional`` ones) is there."""
    have = set(names)
    missing = [c for c in RESULT_COLUMNS if c not in have and c not in optional]
    if missing:
        raise ResultsError(f"{source}: no column {', '.join(map(repr, missing))}: not the results layout")


def _arrow_type_wrong(arrow_type, kind: str) -> bool:
    import pyarrow as pa

    if pa.types.is_null(arrow_type):  # a column with no value at all
        return False
    if pa.types.is_dictionary(arrow_type):
        arrow_type = arrow_type.value_type
    if kind == "text":
        return not (pa.types.is_string(arrow_type) or pa.types.is_large_string(arrow_type))
    if kind == "bool":
        return not pa.types.is_boolean(arrow_type)
    if kind == "int":
        return not pa.types.is_integer(arrow_type)
    return not (pa.types.is_integer(arrow_type) or pa.types.is_floating(arrow_type))


def check_arrow_types(schema, source: str) -> None:
    """``ResultsError`` naming ``source`` and the column unless each of a Parquet file's layout columns
    has its kind's type (text, boolean, whole number, number)."""
    for name in RESULT_COLUMNS:
        index = schema.get_field_index(name)
        if index >= 0 and _arrow_type_wrong(schema.field(index).type, _kind(name)):
            kind = _KIND_NAMES[_kind(name)]
            raise ResultsError(f"{source}: column {name!r} must hold {kind}, holds {schema.field(index).type}")


def check_layout(raw: pd.DataFrame, source: str, optional: tuple[str, ...] = ()) -> pd.DataFrame:
    """``raw`` episode rows as SQLite gives them (a store's, where any column may hold any type) checked
    against the layout and typed (:func:`typed_frame`). ``ResultsError`` naming ``source`` and the column
    for a column that is missing (but ``optional`` ones), a value of the wrong type or one out of range
    (:func:`check_values`): a record of finished work that lacks what Table 1 reads must not give a table
    that looks right."""
    check_columns(raw.columns, source, optional)
    for name in RESULT_COLUMNS:
        if name in raw.columns:
            bad = wrong_type(raw[name], _kind(name))
            if bad.any():
                shown = _example(raw, bad, name)
                raise ResultsError(f"{source}: column {name!r} must hold {_KIND_NAMES[_kind(name)]}, holds {shown}")
    check_present(raw, source)
    df = typed_frame(raw)
    check_values(df, source)
    return df


def _refuser(df: pd.DataFrame, source: str | pd.Series):
    """``refuse(name, bad, what)``: ``ResultsError`` naming the source of the first ``bad`` row of ``df``."""

    def refuse(name: str, bad: pd.Series, what: str) -> None:
        bad = bad.fillna(False).astype(bool)
        if bad.any():
            origin = source if isinstance(source, str) else source[bad].iloc[0]
            raise ResultsError(f"{origin}: column {name!r} {what}, e.g. {_example(df, bad, name)}")

    return refuse


def check_present(df: pd.DataFrame, source: str | pd.Series) -> None:
    """``ResultsError`` unless every row has its identity (:data:`NOT_NULL`); on raw rows too, before
    :func:`typed_frame` (which cannot make a whole-number seed of nothing)."""
    refuse = _refuser(df, source)
    for name in NOT_NULL:
        if name in df:
            refuse(name, df[name].isna(), "has an empty value")


def check_values(df: pd.DataFrame, source: str | pd.Series) -> None:
    """``ResultsError`` unless the typed rows ``df`` hold values the layout allows: the identity and the
    outcome of a finished episode present, status ``ok`` or ``error``, a crashed episode neither at its
    goal nor a near miss, numbers finite and not negative (``jerk_norm`` in [0, 1]), steps whole, the
    seed in range, the scenario known, the options a JSON object. ``source`` names the rows' origin, one
    text or one per row (a frame of several files)."""
    from hylear_sumo.scenarios.catalogue import SCENARIOS
    from hylear_sumo.sim.live_config import LIVE_PREFIX

    refuse = _refuser(df, source)
    check_present(df, source)
    refuse("status", ~df["status"].isin(("ok", "error")), "must be 'ok' or 'error'")
    ok = df["status"] == "ok"
    for name in OK_NOT_NULL:
        refuse(name, ok & df[name].isna(), "has no value in a finished (ok) episode")
    refuse("goal", ok & df["crash"] & df["goal"], "is true in an episode that crashed")
    refuse("near_miss", ok & df["crash"] & df["near_miss"], "is true in an episode that crashed (only without one)")
    for name in _NUMBERS:
        values = df[name]
        refuse(name, values.notna() & ~np.isfinite(values.fillna(0.0)), "must be finite")
        if name in NONNEGATIVE:
            refuse(name, values < 0, "must not be negative")
        if name in UNIT:
            refuse(name, values > 1, "must be in [0, 1]")
    steps = df["steps"]
    refuse("steps", steps.notna() & (steps != np.round(steps.fillna(0.0))), "must be a whole number")
    refuse("seed", (df["seed"] < 0) | (df["seed"] > config.SEED_MAX), f"must be in [0, {config.SEED_MAX}]")
    scenario = df["scenario"].astype(str)
    known = scenario.isin(list(SCENARIOS)) | scenario.str.startswith(LIVE_PREFIX)
    refuse("scenario", ~known, f"names a scenario that is not one of {', '.join(SCENARIOS)} (or live:...)")
    for text in df["options"].dropna().unique():
        try:
            ok_json = isinstance(json.loads(text), dict)
        except ValueError:
            ok_json = False
        if not ok_json:
            refuse("options", df["options"] == text, "must hold a JSON object")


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
        df = check_layout(s.episodes(typed=False), str(store), optional=LATER_STORE_COLUMNS)
    if scene_keys is not None:
        keys = set(scene_keys)
        df = df[df["scene_key"].isin(keys)]
    if methods:
        df = df[select_methods(df, methods)]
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
    check_values(df, f"episodes for {out}")
    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = {"version": RESULTS_VERSION, "episodes": len(df), "methods": sorted(set(df["method_label"])), **(note or {})}
    table = table.replace_schema_metadata({**(table.schema.metadata or {}), META_KEY: json.dumps(meta).encode()})
    out = Path(out)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{out}: cannot create its folder ({exc.strerror or exc})") from None
    with atomic_output(out) as tmp:  # whole or not at all
        pq.write_table(table, tmp, compression="zstd", compression_level=9)
    return len(df)


def read_results(paths: Iterable[str | os.PathLike]) -> pd.DataFrame:
    """The episodes of a set of results files, one frame, each file checked against the layout
    (:func:`check_layout`); the same episode in two files must agree."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    frames, sources = [], []
    files = results_files(paths)
    check_parquet(files)  # a file that is no Parquet at all: the same line as the command line's first check
    for f in files:
        try:
            meta = pq.read_schema(f).metadata or {}
        except (OSError, ValueError) as exc:
            raise ResultsError(f"{f} is not a readable Parquet file: {exc}") from None
        if META_KEY not in meta:
            raise ResultsError(f"{f} is not a hylear-sumo results file (no {META_KEY.decode()} metadata)")
        try:
            table = pq.read_table(f)
        except (OSError, ValueError, pa.ArrowException) as exc:
            first = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:160]
            raise ResultsError(f"{f} is not a readable Parquet file: {first}") from None
        check_columns(table.column_names, str(f))
        check_arrow_types(table.schema, str(f))
        frames.append(table.to_pandas(ignore_metadata=True))  # typed below by the layout, not by pandas' metadata
        sources += [str(f)] * table.num_rows
    raw = pd.concat(frames, ignore_index=True)
    origins = pd.Series(sources, index=raw.index)
    check_present(raw, origins)
    df = typed_frame(raw)
    check_values(df, origins)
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
        return check_layout(s.episodes(typed=False), str(store), optional=LATER_STORE_COLUMNS)
