"""IS-DESPOT: the model, the belief, importance sampling, the agent (issue 5).

The agents here run with a trial cap and few scenarios, so that the decisions are deterministic and
the suite stays short.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hylear_sumo.agents import AgentError, make_agent
from hylear_sumo.agents.despot import DEFAULT_TRIALS
from hylear_sumo.geometry import Polyline
from hylear_sumo.planning.paths import PATH_SOURCES
from hylear_sumo.pomdp.belief import BeliefParams, BeliefTracker, PedestrianBelief, _Hypotheses
from hylear_sumo.pomdp.despot import Despot, DespotParams, PedestrianPrior, sample_scenarios
from hylear_sumo.pomdp.model import ModelParams, SpeedModel, rows_for
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene

FAST = {"K": 30, "trials": 4}
PATH = "astar" if "astar" in PATH_SOURCES else "lane"


def _despot(**extra):
    return make_agent("is-despot-p", path=PATH, **{**FAST, **extra})


def test_avoids_the_crash_that_constant_has(session):
    scene = Scene("01", ped_speed=2.0, trigger=40.0)
    assert run_episode(scene, make_agent("constant"), session).metrics.crash
    m = run_episode(scene, _despot(), session).metrics
    assert not m.crash
    assert m.min_ped_distance > 0.0


def test_does_not_stop_for_a_pedestrian_who_stays(session):
    scene = Scene("01", ped_speed=2.0, trigger=0.0)
    ref = run_episode(scene, make_agent("constant"), session).metrics
    res = run_episode(scene, _despot(), session)
    m = res.metrics
    assert m.goal and not m.near_miss
    speeds = np.array([row[3] for row in res.trace.ego])
    assert speeds[1:].min() > 0.0  # never stands
    assert m.ttg <= 1.05 * ref.ttg


def test_stops_for_a_car_parked_in_its_lane(session):
    """On the lane path the car parked in the lane (12) cannot be passed: the ego must stop short and
    stay stopped (the episode is cut once it has stood for 2 s)."""
    from hylear_sumo.sim.context import EpisodeContext

    scene = Scene("12", car_speed_kmh=15.0)
    agent = make_agent("is-despot-p", path="lane", K=10, trials=2)
    state = session.reset(scene)
    agent.reset(EpisodeContext.of(session, 0))
    standing = 0
    while not session.done and standing < 40:
        state = session.step(agent.act(state.observed()).action)
        standing = standing + 1 if state.ego.speed < 0.05 else 0
    assert not state.safety.crash
    assert standing == 40


def test_crossing_belief_within_one_second_in_an_episode(session):
    scene = Scene("01", ped_speed=1.0, trigger=40.0)
    res = run_episode(scene, _despot(), session)
    t = res.trace
    start = next(i for i, trig in enumerate(t.triggered) if trig)  # the step the pedestrian starts to cross
    within = [t.info[i].get("p_cross") for i in range(start + 1, start + 1 + 20) if i < len(t.info)]
    assert max(p for p in within if p is not None) > 0.8


@pytest.mark.parametrize("speed", [0.3, 1.0, 2.0])
def test_crossing_belief_from_observed_motion(speed):
    params = BeliefParams()
    b = PedestrianBelief(_Hypotheses(params), params)
    for _ in range(5):  # standing first
        b.update(np.zeros(2), road_heading=0.3, dt=0.05)
    assert b.p_crossing() < 0.2
    h = 0.3 - math.pi / 2  # across the road, to the right
    v = speed * np.array([math.cos(h), math.sin(h)])
    steps = 0
    while b.p_crossing() <= 0.8:
        b.update(v, road_heading=0.3, dt=0.05)
        steps += 1
        assert steps <= 20, f"p_cross {b.p_crossing():.3f} after 1 s"
    probs = b.intention_probs()
    assert probs[1] > probs[0]  # to the right, not the left


def test_a_late_pedestrian_starts_from_the_prior():
    tracker = BeliefTracker()
    assert not tracker.beliefs
    hyps = tracker.hyps
    b = PedestrianBelief(hyps, tracker.params)
    np.testing.assert_allclose(b.intention_probs(), np.array(tracker.params.prior) / sum(tracker.params.prior))


def _toy(heading_noise=0.0):
    """A straight road; the ego at 10 m/s; a pedestrian 32 m ahead, 5 m left: standing (98 %) or
    crossing to the right at 1.5 m/s (2 %), which the ego running at full power would hit."""
    path = Polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    params = ModelParams(heading_noise=heading_noise)
    p = np.array([0.98, 0.02])
    prior = PedestrianPrior(
        x=32.0,
        y=5.0,
        directions=np.array([0.0, -math.pi / 2]),
        speeds=np.array([0.0, 1.5]),
        weights=p,
        critical=np.array([False, True]),
    )
    return path, params, prior


def _estimate(k, importance, seed):
    path, params, prior = _toy()
    rng = np.random.default_rng(seed)
    model = SpeedModel(params, path, 0.0, d_goal=200.0, route_length=200.0, n_scenarios=k, rng=rng)
    w = sample_scenarios([prior], model, rng, importance=importance, alpha=0.5)
    rows = rows_for(k, 0.0, 10.0, 0)
    values = model.profile_values(rows, 0, (0,))[:, 0]  # full power throughout
    return float(w @ values / k), bool((model.pspeed > 0).any())


def test_importance_sampling_finds_the_rare_event():
    path, params, prior = _toy()
    # the exact value: each hypothesis is deterministic without heading noise
    vals = []
    for h in (0, 1):
        model = SpeedModel(params, path, 0.0, d_goal=200.0, route_length=200.0, n_scenarios=1)
        model.set_pedestrians(
            np.array([[prior.x]]), np.array([[prior.y]]), prior.directions[[h]][None], prior.speeds[[h]][None]
        )
        vals.append(model.profile_values(rows_for(1, 0.0, 10.0, 0), 0, (0,))[0, 0])
    assert vals[1] < 0 < vals[0]  # crossing means a crash at full power
    truth = 0.98 * vals[0] + 0.02 * vals[1]
    k, runs = 20, 300
    plain = [_estimate(k, False, s) for s in range(runs)]
    weighted = [_estimate(k, True, s) for s in range(runs)]
    err_plain = np.array([e for e, _ in plain]) - truth
    err_is = np.array([e for e, _ in weighted]) - truth
    missed_plain = np.mean([not hit for _, hit in plain])
    missed_is = np.mean([not hit for _, hit in weighted])
    assert abs(err_is.mean()) < 0.01
    assert np.sqrt((err_is**2).mean()) < 0.5 * np.sqrt((err_plain**2).mean())
    assert missed_plain > 0.5 > 0.01 > missed_is


def test_search_prefers_braking_for_a_pedestrian_in_the_lane():
    path = Polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    params = ModelParams()
    prior = PedestrianPrior(
        x=25.0,
        y=0.0,
        directions=np.array([0.0]),
        speeds=np.array([0.0]),
        weights=np.array([1.0]),
        critical=np.array([True]),
    )
    rng = np.random.default_rng(0)
    model = SpeedModel(params, path, 0.0, d_goal=200.0, route_length=200.0, n_scenarios=10, rng=rng)
    w = sample_scenarios([prior], model, rng, importance=True, alpha=0.5)
    result = Despot(DespotParams(scenarios=10, max_trials=10)).search(model, rows_for(10, 0.0, 13.0, 0), w)
    assert result.action == 2
    assert result.root_lower <= result.root_upper + 1e-9


def test_decisions_are_deterministic_with_a_trial_cap(session):
    scene = Scene("04", ped_speed=1.2, trigger=30.0)
    opts = {"K": 16, "trials": 3}
    a = run_episode(scene, make_agent("is-despot-p", path="lane", **opts), session, seed=3).trace
    b = run_episode(scene, make_agent("is-despot-p", path="lane", **opts), session, seed=3).trace
    assert a.action_agent == b.action_agent
    assert any(i.get("despot_trials") for i in a.info)  # the search ran


def test_options_are_validated_and_described():
    agent = make_agent("is-despot-p", path="lane", K="64", D="12", **{"lambda": "0.01", "is": "off"}, trials="5")
    d = agent.describe()
    assert d["version"]
    assert d["options"]["K"] == 64 and d["options"]["D"] == 12 and d["options"]["is"] is False
    assert d["options"]["lambda"] == 0.01 and d["options"]["trials"] == 5 and d["options"]["path"] == "lane"
    for bad in ({"K": "abc"}, {"K": "0"}, {"discount": "1.5"}, {"is": "maybe"}, {"colour": "red"}):
        with pytest.raises(AgentError) as exc:
            make_agent("is-despot-p", path="lane", **bad)
        assert "\n" not in str(exc.value)
    with pytest.raises(AgentError):
        make_agent("is-despot", path="no-such-source")


def test_crossing_direction_on_the_cross_road_of_09(session):
    """09: the pedestrian stands on the cross road's kerb past the left turn. Its crossing directions
    come from the road at the pedestrian (the cross road), not from the ego's heading on the main road:
    crossing to the left of the route is the scripted walk, toward the route's left kerb."""
    from hylear_sumo.agents.despot import curve_speeds

    state = session.reset(Scene("09", ped_speed=1.5, trigger=20.0))
    route = session.route
    a = state.actors
    i = int(np.flatnonzero(a.pedestrians)[0])
    x, y = float(a.xy[i, 0]), float(a.xy[i, 1])
    s, lat = route.project(x, y)
    _, _, road = route.pose(s)
    assert abs(math.remainder(road - state.ego.heading, math.tau)) > 1.2  # the cross road, not the ego's road
    tracker = BeliefTracker()
    hyps = tracker.hyps
    b = PedestrianBelief(hyps, tracker.params)
    walk = road + math.pi / 2  # crossing to the route's left: across the ego's final lane
    v = 1.5 * np.array([math.cos(walk), math.sin(walk)])
    for _ in range(20):  # 1 s
        b.update(v, road_heading=road, dt=0.05)
    assert b.p_crossing() > 0.8 and b.intention_probs()[0] > 0.8
    best = int(np.argmax(b.weights))
    d = b.directions()[best]
    assert abs(math.remainder(d - walk, math.tau)) < 1e-9
    # the model's prediction of that particle passes the route's centre line near the pedestrian
    px, py = x + np.cos(d) * 1.5 * np.arange(0, 5, 0.25), y + np.sin(d) * 1.5 * np.arange(0, 5, 0.25)
    lats = np.array([route.project(u, w)[1] for u, w in zip(px, py)])
    assert lats.max() > 0 > lats.min()
    # the turn governor: a careful speed through the left turn, the limit on the straight before it
    cs, cv = curve_speeds(route, ModelParams())
    turn = cv.argmin()
    assert cv[turn] < 6.5 and cs[turn] < s
    assert cv[cs < cs[turn] - 60.0].min() == pytest.approx(13.89, abs=0.01)


