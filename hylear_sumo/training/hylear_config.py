"""HyLEAR's own settings (the mix of planner and policy actions, the IS-DESPOT teacher), without torch or
numpy: the command line checks them before a training starts, and refuses a bad one at once
(tests/test_cli_imports.py); the loop is ``train_hylear.py``."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from hylear_sumo import config
from hylear_sumo.actions import N_ACTIONS
from hylear_sumo.learning.hyperparameters import HyperparameterError, Hyperparameters, Range

if TYPE_CHECKING:
    import numpy as np


@dataclass(frozen=True)
class MixSchedule(Hyperparameters):
    """Who drives during training: the planner's share β of the executed action's distribution."""

    KIND = "HyLEAR mix settings"
    RANGES = {
        "start": Range(0.0, 1.0),
        "floor": Range(0.0, 1.0),
        "anneal_steps": Range(1, config.MAX_TRAINING_COUNT),
        "planner_confidence": Range(1.0 / N_ACTIONS, 1.0),
    }

    start: float = 1.0
    """β at the first step (1: the planner's policy alone)."""
    floor: float = 0.1
    """β after the anneal (a small floor keeps the planner's caution in the data)."""
    anneal_steps: int = 200_000
    """Simulation steps over which β falls linearly from start to floor (about an hour of collection
    beside the learner on 2 cores; the value of the measured comparison in docs/learning.md)."""
    planner_confidence: float = 0.8
    """The planner's policy: this much on its action a_p, the rest shared by the other two."""

    def beta(self, env_steps: int) -> float:
        f = min(max(env_steps / self.anneal_steps, 0.0), 1.0)
        return self.start + (self.floor - self.start) * f

    def planner_policy(self, a_p: int) -> np.ndarray:
        import numpy as np  # here, not at the top: the command line checks these settings without numpy

        p = np.full(N_ACTIONS, (1.0 - self.planner_confidence) / (N_ACTIONS - 1))
        p[a_p] = self.planner_confidence
        return p

    def probabilities(self, a_p: int, pi: np.ndarray, env_steps: int) -> np.ndarray:
        import numpy as np

        b = self.beta(env_steps)
        p = b * self.planner_policy(a_p) + (1.0 - b) * np.asarray(pi, dtype=float)
        return p / p.sum()


ORIGINAL_MIX = MixSchedule(start=1.0, floor=1.0)


@dataclass(frozen=True)
class HyLEARConfig(Hyperparameters):
    """HyLEAR's own settings (NavSAC's are in :class:`NavSACConfig`, its imitation weight included)."""

    KIND = "HyLEAR settings"
    RANGES = {
        "brake_fraction": Range(0.0, 1.0, hi_open=True),
        "collectors": Range(1, config.MAX_COLLECTORS),
        "sync_every_updates": Range(1, config.MAX_TRAINING_COUNT),
        "max_update_backlog": Range(1, config.MAX_TRAINING_COUNT),
    }

    mix: MixSchedule = MixSchedule()
    """The planner's share of the executed action over training."""
    brake_fraction: float = 0.25
    """Least share of brake-labelled transitions in a batch (stratified sampling; 0 = uniform)."""
    collectors: int = 1
    """Collector processes (each runs SUMO, the hybrid planner and IS-DESPOT)."""
    sync_every_updates: int = config.COLLECTOR_SYNC_EVERY_UPDATES
    """Learner updates between two weight syncs to the collectors."""
    max_update_backlog: int = config.COLLECTOR_MAX_UPDATE_BACKLOG
    """Owed updates above which the learner takes no new episodes (the collectors wait for it to),
    so that the ratio of updates to decisions holds when the learner is the slower side."""
    despot_options: dict = field(default_factory=dict)
    """Options of the IS-DESPOT teacher (as for ``is-despot:...``); its decision period is NavSAC's."""

    def check_more(self) -> None:
        if not isinstance(self.mix, MixSchedule):
            raise HyperparameterError(f"HyLEARConfig: mix must be a MixSchedule, got {self.mix!r}")
        if not isinstance(self.despot_options, dict):
            raise HyperparameterError(f"HyLEARConfig: despot_options must be a mapping, got {self.despot_options!r}")
        from hylear_sumo.agents.options import OptionError, despot_schema

        try:  # the teacher's options as is-despot takes them; its period is NavSAC's
            despot_schema("lane").check("HyLEAR's IS-DESPOT teacher", self.despot_options)
        except OptionError as exc:
            raise HyperparameterError(str(exc)) from None

    @classmethod
    def from_dict(cls, data: dict) -> HyLEARConfig:
        if isinstance(data, dict) and isinstance(data.get("mix"), dict):
            data = {**data, "mix": MixSchedule.from_dict(data["mix"])}
        return super().from_dict(data)


DEFAULT_HYLEAR = HyLEARConfig()
