"""Bad input, command by command: exit code 2, one line on stderr, no traceback, an existing store unchanged,
and no work started (no SUMO, no worker, no training) - plus the files and services that are refused.

Most cases run in this process through ``main(argv)`` (the same exit code and stderr as the shell); a few
run as real subprocesses.
"""

from __future__ import annotations

import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from hylear_sumo.cli.main import main
from hylear_sumo.planning import m2p3
from hylear_sumo.runner import store as store_module
from hylear_sumo.runner.store import Store, StoreError

TESTS = Path(__file__).resolve().parent
CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]


def _row(i: int, **extra) -> dict:
    row = {
        "run_id": 1,
        "method": "constant",
        "options": "{}",
        "method_label": "constant",
        "scenario": "01",
        "scene_key": f"01/v1.00/t{i:d}.00",
        "ped_speed": 1.0,
        "trigger": float(i),
        "seed": 0,
        "status": "ok",
        "finished_at": 0.0,
        "crash": False,
        "near_miss": False,
        "goal": True,
        "steps": 3,
    }
    row.update(extra)
    return row


def _episode(session) -> tuple[dict, pd.DataFrame]:
    """The metrics and trace of a real (short) episode: constant on 01, 1 m/s, trigger 10 m."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.metrics.trace import PathRecorder, trace_frame
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene

    recorder = PathRecorder(make_agent("constant"))
    result = run_episode(Scene("01", ped_speed=1.0, trigger=10.0), recorder, session, seed=0)
    return result.metrics.to_dict(), trace_frame(result, recorder)


@pytest.fixture(scope="module")
def files(tmp_path_factory, session) -> dict[str, Path]:
    """A good store (episode 1 with a trace, 2 with a corrupt trace, 3 with a trace path that leaves the
    store's folder), a foreign SQLite file, a text file, a truncated store, a corrupt M2P3 checkpoint."""
    root = tmp_path_factory.mktemp("bad")
    good = root / "store" / "good.sqlite"
    metrics, trace = _episode(session)
    with Store(good) as s:
        s.start_run("test", "quick", 0, "local", 1, 3, True)
        s.write_episode({**_row(10), **metrics}, trace=trace)
        two = s.write_episode(_row(20), trace=trace)
        three = s.write_episode(_row(30))
        s.compact_traces(1)
        s.finish_run(1)
        s.conn.execute("UPDATE episodes SET trace_file = ? WHERE id = ?", ("good.sqlite.traces/broken.parquet", two))
        s.conn.execute("UPDATE episodes SET trace_file = ? WHERE id = ?", ("../../../etc/passwd", three))
    (good.parent / "good.sqlite.traces" / "broken.parquet").write_bytes(b"PAR1 this is not a parquet file PAR1")
    foreign = root / "foreign.sqlite"
    conn = sqlite3.connect(foreign)
    conn.execute("CREATE TABLE accounts (name TEXT, balance REAL)")
    conn.execute("INSERT INTO accounts VALUES ('alice', 1.0)")
    conn.commit()
    conn.close()
    text = root / "notes.sqlite"
    text.write_text("not a database\n" * 20)
    data = good.read_bytes()
    truncated = root / "truncated.sqlite"
    truncated.write_bytes(data[: len(data) // 2])
    (root / "predictor").mkdir()
    (root / "predictor" / "w.ckpt").write_bytes(b"\x80\x02garbage")  # the .ckpt a --out w.pt would resume
    (root / "a-file").write_text("x")
    header = root / "header.sqlite"  # SQLite's magic, then no database
    header.write_bytes(b"SQLite format 3\x00" + bytes(range(256)) * 16)
    fifo = root / "fifo"
    os.mkfifo(fifo)
    _results_files(root)
    return {
        "root": root,
        "good": good,
        "foreign": foreign,
        "text": text,
        "truncated": truncated,
        "header": header,
        "fifo": fifo,
    }


def _results_files(root: Path) -> None:
    """Beside the stores: a results file (from a committed one) without its crash column, a Parquet file
    that is not a results file, and a text file named .parquet."""
    import pyarrow.parquet as pq

    committed = pq.read_table(TESTS.parent / "results" / "test" / "part-00-of-25" / "constant.parquet")
    pq.write_table(committed.drop(["crash"]), root / "nocrash.parquet")
    pq.write_table(committed.replace_schema_metadata({}), root / "plain.parquet")
    (root / "text.parquet").write_text("not parquet\n")


def _snapshot(files: dict[str, Path]) -> dict:
    """What must not change: every SQLite file's content and the files of the store's folder."""
    out = {}
    for key in ("good", "foreign"):
        conn = sqlite3.connect(f"file:{files[key]}?mode=ro", uri=True)
        out[key] = list(conn.iterdump())
        conn.close()
    out["folder"] = sorted(
        str(p.relative_to(files["root"])) for p in files["root"].rglob("*") if not p.name.endswith(("-wal", "-shm"))
    )
    out["text"] = files["text"].read_bytes()
    out["header"] = files["header"].read_bytes()
    return out


@pytest.fixture
def no_work(monkeypatch):
    """Fail loudly if a case gets as far as starting SUMO, a worker, a training or a Ray cluster."""

    def refuse(*args, **kwargs):
        raise AssertionError("work started for a bad input")

    from hylear_sumo.runner.executors import LocalExecutor, RayExecutor
    from hylear_sumo.sim import session
    from hylear_sumo.training import train_navsac as train

    monkeypatch.setattr(session.libsumo, "start", refuse)
    monkeypatch.setattr(session.libsumo.simulation, "load", refuse)
    monkeypatch.setattr(LocalExecutor, "run", refuse)
    monkeypatch.setattr(RayExecutor, "run", refuse)
    monkeypatch.setattr(m2p3, "make_dataset", refuse)
    monkeypatch.setattr(train, "train_navsac", refuse)


#: (command line with placeholders, a text the error line must hold); GOOD/FOREIGN/TEXT/TRUNC are the
#: files of the fixture, DIR the fixture's folder, FILE a plain file, NODIR a folder that does not exist.
CASES = [
    # bench: method options (item 1), numbers (item 2), files (items 3, 4), services (item 5)
    ("bench --methods is-despot-p:K=-5 --store GOOD", "option K: must be in [1, 10000], got -5"),
    ("bench --methods ttc:horizon=-1 --store GOOD", "option horizon: must be in (0, 25]"),
    ("bench --methods ttc:horizon=NaN --store GOOD", "finite"),
    ("bench --methods ttc:horizon=Infinity --store GOOD", "finite"),
    ("bench --methods ttc:horizon=true --store GOOD", "expected a number"),
    ("bench --methods is-despot:K=1.5 --store GOOD", "expected a whole number"),
    ("bench --methods is-despot:is=maybe --store GOOD", "on/off"),
    ("bench --methods ttc:horizn=3 --store GOOD", "unknown option 'horizn'"),
    ("bench --methods constant:path=nowhere --store GOOD", "'nowhere' is not one of lane"),
    ("bench --methods is-despot-p:trials=-1 --store GOOD", "option trials"),
    ("bench --methods is-despot-p:discount=0 --store GOOD", "option discount"),
    ("bench --methods nobody --store GOOD", "unknown method 'nobody'"),
    ("bench --methods ttc,ttc --store GOOD", "given twice"),
    ("bench --methods navsac-p:checkpoint=DIR/none.pt --store GOOD", "no such checkpoint"),
    ("bench --methods ttc --seed -1 --store GOOD", "--seed: must be in [0, 2147483647]"),
    ("bench --methods ttc --seed 2147483648 --store GOOD", "--seed: must be in [0, 2147483647]"),
    ("bench --methods ttc --seed 1.5 --store GOOD", "--seed: not a whole number"),
    ("bench --methods ttc --workers 0 --store GOOD", "--workers"),
    ("bench --methods ttc --max-scenes 0 --store GOOD", "--max-scenes"),
    ("bench --methods ttc --timeout nan --store GOOD", "--timeout: must be a finite number"),
    ("bench --methods ttc --timeout -1 --store GOOD", "--timeout"),
    ("bench --methods ttc --scenarios 99 --store GOOD", "unknown scenario '99'"),
    ("bench --methods ttc --split nope --store GOOD", "--split"),
    ("bench --methods ttc --store DIR", "is a folder"),
    ("bench --methods ttc --store FOREIGN", "not a hylear-sumo results store"),
    ("bench --methods ttc --store TEXT", "not an SQLite file"),
    ("bench --methods ttc --store TRUNC", "truncated"),
    ("bench --methods ttc --store FILE/x.sqlite", "not a folder"),
    ("bench --methods ttc --store GOOD --log NODIR/sumo.log", "--log"),
    ("bench --methods ttc --store GOOD --address 127.0.0.1:1", "goes with --executor ray"),
    ("bench --methods ttc --store GOOD --episodes 3", "belong to --suite live"),
    ("bench --methods ttc --store GOOD --suite live --episodes 0", "--episodes"),
    ("bench --methods ttc --store GOOD --suite live --seed 2147483647 --episodes 2", "passes 2147483647"),
    # run
    ("run --scenario 01 --ped-speed 1 --trigger 10 --seed -1", "--seed"),
    ("run --scenario 01 --ped-speed inf --trigger 10", "--ped-speed: must be a finite number"),
    ("run --scenario 01 --ped-speed 9 --trigger 10", "pedestrian speed must be in (0, 5]"),
    ("run --scenario 11 --car-speed nan", "--car-speed"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent ttc:horizon=-1", "option horizon"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent is-despot-p:K=0", "option K"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent ttc,constant", "--agent takes one method"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --path nowhere", "'nowhere' is not one of lane"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --trace DIR", "--trace"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --fcd NODIR/f.xml", "--fcd"),
    ("run --sumocfg TEXT --ego ego", "does not parse"),
    # demo
    ("demo --per-scenario 0", "--per-scenario"),
    ("demo --per-scenario two", "--per-scenario: not a whole number"),
    ("demo --methods ttc:horizon=0", "option horizon"),
    # perf
    ("perf env --steps 99", "--steps"),
    ("perf env --steps 1e3", "--steps: not a whole number"),
    ("perf despot --option K=-1", "option K"),
    ("perf despot --option K=nan", "option K"),
    ("perf despot --option wheels=4", "unknown option 'wheels'"),
    ("perf despot --option K", "KEY=VALUE"),
    ("perf despot --states 0", "--states"),
    ("perf decision --methods ttc:horizon=-1", "option horizon"),
    ("perf decision --rounds 0", "--rounds"),
    ("perf planner --every 0", "--every"),
    ("perf planner --scenarios 01,77", "unknown scenario '77'"),
    ("perf learner --repeats 5", "--repeats"),
    ("perf learner --checkpoint DIR/none.pt", "no such file"),
    ("perf live --steps 10", "--steps"),
    ("perf live --actors 0", "--actors"),
    ("perf live --repeats 0", "--repeats"),
    ("perf live --sumo-options foo", "--sumo-options"),
    # train predictor: never the packaged weights unless asked (item 4), numbers, a bad checkpoint
    ("train predictor --epochs 1", "would replace the packaged weights"),
    ("train predictor --epochs 1 --out PACKAGED", "would replace the packaged weights"),
    ("train predictor --epochs 0 --out DIR/w.pt", "--epochs"),
    ("train predictor --lr nan --out DIR/w.pt", "--lr: must be a finite number"),
    ("train predictor --lr 0 --out DIR/w.pt", "--lr"),
    ("train predictor --seed -1 --out DIR/w.pt", "--seed"),
    ("train predictor --max-seconds inf --out DIR/w.pt", "--max-seconds"),
    ("train predictor --hidden 0 --out DIR/w.pt", "--hidden"),
    ("train predictor --tracks 1 --out DIR/w.pt", "--tracks"),
    ("train predictor --out DIR", "--out"),
    ("train predictor --out DIR/w.pt --report NODIR/r.json", "--report"),
    ("train predictor --out DIR/predictor/w.pt", "cannot load it"),
    # train navsac-p / hylear
    ("train navsac-p --seed 2147483648", "--seed"),
    ("train navsac-p --hours nan", "--hours"),
    ("train navsac-p --hours 0", "--hours"),
    ("train navsac-p --max-steps 0", "--max-steps"),
    ("train navsac-p --eval-per-scenario 0", "--eval-per-scenario"),
    ("train navsac-p --set gamma=nan", "--set"),
    ("train navsac-p --set batch_size=2.5", "must be a whole number"),
    ("train navsac-p --set batch_size=true", "must be a whole number"),
    ("train navsac-p --set features=0", "features"),
    ("train navsac-p --set wheels=4", "--set"),
    ("train navsac-p --out FILE", "not a folder"),
    ("train navsac-p --out DIR --resume", "no such checkpoint"),
    ("train hylear --collectors 0", "--collectors"),
    ("train hylear --floor 2", "--floor"),
    ("train hylear --imitation nan", "--imitation"),
    # train: the collectors' executor (issue 21 item 6)
    ("train hylear --address 127.0.0.1:1", "goes with --executor ray"),
    ("train a2c-cadrl-p --address auto", "goes with --executor ray"),
    ("train hyleap --executor slurm", "--executor"),
    ("train navsac-p --executor ray", "give --collectors N (N >= 1) as well"),
    ("train navsac-p --executor ray --collectors 0", "give --collectors N (N >= 1) as well"),
    ("train navsac-p --collectors -1", "--collectors: must be in [0, 64], got -1"),
    ("train navsac-p --collectors 65", "--collectors"),
    ("train navsac-p --collectors 2 --address auto", "goes with --executor ray"),
    ("train navsac-p --collectors 2 --executor dask", "--executor"),
    # table and replay: files (item 3), numbers
    ("table --store DIR/missing.sqlite", "no such file"),
    ("table --store FOREIGN", "not a hylear-sumo results store"),
    ("table --store TEXT", "not an SQLite file"),
    ("table --store TRUNC", "truncated"),
    ("table --store DIR", "is a folder"),
    ("table --store GOOD --methods nobody", "no episodes of method(s) nobody"),
    ("replay --store GOOD --episode 0 --out DIR/r.png", "--episode"),
    ("replay --store GOOD --episode 9223372036854775808 --out DIR/r.png", "--episode"),
    ("replay --store GOOD --episode x --out DIR/r.png", "--episode"),
    ("replay --store GOOD --episode 999 --out DIR/r.png", "no episode 999"),
    ("replay --store GOOD --episode 1 --out DIR/r.txt", ".gif or .png"),
    ("replay --store GOOD --episode 1 --out NODIR/r.png", "--out"),
    ("replay --store GOOD --episode 1 --out DIR/r.png --frames 0", "--frames"),
    ("replay --store GOOD --episode 1 --out DIR/r.gif --fps 21", "--fps"),
    ("replay --store FOREIGN --episode 1 --out DIR/r.png", "not a hylear-sumo results store"),
    ("replay --store GOOD --episode 2 --out DIR/r.png", "not a readable Parquet trace"),
    ("replay --store GOOD --episode 3 --out DIR/r.png", "outside the store's folder"),
    # issue 22: stores on every read path, results files against their layout, methods checked as bench
    # checks them, outputs that are no file, logs that cannot be written
    ("table --store HEADER", "not an SQLite database"),
    ("claims --store HEADER", "not an SQLite database"),
    ("replay --store HEADER --episode 1 --out DIR/r.png", "not an SQLite database"),
    ("export --store HEADER --out DIR/x.parquet", "not an SQLite database"),
    ("bench --methods ttc --store HEADER", "not an SQLite database"),
    ("table --store FIFO", "not a regular file"),
    ("replay --store FIFO --episode 1 --out DIR/r.png", "not a regular file"),
    ("export --store FIFO --out DIR/x.parquet", "not a regular file"),
    ("bench --methods ttc --store FIFO", "not a regular file"),
    ("bench --methods ttc --store /dev/full", "not a regular file"),
    ("bench --methods ttc --store /proc/hylear.sqlite", "under /proc"),
    ("table --results NOCRASH", "nocrash.parquet: no column 'crash'"),
    ("claims --results NOCRASH", "nocrash.parquet: no column 'crash'"),
    ("table --results PLAINPARQ", "not a hylear-sumo results file"),
    ("table --results TEXTPARQ", "not a readable Parquet file"),
    ("table --results DIR/none.parquet", "no results file at"),
    ("table --results NODIR", "no results file at"),
    ("table --results FIFO", "no results files in"),
    ("table --store GOOD --results NOCRASH", "give --store or --results, not both"),
    ("claims --results NOCRASH --store GOOD", "give --store or --results, not both"),
    ("claims --store GOOD --compare constant", "--compare takes A,B"),
    ("claims --store GOOD --compare constant,nobody", "no episodes of nobody"),
    ("claims --store GOOD --methods nobody", "no episodes of method(s) nobody"),
    ("claims --store GOOD --format latex", "--format"),
    ("table --store GOOD --format xml", "--format"),
    ("table --store GOOD --split nope", "--split"),
    ("export --store GOOD --out DIR/x.csv", "must end in .parquet"),
    ("export --store GOOD --out DIR/x.parquet --part 0/2", "--part needs --split"),
    ("export --store GOOD --out DIR/x.parquet --split test --part 2/2", "--part"),
    ("export --store GOOD --out DIR/x.parquet --methods nobody", "nothing to export"),
    ("export --store GOOD --out /dev/full", "not a regular file"),
    ("export --store GOOD --out FIFO", "not a regular file"),
    ("export --store GOOD --out /proc/x.parquet", "under /proc"),
    ("export --store DIR/missing.sqlite --out DIR/x.parquet", "no such file"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --trace /dev/full", "--trace"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --trace FIFO", "not a regular file"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --trace /proc/version", "under /proc"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --fcd /sys/fcd.xml", "under /sys"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --log /dev/full", "--log"),
    ("replay --store GOOD --episode 1 --out /proc/r.png", "under /proc"),
    ("replay --store GOOD --episode 1 --out /dev/full", "not a regular file"),
    ("bench --methods ttc --store GOOD --log /dev/full", "--log: /dev/full: is not a regular file"),
    ("bench --methods ttc --store GOOD --log /proc/version", "--log: /proc/version: is under /proc"),
    ("bench --methods ttc --store GOOD --log FIFO", "is not a regular file"),
    ("bench --methods ttc --store GOOD --log DIR", "is a folder"),
    ("bench --methods ttc --store GOOD --log FILE/sumo.log", "--log"),
    ("demo --log /dev/full", "--log"),
    ("perf env --log /proc/version", "--log"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent ttc:path=hybrid --path lane", "give the path source once"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent hyleap:period=3", "context period (5), got 3"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent hyleap:period=0", "option period"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent ttc:horizon", "write key=value"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent nobody", "unknown method 'nobody'"),
    ("run --scenario 01 --ped-speed 1 --trigger 10 --agent navsac-p:weights=0123", "not the 0123 asked for"),
    ("bench --methods hyleap:period=3 --store GOOD", "context period (5), got 3"),
    ("bench --methods navsac-p:weights=0123 --store GOOD", "not the 0123 asked for"),
    ("bench --methods ttc:path=hybrid;path=lane --store GOOD", "given twice"),
    ("bench --methods ttc:horizon --store GOOD", "write key=value"),
    ("bench --methods , --store GOOD", "no methods given"),
    ("bench --methods :x=1 --store GOOD", "empty method name"),
    ("bench --methods ttc --split test --part 3/2 --store GOOD", "--part"),
    ("bench --methods ttc --split test --part x --store GOOD", "--part"),
    ("bench --methods ttc --store GOOD --executor dask", "--executor"),
    ("demo --methods hyleap:period=3", "context period (5), got 3"),
    ("perf decision --methods hyleap:period=3", "context period (5), got 3"),
    ("run --scenario 99 --ped-speed 1 --trigger 10", "unknown scenario '99'"),
    ("run --scenario 11 --ped-speed 1 --trigger 10", "takes --car-speed"),
    ("run --scenario 01 --car-speed 10", "takes --ped-speed and --trigger"),
    ("run --scenario 01 --ped-speed 1", "needs --ped-speed and --trigger"),
    ("run --scenario 11", "needs --car-speed"),
    ("run --ped-speed 1 --trigger 10", "run needs --scenario"),
    ("run --scenario 01 --ped-speed 1 --trigger -1", "--trigger"),
    ("run --scenario 11 --car-speed 500", "car speed"),
    ("scenarios --all", "unrecognized arguments"),
    ("networks", "required"),
    # the rest
    ("networks frobnicate", "invalid choice"),
    ("nonsense", "invalid choice"),
    ("", "required"),
]


def _argv(line: str, files: dict[str, Path]) -> list[str]:
    root = files["root"]
    names = {
        "GOOD": files["good"],
        "FOREIGN": files["foreign"],
        "TEXT": files["text"],
        "TRUNC": files["truncated"],
        "DIR": root,
        "FILE": root / "a-file",
        "NODIR": root / "no-such-dir",
        "PACKAGED": m2p3.DEFAULT_WEIGHTS,
        "HEADER": files["header"],
        "FIFO": files["fifo"],
        "NOCRASH": root / "nocrash.parquet",
        "PLAINPARQ": root / "plain.parquet",
        "TEXTPARQ": root / "text.parquet",
    }
    out = []
    for word in line.split():
        for key, value in names.items():
            if word == key or word.startswith(key + "/") or word.endswith("=" + key) or f"={key}/" in word:
                word = word.replace(key, str(value), 1)
                break
        out.append(word)
    return out


@pytest.mark.parametrize(("line", "message"), CASES, ids=[c[0] or "(nothing)" for c in CASES])
def test_bad_input_is_one_line_and_exit_code_2(line, message, files, no_work, capsys, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    before = _snapshot(files)
    code = main(_argv(line, files))
    out = capsys.readouterr()
    lines = out.err.strip().splitlines()
    assert code == 2, out.err
    assert len(lines) == 1 and lines[0].startswith("hylear-sumo: error: "), out.err
    assert "Traceback" not in out.err and out.out == ""
    assert message in lines[0]
    assert _snapshot(files) == before


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("bench --methods is-despot-p:K=-5 --store GOOD", "option K"),
        ("run --scenario 01 --ped-speed 1 --trigger 10 --seed 4294967296", "--seed"),
        ("table --store FOREIGN", "not a hylear-sumo results store"),
        ("replay --store GOOD --episode 2 --out DIR/r.png", "not a readable Parquet trace"),
    ],
)
def test_bad_input_from_the_shell(line, message, files, tmp_path):
    before = _snapshot(files)
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    out = subprocess.run([*CLI, *_argv(line, files)], capture_output=True, text=True, timeout=120, env=env)
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2 and out.stdout == "" and len(lines) == 1, out.stderr
    assert lines[0].startswith("hylear-sumo: error: ") and message in lines[0]
    assert _snapshot(files) == before


def test_a_foreign_sqlite_file_is_refused_not_extended(files):
    before = _snapshot(files)
    for readonly in (False, True):
        with pytest.raises(StoreError, match="not a hylear-sumo results store"):
            Store(files["foreign"], readonly=readonly)
    assert _snapshot(files) == before
    tables = sqlite3.connect(files["foreign"]).execute("SELECT name FROM sqlite_master").fetchall()
    assert tables == [("accounts",)]


def test_a_corrupt_or_escaping_trace_is_refused(files):
    with Store(files["good"], readonly=True) as s:
        assert len(s.read_trace(1)) == s.episode(1)["steps"] + 1
        with pytest.raises(StoreError, match="broken.parquet: not a readable Parquet trace"):
            s.read_trace(2)
        with pytest.raises(StoreError, match="outside the store's folder"):
            s.read_trace(3)


def test_a_store_locked_by_another_writer_waits_then_says_so(files, no_work, monkeypatch, capsys, tmp_path):
    path = tmp_path / "locked.sqlite"
    shutil.copy(files["good"], path)
    monkeypatch.setattr(store_module, "BUSY_TIMEOUT_MS", 300)
    holder = sqlite3.connect(path, isolation_level=None)
    holder.execute("BEGIN IMMEDIATE")
    try:
        t0 = time.monotonic()
        code = main(
            [
                "bench",
                "--methods",
                "constant",
                "--scenarios",
                "01",
                "--max-scenes",
                "1",
                "--store",
                str(path),
                "--log",
                str(tmp_path / "sumo.log"),
            ]
        )
        waited = time.monotonic() - t0
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "locked by another writer for more than 0.3 s" in err[0], err
    assert waited >= 0.3
    assert sqlite3.connect(path).execute("SELECT COUNT(*) FROM runs").fetchone() == (1,)  # no run added


def test_an_unreachable_ray_cluster_fails_fast_and_records_no_run(files, capsys, tmp_path):
    pytest.importorskip("ray")
    path = tmp_path / "ray.sqlite"
    shutil.copy(files["good"], path)
    with socket_listening_nowhere() as address:
        t0 = time.monotonic()
        code = main(
            [
                "bench",
                "--methods",
                "constant",
                "--scenarios",
                "01",
                "--max-scenes",
                "1",
                "--store",
                str(path),
                "--executor",
                "ray",
                "--address",
                address,
                "--log",
                str(tmp_path / "sumo.log"),
            ]
        )
        took = time.monotonic() - t0
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and f"cannot reach the Ray cluster at {address}" in err[0], err
    assert took < 30
    assert sqlite3.connect(path).execute("SELECT COUNT(*), COUNT(finished_at) FROM runs").fetchone() == (1, 1)


@pytest.mark.parametrize(
    ("method", "where", "message"),
    [
        ("hylear", "NOWHERE", "cannot reach the Ray cluster at NOWHERE"),
        ("hylear", "ray://head:port", "bad Ray address 'ray://head:port'"),
        ("navsac-p --collectors 2", "NOWHERE", "cannot reach the Ray cluster at NOWHERE"),
    ],
)
def test_a_training_whose_ray_cluster_cannot_be_reached_stops_before_its_run_folder(method, where, message, tmp_path):
    pytest.importorskip("ray")
    out = tmp_path / "run"
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    env.pop("RAY_ADDRESS", None)
    with socket_listening_nowhere() as address:
        where, message = where.replace("NOWHERE", address), message.replace("NOWHERE", address)
        argv = [*CLI, "train", *method.split(), "--executor", "ray", "--address", where, "--out", str(out)]
        argv.append("--no-progress")
        done = subprocess.run(argv, capture_output=True, text=True, timeout=120, env=env)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1, done.stderr
    assert lines[0].startswith("hylear-sumo: error: ") and message in lines[0] and "Traceback" not in done.stderr
    assert not out.exists()  # refused before the run folder was made


def test_collectors_on_ray_without_ray_say_what_to_install(monkeypatch, capsys, tmp_path):
    from hylear_sumo.parallel import ExecutorError, RayPool

    monkeypatch.setitem(sys.modules, "ray", None)  # import ray fails as where it is not installed
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    out = tmp_path / "run"
    for method in (["a2c-cadrl-p"], ["navsac-p", "--collectors", "1"]):
        assert main(["train", *method, "--executor", "ray", "--out", str(out), "--no-progress"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert err == ["hylear-sumo: error: --executor ray needs Ray: pip install 'hylear-sumo[ray]'"]
        assert not out.exists()
    with pytest.raises(ExecutorError, match=r"needs Ray: pip install 'hylear-sumo\[ray\]'"):
        RayPool(1, dict)


@pytest.mark.parametrize(
    ("method", "module", "function", "failure", "line"),
    [
        (
            "hylear",
            "train_hylear",
            "train_hylear",
            "a HyLEAR collector failed: WorkerDied: the Ray actor died during the job (x) (see the SUMO log)",
            "train hylear: a HyLEAR collector failed: WorkerDied: the Ray actor died during the job (x)",
        ),
        (
            "hyleap",
            "train_hyleap",
            "train_hyleap",
            "Timeout: no\nresult",
            "train hyleap: a collector failed: Timeout: no result",
        ),
    ],
)
def test_a_failed_collector_ends_a_training_with_one_line(
    method, module, function, failure, line, monkeypatch, capsys, tmp_path
):
    import importlib

    from hylear_sumo.parallel import WorkerFailed

    def fail(*args, **kwargs):
        assert kwargs["executor"] == "local" and kwargs["address"] is None
        raise WorkerFailed(failure)

    monkeypatch.setattr(importlib.import_module(f"hylear_sumo.training.{module}"), function, fail)
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    assert main(["train", method, "--out", str(tmp_path / "run"), "--no-progress"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"hylear-sumo: error: {line}"), err
    assert err[0].endswith("; no checkpoint was written yet")


class socket_listening_nowhere:
    """A local address with nothing listening on it (a port bound, then closed)."""

    def __enter__(self) -> str:
        import socket

        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        s.close()
        return f"127.0.0.1:{port}"

    def __exit__(self, *exc) -> None:
        pass


def test_sigterm_ends_a_batch_promptly_and_leaves_it_unfinished(tmp_path):
    """SIGTERM as Ctrl-C: the busy worker is killed, the store closed, exit 143 in a few seconds; the run
    keeps finished_at NULL (docs/results-store.md), and a rerun of the same batch would resume it."""
    store, asleep = tmp_path / "term.sqlite", tmp_path / "asleep"
    env = {
        **os.environ,
        "HYLEAR_SUMO_PLUGINS": "plugin_agents",
        "HYLEAR_SUMO_TEST_ASLEEP": str(asleep),
        "PYTHONPATH": os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")]),
    }
    args = [
        *CLI,
        "bench",
        "--methods",
        "sleepy",
        "--scenarios",
        "02",
        "--max-scenes",
        "1",
        "--workers",
        "1",
        "--store",
        str(store),
        "--no-progress",
        "--log",
        str(tmp_path / "sumo.log"),
    ]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None and not asleep.exists():
        time.sleep(0.1)  # until the worker is asleep in its episode
    assert proc.poll() is None and asleep.exists(), proc.communicate()
    t0 = time.monotonic()
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=30)
    took = time.monotonic() - t0
    assert proc.returncode == 143 and err.strip().splitlines() == ["hylear-sumo: terminated"], err
    assert took < 10, took
    runs = sqlite3.connect(store).execute("SELECT finished_at, planned FROM runs").fetchall()
    assert runs == [(None, 1)]


def _can_mount_read_only(tmp_path: Path) -> bool:
    if not shutil.which("unshare"):
        return False
    probe = subprocess.run(
        [
            "unshare",
            "-rm",
            "sh",
            "-c",
            f"mount --bind {tmp_path} {tmp_path} && "
            f"mount -o remount,bind,ro {tmp_path} {tmp_path} && ! touch {tmp_path}/x",
        ],
        capture_output=True,
        timeout=30,
    )
    return probe.returncode == 0


def test_a_store_on_a_read_only_medium_can_be_read_by_table_and_replay(files, tmp_path):
    medium = tmp_path / "medium"
    medium.mkdir()
    shutil.copy(files["good"], medium / "good.sqlite")
    shutil.copytree(files["good"].parent / "good.sqlite.traces", medium / "good.sqlite.traces")
    if not _can_mount_read_only(medium):
        pytest.skip("cannot mount a read-only folder here (no unshare or no user namespaces)")
    out_png = tmp_path / "r.png"
    cli = " ".join(CLI)
    script = (
        f"mount --bind {medium} {medium} && mount -o remount,bind,ro {medium} {medium} && "
        f"{cli} table --store {medium}/good.sqlite && "
        f"{cli} replay --store {medium}/good.sqlite --episode 1 --out {out_png}"
    )
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    done = subprocess.run(["unshare", "-rm", "sh", "-c", script], capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr[-2000:]
    assert "| constant" in done.stdout and "stored trace" in done.stdout
    assert out_png.stat().st_size > 0
    assert sorted(p.name for p in medium.iterdir()) == ["good.sqlite", "good.sqlite.traces"]


# --- the Gymnasium env (item 6; a float action is refused: tests/test_learning.py, test_decision_period...) ---
ENV_SCRIPT = """
import sys
import gymnasium as gym
env = gym.make("hylear_sumo/CTS-v0", scenes=[{"scenario": "11", "car_speed_kmh": 15.0}], observation="vector")
env.reset(seed=0)
done = False
while not done:
    _, _, terminated, truncated, info = env.step(0)
    done = terminated or truncated
env.close()
print("crash" if info["crash"] else "no crash")
print("the program's own stderr", file=sys.stderr)
"""


def test_sumo_warnings_of_a_program_using_the_env_go_to_the_log(tmp_path):
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    out = subprocess.run([sys.executable, "-c", ENV_SCRIPT], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split() == ["crash"]
    assert out.stderr == "the program's own stderr\n"  # SUMO's warnings did not reach it; Python's did
    log = (tmp_path / "state" / "hylear-sumo" / "sumo.log").read_text()
    assert "Warning:" in log and "collision with vehicle 'wrong_way0" in log


def test_a_vector_env_whose_worker_died_says_so_in_one_line():
    import numpy as np

    from hylear_sumo.envs import VectorWorkerDied, make_vector_env

    envs = make_vector_env(1, scenes=[{"scenario": "01", "ped_speed": 1.0, "trigger": 10.0}], observation="vector")
    try:
        envs.reset(seed=0)
        pid = envs.processes[0].pid
        os.kill(pid, signal.SIGKILL)
        with pytest.raises(VectorWorkerDied) as err:
            envs.step(np.array([0]))
        assert str(err.value).startswith(f"vector env: worker 0 (pid {pid}) was killed by SIGKILL")
        assert "\n" not in str(err.value)
    finally:
        t0 = time.monotonic()
        envs.close()  # neither raises nor hangs on the dead worker's pipe
        assert time.monotonic() - t0 < 10


# --- issue 22: one base class; one check of a method; writes that fail after the work -----------------------
def test_every_user_facing_error_is_a_user_error_and_keeps_its_old_base():
    from hylear_sumo.agents import AgentError
    from hylear_sumo.agents.options import OptionError
    from hylear_sumo.checkpoint import CheckpointError
    from hylear_sumo.cli.common import UsageError
    from hylear_sumo.errors import OutputError, UserError
    from hylear_sumo.planning.paths import PathSourceError
    from hylear_sumo.reporting.table import TableError
    from hylear_sumo.runner.executors import ExecutorError
    from hylear_sumo.runner.methods import MethodError
    from hylear_sumo.runner.results import ResultsError
    from hylear_sumo.scenarios.catalogue import ScenarioError
    from hylear_sumo.scenarios.coverage import PartError
    from hylear_sumo.sim.live_config import LiveError
    from hylear_sumo.sim.network import NetworkError
    from hylear_sumo.viz.replay import ReplayError

    bases = {
        AgentError: ValueError,
        OptionError: ValueError,
        CheckpointError: ValueError,
        UsageError: Exception,
        PathSourceError: ValueError,
        TableError: ValueError,
        ExecutorError: RuntimeError,
        MethodError: ValueError,
        ResultsError: ValueError,
        StoreError: RuntimeError,
        ScenarioError: ValueError,
        PartError: ValueError,
        LiveError: ValueError,
        NetworkError: RuntimeError,
        ReplayError: ValueError,
        OutputError: OSError,
    }
    for cls, base in bases.items():
        assert issubclass(cls, UserError) and issubclass(cls, base), cls


def test_the_command_line_catches_any_user_error_in_one_place(monkeypatch, capsys):
    from hylear_sumo.cli import main as cli_main
    from hylear_sumo.errors import UserError

    class SomeNewError(UserError):
        pass

    def boom(args):
        raise SomeNewError("a new layer's bad input\nin two lines")

    monkeypatch.setattr(cli_main, "cmd_scenarios", boom)
    assert main(["scenarios"]) == 2
    assert capsys.readouterr().err == "hylear-sumo: error: a new layer's bad input in two lines\n"


#: Methods as ``run --agent`` and ``bench --methods`` take them: each must be refused (with the same line)
#: or accepted (as the same method) by both.
METHOD_TEXTS = [
    "ttc",
    "ttc:path=hybrid",
    "ttc:horizon=2;path=astar",
    "ttc:horizon=-1",
    "ttc:horizn=1",
    "ttc:path=nowhere",
    "constant:path=lane",
    "is-despot:is=maybe",
    "is-despot-p:K=0",
    "is-despot-p:period=500",
    "hyleap:period=3",
    "hyleap:period=5",
    "navsac-p",
    "navsac-p:weights=0123",
    "a2c-cadrl-p:path=lane",
    "nobody",
    "ttc:horizon",
    ":x=1",
]


@pytest.mark.parametrize("text", METHOD_TEXTS)
def test_run_and_bench_check_a_method_alike(text):
    from hylear_sumo.runner.methods import MethodError, parse_agent, parse_methods

    def outcome(parse):
        try:
            return parse()
        except MethodError as exc:
            return f"refused: {exc}"

    as_bench, as_run = outcome(lambda: parse_methods(text)), outcome(lambda: parse_agent(text))
    assert as_run == (as_bench if isinstance(as_bench, str) else as_bench[0])
    if not isinstance(as_run, str) and "path" not in as_run.options:  # --path is the path= option
        with_path = outcome(lambda: parse_agent(text, path="lane"))
        sep = ";" if ":" in text else ":"
        assert with_path == outcome(lambda: parse_methods(f"{text}{sep}path=lane"))[0]


def test_run_takes_a_method_written_as_for_bench(tmp_path):
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    argv = ["run", "--scenario", "11", "--car-speed", "15", "--agent", "ttc:path=hybrid", "--json"]
    out = subprocess.run([*CLI, *argv], capture_output=True, text=True, timeout=180, env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert '"agent": "ttc"' in out.stdout


def test_an_output_write_that_fails_leaves_nothing(tmp_path):
    """The temporary file of an atomic write is removed when the write fails; an old file stays whole."""
    import errno

    from hylear_sumo.errors import OutputError
    from hylear_sumo.outputs import atomic_output

    target = tmp_path / "out.csv"
    target.write_text("the old file\n")
    with pytest.raises(OutputError, match=r"out.csv: cannot be written \(No space left on device\)"):
        with atomic_output(target) as tmp:
            tmp.write_text("half a fi")
            raise OSError(errno.ENOSPC, "No space left on device")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]
    assert target.read_text() == "the old file\n"
    with atomic_output(target) as tmp:
        tmp.write_text("the new file\n")
    assert target.read_text() == "the new file\n" and sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]
    assert oct(target.stat().st_mode & 0o777) == oct(0o666 & ~_umask())


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@pytest.mark.parametrize("command", ["export", "replay"])
def test_a_full_device_after_the_work_is_one_line_and_no_file(command, files, monkeypatch, capsys, tmp_path):
    """The device fills up while the output is written (after the work): one line, exit 2, nothing left."""
    import errno

    import matplotlib.figure
    import pyarrow.parquet as pq

    def full(_self_or_table, where, *args, **kwargs):
        Path(where).write_bytes(b"PAR1 half")
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(pq, "write_table", full)
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", full)
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path / "state"))
    out = tmp_path / "out" / ("x.parquet" if command == "export" else "r.png")
    out.parent.mkdir()
    argv = {
        "export": ["export", "--store", str(files["good"]), "--out", str(out)],
        "replay": ["replay", "--store", str(files["good"]), "--episode", "1", "--out", str(out)],
    }[command]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"hylear-sumo: error: {out}: cannot be written (No space left on device); nothing written"]
    assert list(out.parent.iterdir()) == []


def _can_mount_tmpfs(tmp_path: Path) -> bool:
    if not shutil.which("unshare"):
        return False
    probe = subprocess.run(
        ["unshare", "-rm", "sh", "-c", f"mount -t tmpfs -o size=16k tmpfs {tmp_path}"], capture_output=True, timeout=30
    )
    return probe.returncode == 0


@pytest.mark.slow
def test_outputs_on_a_really_full_device(files, tmp_path):
    """A 16 KiB tmpfs, filled: the checks up front pass (a new file can be made), the writes after the work
    fail; each command says so in one line, exits 2 and leaves only what was there."""
    device = tmp_path / "device"
    device.mkdir()
    if not _can_mount_tmpfs(device):
        pytest.skip("cannot mount a tmpfs here (no unshare or no user namespaces)")
    cli = " ".join(CLI)
    log = tmp_path / "sumo.log"
    commands = {
        "export": f"export --store {files['good']} --out {device}/x.parquet",
        "replay": f"replay --store {files['good']} --episode 1 --out {device}/r.png --log {log}",
        "run": f"run --scenario 11 --car-speed 15 --trace {device}/t.csv --log {log}",
    }
    script = [f"mount -t tmpfs -o size=16k tmpfs {device}", f"head -c 1000000 /dev/zero > {device}/filler 2>/dev/null"]
    for name, line in commands.items():
        script.append(f"{cli} {line} > {tmp_path}/{name}.out 2> {tmp_path}/{name}.err; echo $? > {tmp_path}/{name}.rc")
        script.append(f"ls -A {device} > {tmp_path}/{name}.ls")
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}
    done = subprocess.run(
        ["unshare", "-rm", "sh", "-c", "; ".join(script)], capture_output=True, text=True, timeout=300, env=env
    )
    assert done.returncode == 0, done.stderr[-2000:]
    for name in commands:
        err = (tmp_path / f"{name}.err").read_text().strip().splitlines()
        assert (tmp_path / f"{name}.rc").read_text().strip() == "2", (name, err)
        assert len(err) == 1 and "cannot be written (" in err[0] and "No space left on device" in err[0], (name, err)
        assert (tmp_path / f"{name}.ls").read_text().split() == ["filler"], name