def test_the_model_knows_the_speed_band_and_the_turn_governor():
    """Scenario 10's band: braking in the model stops at 20 km/h, as the environment forces; above
    the governor's cap the model brakes whatever the action."""
    from hylear_sumo import config

    path = Polyline(np.array([[0.0, 0.0], [300.0, 0.0]]))
    band = config.BAND_10
    model = SpeedModel(
        ModelParams(action_failure=0.0),
        path,
        0.0,
        d_goal=200.0,
        route_length=200.0,
        n_scenarios=1,
        speed_band=band,
        curve_speed=lambda s: np.where(s > 50.0, 7.0, 13.89),
    )
    rows = rows_for(1, 0.0, 8.0, 1)
    for d in range(8):
        rows = model.step(rows, np.array([2]), d).rows
    assert rows.v[0] == pytest.approx(band[0])
    values = model.profile_values(rows_for(1, 0.0, 8.0, 1), 0, (20,))
    assert np.isfinite(values).all()
    rows = rows_for(1, 60.0, 10.0, 1)
    out = model.step(rows, np.array([0]), 0).rows  # accelerate above the cap: the governor brakes
    assert out.v[0] == pytest.approx(10.0 - 5.0 * 0.25)
    rows = rows_for(1, 60.0, 7.0, 1)
    assert model.step(rows, np.array([0]), 0).rows.v[0] == pytest.approx(7.0)  # at the cap: held


def test_the_default_options_are_deterministic(session):
    """No option given: the trial cap, not the clock, ends each search, so reruns match step for step."""
    scene = Scene("03", ped_speed=1.2, trigger=30.0)
    runs = [run_episode(scene, make_agent("is-despot-p", path="lane", K=30), session, seed=3) for _ in range(2)]
    first, second = (r.trace for r in runs)
    trials = [[i.get("despot_trials") for i in t.info] for t in (first, second)]
    assert trials[0] == trials[1] and 0 < max(t or 0 for t in trials[0]) <= DEFAULT_TRIALS  # the capped search ran
    assert first.action_agent == second.action_agent and first.ego == second.ego
