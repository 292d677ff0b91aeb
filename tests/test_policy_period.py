"""The learned methods' decision period at test time (``hylear:period=1``): by default a policy decides
every ``decision_period`` steps, as it was trained; ``period`` makes it decide every that many steps,
holding its action in between, and names itself in the agent's description."""

from __future__ import annotations

from pathlib import Path

import pytest

from hylear_sumo.actions import ACCELERATE, BRAKE
from hylear_sumo.agents import make_agent
from hylear_sumo.agents.learned import PolicyAgent
from hylear_sumo.agents.options import AgentError
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext


class Alternating(PolicyAgent):
    """The shipped HyLEAR agent with its policy replaced by one that alternates, counting its calls."""

    calls = 0

    def choose(self, obs: dict) -> int:
        self.calls += 1
        return BRAKE if self.calls % 2 else ACCELERATE


#: weights trained at period 5 that act as trained (the HyLEAR weights shipped before act_period existed)
AS_TRAINED = str(Path(__file__).resolve().parents[1] / "results/learning/hylear-rgb-s0/best.pt")


def _actions(session, period: int | None, steps: int = 12) -> tuple[list[int], int]:
    base = make_agent("hylear", checkpoint=AS_TRAINED, **({} if period is None else {"period": period}))
    agent = Alternating(base.name, base.policy, base.path_name, period=base.period)
    state = session.reset(Scene("01", 1.5, 20.0))
    agent.reset(EpisodeContext.of(session, 0))
    actions = []
    for _ in range(steps):
        decision = agent.act(state.observed())
        actions.append(decision.action)
        state = session.step(decision.action, decision.path)
    return actions, agent.calls


def test_the_default_period_of_weights_without_an_acting_period_is_the_trained_one(session):
    actions, calls = _actions(session, None)
    trained = make_agent("hylear", checkpoint=AS_TRAINED).policy.decision_period
    assert calls == -(-12 // trained)
    assert actions[:trained] == [BRAKE] * trained and actions[trained] == ACCELERATE


def test_period_one_decides_every_step(session):
    actions, calls = _actions(session, 1)
    assert calls == 12
    assert actions == [BRAKE, ACCELERATE] * 6


def test_the_period_names_itself_only_when_it_is_not_the_trained_one():
    assert "period" not in make_agent("hylear", checkpoint=AS_TRAINED).describe()["options"]
    assert make_agent("hylear", checkpoint=AS_TRAINED, period=1).describe()["options"]["period"] == 1
    shipped = make_agent("hylear")  # the shipped weights were validated deciding every step
    assert shipped.period == 1 < shipped.policy.decision_period
    assert shipped.describe()["options"]["period"] == 1


def test_a_period_out_of_range_is_refused():
    with pytest.raises(AgentError, match="period"):
        make_agent("hylear", period=0)


def _weights_acting_every_step(tmp_path):
    """A copy of weights that act as trained whose metadata names an acting period of 1 (as a run trained
    with ``act_period=1`` writes it)."""
    import json
    import shutil

    source = Path(AS_TRAINED)
    pt = tmp_path / "acting1.pt"
    shutil.copy(source, pt)
    meta = json.loads(source.with_suffix(".json").read_text())
    meta["config"]["act_period"] = 1
    pt.with_suffix(".json").write_text(json.dumps(meta))
    return pt


def test_weights_that_act_at_another_period_decide_at_it_and_name_it_in_their_identity(tmp_path):
    from hylear_sumo.agents.registry import AGENTS

    pt = _weights_acting_every_step(tmp_path)
    agent = make_agent("hylear", checkpoint=str(pt))
    assert agent.period == 1 and agent.describe()["options"]["period"] == 1
    identity = AGENTS["hylear"][0].identity_options
    assert identity(checkpoint=str(pt))["period"] == 1
    assert "period" not in identity(checkpoint=AS_TRAINED)  # weights that act as trained: the label as before
    assert identity()["period"] == 1  # the shipped weights decide every step: their label says so
    assert make_agent("hylear", checkpoint=str(pt), period=5).period == 5
