"""The ego's motion: a kinematic bicycle model driven by a pure-pursuit path tracker."""

from __future__ import annotations

import math
from dataclasses import dataclass

from hylear_sumo import config
from hylear_sumo.geometry import Polyline


@dataclass
class EgoKinematics:
    """Pose of the footprint centre, speed; the wheelbase is centred in the footprint."""

    x: float
    y: float
    heading: float
    speed: float

    def step(self, accel: float, path: Polyline, dt: float = config.STEP_LENGTH) -> tuple[float, float]:
        """Advance one step with longitudinal ``accel`` along ``path``; returns (executed accel, steer).

        The speed is clamped to [0, limit]; the distance uses the mean of the old and new speed, so a
        constant deceleration covers exactly v^2 / 2a.
        """
        v0 = self.speed
        v1 = min(max(v0 + accel * dt, 0.0), config.SPEED_LIMIT)
        steer = pure_pursuit(self, path)
        dist = 0.5 * (v0 + v1) * dt
        half = config.WHEELBASE / 2.0
        c, s = math.cos(self.heading), math.sin(self.heading)
        rx, ry = self.x - half * c, self.y - half * s
        heading = self.heading + dist / config.WHEELBASE * math.tan(steer)
        mid = 0.5 * (self.heading + heading)
        rx += dist * math.cos(mid)
        ry += dist * math.sin(mid)
        self.heading = math.atan2(math.sin(heading), math.cos(heading))
        self.x = rx + half * math.cos(self.heading)
        self.y = ry + half * math.sin(self.heading)
        self.speed = v1
        return (v1 - v0) / dt, steer


def braking_distance(speed, reaction: float = config.STEP_LENGTH):
    """Metres to a standstill from ``speed`` (a float or an array) at the brake action's deceleration,
    after ``reaction`` s at ``speed`` (by default one step: a decision takes effect in the next step)."""
    return speed * speed / (2.0 * -config.BRAKE_ACCEL) + speed * reaction


def pure_pursuit(ego: EgoKinematics, path: Polyline) -> float:
    """Front-wheel angle that steers the rear axle toward a point on ``path`` a look-ahead away."""
    half = config.WHEELBASE / 2.0
    c, s = math.cos(ego.heading), math.sin(ego.heading)
    rx, ry = ego.x - half * c, ego.y - half * s
    lookahead = max(config.PURSUIT_LOOKAHEAD_MIN, config.PURSUIT_LOOKAHEAD_GAIN * ego.speed)
    s_rear, _ = path.project(rx, ry)
    tx, ty, _ = path.pose(s_rear + lookahead)
    dx, dy = tx - rx, ty - ry
    alpha = math.atan2(dy, dx) - ego.heading
    dist = math.hypot(dx, dy)
    steer = math.atan2(2.0 * config.WHEELBASE * math.sin(alpha), dist)
    return max(-config.MAX_STEER, min(config.MAX_STEER, steer))
