"""Pedestrian tracking (methods.md 1.3): a constant-velocity Kalman filter per visible pedestrian
(filterpy) and an intention estimate; the predictors of ``planning.prediction`` and M2P3's baseline
build on it.

Only visible pedestrians are tracked: a pedestrian that drops out of sight loses its track and
starts a fresh one when seen again (the observation holds nothing else).

Intention over {crossing to the left, crossing to the right, walking along, standing}: the tracked
velocity is split into components along and across the ego's route at the pedestrian; each class
has a prototype velocity and the probabilities follow a Gaussian likelihood under the filter's
velocity covariance plus a fixed spread (``INTENTION_SPREAD``).
"""

from __future__ import annotations

import math

import numpy as np
from filterpy.kalman import KalmanFilter

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.sim.world import WorldState

INTENTIONS = ("cross_left", "cross_right", "along", "standing")
#: Prototype (along, right) velocities of the intentions (m/s): a typical walking speed.
WALK_SPEED = 1.2
INTENTION_SPREAD = 0.5  # m/s
#: Filter noise: measurement sigma (m), white-acceleration spectral density (m^2/s^3).
MEASUREMENT_SIGMA = 0.05
ACCEL_NOISE = 0.5
INITIAL_VELOCITY_SIGMA = 1.5  # m/s


def make_filter(x: float, y: float, dt: float = config.STEP_LENGTH) -> KalmanFilter:
    kf = KalmanFilter(dim_x=4, dim_z=2)
    kf.x = np.array([x, y, 0.0, 0.0])
    kf.F = np.array([[1, 0, dt, 0], [0, 1, 0, dt], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float)
    kf.H = np.array([[1, 0, 0, 0], [0, 1, 0, 0]], dtype=float)
    kf.R = np.eye(2) * MEASUREMENT_SIGMA**2
    q = ACCEL_NOISE
    q1 = np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]]) * q
    kf.Q = np.zeros((4, 4))
    kf.Q[np.ix_([0, 2], [0, 2])] = q1
    kf.Q[np.ix_([1, 3], [1, 3])] = q1
    kf.P = np.diag([MEASUREMENT_SIGMA**2, MEASUREMENT_SIGMA**2, INITIAL_VELOCITY_SIGMA**2, INITIAL_VELOCITY_SIGMA**2])
    return kf


class PedestrianTracker:
    """One Kalman filter per visible pedestrian, updated every step."""

    def __init__(self, dt: float = config.STEP_LENGTH) -> None:
        self.dt = dt
        self.filters: dict[str, KalmanFilter] = {}
        self.history: dict[str, list[tuple[float, float]]] = {}

    def reset(self) -> None:
        self.filters.clear()
        self.history.clear()

    def update(self, observation: WorldState) -> None:
        a = observation.actors
        seen = set()
        for i in np.flatnonzero(a.pedestrians & a.visible):
            pid = a.ids[i]
            x, y = float(a.xy[i, 0]), float(a.xy[i, 1])
            seen.add(pid)
            kf = self.filters.get(pid)
            if kf is None:
                self.filters[pid] = make_filter(x, y, self.dt)
                self.history[pid] = [(x, y)]
                continue
            kf.predict()
            kf.update(np.array([x, y]))
            self.history[pid].append((x, y))
        for pid in list(self.filters):
            if pid not in seen:
                del self.filters[pid]
                del self.history[pid]

    def state(self, pid: str) -> np.ndarray:
        return self.filters[pid].x.copy()

    def predict(self, horizon: float, dt: float) -> dict[str, np.ndarray]:
        """Constant-velocity predicted positions (n, 2) at dt, 2dt, ... horizon for every track."""
        t = np.arange(1, int(round(horizon / dt)) + 1) * dt
        out = {}
        for pid, kf in self.filters.items():
            x, y, vx, vy = kf.x
            out[pid] = np.column_stack([x + vx * t, y + vy * t])
        return out

    def intention(self, pid: str, route: Polyline) -> dict[str, float]:
        """Probabilities of the four intentions, from the velocity relative to the route's direction."""
        kf = self.filters[pid]
        x, y, vx, vy = kf.x
        s, _ = route.project(x, y)
        _, _, h = route.pose(s)
        c, sn = math.cos(h), math.sin(h)
        along = vx * c + vy * sn
        right = vx * sn - vy * c  # positive to the right of the route
        protos = {
            "cross_left": (0.0, -WALK_SPEED),
            "cross_right": (0.0, WALK_SPEED),
            "along": (WALK_SPEED, 0.0),
            "standing": (0.0, 0.0),
        }
        var = float(np.trace(kf.P[2:, 2:]) / 2.0) + INTENTION_SPREAD**2
        logs = {}
        for name, (pa, pr) in protos.items():
            d2 = (abs(along) - pa) ** 2 + (right - pr) ** 2  # walking along either way counts
            logs[name] = -d2 / (2.0 * var)
        m = max(logs.values())
        w = {k: math.exp(v - m) for k, v in logs.items()}
        z = sum(w.values())
        return {k: v / z for k, v in w.items()}
