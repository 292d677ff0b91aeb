"""The learned methods' test-time shield (``hylear:shield=ttc``, beyond the paper): it brakes in place of
the policy where the ttc agent's conflict test fires, and stays silent where nothing is in the way."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE
from hylear_sumo.agents import make_agent
from hylear_sumo.agents.learned import PolicyAgent
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import PEDESTRIAN


class AlwaysAccelerate(PolicyAgent):
    """The shipped HyLEAR agent with its policy replaced by one that always accelerates."""

    def choose(self, obs: dict) -> int:
        return ACCELERATE


def _agent(shield: str) -> AlwaysAccelerate:
    base = make_agent("hylear", path="lane", shield=shield)  # the lane: a path that cannot swerve around
    return AlwaysAccelerate(base.name, base.policy, base.path_name, shield_horizon=base.shield_horizon)


def _start(session, agent, scene: Scene):
    state = session.reset(scene)
    agent.reset(EpisodeContext.of(session, 0))
    return state


def _pedestrian_ahead(state, metres: float, ego_speed: float):
    """The state with the ego at ``ego_speed`` and one visible pedestrian standing ``metres`` ahead on its lane."""
    e = state.ego
    ego = replace(e, speed=ego_speed)
    x, y = e.x + metres * np.cos(e.heading), e.y + metres * np.sin(e.heading)
    actors = replace(
        state.actors.subset(np.zeros(len(state.actors), dtype=bool)),
        ids=("walker",),
        roles=("pedestrian",),
        kind=np.array([PEDESTRIAN]),
        xy=np.array([[x, y]]),
        heading=np.array([0.0]),
        velocity=np.zeros((1, 2)),
        length=np.array([0.5]),
        width=np.array([0.5]),
        visible=np.array([True]),
    )
    return replace(state, ego=ego, actors=actors)


def test_the_shield_brakes_for_an_imminent_collision_the_policy_drives_into(session):
    scene = Scene("01", ped_speed=1.0, trigger=0.0)
    for shield, expected in (("ttc", BRAKE), ("none", ACCELERATE)):
        agent = _agent(shield)
        state = _start(session, agent, scene)
        # 10 m/s with a pedestrian 15 m ahead: a meeting in about 1.2 s, inside the 3 s horizon
        decision = agent.act(_pedestrian_ahead(state, 15.0, 10.0).observed())
        assert decision.action == expected, shield
        if shield == "ttc":
            assert decision.info["shield"] == 1.0


def test_the_shield_lets_the_policy_drive_when_the_conflict_is_beyond_its_horizon(session):
    agent = _agent("ttc")
    state = _start(session, agent, Scene("01", ped_speed=1.0, trigger=0.0))
    far = config.SHIELD_TTC_HORIZON * 10.0 + 20.0  # m: more than the horizon's worth of driving at 10 m/s
    decision = agent.act(_pedestrian_ahead(state, far, 10.0).observed())
    assert decision.action == ACCELERATE and decision.info["shield"] == 0.0


def test_the_shield_never_fires_on_an_empty_road(session):
    """A whole episode with every other road user removed from what the agent sees: no override."""
    agent = _agent("ttc")
    state = _start(session, agent, Scene("01", ped_speed=1.0, trigger=0.0))
    fired = []
    while not session.done:
        empty = replace(state, actors=state.actors.subset(np.zeros(len(state.actors), dtype=bool)))
        decision = agent.act(empty.observed())
        fired.append(decision.info["shield"])
        assert decision.action == ACCELERATE
        state = session.step(decision.action, decision.path)
    assert len(fired) > 50 and not any(fired)
    assert state.goal
