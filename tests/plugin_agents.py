"""Test-only agents, registered in ``AGENTS`` on import (``HYLEAR_SUMO_PLUGINS=plugin_agents``).

``failing`` raises on scenario 02, ``sleepy`` sleeps past any short timeout on scenario 02 (touching the
file ``$HYLEAR_SUMO_TEST_ASLEEP`` first, where that is set),
``segfault`` kills its own worker process on scenario 02; elsewhere each behaves like ``constant``.
"""

from __future__ import annotations

import os
import signal
import time

from hylear_sumo.agents import AGENTS
from hylear_sumo.agents.reference import ConstantAgent


class _OnScenario(ConstantAgent):
    victim = "02"

    def reset(self, context) -> None:
        super().reset(context)
        self.scenario = context.scene.scenario

    def act(self, observation):
        if self.scenario == self.victim:
            self.misbehave()
        return super().act(observation)

    def describe(self) -> dict:
        return {"version": f"test-{self.name}", "training_time_s": 3600.0}


class FailingAgent(_OnScenario):
    name = "failing"

    def misbehave(self) -> None:
        raise RuntimeError("injected failure on scenario 02")


class SleepyAgent(_OnScenario):
    name = "sleepy"

    def misbehave(self) -> None:
        mark = os.environ.get("HYLEAR_SUMO_TEST_ASLEEP")  # a file that says the episode is under way
        if mark:
            open(mark, "w").close()
        time.sleep(60)


class SegfaultAgent(_OnScenario):
    name = "segfault"

    def misbehave(self) -> None:
        os.kill(os.getpid(), signal.SIGSEGV)


def _factory(cls):
    def make(path: str | None = None, **options):
        return cls(path=path or "lane", **options)

    return make


for _cls in (FailingAgent, SleepyAgent, SegfaultAgent):
    AGENTS.setdefault(_cls.name, (_factory(_cls), f"test-only: {_cls.__doc__ or _cls.name}"))
