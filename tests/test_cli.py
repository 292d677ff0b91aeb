"""The command line: outcomes, JSON keys, trace and FCD files, one-line errors with exit code 2."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pandas as pd
import pytest

from hylear_sumo.cli.main import main


def _cli(*args, tmp_path=None):
    env = dict(os.environ)
    if tmp_path is not None:
        env["XDG_STATE_HOME"] = str(tmp_path / "state")
    return subprocess.run(
        [sys.executable, "-m", "hylear_sumo.cli.main", *args], capture_output=True, text=True, env=env, timeout=120
    )


def test_scenarios_lists_twelve():
    out = _cli("scenarios")
    assert out.returncode == 0
    assert [line.split()[0] for line in out.stdout.splitlines()] == [f"{i:02d}" for i in range(1, 13)]


def test_run_json_trace_and_fcd(tmp_path):
    trace, fcd = tmp_path / "t.csv", tmp_path / "f.xml"
    out = _cli(
        "run",
        "--scenario",
        "01",
        "--ped-speed",
        "2.0",
        "--trigger",
        "40",
        "--agent",
        "constant",
        "--json",
        "--trace",
        str(trace),
        "--fcd",
        str(fcd),
        tmp_path=tmp_path,
    )
    assert out.returncode == 0, out.stderr
    assert out.stderr == ""  # SUMO's warnings went to the log file
    result = json.loads(out.stdout)
    for key in ("crash", "near_miss", "goal", "ttg", "steps", "min_ped_distance", "jerk", "exec_ms"):
        assert key in result
    assert result["crash"] is True and result["goal"] is False
    df = pd.read_csv(trace)
    assert len(df) == result["steps"] + 1 and {"x", "y", "speed", "ped0_x", "ped0_visible"} <= set(df.columns)
    assert "ego.1" in fcd.read_text()


def test_sumo_warnings_go_to_the_log_not_the_terminal(tmp_path):
    args = ("run", "--scenario", "11", "--car-speed", "15", "--agent", "constant")
    quiet = _cli(*args, tmp_path=tmp_path)
    assert quiet.returncode == 0 and quiet.stderr == ""
    assert "collision with vehicle 'wrong_way0" in (tmp_path / "state" / "hylear-sumo" / "sumo.log").read_text()
    loud = _cli(*args, "--verbose", tmp_path=tmp_path)
    assert "collision with vehicle 'wrong_way0" in loud.stderr


def test_car_speed_scenario_runs():
    out = _cli("run", "--scenario", "12", "--car-speed", "15", "--agent", "ttc", "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["scene"]["car_speed_kmh"] == 15.0


@pytest.mark.parametrize(
    "args",
    [
        ("run", "--scenario", "99", "--ped-speed", "1", "--trigger", "10"),
        ("run", "--scenario", "01", "--ped-speed", "-1", "--trigger", "10"),
        ("run", "--scenario", "01", "--ped-speed", "abc", "--trigger", "10"),
        ("run", "--scenario", "01", "--ped-speed", "1"),
        ("run", "--scenario", "01", "--ped-speed", "1", "--trigger", "10", "--car-speed", "12"),
        ("run", "--scenario", "11", "--ped-speed", "1", "--trigger", "10"),
        ("run", "--scenario", "11", "--car-speed", "15", "--agent", "nobody"),
        ("run", "--scenario", "11", "--car-speed", "15", "--path", "nowhere"),
        ("run", "--scenario", "01", "--ped-speed", "1", "--trigger", "10", "--trace", "/no/such/dir/t.csv"),
        ("nonsense",),
    ],
)
def test_bad_input_gives_one_line_and_code_2(args, capsys):
    assert main(list(args)) == 2
    out = capsys.readouterr()
    assert out.out == ""
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hylear-sumo: error:"), out.err


def test_bad_input_exits_2_from_the_shell():
    out = _cli("run", "--scenario", "13", "--ped-speed", "1", "--trigger", "10")
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip().splitlines() == [
        "hylear-sumo: error: unknown scenario '13': choose one of 01, 02, 03, 04, 05, 06, 07, 08, 09, 10, 11, 12"
    ]


def test_demo_with_an_unknown_method_gives_one_line(capsys):
    assert main(["demo", "--methods", "nobody"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    # other tests may have registered test-only agents, which the list of choices then names too
    assert len(lines) == 1
    assert lines[0].startswith("hylear-sumo: error: unknown method 'nobody': choose one of constant, ttc, is-despot-p")
