"""Results files and stores are checked against the results layout on every read: a file or store with a
column missing, of the wrong type or with a value out of range is refused by ``table``, ``claims``,
``export`` and the notebook's loader, naming the file and the column (never a Table 1 that looks right).
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq
import pytest

from hylear_sumo.cli.main import main
from hylear_sumo.reporting.table import load_episodes, render
from hylear_sumo.runner.results import ResultsError, read_results
from hylear_sumo.runner.store import Store

ROOT = Path(__file__).resolve().parents[1]
#: A committed results file (510 episodes of ttc on part 0/25 of the test split).
GOOD = ROOT / "results" / "test" / "part-00-of-25" / "ttc.parquet"
NOTEBOOK = ROOT / "analysis" / "table1.ipynb"


def _set(table: pa.Table, name: str, values) -> pa.Table:
    return table.set_column(table.schema.get_field_index(name), name, values)


def _first_row(table: pa.Table, name: str, value, kind=None) -> pa.Table:
    """``table`` with column ``name``'s first value replaced by ``value`` (the column's type kept)."""
    column = table.column(name).to_pylist()
    column[0] = value
    return _set(table, name, pa.array(column, type=kind or table.schema.field(name).type))


def _goal_in_a_crash(table: pa.Table) -> pa.Table:
    return _first_row(_first_row(table, "crash", True), "goal", True)


#: (case, change to the good file, what the error line must say after the file's name)
MUTATIONS = [
    ("crash dropped", lambda t: t.drop(["crash"]), "no column 'crash'"),
    ("goal dropped", lambda t: t.drop(["goal"]), "no column 'goal'"),
    ("scene_key dropped", lambda t: t.drop(["scene_key"]), "no column 'scene_key'"),
    ("agent_risk dropped", lambda t: t.drop(["agent_risk"]), "no column 'agent_risk'"),
    (
        "crash as text",
        lambda t: _set(t, "crash", pc.cast(t.column("crash"), pa.string())),
        "'crash' must hold a boolean",
    ),
    ("ttg as text", lambda t: _set(t, "ttg", pc.cast(t.column("ttg"), pa.string())), "'ttg' must hold a number"),
    ("seed as float", lambda t: _set(t, "seed", pc.cast(t.column("seed"), pa.float64())), "'seed' must hold a whole"),
    ("crash as 0/1", lambda t: _set(t, "crash", pc.cast(t.column("crash"), pa.int8())), "'crash' must hold a boolean"),
    ("scenario as int", lambda t: _set(t, "scenario", pa.array([1] * t.num_rows)), "'scenario' must hold text"),
    ("crash missing", lambda t: _first_row(t, "crash", None), "'crash' has no value in a finished (ok) episode"),
    ("ttg negative", lambda t: _first_row(t, "ttg", -1.0), "'ttg' must not be negative"),
    ("exec_ms infinite", lambda t: _first_row(t, "exec_ms", float("inf")), "'exec_ms' must be finite"),
    ("jerk_norm above 1", lambda t: _first_row(t, "jerk_norm", 1.5), "'jerk_norm' must be in [0, 1]"),
    ("seed negative", lambda t: _first_row(t, "seed", -1), "'seed' must be in [0, 2147483647]"),
    ("scenario unknown", lambda t: _first_row(t, "scenario", "99"), "'scenario' names a scenario that is not one"),
    ("status unknown", lambda t: _first_row(t, "status", "done"), "'status' must be 'ok' or 'error'"),
    ("goal in a crash", _goal_in_a_crash, "'goal' is true in an episode that crashed"),
    ("steps fractional", lambda t: _first_row(t, "steps", 2.5), "'steps' must be a whole number"),
    ("options not JSON", lambda t: _first_row(t, "options", "path=lane"), "'options' must hold a JSON object"),
    ("method empty", lambda t: _first_row(t, "method", None), "'method' has an empty value"),
    ("seed empty", lambda t: _first_row(t, "seed", None), "'seed' has an empty value"),
]


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory) -> dict[str, Path]:
    """One results file per mutation of the good one (its metadata kept: a hylear-sumo results file)."""
    root = tmp_path_factory.mktemp("layout")
    good = pq.read_table(GOOD)
    out = {}
    for case, mutate, _ in MUTATIONS:
        path = root / (case.replace(" ", "-").replace("/", "") + ".parquet")
        table = mutate(good)
        pq.write_table(table.replace_schema_metadata(good.schema.metadata), path)
        out[case] = path
    return out


def _notebook_loader(results: Path) -> None:
    """The notebook's first cell (its loader: ``load_episodes`` on $HYLEAR_RESULTS), run in this process."""
    pytest.importorskip("IPython")
    cell = next(c for c in json.loads(NOTEBOOK.read_text())["cells"] if c["cell_type"] == "code")
    source = "".join(line for line in cell["source"] if not line.lstrip().startswith("%"))
    saved = os.environ.get("HYLEAR_RESULTS")
    os.environ["HYLEAR_RESULTS"] = str(results)
    try:
        exec(compile(source, str(NOTEBOOK), "exec"), {})
    finally:
        if saved is None:
            del os.environ["HYLEAR_RESULTS"]
        else:
            os.environ["HYLEAR_RESULTS"] = saved


