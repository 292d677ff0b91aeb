"""Issue 12: the benchmark's perceived risk and comfort, contacts between samples, results files, claims."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from actor_helpers import crafted_actors

from hylear_sumo.agents import make_agent
from hylear_sumo.cli.main import main
from hylear_sumo.metrics import perceived_risk as pr
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.settings import DEFAULT
from hylear_sumo.reporting.claims import binomial_two_sided, compare_crashes, mcnemar, paper_claims, sign_test
from hylear_sumo.reporting.table import load_episodes, render
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.runner.results import ResultsError, export_results, read_results, typed_frame
from hylear_sumo.runner.store import Store
from hylear_sumo.scenarios.coverage import coverage, part_scenes
from hylear_sumo.scenarios.scenes import Scene, split_scenes
from hylear_sumo.sim import safety
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE

DT = 0.05


# --- 1. the benchmark's perceived risk ---------------------------------------------------------------------
def test_risk_of_passing_a_standing_pedestrian_matches_the_hand_computed_field():
    """Straight at 10 m/s along y = 0; a pedestrian stands 20 m ahead, 2 m to the right.

    Row 0: d_la = 5 s * 10 m/s = 50 m, samples every 1 m (s = 0 .. 49); the nearest is s = 20, at
    lateral 2 m; a = 0.0064 (20 - 50)^2 = 5.76, sigma = 0.5 + 0.001 * 20 = 0.52 (straight: no
    steering term); raw = 5.76 exp(-2^2 / (2 * 0.52^2)) * 10 (a pedestrian's cost) = 0.0353;
    risk = 1 - exp(-raw / 0.87112) = 0.0397. Row 2 (x = 1 m): s = 19, a = 0.0064 * 31^2, sigma 0.519.
    """
    n = 40
    xy = np.column_stack([10.0 * DT * np.arange(n), np.zeros(n)])
    ped = crafted_actors([PEDESTRIAN], [[20.0, -2.0]])
    risk = pr.row_risks(xy, np.zeros(n), np.full(n, 10.0), [pr.dynamic_objects(ped)] * n, None)
    raw0 = 5.76 * math.exp(-4.0 / (2 * 0.52**2)) * 10.0
    assert raw0 == pytest.approx(0.0353334, rel=1e-5)
    assert risk[0] == pytest.approx(1.0 - math.exp(-raw0 / 0.87112), rel=1e-9)
    assert risk[0] == pytest.approx(0.0397, abs=1e-4)
    raw2 = 0.0064 * 31**2 * math.exp(-4.0 / (2 * 0.519**2)) * 10.0
    assert risk[2] == pytest.approx(1.0 - math.exp(-raw2 / 0.87112), rel=1e-9)
    hidden = crafted_actors([PEDESTRIAN], [[20.0, -2.0]], visible=[False])  # only visible pedestrians count
    assert pr.row_risks(xy, np.zeros(n), np.full(n, 10.0), [pr.dynamic_objects(hidden)] * n, None)[0] == 0.0
    stopped = pr.row_risks(xy[:1].repeat(3, 0), np.zeros(3), np.zeros(3), [pr.dynamic_objects(ped)] * 3, None)
    assert (stopped == 0.0).all()  # no speed, no field


def test_row_risks_are_the_planners_path_risk_along_the_driven_path():
    """On a turning, slowing trajectory among vehicles, a pedestrian and static points, every row
    equals ``planning.risk.path_risk`` of the executed path (the batched code is the planner's field)."""
    rng = np.random.default_rng(3)
    n = 120
    speed = np.clip(13.0 - 0.08 * np.arange(n), 0.0, None)
    heading = np.concatenate([np.zeros(60), np.linspace(0.0, 1.2, 60)])
    step = speed * DT
    xy = np.column_stack([np.cumsum(step * np.cos(heading)), np.cumsum(step * np.sin(heading))])
    static = np.column_stack([rng.uniform(-10, 120, 600), rng.uniform(-30, 60, 600), rng.choice([0.005, 0.1], 600)])
    actors = crafted_actors(
        [VEHICLE, VEHICLE, PEDESTRIAN], [[30.0, 4.0], [60.0, -3.0], [45.0, 2.5]], heading=[0.3, 3.0, 0.0]
    )
    objs = [pr.dynamic_objects(actors)] * n
    got = pr.row_risks(xy, heading, speed, objs, static)
    path, arc = pr.executed_path(xy, heading[-1])
    ref = [
        riskmod.path_risk(path, arc[k], speed[k], np.vstack([static, riskmod.dynamic_objects(actors, None)]))
        for k in range(n)
    ]
    assert np.allclose(got, ref, rtol=0, atol=1e-12)
    assert got.max() > 0.05  # the case is not trivial
    assert np.allclose(
        np.sort(pr.dynamic_objects(actors), axis=0), np.sort(riskmod.dynamic_objects(actors, None, DEFAULT), axis=0)
    )


@pytest.mark.parametrize("agent", ["constant", "ttc"])
def test_constant_and_ttc_episodes_have_a_comfort(session, agent):
    result = run_episode(Scene("04", ped_speed=1.5, trigger=20.0), make_agent(agent), session)
    m = result.metrics
    assert m.perceived_risk is not None and 0.0 < m.perceived_risk < 1.0
    assert m.comfort == pytest.approx(1.0 / (m.jerk_norm + m.perceived_risk))
    assert m.agent_risk is None  # the lane agents give no estimate of their own
    frame = result.trace.to_frame()
    assert frame["perceived_risk"].notna().all() and frame["agent_risk"].isna().all()
    assert m.perceived_risk == pytest.approx(frame["perceived_risk"].iloc[:-1].mean())


# --- 2. contacts between samples -----------------------------------------------------------------------------
def test_a_pedestrian_touched_only_between_two_samples_is_a_crash():
    """The ego moves 0.7 m along +x (13.9 m/s for 0.05 s) while a (fast) disc crosses its front-left corner:
    clear at both samples (0.11 m and 0.15 m), inside the footprint at mid-step."""
    p0, p1 = np.array([[2.45, 0.7]]), np.array([[2.45, 1.3]])
    for pose, xy in (((0.0, 0.0, 0.0), p0), ((0.7, 0.0, 0.0), p1)):
        assert not safety.pedestrian_checks(*pose, 0.0, xy, np.zeros((1, 2))).hit[0]
    mid = safety.pedestrian_checks(0.35, 0.0, 0.0, 0.0, (p0 + p1) / 2, np.zeros((1, 2)))
    assert mid.hit[0]
    assert (
        safety.swept_crash((0.0, 0.0, 0.0), (0.7, 0.0, 0.0), crafted_actors([PEDESTRIAN], p1), p0, np.zeros(1)) == "a0"
    )
    # the same disc 0.2 m further out never touches
    far0, far1 = p0 + [0.2, 0.2], p1 + [0.2, 0.2]
    assert (
        safety.swept_crash((0.0, 0.0, 0.0), (0.7, 0.0, 0.0), crafted_actors([PEDESTRIAN], far1), far0, np.zeros(1))
        == ""
    )


def test_a_car_touched_only_between_two_samples_is_a_crash():
    """A car crossing southward (heading -90 deg, 0.7 m a step) clips the ego's front-right corner mid-step."""
    c0, c1 = np.array([[3.1, -2.6]]), np.array([[3.1, -3.3]])
    heading = np.array([-math.pi / 2])
    for pose, c in (((0.0, 0.0, 0.0), c0), ((0.7, 0.0, 0.0), c1)):
        assert safety.crash_check(*pose, crafted_actors([VEHICLE], c, heading=heading), np.zeros(0)) == ""
    mid = crafted_actors([VEHICLE], (c0 + c1) / 2, heading=heading)
    assert safety.crash_check(0.35, 0.0, 0.0, mid, np.zeros(0)) == "a0"
    car = crafted_actors([VEHICLE], c1, heading=heading)
    assert safety.swept_crash((0.0, 0.0, 0.0), (0.7, 0.0, 0.0), car, c0, heading) == "a0"
    assert safety.box_clearance(0.7, 0.0, 0.0, safety.vehicle_boxes(car))[0] > 0.0


def test_box_clearance_is_the_distance_between_footprints():
    boxes = np.array([[10.0, 0.0, 0.0, 4.18, 1.8], [0.0, 5.0, math.pi / 2, 4.18, 1.8], [1.0, 0.5, 0.4, 4.18, 1.8]])
    d = safety.box_clearance(0.0, 0.0, 0.0, boxes)
    assert d[0] == pytest.approx(10.0 - 4.18) and d[1] == pytest.approx(5.0 - 0.9 - 2.09) and d[2] == 0.0


# --- 4. results files, parts -------------------------------------------------------------------------------------
def _store(path, methods=("alpha", "beta"), scenes=None, seed=0):
    rng = np.random.default_rng(seed)
    scenes = scenes or part_scenes(split_scenes("quick"), 0, 10)
    with Store(path) as store:
        for method in methods:
            for scene in scenes:
                crash = bool(rng.random() < (0.3 if method == "alpha" else 0.1))
                store.write_episode(
                    {
                        "run_id": 1,
                        "method": method,
                        "options": "{}",
                        "method_label": method,
                        "scenario": scene.scenario,
                        "scene_key": scene.key,
                        "ped_speed": scene.ped_speed,
                        "trigger": scene.trigger,
                        "car_speed_kmh": scene.car_speed_kmh,
                        "split": "quick",
                        "seed": 0,
                        "status": "ok",
                        "finished_at": 0.0,
                        "crash": crash,
                        "near_miss": bool(rng.random() < 0.2) and not crash,
                        "goal": not crash,
                        "ttg": None if crash else 10 + rng.random(),
                        "duration": 9.0,
                        "steps": 180,
                        "jerk": rng.random(),
                        "comfort": 1 + rng.random(),
                        "exec_ms": 0.1 if method == "alpha" else 5.0,
                        "exec_ms_p95": 0.2,
                        "perceived_risk": rng.random() / 5,
                        "agent_risk": None,
                        "training_time_s": 3600.0 if method == "beta" else None,
                    }
                )
    return scenes


def test_table_over_two_results_files_equals_table_over_the_store(tmp_path):
    _store(tmp_path / "s.sqlite")
    a, b = tmp_path / "res" / "alpha.parquet", tmp_path / "res" / "beta.parquet"
    assert export_results(tmp_path / "s.sqlite", a, methods=["alpha"]) > 0
    assert export_results(tmp_path / "s.sqlite", b, methods=["beta"]) > 0
    store = load_episodes(tmp_path / "s.sqlite")
    files = load_episodes(results=[a, b])
    for fmt in ("md", "json", "csv"):
        assert render(files, fmt) == render(store, fmt)
        assert render(files, fmt, per_scenario_table=True) == render(store, fmt, per_scenario_table=True)
    assert render(load_episodes(results=[tmp_path / "res"]), "md") == render(store, "md")  # a folder
    assert render(load_episodes(results=[a, b, a]), "md") == render(store, "md")  # a file twice: no duplicates


def test_table_methods_pick_a_label_alone_as_export_does(tmp_path):
    """``table --methods constant,ttc`` is those two rows: the variant ``ttc:path=hybrid`` (method ``ttc``),
    run on other scenes, neither joins them nor makes the table refuse them for their coverage."""
    scenes = _store(tmp_path / "s.sqlite", methods=("ttc", "constant"))
    with Store(tmp_path / "s.sqlite") as store:
        for scene in scenes[:3]:
            store.write_episode(
                {"run_id": 1, "method": "ttc", "options": '{"path": "hybrid"}', "method_label": "ttc:path=hybrid",
                 "scenario": scene.scenario, "scene_key": scene.key, "ped_speed": scene.ped_speed,
                 "trigger": scene.trigger, "car_speed_kmh": scene.car_speed_kmh, "split": "quick", "seed": 0,
                 "status": "ok", "finished_at": 0.0, "crash": False, "near_miss": False, "goal": True, "ttg": 10.0,
                 "duration": 9.0, "steps": 180, "jerk": 0.1, "comfort": 1.5, "exec_ms": 1.0, "exec_ms_p95": 1.0,
                 "perceived_risk": 0.1, "agent_risk": None, "training_time_s": None}
            )  # fmt: skip
    picked = load_episodes(tmp_path / "s.sqlite", methods=["constant", "ttc"])
    assert sorted(set(picked["method_label"])) == ["constant", "ttc"] and len(picked) == 2 * len(scenes)
    assert "ttc" in render(picked, "md")
    variant = load_episodes(tmp_path / "s.sqlite", methods=["ttc:path=hybrid"])
    assert set(variant["method_label"]) == {"ttc:path=hybrid"} and len(variant) == 3


def test_results_files_that_disagree_are_refused(tmp_path):
    _store(tmp_path / "s.sqlite", methods=("alpha",))
    _store(tmp_path / "t.sqlite", methods=("alpha",), seed=9)
    export_results(tmp_path / "s.sqlite", tmp_path / "s.parquet")
    export_results(tmp_path / "t.sqlite", tmp_path / "t.parquet")
    with pytest.raises(ResultsError, match="disagree"):
        read_results([tmp_path / "s.parquet", tmp_path / "t.parquet"])
    (tmp_path / "junk.parquet").write_text("not parquet")
    with pytest.raises(ResultsError, match="not a readable"):
        read_results([tmp_path / "junk.parquet"])


def test_stratified_parts_are_recognised_and_cover_the_split():
    test = split_scenes("test")
    parts = [part_scenes(test, i, 25) for i in range(25)]
    assert sum(map(len, parts)) == len(test) and len({s.key for p in parts for s in p}) == len(test)
    c = coverage([s.key for s in parts[3]], "test")
    assert c.parts == ((3,), 25) and not c.full and "stratified part 3 of 25" in c.text()
    assert "not the full split" in c.text()
    both = coverage([s.key for s in parts[0] + parts[7]], "test")
    assert both.parts == ((0, 7), 25)
    assert coverage([s.key for s in test], "test").full
    assert coverage([s.key for s in split_scenes("quick")]).text().startswith("quick split: all 512")
    assert coverage([s.key for s in test[:40]], "test").parts is None


def test_export_table_and_claims_on_the_command_line(tmp_path, capsys):
    _store(tmp_path / "s.sqlite")
    out = tmp_path / "r.parquet"
    assert main(["export", "--store", str(tmp_path / "s.sqlite"), "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["table", "--results", str(out)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("Scenes: quick split, stratified part 0 of 10") and "| alpha" in text
    assert main(["claims", "--results", str(out), "--compare", "beta,alpha"]) == 0
    text = capsys.readouterr().out
    assert "beta vs alpha" in text and "not testable" in text  # no hybrids in this set
    for argv in (
        ["table", "--results", str(tmp_path / "none.parquet")],
        ["table", "--store", str(tmp_path / "s.sqlite"), "--results", str(out)],
        ["export", "--store", str(tmp_path / "s.sqlite"), "--out", str(tmp_path / "x.csv")],
        ["claims", "--results", str(out), "--compare", "alpha"],
        ["bench", "--methods", "ttc", "--part", "3/2"],
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "Traceback" not in err


# --- 5. the claims -------------------------------------------------------------------------------------------
def test_mcnemar_matches_the_hand_computed_exact_test():
    """10 pairs where only A crashed, 2 where only B did, 30 concordant: n = 12 discordant,
    P(X <= 2) = (C(12,0) + C(12,1) + C(12,2)) / 2^12 = 79 / 4096, two-sided p = 158 / 4096 = 0.038574."""
    a = np.array([True] * 10 + [False] * 2 + [True] * 5 + [False] * 25)
    b = np.array([False] * 10 + [True] * 2 + [True] * 5 + [False] * 25)
    t = mcnemar(a, b)
    assert (t.pairs, t.a_better, t.b_better) == (42, 2, 10)
    assert t.p == pytest.approx(158 / 4096, abs=1e-12) and t.p == pytest.approx(0.038574, abs=1e-6)
    assert t.verdict() == "contradicted" and mcnemar(b, a).verdict() == "supported"
    assert mcnemar(a[:12] & False, a[:12] & False).p == 1.0
    assert binomial_two_sided(5, 10) == 1.0
    s = sign_test([1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 9], higher_is_better=True)
    assert (s.a_better, s.b_better) == (5, 1) and s.p == pytest.approx(2 * 7 / 64)


def test_exact_tests_hold_past_a_thousand_pairs():
    """Six parts of the test split give sign tests over 3,000 pairs: 2.0**n overflowed a float past
    n = 1023. P(X <= 1) of 1,100 fair trials is (1 + 1100) / 2^1100; the two-sided p twice that."""
    assert binomial_two_sided(1, 1100) == pytest.approx(2 * 1101 / 2**1100, rel=1e-12)
    assert binomial_two_sided(1500, 3000) == 1.0 and binomial_two_sided(0, 3000) == 0.0
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=3000), rng.normal(size=3000)
    s = sign_test(a + 0.3, b, higher_is_better=True)
    assert s.pairs == 3000 and s.a_better > s.b_better and 0.0 < s.p < 0.05


def test_paired_claims_on_constructed_methods():
    rows = []
    for i in range(60):
        for method, crash in (("hylear", i < 2), ("is-despot-p", i < 14), ("navsac-p", i % 3 == 0 and i < 3)):
            # a learned method from its shipped weights is labelled with their hash: claims find it by name
            learned = method == "navsac-p"
            rows.append(
                {
                    "method": method,
                    "options": '{"weights":"abc"}' if learned else "{}",
                    "method_label": "navsac-p:weights=abc" if learned else method,
                    "scene_key": f"0{1 + i % 3}/k{i}",
                    "scenario": f"0{1 + i % 3}",
                    "seed": 0,
                    "status": "ok",
                    "crash": crash,
                    "near_miss": False,
                    "goal": not crash,
                    "ttg": 10.0,
                    "duration": 10.0,
                    "steps": 200,
                    "jerk": 1.0,
                    "comfort": 2.0 if method == "hylear" else 1.0,
                    "exec_ms": 1.0 if method == "hylear" else 10.0,
                    "exec_ms_p95": 1.0,
                    "training_time_s": {"hylear": 3600.0, "navsac-p": 7200.0}.get(method),
                    "method_version": "v",
                }
            )
    df = typed_frame(pd.DataFrame(rows))
    f = paper_claims(df).set_index(["claim", "comparison", "scope"])
    safer = "the hybrids are safer than the single methods"
    assert f.loc[(safer, "hylear vs is-despot-p", "all"), "verdict"] == "supported"  # 2 vs 14 of 60
    assert f.loc[(safer, "hylear vs navsac-p", "all"), "verdict"] == "not significant"  # 2 vs 1
    assert f.loc[(safer, "hyleap vs is-despot-p", "all"), "verdict"] == "not testable"
    assert f.loc[("HyLEAR has the best comfort", "hylear vs navsac-p:weights=abc", "all"), "verdict"] == "supported"
    assert f.loc[("HyLEAR trains fastest of the learners", "hylear", "all"), "verdict"] == "supported"
    assert (
        f.loc[("HyLEAR decides far faster than the planners", "hylear vs is-despot-p", "all"), "verdict"] == "supported"
    )
    per = compare_crashes(df, "hylear", "is-despot-p", "x")
    assert [x.scope for x in per] == ["all", "01", "02", "03"] and sum(x.pairs for x in per[1:]) == 60


def test_unique_pairs_is_numpys_row_unique():
    """IS-DESPOT's grouping (issue 12's cheaper planner episodes): the same groups, order and inverse."""
    from hylear_sumo.pomdp.model import unique_pairs

    rng = np.random.default_rng(5)
    for a, b in (
        (rng.integers(0, 3, 400).astype(np.uint64), rng.integers(0, 2**63, 400, dtype=np.uint64) % np.uint64(37)),
        (rng.choice(np.linspace(0.0, 50.0, 9), 300), rng.choice(np.linspace(0.0, 13.89, 5), 300)),
    ):
        ref, inv = np.unique(np.stack([a, b], axis=1), axis=0, return_inverse=True)
        got, got_inv = unique_pairs(a, b)
        assert np.array_equal(got, ref) and np.array_equal(got_inv, inv.reshape(-1)) and got.dtype == ref.dtype


def test_the_papers_row_stands_beside_a_learned_method_run_from_its_weights():
    from hylear_sumo.reporting.paper import beside, paper_method

    assert paper_method("navsac-p:weights=abc") == "navsac-p" and paper_method("is-despot-p") == "is-despot-p"
    assert paper_method("ttc:path=hybrid") == "ttc:path=hybrid"
    assert paper_method("hylear:checkpoint=x.pt;weights=abc") == "hylear:checkpoint=x.pt;weights=abc"
    ours = pd.DataFrame(
        [
            {
                "method": "navsac-p:weights=abc",
                "SI": 3,
                "crash_pct": 8.0,
                "near_miss_pct": 3.0,
                "ttg": 13.0,
                "comfort": 2.0,
                "exec_ms": 1.5,
            }
        ]
    )
    side = beside(ours).set_index("method")
    assert side.loc["navsac-p:weights=abc", "crash_pct (paper)"] == pytest.approx(21.44)
    assert "navsac-p" not in side.index and "hylear" in side.index  # matched once; the paper's others stay


def test_export_picks_a_label_alone_and_a_name_with_all_its_labels():
    """``export --methods ttc`` is the row ``ttc``, not ``ttc:path=hybrid`` too (a file per row);
    ``--methods a2c-cadrl-p`` is every label of that method (its weights' label)."""
    from hylear_sumo.runner.results import select_methods

    df = pd.DataFrame(
        {
            "method": ["ttc", "ttc", "a2c-cadrl-p", "constant"],
            "method_label": ["ttc", "ttc:path=hybrid", "a2c-cadrl-p:weights=abc", "constant"],
        }
    )
    assert select_methods(df, ["ttc"]).tolist() == [True, False, False, False]
    assert select_methods(df, ["ttc:path=hybrid"]).tolist() == [False, True, False, False]
    assert select_methods(df, ["a2c-cadrl-p", "constant"]).tolist() == [False, False, True, True]


def test_export_picks_a_method_by_the_options_it_was_benched_with():
    """``bench --methods hylear:checkpoint=X`` stores the label the agent gives itself
    (``hylear:checkpoint=X;period=1;weights=<hash>``): ``export --methods hylear:checkpoint=X`` finds it,
    and not a row with another checkpoint or a label without the option."""
    from hylear_sumo.runner.results import select_methods

    df = pd.DataFrame(
        {
            "method": ["hylear", "hylear", "hylear", "ttc"],
            "method_label": [
                "hylear:checkpoint=runs/a/best.pt;period=1;weights=aa",
                "hylear:checkpoint=runs/b/best.pt;period=1;weights=bb",
                "hylear:period=1;weights=cc",
                "ttc:horizon=3.0",
            ],
        }
    )
    assert select_methods(df, ["hylear:checkpoint=runs/a/best.pt"]).tolist() == [True, False, False, False]
    assert select_methods(df, ["hylear:period=1"]).tolist() == [True, True, True, False]
    assert select_methods(df, ["hylear:period=5"]).tolist() == [False, False, False, False]
    assert select_methods(df, ["ttc:horizon=3"]).tolist() == [False, False, False, True]
