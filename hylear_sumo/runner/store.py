"""The results store: one SQLite row per episode, Parquet traces beside it (docs/results-store.md).

Safety rules, in one place:

* WAL journal, ``synchronous=FULL``, a busy timeout: a reader never blocks the writer, two batches
  writing one store at once wait for each other instead of failing, and a committed episode survives
  a ``kill -9`` of the writer (SQLite's WAL is crash-safe; FULL also survives a power cut).
* One transaction per finished episode (``BEGIN IMMEDIATE`` … ``COMMIT``): a batch killed at any moment
  leaves every episode either fully stored or absent.
* The identity of an episode is ``(method, options, scene_key, seed)`` under a UNIQUE index: a rerun,
  or a second batch on the same store, cannot duplicate an episode; an insert of an identity that is
  already there is skipped (``ON CONFLICT DO NOTHING``), except that an ``error`` row may be
  replaced by a new result when the batch was asked to retry errors.
* Traces are written first (to a temporary name, then renamed), the row after: a row never names a
  trace file that is not complete.
* Only a hylear-sumo store is opened: a file that is not SQLite, is truncated, or is an SQLite database
  with other tables (or a newer schema) is refused with one line, never extended with our tables; a
  trace path must stay inside the store's folder. A store on a read-only medium opens for reading.
* A writer waits at most ``config.STORE_BUSY_TIMEOUT_S`` for another writer's lock, then stops with one
  line (:class:`StoreError`); every SQLite error is a :class:`StoreError` naming the file.
"""

from __future__ import annotations

import math
import os
import re
import socket
import sqlite3
import sys
import time
import urllib.parse
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from contextlib import suppress as contextlib_suppress
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import TYPE_CHECKING

from hylear_sumo import config
from hylear_sumo.errors import UserError

if TYPE_CHECKING:
    import pandas as pd

SCHEMA_VERSION = 1
BUSY_TIMEOUT_MS = round(config.STORE_BUSY_TIMEOUT_S * 1000)
#: The tables every hylear-sumo store has; an SQLite file with tables but not these is someone else's.
STORE_TABLES = frozenset({"meta", "runs", "episodes"})
_SQLITE_MAGIC = b"SQLite format 3\x00"
#: Trace columns that belong to one actor (``ped0_x`` …): a merged run file holds every scenario's
#: actors, so an episode's read drops the ones that are empty for it.
_ACTOR_COLUMN = re.compile(r".+_(x|y|heading|visible)$")

#: Metric columns, in the order of :class:`~hylear_sumo.metrics.episode.EpisodeMetrics`, with their
#: SQLite types. Booleans are stored as 0/1, unknown values as NULL.
METRIC_COLUMNS: dict[str, str] = {
    "crash": "INTEGER",
    "crash_with": "TEXT",
    "near_miss": "INTEGER",
    "goal": "INTEGER",
    "ttg": "REAL",
    "duration": "REAL",
    "steps": "INTEGER",
    "jerk": "REAL",
    "jerk_norm": "REAL",
    "perceived_risk": "REAL",
    "comfort": "REAL",
    "min_ped_distance": "REAL",
    "min_ped_ttc": "REAL",
    "impact_speed": "REAL",
    "sidewalk_time": "REAL",
    "oncoming_time": "REAL",
    "exec_ms": "REAL",
    "exec_ms_p50": "REAL",
    "exec_ms_p95": "REAL",
    "sumo_collision": "INTEGER",
    "agent_risk": "REAL",
}