def test_the_good_file_passes_every_reader(capsys):
    assert main(["table", "--results", str(GOOD)]) == 0
    assert main(["claims", "--results", str(GOOD)]) == 0
    assert "| ttc" in capsys.readouterr().out
    assert len(load_episodes(results=[GOOD])) == 510


@pytest.mark.parametrize("reader", ["table", "claims", "load_episodes", "notebook"])
@pytest.mark.parametrize(("case", "message"), [(c, m) for c, _, m in MUTATIONS], ids=[c for c, _, _ in MUTATIONS])
def test_a_results_file_off_the_layout_is_refused(case, message, reader, bad_files, capsys):
    path = bad_files[case]
    if reader in ("table", "claims"):
        code = main([reader, "--results", str(path)])
        out = capsys.readouterr()
        lines = out.err.strip().splitlines()
        assert code == 2 and out.out == "" and len(lines) == 1, out.err
        assert lines[0].startswith(f"hylear-sumo: error: {path}: column") or lines[0].startswith(
            f"hylear-sumo: error: {path}: no column"
        ), lines[0]
        assert message in lines[0]
        return
    with pytest.raises(ResultsError) as err:
        if reader == "load_episodes":
            load_episodes(results=[path])
        else:
            _notebook_loader(path)
    assert str(err.value).startswith(f"{path}: ") and message in str(err.value)


def test_the_bad_file_among_good_ones_is_the_one_named(bad_files, tmp_path):
    good = tmp_path / "good.parquet"
    shutil.copy(GOOD.with_name("constant.parquet"), good)
    with pytest.raises(ResultsError) as err:
        read_results([good, bad_files["ttg negative"]])
    assert str(err.value).startswith(f"{bad_files['ttg negative']}: column 'ttg' must not be negative")


def _store(path: Path) -> Path:
    with Store(path) as s:
        s.start_run("test", "quick", 0, "local", 1, 2, False)
        for i, crash in enumerate((False, True)):
            s.write_episode(
                {
                    "run_id": 1,
                    "method": "constant",
                    "options": "{}",
                    "method_label": "constant",
                    "scenario": "01",
                    "scene_key": f"01/v1.00/t{10 + i}.00",
                    "ped_speed": 1.0,
                    "trigger": 10.0 + i,
                    "seed": 0,
                    "status": "ok",
                    "finished_at": 0.0,
                    "crash": crash,
                    "near_miss": False,
                    "goal": not crash,
                    "ttg": None if crash else 11.0,
                    "steps": 220,
                }
            )
    return path


#: (case, SQL that spoils a good store, the error line's text after the store's name)
STORE_MUTATIONS = [
    (
        "crash as text",
        "UPDATE episodes SET crash = 'yes' WHERE id = 1",
        "column 'crash' must hold a boolean, holds 'yes'",
    ),
    ("crash as 2", "UPDATE episodes SET crash = 2 WHERE id = 1", "column 'crash' must hold a boolean, holds 2"),
    ("ttg as text", "UPDATE episodes SET ttg = 'soon' WHERE id = 1", "column 'ttg' must hold a number, holds 'soon'"),
    ("goal dropped", "ALTER TABLE episodes DROP COLUMN goal", "no column 'goal'"),
    ("ttg negative", "UPDATE episodes SET ttg = -3 WHERE id = 1", "column 'ttg' must not be negative"),
    ("scenario unknown", "UPDATE episodes SET scenario = '99' WHERE id = 2", "column 'scenario' names a scenario"),
    ("crash missing", "UPDATE episodes SET crash = NULL WHERE id = 2", "column 'crash' has no value"),
]


@pytest.mark.parametrize(("case", "sql", "message"), STORE_MUTATIONS, ids=[c for c, _, _ in STORE_MUTATIONS])
def test_a_store_off_the_layout_is_refused_by_every_reader(case, sql, message, tmp_path, capsys):
    path = _store(tmp_path / "s.sqlite")
    conn = sqlite3.connect(path)
    conn.execute(sql)
    conn.commit()
    conn.close()
    for argv in (["table"], ["claims"], ["export", "--out", str(tmp_path / "x.parquet")]):
        code = main([*argv, "--store", str(path)])
        out = capsys.readouterr()
        lines = out.err.strip().splitlines()
        assert code == 2 and out.out == "" and len(lines) == 1, (argv, out.err)
        assert lines[0].startswith(f"hylear-sumo: error: {path}: ") and message in lines[0], lines[0]
    assert not (tmp_path / "x.parquet").exists()
    with pytest.raises(ResultsError, match="column|no column"):
        load_episodes(path)


def test_a_store_made_before_agent_risk_reads_as_before(tmp_path, capsys):
    """The one column added to stores since their first schema may be missing (read as NULL)."""
    path = _store(tmp_path / "s.sqlite")
    before = render(load_episodes(path), "md")
    conn = sqlite3.connect(path)
    conn.execute("ALTER TABLE episodes DROP COLUMN agent_risk")
    conn.commit()
    conn.close()
    assert render(load_episodes(path), "md") == before
    assert main(["table", "--store", str(path)]) == 0
    assert "| constant" in capsys.readouterr().out
