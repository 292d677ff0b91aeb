"""Pedestrian prediction (methods.md 1.3): the planner's predictors by name. ``kalman`` extrapolates the
constant-velocity tracks of :mod:`hylear_sumo.planning.tracking`; ``m2p3`` is the learned predictor of
:mod:`hylear_sumo.planning.m2p3`.
"""

from __future__ import annotations

import numpy as np

from hylear_sumo.planning.tracking import (  # noqa: F401 - the tracker's names, kept here for old imports
    ACCEL_NOISE,
    INITIAL_VELOCITY_SIGMA,
    INTENTION_SPREAD,
    INTENTIONS,
    MEASUREMENT_SIGMA,
    WALK_SPEED,
    PedestrianTracker,
    make_filter,
)
from hylear_sumo.sim.world import WorldState


class KalmanPredictor:
    """The planner's default predictor: the tracker's constant-velocity extrapolation."""

    name = "kalman"

    def __init__(self) -> None:
        self.tracker = PedestrianTracker()

    def reset(self) -> None:
        self.tracker.reset()

    def update(self, observation: WorldState) -> None:
        self.tracker.update(observation)

    def predict(self, horizon: float, dt: float) -> dict[str, np.ndarray]:
        return self.tracker.predict(horizon, dt)


def make_predictor(name: str):
    if name == "kalman":
        return KalmanPredictor()
    if name == "m2p3":
        from hylear_sumo.planning.m2p3 import M2P3Predictor

        return M2P3Predictor()
    raise ValueError(f"unknown predictor {name!r}: choose kalman or m2p3")