_SCHEMA = f"""
CREATE TABLE IF NOT EXISTS meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY,
    started_at REAL NOT NULL,
    finished_at REAL,
    host TEXT NOT NULL,
    pid INTEGER NOT NULL,
    package_version TEXT NOT NULL,
    command TEXT NOT NULL,
    split TEXT,
    seed INTEGER,
    executor TEXT,
    workers INTEGER,
    planned INTEGER,
    traces INTEGER NOT NULL DEFAULT 0
);
CREATE TABLE IF NOT EXISTS episodes (
    id INTEGER PRIMARY KEY,
    run_id INTEGER REFERENCES runs(id),
    method TEXT NOT NULL,
    options TEXT NOT NULL,
    method_label TEXT NOT NULL,
    method_version TEXT,
    method_meta TEXT,
    training_time_s REAL,
    scenario TEXT NOT NULL,
    scene_key TEXT NOT NULL,
    ped_speed REAL,
    trigger REAL,
    car_speed_kmh REAL,
    split TEXT,
    seed INTEGER NOT NULL,
    status TEXT NOT NULL CHECK (status IN ('ok', 'error')),
    error TEXT,
    {", ".join(f"{name} {kind}" for name, kind in METRIC_COLUMNS.items())},
    wall_s REAL,
    host TEXT,
    pid INTEGER,
    finished_at REAL NOT NULL,
    trace_file TEXT
);
CREATE UNIQUE INDEX IF NOT EXISTS episodes_identity ON episodes (method, options, scene_key, seed);
CREATE INDEX IF NOT EXISTS episodes_scenario ON episodes (scenario);
"""


class StoreError(UserError, RuntimeError):
    """The store cannot be opened or is not a hylear-sumo results store."""


def package_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("hylear-sumo")
    except PackageNotFoundError:  # pragma: no cover - running from a bare source tree
        return "0+unknown"


@dataclass(frozen=True)
class EpisodeKey:
    """The identity of an episode in the store (the UNIQUE index)."""

    method: str
    options: str  # canonical JSON
    scene_key: str
    seed: int


