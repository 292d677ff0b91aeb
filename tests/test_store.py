"""The results store: identity, error replacement, traces, concurrent writers."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
import textwrap

import pandas as pd
import pytest

from hylear_sumo.runner.store import Store, StoreError


def _row(scene_key="01/v1.00/t10.00", method="ttc", status="ok", crash=False, **extra):
    row = {
        "run_id": 1,
        "method": method,
        "options": "{}",
        "method_label": method,
        "scenario": scene_key[:2],
        "scene_key": scene_key,
        "seed": 0,
        "status": status,
        "finished_at": 0.0,
        "crash": crash,
        "near_miss": False,
        "goal": not crash,
        "steps": 10,
        "exec_ms": 0.1,
        "duration": 0.5,
    }
    row.update(extra)
    return row


def test_identity_is_unique_and_errors_can_be_replaced(tmp_path):
    with Store(tmp_path / "s.sqlite") as store:
        assert store.conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        first = store.write_episode(_row())
        assert first == 1
        assert store.write_episode(_row(crash=True)) is None  # same identity: skipped
        assert store.write_episode(_row(method="constant")) == 2
        err = store.write_episode(_row(scene_key="02/v1.00/t10.00", status="error", error="boom"))
        assert store.write_episode(_row(scene_key="02/v1.00/t10.00"), replace_error=False) is None
        assert store.write_episode(_row(scene_key="02/v1.00/t10.00"), replace_error=True) == err
        # an ok row is never replaced, even when retrying errors
        assert store.write_episode(_row(crash=True), replace_error=True) is None
        df = store.episodes()
    assert len(df) == 3
    assert df.set_index("id").loc[err, "status"] == "ok"
    assert not bool(df.set_index("id").loc[first, "crash"])


def test_not_a_store(tmp_path):
    bad = tmp_path / "x.sqlite"
    sqlite3.connect(bad).execute("CREATE TABLE other (a)").connection.commit()
    with pytest.raises(StoreError):
        Store(bad, readonly=True)
    with pytest.raises(StoreError):
        Store(tmp_path / "missing.sqlite", readonly=True)


def test_traces_written_compacted_and_read(tmp_path):
    with Store(tmp_path / "s.sqlite") as store:
        t1 = pd.DataFrame({"step": [0, 1], "x": [0.0, 1.0], "ped0_x": [5.0, 5.0], "ped0_visible": [True, False]})
        t2 = pd.DataFrame({"step": [0, 1, 2], "x": [0.0, 1.0, 2.0], "parked0_x": [9.0, 9.0, 9.0]})
        a = store.write_episode(_row(), trace=t1)
        b = store.write_episode(_row(method="constant"), trace=t2)
        part = store.episode(a)["trace_file"]
        assert part.endswith(f"ep-{a:07d}.parquet")
        store.compact_traces(1)
        assert store.episode(a)["trace_file"] == store.episode(b)["trace_file"] == "s.sqlite.traces/run-0001.parquet"
        assert not (tmp_path / part).exists()
        back_a, back_b = store.read_trace(a), store.read_trace(b)
    assert list(back_a.columns) == ["step", "x", "ped0_x", "ped0_visible"]
    assert back_a["ped0_visible"].tolist() == [True, False]
    assert list(back_b.columns) == ["step", "x", "parked0_x"] and len(back_b) == 3


WRITER = textwrap.dedent(
    """
    import sys
    from hylear_sumo.runner.store import Store
    path, offset = sys.argv[1], int(sys.argv[2])
    with Store(path) as store:
        for i in range(offset, offset + 120):
            store.write_episode({"run_id": 1, "method": "m", "options": "{}", "method_label": "m",
                                 "scenario": "01", "scene_key": f"01/{i}", "seed": 0, "status": "ok",
                                 "finished_at": 0.0, "crash": i % 2 == 0})
    """
)


def test_two_writers_at_once_neither_corrupt_nor_duplicate(tmp_path):
    path = tmp_path / "s.sqlite"
    Store(path).close()
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(path), str(off)]) for off in (0, 60)]
    assert [p.wait(60) for p in procs] == [0, 0]
    conn = sqlite3.connect(path)
    assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    assert conn.execute("SELECT COUNT(*), COUNT(DISTINCT scene_key) FROM episodes").fetchone() == (180, 180)
