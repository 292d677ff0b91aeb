"""The SUMO world of issue 2: networks, scenes, splits, actors, dynamics, safety and the reference agents."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.agents.base import Decision
from hylear_sumo.geometry import Polyline
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.catalogue import SCENARIOS
from hylear_sumo.scenarios.scenes import Scene, split_scenes
from hylear_sumo.sim.ego import EgoKinematics
from hylear_sumo.sim.network import committed_matches_fresh_build


@pytest.mark.parametrize("layout", config.LAYOUTS)
def test_committed_networks_match_a_fresh_netconvert_build(layout):
    assert committed_matches_fresh_build(layout)


def test_split_sizes():
    assert len(split_scenes("train")) == 5535
    assert len(split_scenes("validation")) == 4968
    assert len(split_scenes("test")) == 12622
    quick = split_scenes("quick")
    assert {s.scenario for s in quick} == set(SCENARIOS)
    assert 40 <= min(sum(s.scenario == sid for s in quick) for sid in SCENARIOS if sid not in ("11", "12"))
    assert set(quick) <= set(split_scenes("test"))
    assert len(set(split_scenes("validation"))) == 4968  # each validation scene once


def test_braking_from_the_limit_stops_in_19_3_m():
    path = Polyline(np.array([[0.0, 0.0], [100.0, 0.0]]))
    ego = EgoKinematics(0.0, 0.0, 0.0, config.SPEED_LIMIT)
    while ego.speed > 0.0:
        ego.step(config.BRAKE_ACCEL, path)
    assert ego.x == pytest.approx(19.3, abs=0.2)


class _AccelerateThenBrake:
    """Accelerates to the limit, holds it 1 s, then brakes to a stop and stays."""

    name = "accel-brake"

    def reset(self, context):
        self.held = 0

    def act(self, obs):
        if obs.ego.speed < config.SPEED_LIMIT and self.held == 0:
            return Decision(0)
        self.held += 1
        return Decision(1 if self.held < 20 else 2)


def test_braking_distance_in_the_session(session):
    result = run_episode(Scene("01", ped_speed=1.0, trigger=0.0), _AccelerateThenBrake(), session)
    df = result.trace.to_frame()
    braking = df[df.action_exec == 2]
    start = df.loc[braking.index[0] - 1]
    stop = braking[braking.speed == 0.0].iloc[0]
    assert start.speed == pytest.approx(config.SPEED_LIMIT)
    assert stop.x - start.x == pytest.approx(19.3, abs=0.2)


def test_same_scene_and_seed_give_identical_traces(session):
    scene = Scene("03", ped_speed=1.3, trigger=25.0)
    first = run_episode(scene, make_agent("ttc"), session, seed=7).trace.to_frame().drop(columns="exec_ms")
    run_episode(Scene("12", car_speed_kmh=14.0), make_agent("constant"), session)  # something in between
    run_episode(Scene("09", ped_speed=1.0, trigger=10.0), make_agent("constant"), session)  # another layout
    second = run_episode(scene, make_agent("ttc"), session, seed=7).trace.to_frame().drop(columns="exec_ms")
    pd.testing.assert_frame_equal(first, second, check_exact=True)


def test_constant_crashes_into_the_crossing_pedestrian_and_ttc_does_not(session):
    scene = Scene("01", ped_speed=2.0, trigger=35.0)
    constant = run_episode(scene, make_agent("constant"), session).metrics
    ttc = run_episode(scene, make_agent("ttc"), session).metrics
    assert constant.crash and constant.crash_with == "ped0" and constant.impact_speed > 10.0
    assert not ttc.crash and ttc.goal


def test_a_pedestrian_walking_into_the_side_between_two_samples_is_a_crash(session):
    """At 2 m/s the pedestrian of 01 walks into the flank of the ttc ego, which passes at 10 m/s: no
    sample shows an overlap (5 cm clearance at the closest), the swept check finds the contact."""
    m = run_episode(Scene("01", ped_speed=2.0, trigger=40.0), make_agent("ttc"), session).metrics
    assert m.crash and m.crash_with == "ped0" and not m.goal
    assert 0.0 < m.min_ped_distance < 0.1 and m.impact_speed > 5.0


def test_constant_reaches_the_goal_when_nobody_crosses(session):
    m = run_episode(Scene("01", ped_speed=2.0, trigger=0.0), make_agent("constant"), session).metrics
    assert m.goal and not m.crash and not m.near_miss
    # 117 m (the goal counts within 3 m of the route end) from standstill: 5.56 s accelerating over
    # 38.6 m, then 78.4 m at the limit
    assert m.ttg == pytest.approx(5.556 + 78.4 / 13.89, abs=0.1)


# Where the table of benchmark.md section 3 puts each actor, in world coordinates, worked out by hand
# from the layouts: straight: ego starts at (20, -2) heading east, lane centre y = -2, so
# (ahead, lat) -> (20 + ahead, -2 - lat); tjunction toward the T: starts at (32.5, -2), same frame;
# 06 starts at the T at (190.5, 2) heading west: (190.5 - ahead, 2 + lat); 09: 17 m up the cross road,
# 2.5 m right of the north-bound lane centre x = 202.
EXPECTED_START = {
    "01": {"ego": (20.0, -2.0), "ped0": (90.0, 4.5)},
    "02": {"ego": (32.5, -2.0), "ped0": (102.5, 4.5)},
    "03": {"ego": (20.0, -2.0), "ped0": (87.0, 3.0), "parked0": (84.0, 3.0)},
    "04": {"ego": (20.0, -2.0), "ped0": (90.0, -6.0)},
    "05": {"ego": (32.5, -2.0), "ped0": (102.5, -6.0)},
    "06": {"ego": (190.5, 2.0), "ped0": (120.5, -6.0)},
    "07": {"ego": (20.0, -2.0), "ped0": (87.0, -5.0), "parked0": (84.0, -5.0)},
    "08": {"ego": (20.0, -2.0), "ped0": (87.0, -6.3), "parked0": (84.0, -6.3)},
    "09": {"ego": (32.5, -2.0), "ped0": (204.5, 17.0)},
    "10": {"ego": (20.0, -2.0), "ped0": (60.0, -4.5), "yielding0": (160.0, 2.0)},
    "11": {
        "ego": (20.0, -2.0),
        "wrong_way0": (75.0, -2.0),
        **{f"parked{i + 1}": (25.0 + 7.0 * i, 2.0) for i in range(12)},
    },
    "12": {"ego": (20.0, -2.0), "parked0": (70.0, -2.0), "oncoming1": (120.0, 2.0)},
}
ROUTE_LENGTH = {"02": 158.0, "06": 118.0, "09": 190.0, "11": 95.0, "12": 100.0}


@pytest.mark.parametrize("sid", sorted(SCENARIOS))
def test_actors_start_where_the_table_says(session, sid):
    scene = Scene(sid, car_speed_kmh=15.0) if SCENARIOS[sid].takes_car_speed else Scene(sid, 1.0, 20.0)
    state = session.reset(scene)
    expected = EXPECTED_START[sid]
    assert (state.ego.x, state.ego.y) == pytest.approx(expected["ego"], abs=0.1)
    assert set(state.actors.ids) == set(expected) - {"ego"}
    for aid, xy in zip(state.actors.ids, state.actors.xy):
        assert tuple(xy) == pytest.approx(expected[aid], abs=0.1), aid
    assert state.goal_s - state.start_s == pytest.approx(ROUTE_LENGTH.get(sid, 120.0))
    assert state.ego.speed == pytest.approx(20.0 / 3.6 if sid == "11" else 0.0)


def test_pedestrian_behind_the_parked_car_is_hidden_until_it_steps_out(session):
    df = run_episode(Scene("07", ped_speed=1.5, trigger=40.0), make_agent("constant"), session).trace.to_frame()
    ego_front = df.x + config.EGO_LENGTH / 2
    car_rear = 84.0 - config.CAR_LENGTH / 2
    forty_before = df[(car_rear - ego_front).between(39.0, 40.0)]
    assert len(forty_before) and not forty_before.ped0_visible.any()
    assert not df[~df.triggered].ped0_visible.any()  # standing behind the car it is never seen
    # once it has stepped out past the car's inner side (lat < 2.1, i.e. y > -4.1) it is seen
    in_range = np.hypot(df.ped0_x - df.x, df.ped0_y - df.y) < config.VISIBILITY_RANGE - 1.0
    stepped_out = df[(df.ped0_y > -4.1 + config.PEDESTRIAN_RADIUS) & in_range]
    assert len(stepped_out) and stepped_out.ped0_visible.all()


def test_wrong_way_car_on_the_lane_path(session):
    scene = Scene("11", car_speed_kmh=15.0)
    constant = run_episode(scene, make_agent("constant"), session).metrics
    assert constant.crash and constant.crash_with == "wrong_way0"
    result = run_episode(scene, make_agent("ttc"), session)
    assert not result.metrics.crash and not result.metrics.goal  # stops short; escaping needs the planner
    df = result.trace.to_frame()
    gap = (df.wrong_way0_x - df.x) - config.CAR_LENGTH
    assert df.speed.iloc[-1] == 0.0 and gap.iloc[-1] > 0.0


def test_speed_band_of_scenario_10_forces_the_action(session):
    df = run_episode(Scene("10", ped_speed=1.0, trigger=10.0), make_agent("ttc"), session).trace.to_frame()
    slow = df[(df.step > 0) & (df.speed.shift(1) < config.BAND_10[0] - 1e-6)]
    assert (slow.action_exec == 0).all()
    assert (df.speed[df.step > 0] <= config.BAND_10[1] + 0.2).all()


def test_ego_on_the_sidewalk_is_not_a_crash_but_off_road_is(session):
    from hylear_sumo.sim import safety

    road = session.worlds["straight"].network.road_map if "straight" in session.worlds else None
    if road is None:
        session.reset(Scene("01", 1.0, 0.0))
        road = session.world.network.road_map
    empty = session.reset(Scene("12", car_speed_kmh=12.0)).actors.subset(np.zeros(2, dtype=bool))
    on_sidewalk = safety.road_classes_under(road, 30.0, -6.0, 0.0)
    assert safety.crash_check(30.0, -6.0, 0.0, empty, on_sidewalk) == ""
    beyond = safety.road_classes_under(road, 30.0, -7.5, 0.0)
    assert safety.crash_check(30.0, -7.5, 0.0, empty, beyond) == "offroad"


def _reference_checks(x, y, h, v, xy, vel):
    """The definitions of benchmark.md section 6, written plainly, one pedestrian at a time."""
    from hylear_sumo.geometry import disc_box_distance, ray_box_entry_time, to_local

    L, W, r = config.EGO_LENGTH, config.EGO_WIDTH, config.PEDESTRIAN_RADIUS
    fx, fy = to_local(xy[:, 0], xy[:, 1], x, y, h)
    clearance = np.maximum(disc_box_distance(xy[:, 0], xy[:, 1], x, y, h, L, W) - r, 0.0)
    near = v > config.NEAR_MISS_MIN_SPEED and bool(
        np.any(
            (fx <= L / 2 + config.NEAR_MISS_FRONT)
            & (fx >= -L / 2 - config.NEAR_MISS_SIDE)
            & (np.abs(fy) <= W / 2 + config.NEAR_MISS_SIDE)
        )
    )
    rel = vel - v * np.array([np.cos(h), np.sin(h)])
    rvx, rvy = to_local(rel[:, 0] + x, rel[:, 1] + y, x, y, h)  # rotate the relative velocity
    ttc = np.array(
        [float(ray_box_entry_time(fx[i], fy[i], rvx[i], rvy[i], L / 2 + r, W / 2 + r)) for i in range(len(xy))]
    )
    return clearance, near, ttc


def test_fused_pedestrian_checks_agree_with_the_plain_definitions():
    from hylear_sumo.sim import safety
    from hylear_sumo.sim.world import PEDESTRIAN, Actors

    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 4))
        xy = rng.uniform(-6, 6, size=(n, 2))
        vel = rng.normal(0, 1.5, size=(n, 2))
        x, y, h, v = *rng.uniform(-1, 1, 2), rng.uniform(-np.pi, np.pi), rng.uniform(0, 14)
        actors = Actors(
            tuple(f"p{i}" for i in range(n)),
            ("pedestrian",) * n,
            np.full(n, PEDESTRIAN, np.int8),
            xy,
            np.zeros(n),
            vel,
            np.full(n, 0.5),
            np.full(n, 0.5),
            np.ones(n, bool),
        )
        fused = safety.pedestrian_checks(x, y, h, v, xy, vel)
        clearance, near, ttc = _reference_checks(x, y, h, v, xy, vel)
        np.testing.assert_allclose(fused.clearance, clearance)
        np.testing.assert_allclose(fused.ttc, ttc)
        assert fused.near_miss == near
        np.testing.assert_array_equal(fused.hit, clearance <= 0.0)
        ok_road = np.full(4, 1, dtype=np.uint8)
        assert (safety.crash_check(x, y, h, actors, ok_road) != "") == bool(fused.hit.any())