def _clean(value):
    """SQLite-ready: bools as ints, non-finite floats as NULL."""
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _sql_problem(path: Path, exc: BaseException) -> str:
    """One line for an SQLite error of the store at ``path``."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    low = text.lower()
    if "locked" in low or "busy" in low:
        return (
            f"{path}: locked by another writer for more than {BUSY_TIMEOUT_MS / 1000:g} s; try again when it "
            "has finished (the episodes stored so far are kept)"
        )
    if "readonly" in low or "read-only" in low:
        return f"{path}: cannot be written (a read-only file, folder or medium); table and replay can still read it"
    if "not a database" in low:
        return f"{path}: not an SQLite database (truncated or corrupt?)"
    if "malformed" in low or "corrupt" in low:
        return f"{path}: corrupt ({text})"
    if "unable to open" in low:
        return f"{path}: cannot be opened ({text})"
    return f"{path}: {text}"


@contextmanager
def _errors(path: Path) -> Iterator[None]:
    """Every SQLite error (direct or through pandas) as a :class:`StoreError` naming the store."""
    try:
        yield
    except sqlite3.Error as exc:
        raise StoreError(_sql_problem(path, exc.__cause__ or exc)) from None
    except Exception as exc:
        pandas = sys.modules.get("pandas")  # only a pandas reader raises pandas' error: no import for it here
        if pandas is not None and isinstance(exc, pandas.errors.DatabaseError):
            raise StoreError(_sql_problem(path, exc.__cause__ or exc)) from None
        raise


def _check_sqlite_file(path: Path) -> None:
    """``StoreError`` unless ``path`` starts like an SQLite file and is as long as its header says (a
    file cut short is refused before SQLite reads garbage from it)."""
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            header = f.read(100)
    except OSError as exc:
        raise StoreError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if size == 0:
        raise StoreError(f"{path}: is empty, not a hylear-sumo results store")
    if len(header) < 100 or not header.startswith(_SQLITE_MAGIC):
        raise StoreError(f"{path}: not an SQLite file, so not a hylear-sumo results store")
    page_size = int.from_bytes(header[16:18], "big")
    page_size = 65536 if page_size == 1 else page_size
    change, pages, valid_for = (int.from_bytes(header[i : i + 4], "big") for i in (24, 28, 92))
    wal = path.with_name(path.name + "-wal")
    wal_has_pages = wal.exists() and wal.stat().st_size > 0  # then the header may lag behind
    if pages and valid_for == change and not wal_has_pages and size < pages * page_size:
        raise StoreError(f"{path}: truncated ({size} bytes of the {pages * page_size} its header records)")


class Store:
    """An open results store. Use as a context manager, or call :meth:`close`.

    ``readonly`` opens an existing store for reading only (``table``, ``replay``), also on a read-only
    medium; otherwise a missing store is created (with its folders) and an existing file must be a
    hylear-sumo store. Every problem is a :class:`StoreError` with one line naming the file."""

    def __init__(self, path: str | os.PathLike, readonly: bool = False) -> None:
        self.path = Path(path)
        self.readonly = readonly
        if self.path.is_dir():
            raise StoreError(f"{self.path}: is a folder, not a results store")
        if readonly:
            if not self.path.exists():
                raise StoreError(f"no results store at {self.path}")
            _check_sqlite_file(self.path)
            self.conn = self._open_readonly()
            self._check_ours(new_ok=False)
            return
        if self.path.exists() and self.path.stat().st_size > 0:
            _check_sqlite_file(self.path)
            if not os.access(self.path.parent, os.W_OK | os.X_OK) or not os.access(self.path, os.W_OK):
                raise StoreError(_sql_problem(self.path, sqlite3.OperationalError("readonly")))
        else:
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise StoreError(f"{self.path}: cannot create its folder ({exc.strerror or exc})") from None
        self.conn = self._connect(str(self.path), uri=False)
        try:
            self._check_ours(new_ok=True)
            with _errors(self.path):
                self.conn.execute("PRAGMA journal_mode = WAL")
                self.conn.execute("PRAGMA synchronous = FULL")
                with self.transaction():
                    for statement in _SCHEMA.split(";"):  # idempotent (IF NOT EXISTS)
                        if statement.strip():
                            self.conn.execute(statement)
                    self.conn.execute("INSERT OR IGNORE INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
                    self._add_missing_metric_columns()
        except BaseException:
            self.conn.close()
            raise

    def _connect(self, target: str, uri: bool) -> sqlite3.Connection:
        with _errors(self.path):
            conn = sqlite3.connect(target, uri=uri, timeout=BUSY_TIMEOUT_MS / 1000, isolation_level=None)
            conn.execute(f"PRAGMA busy_timeout = {BUSY_TIMEOUT_MS}")
        return conn

    def _open_readonly(self) -> sqlite3.Connection:
        """``mode=ro``; where SQLite cannot create the WAL's shared-memory file beside the store (a
        read-only folder or medium), ``immutable=1``, which needs none, as long as no ``-wal`` file holds
        writes that the main file lacks."""
        base = "file:" + urllib.parse.quote(str(self.path.absolute())) + "?mode=ro"
        conn = self._connect(base, uri=True)
        try:
            conn.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
            return conn
        except sqlite3.Error as exc:  # DatabaseError too: an SQLite header over something else
            conn.close()
            if not isinstance(exc, sqlite3.OperationalError) or "unable to open" not in str(exc):
                raise StoreError(_sql_problem(self.path, exc)) from None
        wal = self.path.with_name(self.path.name + "-wal")
        if wal.exists() and wal.stat().st_size > 0:
            raise StoreError(
                f"{self.path}: cannot be read here: its {wal.name} holds writes that need a writable "
                "folder (copy the store, its -wal and -shm files to one)"
            )
        return self._connect(base + "&immutable=1", uri=True)

    def _check_ours(self, new_ok: bool) -> None:
        """``StoreError`` unless the database is a hylear-sumo store of a schema this code reads (with
        ``new_ok``, an SQLite database without any table is one to initialise)."""
        with _errors(self.path):
            tables = {r[0] for r in self.conn.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            if not tables and new_ok:
                return
            if not STORE_TABLES <= tables:
                shown = ", ".join(sorted(tables)[:5]) or "none"
                raise StoreError(
                    f"{self.path}: an SQLite database but not a hylear-sumo results store (its tables: "
                    f"{shown}); refusing to touch it"
                )
            row = self.conn.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
        try:
            version = int(row[0]) if row is not None else None
        except (TypeError, ValueError):
            version = None
        if version is None:
            raise StoreError(f"{self.path}: not a hylear-sumo results store (no schema version in its meta table)")
        if version > SCHEMA_VERSION:
            raise StoreError(
                f"{self.path}: written by a newer hylear-sumo (store schema {version}; this version "
                f"reads up to {SCHEMA_VERSION})"
            )

    # --- plumbing --------------------------------------------------------------------------------------
    def _add_missing_metric_columns(self) -> None:
        """Metric columns added since a store was made (``agent_risk``) are added to it, NULL in old rows."""
        have = {r[1] for r in self.conn.execute("PRAGMA table_info(episodes)")}
        for name, kind in METRIC_COLUMNS.items():
            if name not in have:
                self.conn.execute(f"ALTER TABLE episodes ADD COLUMN {name} {kind}")

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """``BEGIN IMMEDIATE`` … ``COMMIT``: takes the write lock up front, waits the busy timeout for it
        (then :class:`StoreError`: locked by another writer)."""
        with _errors(self.path):
            self.conn.execute("BEGIN IMMEDIATE")
        try:
            with _errors(self.path):
                yield self.conn
        except BaseException:
            if self.conn.in_transaction:
                self.conn.execute("ROLLBACK")
            raise
        with _errors(self.path):
            self.conn.execute("COMMIT")

    def close(self) -> None:
        self.conn.close()

    def __enter__(self) -> Store:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def traces_dir(self) -> Path:
        """Folder of the Parquet traces: ``<store>.traces/`` beside the SQLite file."""
        return self.path.with_name(self.path.name + ".traces")

    # --- runs ------------------------------------------------------------------------------------------
    def start_run(
        self, command: str, split: str | None, seed: int | None, executor: str, workers: int, planned: int, traces: bool
    ) -> int:
        with self.transaction() as c:
            cur = c.execute(
                "INSERT INTO runs (started_at, host, pid, package_version, command, split, seed, executor, workers,"
                " planned, traces) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    time.time(),
                    socket.gethostname(),
                    os.getpid(),
                    package_version(),
                    command,
                    split,
                    seed,
                    executor,
                    workers,
                    planned,
                    int(traces),
                ),
            )
            return int(cur.lastrowid)

    def finish_run(self, run_id: int) -> None:
        with self.transaction() as c:
            c.execute("UPDATE runs SET finished_at = ? WHERE id = ?", (time.time(), run_id))

    # --- episodes --------------------------------------------------------------------------------------
    def stored_keys(self, statuses: Iterable[str] = ("ok", "error")) -> set[EpisodeKey]:
        marks = ",".join("?" for _ in statuses)
        with _errors(self.path):
            rows = self.conn.execute(
                f"SELECT method, options, scene_key, seed FROM episodes WHERE status IN ({marks})", tuple(statuses)
            ).fetchall()
        return {EpisodeKey(*r) for r in rows}

    def next_episode_id(self) -> int:
        with _errors(self.path):
            row = self.conn.execute("SELECT COALESCE(MAX(id), 0) + 1 FROM episodes").fetchone()
        return int(row[0])

    def write_episode(self, row: dict, replace_error: bool = False, trace: pd.DataFrame | None = None) -> int | None:
        """Store one finished episode in its own transaction; returns its id, None when already stored.

        ``row`` holds the ``episodes`` columns (metrics may be missing for an error). With
        ``replace_error`` an existing ``error`` row of the same identity is replaced (same id kept).
        A ``trace`` is written to ``<store>.traces/run-<run>/ep-<id>.parquet`` inside the same
        transaction, so the row and its trace commit together.
        """
        row = {k: _clean(v) for k, v in row.items() if k != "id"}
        cols = list(row)
        sql = f"INSERT INTO episodes ({', '.join(cols)}) VALUES ({', '.join('?' for _ in cols)})"
        if replace_error:
            updates = ", ".join(f"{c} = excluded.{c}" for c in cols)
            sql += (
                f" ON CONFLICT (method, options, scene_key, seed) DO UPDATE SET {updates}"
                " WHERE episodes.status = 'error'"
            )
        else:
            sql += " ON CONFLICT (method, options, scene_key, seed) DO NOTHING"
        with self.transaction() as c:
            cur = c.execute(sql, [row[k] for k in cols])
            if cur.rowcount == 0:
                return None
            found = c.execute(
                "SELECT id FROM episodes WHERE method = ? AND options = ? AND scene_key = ? AND seed = ?",
                (row["method"], row["options"], row["scene_key"], row["seed"]),
            ).fetchone()
            episode_id = int(found[0])
            if trace is not None:
                rel = self._write_trace_part(int(row.get("run_id") or 0), episode_id, trace)
                c.execute("UPDATE episodes SET trace_file = ? WHERE id = ?", (rel, episode_id))
            return episode_id

    def episodes(self, where: str = "", params: tuple = (), typed: bool = True) -> pd.DataFrame:
        """All episode rows (optionally filtered by an SQL ``where`` clause) as a DataFrame; with ``typed``
        the booleans as booleans (:func:`with_booleans`), else as SQLite holds them (what
        ``runner.results.check_layout`` checks)."""
        import pandas as pd  # here: opening and checking a store needs no pandas (tests/test_cli_imports.py)

        sql = "SELECT * FROM episodes" + (f" WHERE {where}" if where else "") + " ORDER BY id"
        with _errors(self.path):
            df = pd.read_sql_query(sql, self.conn, params=params)
        return with_booleans(df) if typed else df

    def episode(self, episode_id: int) -> dict:
        if not 0 <= int(episode_id) <= 2**63 - 1:  # SQLite's INTEGER
            raise StoreError(f"no episode {episode_id} in {self.path}")
        with _errors(self.path):
            cur = self.conn.execute("SELECT * FROM episodes WHERE id = ?", (int(episode_id),))
            row = cur.fetchone()
        if row is None:
            raise StoreError(f"no episode {episode_id} in {self.path}")
        return dict(zip([d[0] for d in cur.description], row, strict=True))

    # --- traces ----------------------------------------------------------------------------------------
    def _write_trace_part(self, run_id: int, episode_id: int, trace: pd.DataFrame) -> str:
        import pyarrow as pa
        import pyarrow.parquet as pq

        folder = self.traces_dir / f"run-{run_id:04d}"
        final = folder / f"ep-{episode_id:07d}.parquet"
        tmp = final.with_suffix(".parquet.tmp")
        table = pa.Table.from_pandas(trace.assign(episode_id=episode_id), preserve_index=False)
        try:
            folder.mkdir(parents=True, exist_ok=True)
            pq.write_table(table, tmp, compression="zstd")
            os.replace(tmp, final)
        except OSError as exc:
            tmp.unlink(missing_ok=True)  # no partial file left (a full device)
            raise StoreError(f"{final}: cannot write the trace ({exc.strerror or exc})") from None
        return str(final.relative_to(self.path.parent))

    def compact_traces(self, run_id: int) -> Path | None:
        """Merge a run's per-episode trace parts into one Parquet file ``run-<run>.parquet``.

        Order of work keeps every row pointing at a complete file: write the merged file (temporary
        name, then rename), repoint the rows in one transaction, then delete the parts.
        """
        import pyarrow as pa
        import pyarrow.parquet as pq

        folder = self.traces_dir / f"run-{run_id:04d}"
        parts = sorted(folder.glob("ep-*.parquet")) if folder.is_dir() else []
        if not parts:
            return None
        final = self.traces_dir / f"run-{run_id:04d}.parquet"
        tmp = final.with_suffix(".parquet.tmp")
        try:
            tables = [pq.read_table(p) for p in parts]
            if final.is_file():  # an earlier compaction of the same run (a rerun appended parts)
                tables.insert(0, pq.read_table(final))
            merged = pa.concat_tables(tables, promote_options="permissive")
            pq.write_table(merged, tmp, compression="zstd", row_group_size=64 * 1024)
            os.replace(tmp, final)
        except (pa.ArrowException, OSError) as exc:  # the parts stay, each readable where it is whole
            tmp.unlink(missing_ok=True)
            first = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:160]
            raise StoreError(f"{folder}: cannot merge the traces of run {run_id} ({first})") from None
        rel = str(final.relative_to(self.path.parent))
        ids = [int(p.stem.split("-")[1]) for p in parts]
        with self.transaction() as c:
            c.executemany("UPDATE episodes SET trace_file = ? WHERE id = ?", [(rel, i) for i in ids])
        for p in parts:
            p.unlink(missing_ok=True)
        with contextlib_suppress(OSError):
            folder.rmdir()
        return final

    def read_trace(self, episode_id: int) -> pd.DataFrame | None:
        """The stored per-step trace of an episode, or None when none was kept.

        ``StoreError`` when the row names a trace outside the store's folder, a trace file that is gone,
        or one that is not a readable Parquet trace (truncated, corrupt, foreign)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        rel = self.episode(episode_id).get("trace_file")
        if not rel:
            return None
        path = self.trace_path(str(rel))
        if not path.is_file():
            raise StoreError(f"{path}: the trace of episode {episode_id} is missing (replay --resimulate re-runs it)")
        try:
            table = pq.read_table(path, filters=[("episode_id", "=", episode_id)])
            df = table.to_pandas()
        except (pa.ArrowException, OSError, KeyError, ValueError, TypeError) as exc:
            first = (str(exc).strip().splitlines() or [type(exc).__name__])[0][:160]
            raise StoreError(f"{path}: not a readable Parquet trace ({first})") from None
        if "step" not in df.columns:
            raise StoreError(f"{path}: not a hylear-sumo trace (no step column)")
        keep = [c for c in df.columns if not (_ACTOR_COLUMN.match(c) and df[c].isna().all())]
        return df[keep].drop(columns=["episode_id"]).reset_index(drop=True)

    def trace_path(self, rel: str) -> Path:
        """The trace file a row names, which must lie inside the store's folder (``StoreError`` for an
        absolute path or one that climbs out with ``..``: a store must not make us read elsewhere)."""
        parts = PurePosixPath(rel.replace("\\", "/"))
        if parts.is_absolute() or ".." in parts.parts or Path(rel).is_absolute() or not parts.parts:
            raise StoreError(f"{self.path}: a trace path {rel!r} outside the store's folder; refusing to read it")
        return self.path.parent / Path(*parts.parts)

    def runs(self) -> pd.DataFrame:
        import pandas as pd

        with _errors(self.path):
            return pd.read_sql_query("SELECT * FROM runs ORDER BY id", self.conn)


def check_store(path: str | os.PathLike, readonly: bool = False, episode: int | None = None) -> None:
    """What opening ``path`` as a store (``Store(path, readonly)``) would refuse, and with ``episode``
    a missing episode, as one :class:`StoreError`, without pandas: the command line calls it before it
    imports the readers (tests/test_cli_imports.py). A store that does not exist yet (or is empty) is
    not opened unless ``readonly``: the batch creates it."""
    p = Path(path)
    if not readonly and not p.is_dir() and not (p.exists() and p.stat().st_size > 0):
        return
    with Store(p, readonly=readonly) as store:
        if episode is not None:
            store.episode(episode)


def with_booleans(df: pd.DataFrame) -> pd.DataFrame:
    """Episode rows as SQLite gives them with the boolean columns (0/1 there) as booleans."""
    for name in ("crash", "near_miss", "goal", "sumo_collision"):
        df[name] = df[name].astype("boolean")
    return df
