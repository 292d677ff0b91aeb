"""Helpers of the training tests: a tiny ``train`` command line and waiting for its checkpoint."""

from __future__ import annotations

import pytest


def small_training_args(method: str, out, *extra: str) -> list[str]:
    """``hylear-sumo train METHOD`` on a tiny budget: checkpoints every 2.4 s, no validation until the end."""
    import sys

    return [
        sys.executable,
        "-m",
        "hylear_sumo.cli.main",
        "train",
        method,
        "--out",
        str(out),
        "--hours",
        "1",
        "--checkpoint-every",
        "0.04",
        "--eval-every",
        "600",
        "--eval-per-scenario",
        "1",
        "--no-progress",
        "--set",
        "batch_size=8",
        "--set",
        "buffer_size=3000",
        *extra,
    ]


def wait_for_checkpoint_with_updates(out, timeout_s: float) -> None:
    """Wait until the run in ``out`` has written a checkpoint after its first update."""
    import json
    import time

    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        side = out / "last.json"
        try:
            if side.exists() and json.loads(side.read_text()).get("updates", 0) > 0:
                return
        except ValueError:  # caught between the write and the rename of another file: try again
            pass
        time.sleep(0.5)
    pytest.fail(f"no checkpoint with updates within {timeout_s:.0f} s")


def bench_rows(methods: str, store, scenarios: str = "01,04", *extra: str) -> list[tuple]:
    """``bench`` of ``methods`` on one scene of each of ``scenarios`` (one worker) into ``store``; the
    stored (method, options, method_version, status, training_time_s) rows. Fails the test on a
    non-zero exit."""
    import sqlite3
    import subprocess
    import sys

    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "hylear_sumo.cli.main",
            "bench",
            "--methods",
            methods,
            "--scenarios",
            scenarios,
            "--max-scenes",
            "1",
            "--workers",
            "1",
            "--store",
            str(store),
            "--no-progress",
            *extra,
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    with sqlite3.connect(store) as db:
        return db.execute("SELECT method, options, method_version, status, training_time_s FROM episodes").fetchall()


def children(pid: int) -> list[int]:
    """The processes whose parent is ``pid`` (from /proc)."""
    from pathlib import Path

    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def group_gone(pgid: int, timeout_s: float = 20.0) -> bool:
    """Whether every process of group ``pgid`` has ended within ``timeout_s`` (a worker left behind has not)."""
    import os
    import time

    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        time.sleep(0.2)
    return False
