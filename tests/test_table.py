"""Table 1 on a constructed store: SI, rates and Wilson intervals against hand-computed values."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from hylear_sumo import config
from hylear_sumo.cli.main import main
from hylear_sumo.reporting.table import (
    FAILS,
    NOISE,
    PASSES,
    TableError,
    effective_n,
    load_episodes,
    per_scenario,
    render,
    si_bootstrap,
    si_interval,
    table1,
    verdict_table,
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


# --- rows of different coverage: --common -------------------------------------------------------------------
def coverage_rows(method: str, scenes, crash_every: int) -> list[dict]:
    """One ``ok`` episode per scene; every ``crash_every``-th scene crashes."""
    return [
        {
            "run_id": 1,
            "method": method,
            "options": "{}",
            "method_label": method,
            "scenario": scene.scenario,
            "scene_key": scene.key,
            "ped_speed": scene.ped_speed,
            "trigger": scene.trigger,
            "split": "test",
            "seed": 0,
            "status": "ok",
            "finished_at": 0.0,
            "crash": i % crash_every == 0,
            "near_miss": False,
            "goal": i % crash_every != 0,
            "ttg": None if i % crash_every == 0 else 10.0,
            "duration": 10.0,
            "steps": 100,
            "exec_ms": 1.0,
            "exec_ms_p95": 1.5,
            "jerk": 0.5,
            "comfort": 2.0,
        }
        for i, scene in enumerate(scenes)
    ]


@pytest.fixture
def uneven(tmp_path):
    """alpha ran scenes 0-29 of 01 and 02, beta scenes 10-39 (20 shared a scenario): a store, and the
    same episodes as one results file per method."""
    from hylear_sumo.runner.results import export_results
    from hylear_sumo.scenarios.scenes import split_scenes

    scenes = {s: split_scenes("test", [s])[:40] for s in ("01", "02")}
    store = tmp_path / "s.sqlite"
    with Store(store) as s:
        for method, lo, hi, every in (("alpha", 0, 30, 3), ("beta", 10, 40, 5)):
            for group in scenes.values():
                for row in coverage_rows(method, group[lo:hi], every):
                    s.write_episode(row)
    for method in ("alpha", "beta"):
        export_results(store, tmp_path / "res" / f"{method}.parquet", methods=[method])
    return store, tmp_path / "res"


@pytest.mark.parametrize("source", ["store", "results"])
@pytest.mark.parametrize("fmt", ["md", "csv", "latex", "json"])
def test_common_keeps_the_shared_scenes_and_says_so(uneven, capsys, source, fmt):
    store, res = uneven
    src = ["--store", str(store)] if source == "store" else ["--results", str(res)]
    assert main(["table", *src, "--format", fmt]) == 2  # refused by default
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "different scene sets" in err[0] and "--common" in err[0]

    assert main(["table", *src, "--format", fmt, "--common"]) == 0
    out, err = capsys.readouterr()
    note = "common scenes only: the 40 scenes all 2 rows ran; 40 episodes on other scenes left out"
    first = out.splitlines()[0] if fmt in ("md", "latex") else err.splitlines()[0]
    assert note in first and first.startswith({"md": "Scenes: ", "latex": "% Scenes: "}.get(fmt, "table: Scenes: "))
    shared = load_episodes(store)
    shared = shared[shared["scene_key"].isin(set(shared.loc[shared["method"] == "alpha", "scene_key"]))]
    shared = shared[shared["scene_key"].isin(set(shared.loc[shared["method"] == "beta", "scene_key"]))]
    assert len(shared) == 80
    expected = table1(shared).set_index("method")
    if fmt == "json":
        rows = {r["method"]: r for r in json.loads(out)}
        for m in ("alpha", "beta"):
            assert rows[m]["scenes"] == 40 and rows[m]["crash_pct"] == pytest.approx(expected.loc[m, "crash_pct"])
        # alpha crashes on scenes 0, 3, .. of 0-29: of the shared 10-29, 12, 15, .., 27 = 6 of 20 a scenario
        assert rows["alpha"]["crash_pct"] == pytest.approx(30.0)
        assert rows["beta"]["crash_pct"] == pytest.approx(20.0)  # scenes 10, 15, 20, 25 of beta's 10-39
    elif fmt == "csv":
        assert out.splitlines()[0].startswith("method,SI,SI_lo,SI_hi")
        assert len(out.splitlines()) == 3
    else:
        assert "alpha" in out and "beta" in out
        assert ("| 40 " if fmt == "md" else "& 40 ") in out  # the scenes column


def test_common_with_nothing_shared(tmp_path, capsys):
    from hylear_sumo.scenarios.scenes import split_scenes

    scenes = split_scenes("test", ["01"])
    with Store(tmp_path / "s.sqlite") as s:
        for row in coverage_rows("alpha", scenes[:5], 2) + coverage_rows("beta", scenes[5:10], 2):
            s.write_episode(row)
    assert main(["table", "--store", str(tmp_path / "s.sqlite"), "--common"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no scene was run by every row" in err[0]


# --- the SI's uncertainty ---------------------------------------------------------------------------------
def counted_frame(plan: dict[str, list[tuple[str, int, int, int]]]) -> pd.DataFrame:
    """Episode rows from (scenario, episodes, crashes, near-misses) per method."""
    rows = []
    for method, scenarios in plan.items():
        for scenario, n, crashes, near in scenarios:
            for i in range(n):
                rows.append(
                    {
                        "method": method,
                        "method_label": method,
                        "method_version": "t",
                        "scenario": scenario,
                        "scene_key": f"{scenario}/{i}",
                        "seed": 0,
                        "status": "ok",
                        "crash": i < crashes,
                        "near_miss": crashes <= i < crashes + near,
                        "goal": i >= crashes,
                        "ttg": 10.0,
                        "duration": 10.0,
                        "steps": 100,
                        "exec_ms": 1.0,
                        "exec_ms_p95": 1.0,
                        "jerk": 0.5,
                        "comfort": 2.0,
                        "min_ped_distance": 3.0,
                        "impact_speed": 0.0,
                        "training_time_s": None,
                    }
                )
    return pd.DataFrame(rows)


def test_si_verdicts_and_interval_on_known_counts():
    # 300 scenes each: 0 crashes (Wilson's upper bound 1.26 %: passes clearly), 15 crashes = 5 % (on the
    # line: the point fails, the interval 3.1-8.1 % straddles it), 60 crashes (20 %: fails clearly),
    # 3 crashes and 30 near-misses = 10 % (on the near-miss line)
    plan = {"m": [("01", 300, 0, 0), ("02", 300, 15, 0), ("03", 300, 60, 0), ("04", 300, 3, 30)]}
    df = counted_frame(plan)
    scen = per_scenario(df).set_index("scenario")
    assert list(scen["si_verdict"]) == [PASSES, NOISE, FAILS, NOISE]
    assert list(scen["si_pass"]) == [True, False, False, False]
    assert scen.loc["01", "crash_hi"] == pytest.approx(100 * wilson_counts(0, 300)[1])
    assert scen.loc["01", "crash_hi"] < 5.0
    lo, hi = wilson_counts(15, 300)
    assert 100 * lo < 5.0 < 100 * hi
    t = table1(df).iloc[0]
    assert (t["SI"], t["SI_clear"], t["SI_noise"], t["SI_fail"]) == (1, 1, 2, 1)
    assert t["scenario_verdicts"] == {"01": PASSES, "02": NOISE, "03": FAILS, "04": NOISE}
    # 01 always passes, 03 never; 02 and 04 pass in about half of the resamples each (a rate at the line
    # falls below it a little under half the time): SI 1 to 3, the interval [1, 3]
    si = si_bootstrap(per_scenario(df), "m")
    assert si.shape == (config.SI_BOOTSTRAP_RESAMPLES,) and set(np.unique(si)) == {1, 2, 3}
    share_02 = 0.5  # P(Bin(300, 0.05) < 15) = 0.44
    assert abs((si >= 2).mean() - (1 - (1 - share_02) ** 2)) < 0.1
    assert (t["SI_lo"], t["SI_hi"]) == (1, 3) == si_interval(si)
    # seeded: the same rows give the same resamples, whatever other rows the table holds
    assert np.array_equal(si, si_bootstrap(per_scenario(df), "m"))
    both = counted_frame({**plan, "other": [("01", 300, 100, 0)]})
    assert table1(both, check=False).set_index("method").loc["m", ["SI_lo", "SI_hi"]].tolist() == [1, 3]


def test_si_interval_narrows_with_scenes():
    # the same 2 % crash rate on 50 scenes (Wilson upper 10.5 %: within noise) and on 1,000 (3.1 %: clear)
    small = per_scenario(counted_frame({"m": [("01", 50, 1, 0)]})).iloc[0]
    large = per_scenario(counted_frame({"m": [("01", 1000, 20, 0)]})).iloc[0]
    assert small["si_verdict"] == NOISE and large["si_verdict"] == PASSES


def test_si_in_every_format(tmp_path):
    build_store(tmp_path / "s.sqlite")
    df = load_episodes(tmp_path / "s.sqlite")
    rows = {r["method"]: r for r in json.loads(render(df, "json"))}
    assert rows["alpha"]["SI"] == 1 and rows["alpha"]["SI_lo"] <= 1 <= rows["alpha"]["SI_hi"]
    assert set(rows["alpha"]["scenario_verdicts"]) == {"01", "02", "11"}
    per = json.loads(render(df, "json", per_scenario_table=True))
    assert {r["si_verdict"] for r in per} <= {PASSES, NOISE, FAILS}
    md = render(df, "md")
    assert "SI 95% CI" in md.splitlines()[0] and "clear / noise / fail" in md.splitlines()[0]
    assert "SI verdict" in render(df, "md", per_scenario_table=True).splitlines()[0]
    assert "SI\\_lo" not in render(df, "latex") and "SI 95\\% CI" in render(df, "latex")
    v = verdict_table(per_scenario(df))
    # beta 01: 10 crashes of 20 fails clearly; alpha 02: 1 of 20 (5 %) within noise, the point failing
    assert v.loc["beta", "01"] == "fail" and v.loc["alpha", "02"] == "fail?"


def test_rows_split_by_the_training_ranges():
    """Scenes inside the train split's scenarios, speeds and triggers count as inside; a faster pedestrian,
    a farther trigger or an untrained scenario as outside; each side's rates are its own episodes'."""
    from hylear_sumo.reporting.table import by_training_range
    from hylear_sumo.scenarios.scenes import in_training_ranges, split_scenes

    train = split_scenes("train")
    assert in_training_ranges(
        [s.scenario for s in train], [s.ped_speed for s in train], [s.trigger for s in train]
    ).all()
    assert not in_training_ranges(["10", "01", "01", "01"], [1.0, 2.85, 0.25, 1.0], [20.0, 20.0, 20.0, 49.75]).any()
    rows = [
        # (scenario, speed, trigger, crash): 4 inside with 1 crash, 2 outside with 2 crashes
        ("01", 1.0, 20.0, True),
        ("02", 0.6, 40.0, False),
        ("09", 2.0, 0.0, False),
        ("03", 1.5, 10.0, False),
        ("01", 2.85, 20.0, True),
        ("10", 1.0, 20.0, True),
    ]
    df = pd.DataFrame(
        {
            "method_label": "m",
            "status": "ok",
            "scenario": [r[0] for r in rows],
            "ped_speed": [r[1] for r in rows],
            "trigger": [r[2] for r in rows],
            "crash": [r[3] for r in rows],
            "near_miss": False,
            "goal": [not r[3] for r in rows],
        }
    )
    t = by_training_range(df).set_index("training_range")
    assert t.loc["inside", "episodes"] == 4 and t.loc["inside", "crash_pct"] == 25.0
    assert t.loc["outside", "episodes"] == 2 and t.loc["outside", "crash_pct"] == 100.0
    assert t.loc["outside", "goal_pct"] == 0.0 and t.loc["inside", "crash_lo"] < 25.0 < t.loc["inside", "crash_hi"]


def test_claims_common_keeps_the_shared_scenes(uneven, capsys):
    """claims refuses rows of different coverage as table does, and --common keeps the shared scenes."""
    store, _ = uneven
    assert main(["claims", "--store", str(store)]) == 2
    assert "different scene sets" in capsys.readouterr().err
    assert main(["claims", "--store", str(store), "--common", "--compare", "beta,alpha", "--format", "json"]) == 0
    out, err = capsys.readouterr()
    assert "common scenes only: the 40 scenes all 2 rows ran" in err.splitlines()[0]
    rows = json.loads(out)
    assert any("beta crashes less than alpha" in json.dumps(r) for r in rows)


def test_table_takes_a_method_as_it_was_benched(tmp_path, capsys):
    """``table --methods hylear:checkpoint=X`` is the row that ``bench --methods hylear:checkpoint=X``
    stored under its full label (with the period and weights the agent added); an option no row has is
    refused in one line."""
    from hylear_sumo.scenarios.scenes import split_scenes

    path = tmp_path / "s.sqlite"
    scenes = split_scenes("test", ["01"])[:10]
    with Store(path) as s:
        for label in (
            "hylear:checkpoint=runs/a/best.pt;period=1;weights=aa",
            "hylear:checkpoint=runs/b/best.pt;weights=bb",
        ):
            for row in coverage_rows("hylear", scenes, 4):
                s.write_episode({**row, "method_label": label})
    assert (
        main(["table", "--store", str(path), "--methods", "hylear:checkpoint=runs/a/best.pt", "--format", "csv"]) == 0
    )
    out = capsys.readouterr().out
    assert "runs/a/best.pt;period=1;weights=aa" in out and "runs/b" not in out
    assert main(["table", "--store", str(path), "--methods", "hylear:checkpoint=runs/c/best.pt"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "runs/c/best.pt" in err[0]
