"""Particle belief over each tracked pedestrian's intention (methods.md sections 1.3 and 2).

Each pedestrian's belief is a weighted particle set with a fixed support: one particle per
(intention, speed) hypothesis. The intentions are the four goals of 1.3, relative to the road at the
pedestrian (the route's heading at its projection): crossing to the left, crossing to the right,
walking along (either way: two particle families), standing. Speeds run over a grid.

The update uses the real elapsed time: each environment step (0.05 s) the weights first mix toward the
prior at an intention-change hazard rate (``switch_rate`` per second), then take the likelihood of the
observed velocity under each hypothesis, tempered by ``dt / evidence_time`` so that evidence accrues
per second of observation, not per call (the original ran its 4 Hz model at 20 Hz). A pedestrian
that becomes visible late starts from the prior.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.sim.world import WorldState

INTENTIONS = ("cross_left", "cross_right", "along", "stand")
CROSS_LEFT, CROSS_RIGHT, ALONG, STAND = range(4)


@dataclass(frozen=True)
class BeliefParams:
    speeds: tuple[float, ...] = tuple(round(0.2 * i, 2) for i in range(1, 16))  # 0.2 ... 3.0 m/s
    prior: tuple[float, float, float, float] = (0.2, 0.2, 0.3, 0.3)  # cross left, right, along, stand
    switch_rate: float = 0.5  # 1/s, hazard of an intention change (keeps the belief recoverable)
    evidence_time: float = 0.25  # s of observation that count as one independent observation
    sigma_speed: float = 0.15  # m/s along a hypothesis's direction
    sigma_floor: float = 0.1  # m/s across it (and for standing), plus speed × heading noise
    heading_noise: float = 0.19  # rad


class _Hypotheses:
    """The fixed support: intention code, direction offset from the road heading, speed."""

    def __init__(self, params: BeliefParams) -> None:
        sp = np.array(params.speeds, dtype=float)
        n = len(sp)
        fam = [(CROSS_LEFT, math.pi / 2), (CROSS_RIGHT, -math.pi / 2), (ALONG, 0.0), (ALONG, math.pi)]
        self.intention = np.concatenate([np.full(n, code) for code, _ in fam] + [[STAND]]).astype(np.intp)
        self.offset = np.concatenate([np.full(n, off) for _, off in fam] + [[0.0]])
        self.speed = np.concatenate([sp] * len(fam) + [[0.0]])
        prior_i = np.array(params.prior, dtype=float)
        prior_i = prior_i / prior_i.sum()
        counts = np.array([n, n, 2 * n, 1], dtype=float)
        self.prior = prior_i[self.intention] / counts[self.intention]
        self.sigma_par = np.where(self.speed > 0, params.sigma_speed, params.sigma_floor)
        self.sigma_perp = params.sigma_floor + self.speed * params.heading_noise

    def __len__(self) -> int:
        return len(self.speed)


class PedestrianBelief:
    """One pedestrian's particle weights; ``road_heading`` is refreshed at every update."""

    def __init__(self, hyps: _Hypotheses, params: BeliefParams) -> None:
        self.h = hyps
        self.params = params
        self.weights = hyps.prior.copy()
        self.road_heading = 0.0
        self.updates = 0

    def directions(self) -> np.ndarray:
        """World walking direction of every particle."""
        return self.road_heading + self.h.offset

    def update(self, velocity: np.ndarray, road_heading: float, dt: float) -> None:
        h, p = self.h, self.params
        self.road_heading = float(road_heading)
        eps = 1.0 - math.exp(-p.switch_rate * dt)
        w = (1.0 - eps) * self.weights + eps * h.prior
        d = self.directions()
        ux, uy = np.cos(d), np.sin(d)
        vx, vy = float(velocity[0]), float(velocity[1])
        par = vx * ux + vy * uy - h.speed
        perp = vy * ux - vx * uy
        loglik = -0.5 * ((par / h.sigma_par) ** 2 + (perp / h.sigma_perp) ** 2) - np.log(h.sigma_par * h.sigma_perp)
        logw = np.log(np.maximum(w, 1e-300)) + (dt / p.evidence_time) * loglik
        logw -= logw.max()
        w = np.exp(logw)
        self.weights = w / w.sum()
        self.updates += 1

    def intention_probs(self) -> np.ndarray:
        """Probability of each of INTENTIONS."""
        return np.bincount(self.h.intention, weights=self.weights, minlength=len(INTENTIONS))

    def p_crossing(self) -> float:
        probs = self.intention_probs()
        return float(probs[CROSS_LEFT] + probs[CROSS_RIGHT])


class BeliefTracker:
    """Beliefs per pedestrian id, updated each environment step from what the ego sees.

    Pedestrians out of sight keep their belief (it is not updated) and are not planned for.
    """

    def __init__(self, params: BeliefParams | None = None) -> None:
        self.params = params or BeliefParams()
        self.hyps = _Hypotheses(self.params)
        self.beliefs: dict[str, PedestrianBelief] = {}

    def reset(self) -> None:
        self.beliefs = {}

    def update(self, observation: WorldState, road: Polyline, dt: float = config.STEP_LENGTH) -> list[str]:
        """Update every visible pedestrian; returns their ids in observation order."""
        a = observation.actors
        seen = []
        for i in np.flatnonzero(a.pedestrians & a.visible):  # over visible pedestrians (a handful)
            pid = a.ids[i]
            belief = self.beliefs.get(pid)
            if belief is None:
                belief = self.beliefs[pid] = PedestrianBelief(self.hyps, self.params)
            s, _ = road.project(float(a.xy[i, 0]), float(a.xy[i, 1]))
            _, _, heading = road.pose(s)
            belief.update(a.velocity[i], heading, dt)
            seen.append(pid)
        return seen
