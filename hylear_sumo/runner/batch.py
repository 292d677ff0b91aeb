"""Batch runs: every (method, scene) episode of a split on worker processes, into the results store.

The driver plans the episodes, leaves out those already in the store (a rerun resumes), hands the
rest to an executor (:mod:`hylear_sumo.runner.executors`) and writes each result into the store in
its own transaction as it arrives, with a live progress line. See docs/results-store.md.
"""

from __future__ import annotations

import shlex
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.runner.executors import LocalExecutor, RayExecutor, WorkerInit
from hylear_sumo.runner.methods import MethodSpec, plugin_modules
from hylear_sumo.runner.store import METRIC_COLUMNS, EpisodeKey, Store, StoreError, with_booleans
from hylear_sumo.scenarios.scenes import Scene

#: Without a terminal, a progress line at most this often (s).
PROGRESS_EVERY_S = 10.0
#: Default per-episode wall-clock limit (s); an episode has at most 500 steps.
DEFAULT_TIMEOUT_S = config.EPISODE_TIMEOUT_S


@dataclass
class BatchConfig:
    methods: list[MethodSpec]
    scenes: list[Scene]
    store: Path
    seed: int = 0
    workers: int = 2
    executor: str = "local"  # or "ray"
    address: str | None = None  # Ray cluster address
    traces: bool = False
    timeout_s: float | None = DEFAULT_TIMEOUT_S
    retry_errors: bool = False
    split: str | None = None  # recorded with the run and its episodes
    log_file: Path | None = None
    verbose: bool = False
    command: str = field(default_factory=lambda: shlex.join(sys.argv))


@dataclass
class BatchSummary:
    run_id: int
    planned: int  # episodes of the batch
    skipped: int  # already in the store
    done: int = 0  # run now
    crashes: int = 0
    errors: int = 0
    duplicates: int = 0  # finished here but stored meanwhile by another batch
    wall_s: float = 0.0
    workers: int = 0
    replaced_workers: int = 0

    @property
    def episodes_per_s(self) -> float:
        return self.done / self.wall_s if self.wall_s > 0 else 0.0


def make_tasks(cfg: BatchConfig) -> list[dict]:
    """Every episode of the batch, ordered by scene then method (a worker's layout changes rarely)."""
    return [
        {
            "method": m.name,
            "options": m.options,
            "options_json": m.options_json,
            "label": m.label,
            "scene": scene.to_dict(),
            "scene_key": scene.key,
            "seed": cfg.seed,
            "traces": cfg.traces,
        }
        for scene in cfg.scenes
        for m in cfg.methods
    ]


def task_key(task: dict) -> EpisodeKey:
    return EpisodeKey(task["method"], task["options_json"], task["scene_key"], int(task["seed"]))


def episode_row(task: dict, result: dict, run_id: int, split: str | None) -> dict:
    """The ``episodes`` row of a finished task."""
    import json

    scene = task["scene"]
    meta = result.get("meta")
    row = {
        "run_id": run_id,
        "method": task["method"],
        "options": task["options_json"],
        "method_label": task["label"],
        "method_version": result.get("method_version"),
        "method_meta": json.dumps(meta, sort_keys=True) if meta is not None else None,
        "training_time_s": (meta or {}).get("training_time_s"),
        "scenario": scene["scenario"],
        "scene_key": task["scene_key"],
        "ped_speed": scene.get("ped_speed"),
        "trigger": scene.get("trigger"),
        "car_speed_kmh": scene.get("car_speed_kmh"),
        "split": split,
        "seed": int(task["seed"]),
        "status": result["status"],
        "error": result.get("error"),
        "wall_s": result.get("wall_s"),
        "host": result.get("host"),
        "pid": result.get("pid"),
        "finished_at": time.time(),
    }
    metrics = result.get("metrics") or {}
    for name in METRIC_COLUMNS:
        row[name] = metrics.get(name)
    return row


