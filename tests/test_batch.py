"""Batch runs: resume after kill -9, failing / hanging / crashing episodes, the demo."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hylear_sumo.cli.bench import select_scenes
from hylear_sumo.runner.batch import BatchConfig, run_batch
from hylear_sumo.runner.methods import MethodError, parse_method, parse_methods

TESTS = Path(__file__).resolve().parent
BENCH = [sys.executable, "-m", "hylear_sumo.cli.main", "bench"]
METRICS = ["crash", "near_miss", "goal", "ttg", "steps", "jerk", "min_ped_distance"]


def test_method_options_parse_to_canonical_json():
    m = parse_method("ttc:path=lane;horizon=2.5")
    assert m.name == "ttc" and m.options == {"path": "lane", "horizon": 2.5}
    assert m.options_json == '{"horizon":2.5,"path":"lane"}' and m.label == "ttc:horizon=2.5;path=lane"
    assert parse_method("ttc:horizon=2.5;path=lane").options_json == m.options_json
    assert parse_method("constant").label == "constant"
    for bad in ("nope", "ttc:horizon", "ttc:wheels=4", "ttc,ttc"):
        with pytest.raises(MethodError):
            parse_methods(bad)


def _rows(store):
    conn = sqlite3.connect(store)
    conn.row_factory = sqlite3.Row
    return [dict(r) for r in conn.execute("SELECT * FROM episodes ORDER BY id")]


def test_resume_after_kill_9_gives_every_episode_once(tmp_path):
    store = tmp_path / "kill.sqlite"
    args = [
        *BENCH,
        "--methods",
        "constant,ttc",
        "--split",
        "quick",
        "--scenarios",
        "01,02",
        "--max-scenes",
        "10",
        "--workers",
        "2",
        "--store",
        str(store),
        "--no-progress",
        "--log",
        str(tmp_path / "sumo.log"),
    ]
    expected = 2 * 2 * 10
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    seen = 0
    while time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
        if store.exists():
            try:
                seen = sqlite3.connect(store, timeout=5).execute("SELECT COUNT(*) FROM episodes").fetchone()[0]
            except sqlite3.OperationalError:
                continue
        if seen >= 6:
            break
    assert proc.poll() is None, f"the batch ended before it could be killed: {proc.stderr.read().decode()[-500:]}"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(10)
    before = _rows(store)
    assert 6 <= len(before) < expected
    done = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-1000:]
    after = _rows(store)
    keys = [(r["method"], r["options"], r["scene_key"], r["seed"]) for r in after]
    assert len(after) == expected and len(set(keys)) == expected
    assert all(r["status"] == "ok" for r in after), [r["error"] for r in after if r["status"] != "ok"]
    by_id = {r["id"]: r for r in after}
    for r in before:  # nothing finished before the kill was lost or rewritten
        assert {k: by_id[r["id"]][k] for k in METRICS + ["scene_key", "method"]} == {
            k: r[k] for k in METRICS + ["scene_key", "method"]
        }
    again = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0 and f"{expected} already stored" in again.stdout
    assert len(_rows(store)) == expected


def test_failing_hanging_and_crashing_episodes_are_stored_as_errors(tmp_path, monkeypatch):
    monkeypatch.setenv("HYLEAR_SUMO_PLUGINS", "plugin_agents")
    monkeypatch.syspath_prepend(str(TESTS))
    scenes = select_scenes("quick", "01,02", max_scenes=1)
    cfg = BatchConfig(
        methods=parse_methods("failing,sleepy,segfault"),
        scenes=scenes,
        store=tmp_path / "e.sqlite",
        workers=2,
        timeout_s=12.0,  # far below sleepy's 60 s, and room for a scene-01 episode on a loaded machine
        log_file=tmp_path / "sumo.log",
    )
    summary = run_batch(cfg, progress=False)
    assert summary.done == 6 and summary.errors == 3
    rows = _rows(cfg.store)
    errors = {r["method"]: r for r in rows if r["status"] == "error"}
    assert set(errors) == {"failing", "sleepy", "segfault"}
    assert all(r["scenario"] == "02" for r in errors.values())
    assert "RuntimeError: injected failure on scenario 02" in errors["failing"]["error"]
    assert errors["sleepy"]["error"].startswith("Timeout")
    assert "SIGSEGV" in errors["segfault"]["error"]
    ok = [r for r in rows if r["status"] == "ok"]
    assert len(ok) == 3 and all(r["scenario"] == "01" and r["steps"] > 0 for r in ok)
    assert {r["method_version"] for r in ok} == {"test-failing", "test-sleepy", "test-segfault"}
    assert all(r["training_time_s"] == 3600.0 for r in ok)
    # a rerun skips everything stored, errors included, unless asked to retry them
    assert run_batch(cfg, progress=False).done == 0
    cfg.retry_errors, cfg.methods = True, parse_methods("failing")
    again = run_batch(cfg, progress=False)
    assert again.done == 1 and again.errors == 1 and len(_rows(cfg.store)) == 6


def _markdown_rows(text: str) -> dict[str, dict[str, str]]:
    """The rows of the first markdown table in ``text`` by their first cell, as {column: cell}."""
    lines = [line for line in text.splitlines() if line.startswith("|")]
    head = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]]
    return {r[0]: dict(zip(head, r)) for r in rows}


def test_demo_prints_table_1(capsys):
    from hylear_sumo.cli.main import main

    assert main(["demo", "--per-scenario", "1", "--methods", "constant,ttc"]) == 0
    out = capsys.readouterr().out
    assert "12 scenes of the quick split (1 per scenario), constant,ttc, 24 episodes" in out
    rows = _markdown_rows(out)
    assert set(rows) == {"constant", "ttc"}
    crash = {}
    for method, row in rows.items():
        assert row["scenes"] == "12"
        safe, of = row["SI"].split("/")
        assert of == "12" and 0 <= int(safe) <= 12
        crash[method] = float(row["crash % [95% CI]"].split()[0])
        assert 0.0 <= crash[method] <= 100.0 and 0.0 <= float(row["goal %"]) <= 100.0
    # the same scenes: ttc brakes for what constant drives into, so it never crashes more often
    assert crash["ttc"] <= crash["constant"]
