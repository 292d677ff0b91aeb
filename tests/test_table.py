"""Table 1 on a constructed store: SI, rates and Wilson intervals against hand-computed values."""

from __future__ import annotations

import json
import math

import pytest

from hylear_sumo.cli.main import main
from hylear_sumo.reporting.table import (
    TableError,
    effective_n,
    load_episodes,
    per_scenario,
    render,
    table1,
    wilson_counts,
)
from hylear_sumo.runner.store import Store


def test_wilson_by_hand():
    # 2 of 10: centre (0.2 + 1.96²/20) / (1 + 1.96²/10), half-width 1.96 sqrt(0.016 + 1.96²/400) / (1 + 1.96²/10)
    lo, hi = wilson_counts(2, 10)
    assert lo == pytest.approx(0.056682, abs=1e-6) and hi == pytest.approx(0.509838, abs=1e-6)
    lo, hi = wilson_counts(0, 20)
    assert lo == 0.0 and hi == pytest.approx(0.161126, abs=1e-6)
    assert effective_n([10, 10, 10]) == pytest.approx(30)
    assert effective_n([10, 40]) == pytest.approx(4 / (1 / 10 + 1 / 40))


# (scenario, episodes, crashes, near-misses, goals) per method
PLAN = {
    "alpha": [("01", 20, 0, 1, 19), ("02", 20, 1, 0, 19), ("11", 20, 0, 3, 17)],
    "beta": [("01", 20, 10, 2, 8), ("02", 20, 0, 0, 20), ("11", 20, 0, 1, 19)],
}


def build_store(path, plan=PLAN, unequal=False):
    with Store(path) as store:
        for method, scenarios in plan.items():
            for scenario, n, crashes, near, goals in scenarios:
                for i in range(n):
                    crash = i < crashes
                    near_miss = crashes <= i < crashes + near
                    goal = not crash and i < crashes + goals
                    store.write_episode(
                        {
                            "run_id": 1,
                            "method": method,
                            "options": "{}",
                            "method_label": method,
                            "scenario": scenario,
                            "scene_key": f"{scenario}/s{i}",
                            "seed": 0,
                            "status": "ok",
                            "finished_at": 0.0,
                            "crash": crash,
                            "near_miss": near_miss,
                            "goal": goal,
                            "ttg": 10.0 + i if goal else None,
                            "duration": 10.0 + i if goal else 5.0,
                            "steps": 100,
                            "exec_ms": 1.0 if method == "alpha" else 2.0,
                            "exec_ms_p95": 1.5,
                            "jerk": 0.5,
                            "comfort": None,
                            "training_time_s": 7200.0 if method == "beta" else None,
                        }
                    )


def test_si_and_rates_match_hand_computed(tmp_path):
    build_store(tmp_path / "s.sqlite")
    df = load_episodes(tmp_path / "s.sqlite")
    t = table1(df).set_index("method")
    # alpha: crash 0, 5, 0 %; near-miss 5, 0, 15 % -> SI 1 (02: 5 % is not < 5; 11: 15 % near-misses)
    # beta: crash 50, 0, 0 %; near-miss 10, 0, 5 % -> SI 2 (01 fails)
    assert t.loc["alpha", "SI"] == 1 and t.loc["beta", "SI"] == 2
    assert t.loc["alpha", "crash_pct"] == pytest.approx(5 / 3)
    assert t.loc["beta", "crash_pct"] == pytest.approx(50 / 3)
    assert t.loc["beta", "near_miss_pct"] == pytest.approx(5.0)
    # equal episode counts: the table interval is the Wilson interval of the pooled counts
    lo, hi = wilson_counts(1, 60)
    assert t.loc["alpha", "crash_lo"] == pytest.approx(100 * lo) and t.loc["alpha", "crash_hi"] == pytest.approx(
        100 * hi
    )
    lo, hi = wilson_counts(3, 60)
    assert t.loc["beta", "near_miss_lo"] == pytest.approx(100 * lo)
    assert t.loc["alpha", "goal_pct"] == pytest.approx(100 * 55 / 60)
    assert t.loc["alpha", "exec_ms"] == pytest.approx(1.0) and t.loc["beta", "exec_ms"] == pytest.approx(2.0)
    assert t.loc["beta", "training_time_s"] == pytest.approx(7200.0)
    assert math.isnan(t.loc["alpha", "training_time_s"]) or t.loc["alpha", "training_time_s"] is None
    assert t.loc["alpha", "comfort"] is None
    # TTG over goal episodes only: alpha 01 reaches the goal in episodes 1..19 (near-miss 0 still reaches it)
    s = per_scenario(df).set_index(["method", "scenario"])
    assert s.loc[("alpha", "01"), "ttg"] == pytest.approx(sum(10.0 + i for i in range(19)) / 19)
    assert s.loc[("beta", "01"), "crash_pct"] == 50.0
    lo, hi = wilson_counts(10, 20)
    assert s.loc[("beta", "01"), "crash_lo"] == pytest.approx(100 * lo)


def test_unequal_counts_use_the_effective_sample_size(tmp_path):
    plan = {"alpha": [("01", 40, 4, 0, 36), ("11", 10, 0, 0, 10)]}
    build_store(tmp_path / "s.sqlite", plan)
    t = table1(load_episodes(tmp_path / "s.sqlite")).iloc[0]
    p = (10.0 + 0.0) / 2 / 100  # mean of 10 % and 0 %
    n_eff = 4 / (1 / 40 + 1 / 10)  # 16
    z = 1.959963984540054
    centre = (p + z * z / (2 * n_eff)) / (1 + z * z / n_eff)
    half = z * math.sqrt(p * (1 - p) / n_eff + z * z / (4 * n_eff**2)) / (1 + z * z / n_eff)
    assert t["crash_pct"] == pytest.approx(5.0)
    assert t["crash_lo"] == pytest.approx(100 * (centre - half)) and t["crash_hi"] == pytest.approx(
        100 * (centre + half)
    )


def test_formats_and_mixed_scene_sets(tmp_path, capsys):
    path = tmp_path / "s.sqlite"
    build_store(path)
    df = load_episodes(path)
    assert render(df, "md").splitlines()[0].startswith("| method")
    assert "\\toprule" in render(df, "latex")
    assert render(df, "csv").splitlines()[0].startswith("method,SI")
    assert {r["method"] for r in json.loads(render(df, "json"))} == {"alpha", "beta"}
    assert len(json.loads(render(df, "json", per_scenario_table=True))) == 6
    assert main(["table", "--store", str(path), "--format", "json"]) == 0
    capsys.readouterr()
    # one more scene for alpha only: the table is refused with one line and exit 2
    with Store(path) as store:
        store.write_episode(
            {
                "run_id": 1,
                "method": "alpha",
                "options": "{}",
                "method_label": "alpha",
                "scenario": "01",
                "scene_key": "01/extra",
                "seed": 0,
                "status": "ok",
                "finished_at": 0.0,
                "crash": False,
                "near_miss": False,
                "goal": True,
                "steps": 1,
            }
        )
    with pytest.raises(TableError):
        render(load_episodes(path), "md")
    assert main(["table", "--store", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "different scene sets" in err[0]
    assert main(["table", "--store", str(path), "--methods", "beta"]) == 0
    assert main(["table", "--store", str(tmp_path / "none.sqlite")]) == 2
