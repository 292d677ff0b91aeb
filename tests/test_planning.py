"""The hybrid planner (issue 4): risk field, tracker, rulebook, cost maps and searches, M2P3, closed loop."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.geometry import Polyline, box_corners, boxes_overlap
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.planner import YIELD, HybridPlanner
from hylear_sumo.planning.rulebook import DEFAULT_RULES, PathInfo, Rule, Rulebook
from hylear_sumo.planning.tracking import PedestrianTracker
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.session import Session
from hylear_sumo.sim.world import Actors

# --- risk field --------------------------------------------------------------------------------------------
STRAIGHT = Polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))


def _ped_risk(speed: float, lateral: float, ahead: float = 20.0) -> float:
    return riskmod.path_risk(STRAIGHT, 0.0, speed, np.array([[ahead, -lateral, 10.0]]))


def test_risk_rises_with_speed_and_proximity_and_stays_in_unit_interval():
    speeds = [2.0, 5.0, 8.0, 11.0, 13.89]
    by_speed = [_ped_risk(v, 1.0) for v in speeds]
    assert all(b > a for a, b in zip(by_speed, by_speed[1:]))
    laterals = [3.0, 2.0, 1.5, 1.0, 0.5, 0.0]
    by_lat = [_ped_risk(8.0, d) for d in laterals]
    assert all(b > a for a, b in zip(by_lat, by_lat[1:]))
    many = np.array([[x, y, 10.0] for x in range(0, 80, 2) for y in (-0.5, 0.0, 0.5)])
    for r in by_speed + by_lat + [riskmod.path_risk(STRAIGHT, 0.0, 13.89, many), _ped_risk(0.0, 0.0)]:
        assert 0.0 <= r <= 1.0
    assert riskmod.path_risk(STRAIGHT, 0.0, 13.89, many) > 0.99


def test_risk_calibration_constant_gives_the_reference_situation_0_1():
    assert riskmod.calibrate() == pytest.approx(riskmod.RISK_SCALE, rel=1e-4)
    ref = _ped_risk(riskmod.CALIBRATION_SPEED, riskmod.CALIBRATION_LATERAL, riskmod.CALIBRATION_AHEAD)
    assert ref == pytest.approx(config.RISK_ACCEPTABLE, abs=1e-4)


# --- tracker -------------------------------------------------------------------------------------------------
def _ped_state(t: float, xy, visible=True):
    from types import SimpleNamespace

    actors = Actors(
        ids=("ped0",),
        roles=("pedestrian",),
        kind=np.array([0], dtype=np.int8),
        xy=np.array([xy]),
        heading=np.zeros(1),
        velocity=np.zeros((1, 2)),
        length=np.array([0.5]),
        width=np.array([0.5]),
        visible=np.array([visible]),
    )
    return SimpleNamespace(time=t, actors=actors)


def test_kalman_tracker_follows_a_constant_velocity_pedestrian_within_0_1_m():
    rng = np.random.default_rng(0)
    tracker = PedestrianTracker()
    v = np.array([0.3, -1.4])
    dt = config.STEP_LENGTH
    for k in range(60):
        true = np.array([50.0, 4.0]) + v * k * dt
        tracker.update(_ped_state(k * dt, true + rng.normal(0, 0.03, 2)))
        if k >= 20:
            assert np.linalg.norm(tracker.state("ped0")[:2] - true) < 0.1
    pred = tracker.predict(2.0, 0.1)["ped0"]
    future = np.array([50.0, 4.0]) + v * (59 * dt + np.arange(1, 21) * 0.1)[:, None]
    assert np.abs(pred - future).max() < 0.5  # 2 s ahead, from noisy measurements (sigma 3 cm)
    assert np.linalg.norm(tracker.state("ped0")[2:] - v) < 0.25
    probs = tracker.intention("ped0", STRAIGHT)
    assert max(probs, key=probs.get) == "cross_right" and sum(probs.values()) == pytest.approx(1.0)
    tracker.update(_ped_state(3.0, (0, 0), visible=False))
    assert "ped0" not in tracker.filters  # only visible pedestrians are tracked


# --- rulebook -------------------------------------------------------------------------------------------------
def _info(name, risk, sidewalk=0.0, outside=0.0, length=50.0, blocked=False):
    return PathInfo(name, blocked, risk, sidewalk, outside, length)


def test_rulebook_lexicographic_selection_and_explanations():
    book = Rulebook()
    sel = book.select(
        [_info("normal", 0.05, 0, 10, 50), _info("relaxed", 0.02, 12, 12, 49), _info("predicted", 0.05, 0, 0, 52)]
    )
    assert sel.index == 2 and sel.rule.startswith("R3")  # R1 ties normal/predicted, R3 decides
    sel = book.select([_info("normal", 0.5, 0, 10), _info("relaxed", 0.3, 12, 12), _info("predicted", 0.6)])
    assert sel.index == 1 and sel.rule.startswith("R2")  # none acceptable: risk decides, sidewalk may win
    sel = book.select(
        [_info("normal", 0, blocked=True), _info("relaxed", 0.02, 8, 8), _info("predicted", 0, blocked=True)]
    )
    assert sel.index == 1 and sel.rule.startswith("R2") and "blocked" in sel.explanation
    assert book.select([_info("a", 0, blocked=True)]).index == -1
    # a user rule: avoid paths longer than 51 m, inserted first
    book2 = book.with_rule(Rule("R0 short", lambda p: max(p.length - 51.0, 0.0)), priority=0)
    sel = book2.select([_info("normal", 0.05, 0, 10, 50), _info("predicted", 0.05, 0, 0, 52)])
    assert sel.index == 0 and sel.rule == "R0 short"
    assert [r.name for r in book2.rules][1:] == [r.name for r in DEFAULT_RULES]


# --- planner on scenario states --------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def session():
    with Session() as s:
        yield s


def _context(session, scene):
    state = session.reset(scene)
    ctx = EpisodeContext.of(session, 0)
    return ctx, state.observed()


def _moved(obs, actor_id, xy=None, drop=False):
    a = obs.actors
    keep = np.array([i != actor_id for i in a.ids])
    if drop:
        return replace(obs, actors=a.subset(keep))
    new_xy = a.xy.copy()
    new_xy[a.ids.index(actor_id)] = xy
    return replace(obs, actors=replace(a, xy=new_xy, velocity=np.zeros_like(a.velocity)))


def _ego_ahead(obs, s):
    x, y, h = obs.route.pose(s)
    return replace(obs, ego=replace(obs.ego, x=x, y=y, heading=h, s=s, lat=0.0, speed=3.0))


def _driving(obs, actor_id, speed):
    """``actor_id`` driving at ``speed`` along its heading (the first observation has no velocities yet)."""
    a = obs.actors
    i = a.ids.index(actor_id)
    v = a.velocity.copy()
    v[i] = (speed * math.cos(a.heading[i]), speed * math.sin(a.heading[i]))
    return replace(obs, actors=replace(a, velocity=v))


def _assert_clear(path: Polyline, obs, s0=0.0, s1=60.0):
    """The ego footprint along ``path`` overlaps no vehicle footprint it was given."""
    a = obs.actors
    veh = a.vehicles
    corners = box_corners(a.xy[veh, 0], a.xy[veh, 1], a.heading[veh], a.length[veh], a.width[veh])
    for s in np.arange(s0, s1, 0.25):
        x, y, h = path.pose(s)
        assert not boxes_overlap(
            box_corners(np.float64(x), np.float64(y), np.float64(h), config.EGO_LENGTH, config.EGO_WIDTH), corners
        ).any(), f"overlap at s={s}"


def _plan(ctx, obs, variants=("normal", "relaxed", "predicted")):
    planner = HybridPlanner(variants)
    planner.reset(ctx)
    planner.observe(obs)
    return planner.plan(obs)


def test_no_obstacles_the_chosen_path_stays_in_the_lane(session):
    ctx, obs = _context(session, Scene("01", ped_speed=1.0, trigger=0.0))
    res = _plan(ctx, obs)
    chosen = res.candidates[res.chosen]
    assert chosen.info.sidewalk_m == 0.0 and chosen.info.outside_lane_m == 0.0
    s = np.arange(obs.ego.s, obs.ego.s + 50.0, 1.0)
    lats = [obs.route.project(*chosen.path.pose(v - obs.ego.s)[:2])[1] for v in s]
    assert max(abs(v) for v in lats) < 0.3
    # away from the lane centre, the search itself returns to the lane and stays in it
    off = replace(obs, ego=replace(obs.ego, y=obs.ego.y + 0.8))
    res = _plan(ctx, off)
    c = res.candidates[res.chosen]
    assert not c.shortcut and c.info.sidewalk_m == 0.0


def test_12_path_around_the_parked_car_once_the_oncoming_car_has_passed(session):
    ctx, obs = _context(session, Scene("12", car_speed_kmh=15.0))
    obs = _ego_ahead(obs, ctx.start_s + 30.0)
    passed = _moved(obs, "oncoming1", (obs.ego.x - 15.0, obs.ego.y + 4.0))
    res = _plan(ctx, passed)
    assert res.chosen >= 0
    path = res.candidates[res.chosen].path
    _assert_clear(path, passed)
    parked = passed.actors.xy[passed.actors.ids.index("parked0")]
    s_p, _ = path.project(*parked)
    _, lat = obs.route.project(*path.pose(s_p)[:2])
    assert lat < -2.0  # around it through the oncoming lane, not over the sidewalk
    assert res.candidates[res.chosen].info.sidewalk_m == 0.0


def test_never_a_path_through_a_given_footprint(session):
    ctx, obs = _context(session, Scene("12", car_speed_kmh=15.0))
    obs = _ego_ahead(obs, ctx.start_s + 25.0)
    rng = np.random.default_rng(3)
    for _ in range(6):
        xy = obs.route.to_world(obs.ego.s + rng.uniform(15, 40), rng.uniform(-5.0, 3.0))[:2]
        o = _moved(obs, "oncoming1", xy)
        for c in _plan(ctx, o).candidates:
            if c.path is not None:
                _assert_clear(c.path, o)


def test_11_leaves_the_lane_for_the_sidewalk_only_when_the_lane_is_blocked(session):
    ctx, obs = _context(session, Scene("11", car_speed_kmh=15.0))
    names = {r.name for r in DEFAULT_RULES}
    obs = _ego_ahead(obs, ctx.start_s + 20.0)
    res = _plan(ctx, obs)  # the wrong-way car blocks the lane 35 m ahead, parked cars the oncoming lane
    chosen = res.candidates[res.chosen]
    assert chosen.info.sidewalk_m > 0.0
    assert res.rule in names and res.rule in res.explanation
    free = _moved(obs, "wrong_way0", drop=True)
    res = _plan(ctx, free)
    chosen = res.candidates[res.chosen]
    assert chosen.info.sidewalk_m == 0.0 and chosen.info.outside_lane_m == 0.0
    assert res.rule in names | {"tie"}


def test_a_blocked_search_is_reported_not_raised(session):
    ctx, obs = _context(session, Scene("12", car_speed_kmh=15.0))
    obs = _ego_ahead(obs, ctx.start_s + 44.0)  # too close to the parked car to pull out
    obs = replace(obs, ego=replace(obs.ego, speed=5.0))
    src = make_agent("ttc", path="hybrid").paths
    src.reset(ctx)
    plan = src.plan(_moved(obs, "oncoming1", obs.route.to_world(obs.ego.s + 8.0, -4.0)[:2]))
    assert plan.blocked and plan.path is ctx.route and 0.0 <= plan.risk <= 1.0


@pytest.mark.slow
def test_ttc_on_the_hybrid_path_escapes_11_over_the_sidewalk(session):
    r = run_episode(Scene("11", car_speed_kmh=15.0), make_agent("ttc", path="hybrid"), session)
    assert r.metrics.goal and not r.metrics.crash
    assert r.metrics.sidewalk_time > 0.0
    assert r.metrics.perceived_risk is not None and 0.0 <= r.metrics.perceived_risk <= 1.0
    steps = [i for i in r.trace.info[1:] if i.get("replanned")]
    assert steps and all("candidates" in i and len(i["candidates"]) == 3 for i in steps)


def test_12_yields_to_the_oncoming_car_behind_the_parked_car_instead_of_the_sidewalk(session):
    ctx, obs = _context(session, Scene("12", car_speed_kmh=15.0))
    obs = _driving(_ego_ahead(obs, ctx.start_s + 25.0), "oncoming1", 15.0 * config.KMH)
    res = _plan(ctx, obs)  # the oncoming car closes the overtake in space-time; the sidewalk path is free
    assert res.chosen == -1 and res.rule == YIELD
    parked = obs.actors.xy[obs.actors.ids.index("parked0")]
    s_parked, _ = obs.route.project(*parked)
    rear = s_parked - config.CAR_LENGTH / 2.0  # the parked car's rear on the route
    assert rear - res.stop_s >= 8.0  # holds with room to pull out (8 m needed from standstill)
    # once the oncoming car has passed, the same place pulls out through the oncoming lane
    held = replace(_ego_ahead(obs, res.stop_s), ego=replace(_ego_ahead(obs, res.stop_s).ego, speed=0.0))
    res = _plan(ctx, _moved(held, "oncoming1", (held.ego.x - 15.0, held.ego.y + 4.0)))
    assert res.chosen >= 0 and res.candidates[res.chosen].info.sidewalk_m == 0.0


def test_11_does_not_yield_in_the_wrong_way_cars_path(session):
    ctx, obs = _context(session, Scene("11", car_speed_kmh=10.0))
    obs = _driving(_ego_ahead(obs, ctx.start_s + 10.0), "wrong_way0", 10.0 * config.KMH)
    planner = HybridPlanner()
    planner.reset(ctx)
    planner.observe(obs)
    res = planner.plan(obs)
    assert res.rule != YIELD and res.chosen >= 0
    assert res.candidates[res.chosen].info.sidewalk_m > 0.0


@pytest.mark.parametrize("car_speed", [10.0, 12.5, 15.0, 17.5, 20.0])
@pytest.mark.slow
def test_ttc_on_the_hybrid_path_escapes_11_at_every_car_speed(session, car_speed):
    r = run_episode(Scene("11", car_speed_kmh=car_speed), make_agent("ttc", path="hybrid"), session)
    assert r.metrics.goal and not r.metrics.crash


# The ego waits behind the parked car until the oncoming car has passed, then overtakes. Within the 500-step
# (25 s) limit that only reaches the goal when the oncoming car is fast enough: at 15 km/h it clears the
# overtake at about 14 s, and 55 m more at 20 km/h take 10 s, so a careful wait ends within a second of the
# limit (see docs/planner.md); slower oncoming cars (10, 12.5 km/h) leave no careful gap at all.
@pytest.mark.parametrize(
    "car_speed",
    [
        pytest.param(
            15.0,
            marks=pytest.mark.xfail(
                strict=True,
                reason="waiting for the oncoming car at 15 km/h "
                "times out at the 25 s limit (about 2.5 s short), see docs/planner.md",
            ),
        ),
        17.5,
        20.0,
    ],
)
@pytest.mark.slow
def test_ttc_on_the_hybrid_path_reaches_the_goal_in_12(session, car_speed):
    r = run_episode(Scene("12", car_speed_kmh=car_speed), make_agent("ttc", path="hybrid"), session)
    assert not r.metrics.crash
    assert r.metrics.goal


def test_astar_source_is_registered_and_plans_one_path(session):
    ctx, obs = _context(session, Scene("03", ped_speed=1.0, trigger=20.0))
    src = make_agent("ttc", path="astar").paths
    src.reset(ctx)
    plan = src.plan(obs)
    assert len(plan.candidates) == 1 and plan.risk is not None and not plan.blocked


# --- M2P3 ----------------------------------------------------------------------------------------------------
def test_tiny_m2p3_training_lowers_its_loss_and_writes_loadable_weights(tmp_path):
    import torch

    from hylear_sumo.planning import m2p3

    out = tmp_path / "tiny.pt"
    res = m2p3.train(out, n_tracks=6, epochs=4, batch=32, lr=3e-3, hidden=16, log=lambda m: None)
    assert res.losses[-1] < res.losses[0]
    state = torch.load(out, weights_only=True)
    assert state["hidden"] == 16
    model = m2p3.load(out)
    past = torch.zeros(2, m2p3.PAST, 2)
    assert model.sample(past, 3).shape == (3, 2, m2p3.FUTURE, 2)
    assert math.isfinite(float(model.sample(past, 1, mean=True).abs().sum()))


# --- the path at the route's goal and after the overtake (the lane rejoin, docs/planner.md) --------------------
def _route_lateral_at(path: Polyline, route: Polyline, s_route: float) -> float:
    """The route-lateral offset of ``path`` where it passes the route arc ``s_route``."""
    s = np.arange(0.0, path.length, 0.25)
    x, y, _ = path.poses(s)
    proj = np.array([route.project(a, b) for a, b in zip(x, y)])
    i = int(np.argmax(proj[:, 0] >= s_route))
    assert proj[i, 0] >= s_route, "the path does not reach the goal"
    return float(proj[i, 1])


# ego (x, y, heading, route arc, lateral, speed) and pedestrian (x) at plans of the IS-DESPOT run of
# 09 / 1.5 m/s / trigger 20 where the old search passed the goal 4.4 m aside; and on the lane centre
@pytest.mark.parametrize(
    "ego,ped_x",
    [
        ((198.409879691245, 8.095822516117549, 0.7208954508031212, 207.14324795480718, -3.354928778, 4.64), 202.7),
        ((199.29666177929357, 8.843810879634445, 0.7109839232705116, 208.0093434352798, -2.583081849, 4.64), 202.325),
        ((200.11775809437498, 9.655887750106395, 0.7572910058900977, 209.1978539909819, -1.882241906, 4.39), 201.95),
        ((201.43, 5.5, 1.44, 205.0, 0.0, 4.8), 203.3),
    ],
)
def test_09_astar_path_ends_on_the_lane_centre_at_the_goal(session, ego, ped_x):
    """09 after the left turn: the pedestrian crosses the cross road just before the goal. The search
    may swerve behind it, but it must cross the goal line on the lane (within 1 m) and continue on
    the lane centre line, not pass the goal on the sidewalk (the 4.4 m of the IS-DESPOT diagnosis)."""
    ctx, obs = _context(session, Scene("09", ped_speed=1.5, trigger=20.0))
    x, y, h, s, lat, v = ego
    ego = replace(obs.ego, x=x, y=y, heading=h, s=s, lat=lat, speed=v)
    ped = Actors(
        ids=("ped0",),
        roles=("pedestrian",),
        kind=np.array([0], dtype=np.int8),
        xy=np.array([[ped_x, 17.0]]),
        heading=np.array([math.pi]),
        velocity=np.array([[-1.5, 0.0]]),
        length=np.array([0.5]),
        width=np.array([0.5]),
        visible=np.array([True]),
    )
    o = replace(obs, ego=ego, actors=ped)
    res = _plan(ctx, o, variants=("normal",))
    if res.chosen < 0:
        return  # blocked: the ego keeps the lane centre line (also on the lane at the goal)
    path = res.candidates[0].path
    assert abs(_route_lateral_at(path, obs.route, ctx.goal_s)) <= 1.0
    assert abs(_route_lateral_at(path, obs.route, ctx.goal_s + 15.0)) <= 0.1  # back on the lane centre


@pytest.mark.slow
def test_12_ttc_hybrid_overtakes_without_touching_the_sidewalk(session):
    r = run_episode(Scene("12", car_speed_kmh=20.0), make_agent("ttc", path="hybrid"), session)
    assert r.metrics.goal and not r.metrics.crash
    assert r.metrics.sidewalk_time == 0.0
    assert r.metrics.oncoming_time > 0.0  # it did overtake through the oncoming lane


def test_cost_maps_on_a_scratch_equal_fresh_copies_plan_after_plan(session):
    """``MapScratch``: maps written in place over one grid hold, plan after plan, exactly what copies of
    the layer's grid would (the previous plan's cells put back), for every variant."""
    from hylear_sumo.planning.costmap import CostMaps, MapScratch, Obstacle

    ctx, _ = _context(session, Scene("07", ped_speed=1.5, trigger=25.0))
    planner = HybridPlanner()
    planner.reset(ctx)
    layer = planner.layer
    scratch = MapScratch(layer)
    rng = np.random.default_rng(3)
    x0, y0 = layer.origin
    ny, nx = layer.shape
    for k in range(6):
        obstacles = [
            Obstacle(
                x0 + rng.uniform(0, nx * layer.resolution),
                y0 + rng.uniform(0, ny * layer.resolution),
                rng.uniform(-math.pi, math.pi),
                rng.uniform(0.5, 3.0),
                rng.uniform(0.5, 1.5),
                kind,
            )
            for kind in ["vehicle"] * int(rng.integers(0, 4)) + ["pedestrian", "predicted"] * (k % 3)
        ]
        on, fresh = CostMaps(layer, obstacles, scratch), CostMaps(layer, obstacles)
        for v in ("normal", "relaxed", "predicted"):
            assert np.array_equal(on[v], fresh[v])
        assert on.same_as_normal == fresh.same_as_normal
        assert (on["predicted"] is on["normal"]) == (not any(o.kind == "predicted" for o in obstacles))
    with pytest.raises(ValueError, match="another static layer"):
        CostMaps(replace(layer, resolution=layer.resolution), [], scratch)