class Progress:
    """tqdm bar on a terminal (done, total, rate, ETA; crashes and errors as postfix), else a line now
    and then. Progress goes to stderr, so stdout keeps only the tables."""

    def __init__(self, total: int, enabled: bool = True, stream=None) -> None:
        self.stream = stream or sys.stderr
        self.total = total
        self.done = self.crashes = self.errors = 0
        self.t0 = time.monotonic()
        self.last = self.t0
        self.bar = None
        self.enabled = enabled and total > 0
        if self.enabled and getattr(self.stream, "isatty", lambda: False)():
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit="ep", file=self.stream, dynamic_ncols=True, smoothing=0.1)
            self.bar.set_postfix(crashes=0, errors=0)

    def update(self, row: dict) -> None:
        self.done += 1
        self.crashes += int(bool(row.get("crash")))
        self.errors += int(row["status"] == "error")
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.set_postfix(crashes=self.crashes, errors=self.errors, refresh=False)
            self.bar.update(1)
            return
        now = time.monotonic()
        if now - self.last >= PROGRESS_EVERY_S or self.done == self.total:
            self.last = now
            print(self.line(), file=self.stream, flush=True)

    def line(self) -> str:
        elapsed = time.monotonic() - self.t0
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else float("nan")
        eta_text = time.strftime("%H:%M:%S", time.gmtime(eta)) if eta == eta else "?"
        return (
            f"bench: {self.done}/{self.total} ({100 * self.done / self.total:.0f}%) {rate:.1f} ep/s "
            f"ETA {eta_text} crashes {self.crashes} errors {self.errors}"
        )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def make_executor(cfg: BatchConfig):
    init = WorkerInit(str(cfg.log_file) if cfg.log_file else None, cfg.verbose, tuple(plugin_modules()))
    if cfg.executor == "local":
        return LocalExecutor(cfg.workers, init, cfg.timeout_s)
    if cfg.executor == "ray":
        return RayExecutor(cfg.workers or None, init, cfg.timeout_s, address=cfg.address)
    raise ValueError(f"unknown executor {cfg.executor!r}: choose local or ray")


def run_batch(cfg: BatchConfig, progress: bool = True, on_row: Callable[[dict], None] | None = None) -> BatchSummary:
    """Run the batch's missing episodes and store them; returns what happened.

    The store is opened and the executor connected before the run is recorded, so a store that cannot
    be opened or a cluster that cannot be reached leaves no run behind. The run's ``finished_at`` is set
    only when every planned episode was stored: a run stopped by Ctrl-C, SIGTERM, an error (a store that
    stayed locked) or a kill keeps NULL there (docs/results-store.md)."""
    t0 = time.monotonic()
    with Store(cfg.store) as store:
        tasks = make_tasks(cfg)
        skip_statuses = ("ok",) if cfg.retry_errors else ("ok", "error")
        stored = store.stored_keys(skip_statuses)
        todo = [t for t in tasks if task_key(t) not in stored]
        executor = make_executor(cfg)
        try:
            if todo:
                executor.start()
            run_id = store.start_run(cfg.command, cfg.split, cfg.seed, cfg.executor, cfg.workers, len(todo), cfg.traces)
        except BaseException:
            executor.close()
            raise
        summary = BatchSummary(run_id=run_id, planned=len(tasks), skipped=len(tasks) - len(todo), workers=cfg.workers)
        bar = Progress(len(todo), enabled=progress)
        completed = False
        results = executor.run(todo)
        try:
            for task, result in results:
                row = episode_row(task, result, run_id, cfg.split)
                trace = result.get("trace") if cfg.traces else None
                stored_id = store.write_episode(row, replace_error=cfg.retry_errors, trace=trace)
                if stored_id is None:
                    summary.duplicates += 1
                summary.done += 1
                summary.crashes += int(bool(row.get("crash")))
                summary.errors += int(row["status"] == "error")
                bar.update(row)
                if on_row is not None:
                    on_row(row)
            completed = True
        finally:
            results.close()  # stops the workers now, also when the store failed or a signal came
            bar.close()
            executor.close()
            summary.replaced_workers = executor.replaced
            summary.wall_s = time.monotonic() - t0
            _finish(store, run_id, cfg.traces, completed)
    return summary


def _finish(store: Store, run_id: int, traces: bool, completed: bool) -> None:
    """Merge the run's trace parts and, for a completed run, set ``finished_at``. After a failure the
    original error stands: a second one here (the store still locked) leaves the parts, which stay
    readable, and the run unfinished."""
    try:
        if traces:
            store.compact_traces(run_id)
        if completed:
            store.finish_run(run_id)
    except StoreError:
        if completed:
            raise


def batch_frame(store_path: Path, methods: list[MethodSpec], scenes: list[Scene], seed: int):
    """The stored rows of exactly this batch's episodes (for its end-of-run summary)."""
    from hylear_sumo.runner.results import LATER_STORE_COLUMNS, check_layout

    with Store(store_path, readonly=True) as store:
        df = store.episodes("seed = ?", (seed,), typed=False)
    check_layout(df, str(store_path), LATER_STORE_COLUMNS)  # as every read of a store is (runner.results)
    df = with_booleans(df)
    keys = {(m.name, m.options_json) for m in methods}
    scene_keys = {s.key for s in scenes}
    triples = zip(df["method"], df["options"], df["scene_key"], strict=True)
    mask = [(m, o) in keys and k in scene_keys for m, o, k in triples]
    return df[mask]
