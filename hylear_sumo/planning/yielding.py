"""Yielding to moving traffic (methods.md 1, docs/planner.md): when moving traffic leaves the normal path
blocked or only a sidewalk path, and the road would be free without it, the ego holds in its lane short
of the block and lets the traffic pass, where no moving vehicle will sweep the lane.
"""

from __future__ import annotations

import math

import numpy as np

from hylear_sumo import config
from hylear_sumo.planning.costmap import CostMaps
from hylear_sumo.planning.hybrid_astar import path_closed
from hylear_sumo.planning.rulebook import PathInfo
from hylear_sumo.sim.ego import braking_distance
from hylear_sumo.sim.world import WorldState

YIELD = "yield to moving traffic"
YIELD_TOLERANCE = 0.5  # m of sidewalk, R1's tolerance


class TrafficYield:
    """The yield decisions of one :class:`~hylear_sumo.planning.planner.HybridPlanner` (its searches, its
    raster, its route), with the cache of the last wait: the verdict "free without traffic" per ego cell
    and standing obstacles, and where the ego waits."""

    def __init__(self, planner) -> None:
        self.planner = planner
        self.reset()

    def reset(self) -> None:
        self.alone_cache: dict = {}
        self.waiting: tuple | None = None  # (cache key, hold point) of the last plan's yield

    def hold(self, normal: PathInfo, maps: CostMaps, observation: WorldState, objects: np.ndarray) -> float | None:
        """The hold point when the ego should let moving traffic pass, else None.

        Moving traffic leaves the normal map blocked or only a sidewalk path (the other variants have at
        least as much sidewalk), the road without moving vehicles has a path with less sidewalk (R1
        prefers waiting for it), and the ego can wait in its lane where no moving vehicle will come
        (``yield_point``). The verdict "free without traffic" is cached per standing obstacles and
        ego cell while the ego waits (that search is what a yield costs)."""
        if not (normal.blocked or normal.sidewalk_m > 0.0):
            return None
        stop_s = self.yield_point(observation, maps.occupancy)
        if stop_s is None:
            return None
        key = wait_key(observation, maps)
        sidewalk = self.alone_cache.get(key)
        if sidewalk is None:
            alone = self.planner.candidate("normal", maps.without_moving(), observation, objects, None)
            sidewalk = math.inf if alone.info.blocked else alone.info.sidewalk_m
            self.alone_cache = {key: (sidewalk, alone.path)}
        else:
            sidewalk = sidewalk[0]
        if math.isinf(sidewalk) or (not normal.blocked and sidewalk + YIELD_TOLERANCE >= normal.sidewalk_m):
            return None
        self.waiting = (key, stop_s)
        return stop_s

    def still_waiting(self, observation: WorldState, maps: CostMaps) -> float | None:
        """A cheap re-plan while the ego waits where it waited last plan: the yield stands as long as the
        path it waits for (the normal path without moving traffic) is still closed in space-time and the
        place is still a safe one (``yield_point``); the searches run again once it opens."""
        if self.waiting is None or maps.occupancy is None:
            return None
        key, _ = self.waiting
        self.waiting = None
        e = observation.ego
        now = wait_key(observation, maps)
        cached = self.alone_cache.get(key)
        if now != key or cached is None or cached[1] is None:
            return None
        path = cached[1]
        s0, _ = path.project(e.x, e.y)
        arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path.points, axis=0).T))])
        pts = path.points[np.searchsorted(arc, s0) :]
        layer = self.planner.layer
        if not path_closed(pts, maps.occupancy, layer.shape, layer.origin, layer.resolution, e.speed, self.planner.cfg):
            return None
        stop_s = self.yield_point(observation, maps.occupancy)
        if stop_s is None:
            return None
        self.waiting = (key, stop_s)
        return stop_s

    def yield_point(self, observation: WorldState, occupancy) -> float | None:
        """Where the ego should hold to let moving traffic pass, or None when it may not: the hold point
        (``hold_gap`` before the first standing vehicle on its lane) when the ego is still in its lane,
        can stop there, and no moving vehicle will cover the lane from the ego to it (the space-time
        occupancy, ``moving_horizon``): waiting in a wrong-way car's path (11) is no wait."""
        cfg = self.planner.cfg
        e = observation.ego
        s_ego, lat = self.planner.route.project(e.x, e.y)
        if abs(lat) > cfg.yield_max_lateral:
            return None  # committed: the ego has left its lane (an overtake under way)
        stop_s = self.planner.hold_point(observation, standing_only=True)
        if stop_s >= self.planner.goal_s:
            return None
        if stop_s < s_ego + braking_distance(e.speed) - cfg.yield_braking_slack:
            return None  # too late to stop short of the block: go on (committed)
        half = config.EGO_LENGTH / 2.0
        s = np.arange(s_ego - half, stop_s + half + 1e-9, cfg.sample_spacing)
        x, y, _ = self.planner.route.poses(s)
        idx = self.planner.layer.flat_index(x, y)
        t_in = occupancy[0][np.maximum(idx, 0)]
        if np.any((idx >= 0) & np.isfinite(t_in)):
            return None
        return stop_s


def wait_key(observation: WorldState, maps: CostMaps) -> tuple:
    """Where the ego waits (1 m, 5 degree cells) and the standing vehicles: the yield cache's key."""
    e = observation.ego
    standing = tuple((round(o.x, 1), round(o.y, 1)) for o in maps.obstacles if o.kind == "vehicle" and not o.moving)
    return round(e.x), round(e.y), round(e.heading / math.radians(5.0)), standing
