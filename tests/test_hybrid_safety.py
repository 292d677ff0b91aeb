"""Issue 15: the hybrid path must not make IS-DESPOT less safe than the single A* path.

- R0 (``rulebook.PEDESTRIAN_RULE``): a candidate that crosses a walking pedestrian's predicted path where
  the lane would not is vetoed; with every candidate vetoed the lane is the path.
- A blocked plan's hold point counts pedestrians in the lane, not only vehicles.
- Regression scenes in which ``is-despot`` (hybrid path) crashed and ``is-despot-p`` (A* path) did not.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.planning.planner import HybridPlanner
from hylear_sumo.planning.rulebook import PED_CROSS_KEY, PEDESTRIAN_RULE, Rulebook
from hylear_sumo.planning.settings import DEFAULT
from hylear_sumo.planning.sources import AStarPath
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.session import Session


@pytest.fixture(scope="module")
def session():
    with Session() as s:
        yield s


def _context(session, scene):
    state = session.reset(scene)
    ctx = EpisodeContext.of(session, 0)
    return ctx, state  # the full state: the pedestrian is made visible below


def _scene_at(obs, ego_s: float, ego_speed: float, ped_xy, ped_velocity, t: float = 0.0):
    """The observation with the ego on its lane centre at route arc ``ego_s`` and the one pedestrian visible
    at ``ped_xy`` walking at ``ped_velocity``, at time ``t``."""
    x, y, h = obs.route.pose(ego_s)
    a = obs.actors
    i = a.ids.index("ped0")
    xy, vel, vis = a.xy.copy(), a.velocity.copy(), a.visible.copy()
    xy[i], vel[i], vis[i] = ped_xy, ped_velocity, True
    return replace(
        obs,
        time=t,
        ego=replace(obs.ego, x=x, y=y, heading=h, s=ego_s, lat=0.0, speed=ego_speed),
        actors=replace(a, xy=xy, velocity=vel, visible=vis),
    )


def _walked(planner, obs, ego_s, ego_speed, ped_xy0, ped_velocity, steps: int = 20):
    """Feed ``steps`` observations (0.05 s apart) of the pedestrian walking at ``ped_velocity`` (the ego
    held at ``ego_s``) so the predictor has its velocity; return the last observation."""
    dt = config.STEP_LENGTH
    p0, v = np.asarray(ped_xy0, dtype=float), np.asarray(ped_velocity, dtype=float)
    o = None
    for k in range(steps):
        o = _scene_at(obs, ego_s, ego_speed, p0 + v * (k * dt), v, t=k * dt)
        planner.observe(o)
    return o


def test_the_only_alternative_that_crosses_a_crossing_pedestrians_path_is_not_chosen_over_the_lane(session):
    """04: the pedestrian steps off the near-side kerb and walks left across the ego's lane. The predicted
    map closes the lane ahead, so its search swerves left, where the pedestrian is heading; its risk is
    lower than the lane's, so R2 used to choose it. R0 vetoes it and the lane (the normal path) is taken."""
    ctx, obs = _context(session, Scene("04", ped_speed=1.2, trigger=40.75))
    planner = HybridPlanner(("normal", "predicted"))
    planner.reset(ctx)
    ego_s = 62.0
    ped0 = obs.route.to_world(90.0, 3.2)[:2]  # lat +3.2 (the kerb), walking left for 0.5 s: lat +2.6
    _, _, h = obs.route.pose(90.0)
    vel = 1.2 * np.array([-np.sin(h), np.cos(h)])  # to the left of the route
    o = _walked(planner, obs, ego_s, 10.0, ped0, vel, steps=10)
    res = planner.plan(o)
    normal, predicted = res.candidates[0], res.candidates[1]
    assert predicted.path is not None and not predicted.info.blocked
    # the alternative swerves left of the lane at the pedestrian, toward where it walks
    s_p, _ = predicted.path.project(*o.actors.xy[0])
    _, lat = obs.route.project(*predicted.path.pose(s_p)[:2])
    assert lat < -0.5
    assert predicted.info.extra[PED_CROSS_KEY] > DEFAULT.ped_cross_tolerance
    assert normal.info.extra[PED_CROSS_KEY] <= DEFAULT.ped_cross_tolerance
    # without R0 the rulebook would choose the swerve (lower risk, nothing acceptable): the test can fail
    old = Rulebook(tuple(r for r in Rulebook().rules if r.name != PEDESTRIAN_RULE))
    assert old.select([c.info for c in res.candidates]).index == 1
    chosen = res.candidates[res.chosen] if res.chosen >= 0 else None
    assert chosen is not None and chosen.variant in ("normal", "lane"), res.explanation
    assert res.rule == PEDESTRIAN_RULE and "vetoes predicted" in res.explanation


