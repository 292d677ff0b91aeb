"""The hybrid planner's core (methods.md 1): cost maps -> one hybrid A* search per variant -> risk ->
rulebook. A search that finds nothing marks its candidate blocked; when every candidate is blocked
the result chooses none (``chosen = -1``) and names a hold point. The planner never raises for an
unreachable goal.

Its two helpers have their own modules: yielding to moving traffic (:mod:`hylear_sumo.planning.yielding`)
and joining a search's path back to the lane (:mod:`hylear_sumo.planning.rejoin`); the path sources
``astar`` and ``hybrid`` built on it are :mod:`hylear_sumo.planning.sources`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.costmap import (
    FP_OTHER_ROAD,
    FP_SIDEWALK,
    HALF_WIDTH,
    CostMaps,
    MapScratch,
    Obstacle,
    observed_obstacles,
    static_layer,
)
from hylear_sumo.planning.hybrid_astar import Goal, search
from hylear_sumo.planning.prediction import make_predictor
from hylear_sumo.planning.rejoin import LaneRejoin
from hylear_sumo.planning.rulebook import PED_CROSS_KEY, PEDESTRIAN_RULE, PathInfo, Rulebook
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.planning.yielding import YIELD, TrafficYield
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import WorldState

SPATIAL = "spatial fallback"
SPATIAL_WHY = "no path free in space-time and no safe place to wait: spatially free paths"


@dataclass
class Candidate:
    variant: str
    path: Polyline | None  # None when blocked
    info: PathInfo
    goal_s: float = 0.0  # route arc of the local goal
    search_ms: float = 0.0
    expansions: int = 0
    shortcut: bool = False


@dataclass
class PlanResult:
    candidates: list[Candidate]
    chosen: int  # -1 when all blocked
    rule: str
    explanation: str
    obstacles: list[Obstacle] = field(default_factory=list)
    stop_s: float | None = None  # the hold point (route arc) of a yield


class HybridPlanner:
    """Plans on an observation: ``variants`` cost maps, one search each, risk and (for k > 1) rules."""

    def __init__(
        self,
        variants: tuple[str, ...] = ("normal", "relaxed", "predicted"),
        cfg: PlannerConfig = DEFAULT,
        rulebook: Rulebook | None = None,
    ) -> None:
        self.variants = variants
        self.cfg = cfg
        self.rulebook = rulebook or Rulebook(acceptable_risk=cfg.risk_acceptable)
        self.predictor = make_predictor(cfg.predictor)
        self.yielding = TrafficYield(self)
        self._shortcuts: dict[tuple[float, float], tuple[Polyline, PathInfo]] = {}
        self._scratch: MapScratch | None = None  # the plans' cost maps, written in place (one plan at a time)

    def reset(self, context: EpisodeContext) -> None:
        spec = context.scenario.ego
        lane_ids = tuple(context.network.route_lanes(spec.edges, spec.lane_index))
        self.layer = static_layer(context.network, lane_ids, self.cfg)
        if self._scratch is None or self._scratch.layer is not self.layer:
            self._scratch = MapScratch(self.layer)
        self.route = context.route
        self.goal_s = context.goal_s
        self.predictor.reset()
        self.yielding.reset()
        self.rejoin = LaneRejoin(self.route, self.layer, self.cfg, self.goal_s)
        self._shortcuts = {}

    def observe(self, observation: WorldState) -> None:
        """Feed the step's observation to the predictor (every step, planned or not)."""
        self.predictor.update(observation)

    def predictions(self) -> dict:
        if "predicted" not in self.variants:
            return {}
        return self.predictor.predict(self.cfg.prediction_horizon, self.cfg.prediction_dt)

    # --- one plan ---------------------------------------------------------------------------------------
    def plan(self, observation: WorldState) -> PlanResult:
        self._shortcuts = {}  # this call's lane paths (``candidate``)
        try:
            return self._plan(observation)
        finally:
            self._shortcuts = {}

    def _plan(self, observation: WorldState) -> PlanResult:
        cfg = self.cfg
        preds = self.predictions()
        obstacles = observed_obstacles(observation, preds, cfg)
        maps = CostMaps(self.layer, obstacles, self._scratch)
        maps.add_moving(observation, cfg)
        objects = self.risk_objects(observation, preds)
        stop_s = self.yielding.still_waiting(observation, maps)
        if stop_s is not None:
            return PlanResult(
                [],
                -1,
                YIELD,
                f"still waiting: the path without moving traffic is closed in space-time; hold at s={stop_s:.1f}",
                maps.obstacles,
                stop_s,
            )
        cands: list[Candidate] = []
        for v in self.variants:
            if maps.same_as_normal.get(v) and cands and cands[0].variant == "normal":
                c0 = cands[0]  # same map, same search: reuse it
                cands.append(Candidate(v, c0.path, replace(c0.info, name=v), c0.goal_s, 0.0, 0, c0.shortcut))
                continue
            cands.append(self.candidate(v, maps[v], observation, objects, maps.occupancy))
            if len(cands) == 1 and maps.occupancy is not None and cfg.yield_to_moving:
                stop_s = self.yielding.hold(cands[0].info, maps, observation, objects)
                if stop_s is not None:
                    c = cands[0]
                    why = "blocked" if c.info.blocked else f"{c.info.sidewalk_m:.0f} m on the sidewalk"
                    text = (
                        f"moving traffic leaves the normal path {why}, the road is free without it: hold in "
                        f"the lane at s={stop_s:.1f} and yield"
                    )
                    return PlanResult(cands, -1, YIELD, text, obstacles, stop_s)
        crossing = None
        if len(cands) == 1:
            c = cands[0]
            result = PlanResult(cands, -1 if c.info.blocked else 0, "single path", c.variant, obstacles)
        else:
            crossing = self.crossing_walks(observation, preds)
            cands = self._mark_crossing(cands, observation, crossing)
            sel = self.rulebook.select([c.info for c in cands])
            result = PlanResult(cands, sel.index, sel.rule, sel.explanation, obstacles)
            if sel.index < 0 and sel.rule == PEDESTRIAN_RULE:
                return self._lane_result(cands, maps, observation, objects, sel.explanation, obstacles)
        if maps.occupancy is None:
            return result
        if result.chosen < 0:
            # every path is closed in space-time and the ego may not wait where it is (moving traffic
            # sweeps its lane, or it has left the lane): the best spatially free path, the speed rule
            # times it
            spatial = [self.candidate(v, maps[v], observation, objects, None) for v in self._spatial_variants(maps)]
            if len(spatial) == 1:
                if not spatial[0].info.blocked:
                    return PlanResult(spatial, 0, SPATIAL, f"{SPATIAL_WHY} | {spatial[0].variant}", obstacles)
            else:
                spatial = self._mark_crossing(spatial, observation, crossing)
                sel2 = self.rulebook.select([c.info for c in spatial])
                if sel2.index >= 0:
                    return PlanResult(spatial, sel2.index, sel2.rule, f"{SPATIAL_WHY} | {sel2.explanation}", obstacles)
        return result

    # --- R0: do not cross a pedestrian's path where the lane would not (issue 15) ----------------------
    def crossing_walks(self, observation: WorldState, preds: dict) -> list[tuple[np.ndarray, np.ndarray]]:
        """Each visible walking pedestrian's predicted walk over ``ped_cross_horizon``: (points (n, 2), metres
        each point stands for). The predictor's track from the current position, extended beyond its end
        at its last velocity."""
        cfg = self.cfg
        a = observation.actors
        out = []
        dt = cfg.prediction_dt
        n = int(round(cfg.ped_cross_horizon / dt))
        for i in np.flatnonzero(a.pedestrians & a.visible):  # visible pedestrians (a handful)
            track = preds.get(a.ids[i])
            if track is None or len(track) < 2:
                continue
            track = np.asarray(track, dtype=float)
            vel = (track[-1] - track[-2]) / dt
            speed = float(np.hypot(*vel))
            if speed < cfg.ped_cross_min_speed:
                continue
            extra = track[-1] + vel * (np.arange(1, max(n - len(track), 0) + 1) * dt)[:, None]
            pts = np.vstack([a.xy[i][None, :], track, extra])[: n + 1]
            step = np.hypot(*np.diff(pts, axis=0).T)
            out.append((pts, np.concatenate([[0.0], step])))
        return out

    def _corridor(self, path: Polyline, s0: float, s1: float) -> np.ndarray:
        s = np.arange(s0, max(s1, s0 + self.cfg.sample_spacing), self.cfg.sample_spacing)
        x, y, _ = path.poses(s)
        return np.column_stack([x, y])

    def _inside(self, corridor: np.ndarray, pts: np.ndarray) -> np.ndarray:
        r = config.PEDESTRIAN_RADIUS + HALF_WIDTH + self.cfg.margin_pedestrian
        d2 = (pts[:, None, 0] - corridor[None, :, 0]) ** 2 + (pts[:, None, 1] - corridor[None, :, 1]) ** 2
        return d2.min(axis=1) <= r * r

    def pedestrian_crossing(
        self, path: Polyline, observation: WorldState, goal_s: float, walks: list[tuple[np.ndarray, np.ndarray]]
    ) -> float:
        """R0's measurement on ``path``: metres of the pedestrians' predicted walks inside its corridor (ahead
        of the ego, to the local goal) but outside the lane's corridor over the same stretch."""
        if not walks:
            return 0.0
        e = observation.ego
        s0, _ = path.project(e.x, e.y)
        gx, gy, _ = self.route.pose(goal_s)
        s1, _ = path.project(gx, gy)
        here = self._corridor(path, s0, s1)
        s_ego, _ = self.route.project(e.x, e.y)
        lane = self._corridor(self.route, s_ego, goal_s)
        total = 0.0
        for pts, step in walks:
            total += float(np.sum(step[self._inside(here, pts) & ~self._inside(lane, pts)]))
        return total

    def _mark_crossing(self, cands: list[Candidate], observation: WorldState, walks) -> list[Candidate]:
        if not walks:
            return cands
        out = []
        for c in cands:
            if c.path is not None:
                m = self.pedestrian_crossing(c.path, observation, c.goal_s, walks)
                c = replace(c, info=replace(c.info, extra={**c.info.extra, PED_CROSS_KEY: m}))
            out.append(c)
        return out

    def _lane_result(
        self,
        cands: list[Candidate],
        maps: CostMaps,
        observation: WorldState,
        objects: np.ndarray,
        why: str,
        obstacles: list[Obstacle],
    ) -> PlanResult:
        """Every free candidate crosses a pedestrian's path where the lane would not: the lane is the path,
        or, when the lane itself is blocked (the pedestrian is in it), a hold on the lane before it."""
        e = observation.ego
        s_ego, _ = self.route.project(e.x, e.y)
        goal_s = self.local_goal(s_ego, maps["normal"])
        s = np.arange(s_ego, goal_s + 1e-9, self.cfg.sample_spacing)
        x, y, _ = self.route.poses(s)
        idx = self.layer.flat_index(x, y)
        free = bool(np.all(idx >= 0) and np.all(np.isfinite(maps["normal"][np.maximum(idx, 0)])))
        if free:
            info = self.path_info("lane", self.route, observation, objects, goal_s)
            lane = Candidate("lane", self.route, info, goal_s)
            return PlanResult([*cands, lane], len(cands), PEDESTRIAN_RULE, f"{why}: the lane", obstacles)
        stop_s = self.hold_point(observation)
        return PlanResult(
            cands, -1, PEDESTRIAN_RULE, f"{why}: the lane is blocked, hold at s={stop_s:.1f}", obstacles, stop_s
        )

    def _spatial_variants(self, maps: CostMaps) -> list[str]:
        return [v for v in self.variants if not (v == "predicted" and maps.same_as_normal.get(v))]

    def risk_objects(self, observation: WorldState, preds: dict) -> np.ndarray:
        """The risk field's objects (x, y, cost): the static ones near the ego (``risk_kernel.near_rows``),
        then the dynamic ones; the same rows in the same order as :meth:`risk_objects_reference`."""
        e = observation.ego
        r = self.cfg.t_la * 13.89 + 10.0
        near = riskmod.risk_kernel.near_rows(self.layer.risk_points, float(e.x), float(e.y), r)
        return np.vstack([near, riskmod.dynamic_objects(observation.actors, preds, self.cfg)])

    def risk_objects_reference(self, observation: WorldState, preds: dict) -> np.ndarray:
        """:meth:`risk_objects` in numpy."""
        e = observation.ego
        pts = self.layer.risk_points
        r = self.cfg.t_la * 13.89 + 10.0
        near = (np.abs(pts[:, 0] - e.x) <= r) & (np.abs(pts[:, 1] - e.y) <= r)
        return np.vstack([pts[near], riskmod.dynamic_objects_reference(observation.actors, preds, self.cfg)])

    def local_goal(self, s_ego: float, cost: np.ndarray) -> float:
        cfg = self.cfg
        end = self.goal_s
        if end - s_ego <= cfg.local_goal_max:
            return end
        ahead = cfg.local_goal_ahead
        trial = [s_ego + ahead + d for d in np.arange(0.0, cfg.local_goal_max - ahead + 1e-9, 2.0)]
        trial += [s_ego + ahead - d for d in np.arange(2.0, ahead - cfg.local_goal_min + 1e-9, 2.0)]
        for s in trial:
            x, y, _ = self.route.pose(s)
            idx = int(self.layer.flat_index(x, y))
            if idx >= 0 and math.isfinite(cost[idx]):
                return s
        return s_ego + cfg.local_goal_ahead

    def _lane_is_free(self, s0: float, s1: float, cost: np.ndarray) -> bool:
        s = np.arange(s0, s1 + 1e-9, self.cfg.sample_spacing)
        x, y, _ = self.route.poses(s)
        idx = self.layer.flat_index(x, y)
        return bool(np.all(idx >= 0) and np.all(cost[np.maximum(idx, 0)] <= self.cfg.cost_ego_lane))

    def hold_point(self, observation: WorldState, standing_only: bool = False) -> float:
        """Route arc where the ego should hold when every path is blocked: ``hold_gap`` before the first
        cell of its lane blocked by a vehicle, and its front ``hold_gap_pedestrian`` before the disc of a
        visible pedestrian in its lane, whichever comes first (the goal when nothing blocks it). With
        ``standing_only``: standing vehicles only, no pedestrians."""
        e = observation.ego
        a = observation.actors
        g = HALF_WIDTH + self.cfg.margin_vehicle
        s = np.arange(e.s, min(e.s + self.cfg.local_goal_max, self.goal_s), 0.5)
        x, y, _ = self.route.poses(s)
        first = self.goal_s
        for i in range(len(a)):
            if a.kind[i] != 1 or (standing_only and math.hypot(*a.velocity[i]) > 0.1):
                continue
            c, sn = math.cos(a.heading[i]), math.sin(a.heading[i])
            fx = (x - a.xy[i, 0]) * c + (y - a.xy[i, 1]) * sn
            fy = -(x - a.xy[i, 0]) * sn + (y - a.xy[i, 1]) * c
            hit = np.flatnonzero((np.abs(fx) <= a.length[i] / 2 + g) & (np.abs(fy) <= a.width[i] / 2 + g))
            if hit.size:
                first = min(first, float(s[hit[0]]))
        hold = max(first - self.cfg.hold_gap, e.s) if first < self.goal_s else self.goal_s
        if standing_only:
            return hold
        # visible pedestrians in the lane ahead: the ego's front ``hold_gap_pedestrian`` before the disc
        lane_half = HALF_WIDTH + config.PEDESTRIAN_RADIUS + self.cfg.margin_pedestrian
        for i in np.flatnonzero(a.pedestrians & a.visible):  # visible pedestrians (a handful)
            sp, lat = self.route.project(float(a.xy[i, 0]), float(a.xy[i, 1]))
            if abs(lat) > lane_half or sp <= e.s or sp >= self.goal_s + config.GOAL_TOLERANCE:
                continue
            gap = config.PEDESTRIAN_RADIUS + config.EGO_LENGTH / 2.0 + self.cfg.hold_gap_pedestrian
            hold = min(hold, max(sp - gap, e.s))
        return hold

    def candidate(
        self, variant: str, cost: np.ndarray, obs: WorldState, objects: np.ndarray, occupancy=None
    ) -> Candidate:
        cfg = self.cfg
        e = obs.ego
        t0 = time.perf_counter()
        s_ego, lat = self.route.project(e.x, e.y)
        goal_s = self.local_goal(s_ego, cost)
        gx, gy, gh = self.route.pose(goal_s)
        _, _, rh = self.route.pose(s_ego)
        dh = abs((e.heading - rh + math.pi) % (2 * math.pi) - math.pi)
        shortcut = False
        expansions = 0
        if abs(lat) <= cfg.shortcut_lateral and dh <= cfg.shortcut_heading and self._lane_is_free(s_ego, goal_s, cost):
            # the lane to the same local goal is the same path with the same measurements, whichever
            # variant's map found it free: measured once per planning call
            known = self._shortcuts.get((s_ego, goal_s))
            if known is not None:
                path, info = known
                ms = (time.perf_counter() - t0) * 1e3
                return Candidate(variant, path, replace(info, name=variant), goal_s, ms, 0, True)
            path = self.route.sub(s_ego, goal_s + cfg.path_extension)
            shortcut = True
            found = True
        else:
            goal = Goal(gx, gy, gh, cfg.goal_lateral_tolerance, cfg.goal_heading_tolerance, goal_s >= self.goal_s)
            res = search(
                cost,
                self.layer.shape,
                self.layer.origin,
                self.layer.resolution,
                (e.x, e.y, e.heading),
                goal,
                e.speed,
                cfg,
                occupancy,
            )
            expansions = res.expansions
            found = res.found
            path = None
            if found:
                path = self.rejoin.join(res.points, cost, occupancy, e.speed, goal_s)
        ms = (time.perf_counter() - t0) * 1e3
        if not found:
            info = PathInfo(variant, True, 1.0, math.inf, math.inf, math.inf)
            return Candidate(variant, None, info, goal_s, ms, expansions, shortcut)
        info = self.path_info(variant, path, obs, objects, goal_s)
        if shortcut:
            self._shortcuts[(s_ego, goal_s)] = (path, info)
        return Candidate(variant, path, info, goal_s, (time.perf_counter() - t0) * 1e3, expansions, shortcut)

    def path_info(self, variant: str, path: Polyline, obs: WorldState, objects: np.ndarray, goal_s: float) -> PathInfo:
        """The rules' measurements on ``path`` up to the local goal, and its risk."""
        e = obs.ego
        s0, _ = path.project(e.x, e.y)
        gx, gy, _ = self.route.pose(goal_s)
        s1, _ = path.project(gx, gy)
        spacing = self.cfg.sample_spacing
        s = np.arange(s0, max(s1, s0 + spacing), spacing)
        x, y, _ = path.poses(s)
        fc = self.layer.footprint_class_at(x, y)
        sidewalk = float(np.count_nonzero(fc == FP_SIDEWALK) * spacing)
        outside = float(np.count_nonzero(fc >= FP_OTHER_ROAD) * spacing)
        r = riskmod.path_risk(path, s0, e.speed, objects, self.cfg)
        return PathInfo(variant, False, r, sidewalk, outside, float(s1 - s0))