def test_every_candidate_crossing_the_pedestrians_path_leaves_the_lane(session):
    """With a single alternative that crosses the walk (the normal variant left out), the lane is the path."""
    ctx, obs = _context(session, Scene("04", ped_speed=1.2, trigger=40.75))
    planner = HybridPlanner(("predicted", "predicted"))
    planner.reset(ctx)
    ped0 = obs.route.to_world(90.0, 3.2)[:2]
    _, _, h = obs.route.pose(90.0)
    o = _walked(planner, obs, 62.0, 10.0, ped0, 1.2 * np.array([-np.sin(h), np.cos(h)]), steps=10)
    res = planner.plan(o)
    assert res.rule == PEDESTRIAN_RULE
    assert res.chosen == len(res.candidates) - 1 and res.candidates[res.chosen].variant == "lane"
    assert res.candidates[res.chosen].path is ctx.route


def test_a_blocked_plans_stop_point_lies_before_a_pedestrian_standing_in_the_lane(session):
    ctx, obs = _context(session, Scene("04", ped_speed=1.2, trigger=40.75))
    ego_s = 60.0
    ped_s = 80.0
    o = _scene_at(obs, ego_s, 8.0, obs.route.to_world(ped_s, 0.3)[:2], (0.0, 0.0))
    # a search budget of one expansion finds nothing: the plan is blocked and holds on the lane
    src = AStarPath(cfg=replace(DEFAULT, max_expansions=1))
    src.reset(ctx)
    plan = src.plan(o)
    assert plan.blocked and plan.path is ctx.route
    stop_s = plan.info["stop_s"]
    front = stop_s + config.EGO_LENGTH / 2.0
    assert ego_s <= stop_s and front <= ped_s - config.PEDESTRIAN_RADIUS - 1.5  # the near-miss box stays clear
    assert front >= ped_s - config.PEDESTRIAN_RADIUS - DEFAULT.hold_gap_pedestrian - 0.01  # not far before it
    # a pedestrian on the sidewalk is not in the lane: the hold point stays at the goal
    side = _scene_at(obs, ego_s, 8.0, obs.route.to_world(ped_s, 4.0)[:2], (0.0, 0.0))
    src.reset(ctx)
    assert src.planner.hold_point(side) == pytest.approx(ctx.goal_s)


#: Scenes of the quick split in which ``is-despot`` crashed on the hybrid path and ``is-despot-p`` did not
#: (agent version 3, docs/planner.md "Why the hybrid path made IS-DESPOT less safe").
#: The first is the issue's; the others are from the 48-scene subset (04, 05, 07, 08, ``--max-scenes 12``).
REGRESSION_SCENES = [
    ("04", 1.15, 40.75),
    ("04", 1.25, 44.75),
    ("05", 1.75, 39.75),
    ("07", 1.05, 36.75),
    ("08", 1.75, 39.75),
]


@pytest.mark.parametrize("scenario,speed,trigger", REGRESSION_SCENES)
def test_is_despot_on_the_hybrid_path_does_not_crash_where_the_astar_path_does_not(session, scenario, speed, trigger):
    r = run_episode(Scene(scenario, ped_speed=speed, trigger=trigger), make_agent("is-despot"), session)
    assert not r.metrics.crash
