"""The hybrid planner (methods.md 1): cost maps -> one hybrid A* search per variant -> risk -> rulebook,
and the two path sources built on it: ``astar`` (one path on the normal map, for the "-p"
baselines) and ``hybrid`` (three paths, their risk and the rulebook's choice, for HyLEAR).

A source replans every ``replan_period`` seconds, and at once when a new obstacle is observed or the
current path becomes blocked; between plans it keeps the path and refreshes its risk every step
(the trace's ``risk``). A search that finds nothing marks its candidate blocked; when every
candidate is blocked the plan is ``blocked=True`` and the ego keeps its lane centre line (the
agent's speed rule then stops it short of what blocks it). The planner never raises for an
unreachable goal.

Trace keys in ``PathPlan.info`` (also ``Decision.info``): ``risk``, ``rule``, ``blocked``,
``path_variant``, ``replanned``, ``explanation``, ``candidates`` (per candidate: variant, blocked,
risk, violations, and ``points``, a list of [x, y] every 2 m for drawing), ``plan_ms``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from hylear_sumo.agents.base import EpisodeContext
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.costmap import FP_OTHER_ROAD, FP_SIDEWALK, CostMaps, Obstacle, observed_obstacles, static_layer
from hylear_sumo.planning.hybrid_astar import Goal, search
from hylear_sumo.planning.paths import PathPlan
from hylear_sumo.planning.prediction import make_predictor
from hylear_sumo.planning.rulebook import PathInfo, Rulebook
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.sim.geometry import Polyline
from hylear_sumo.sim.world import WorldState


YIELD = "yield to moving traffic"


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


class HybridPlanner:
    """Plans on an observation: ``variants`` cost maps, one search each, risk and (for k > 1) rules."""

    def __init__(self, variants: tuple[str, ...] = ("normal", "relaxed", "predicted"), cfg: PlannerConfig = DEFAULT,
                 rulebook: Rulebook | None = None) -> None:  # fmt: skip
        self.variants = variants
        self.cfg = cfg
        self.rulebook = rulebook or Rulebook(acceptable_risk=cfg.risk_acceptable)
        self.predictor = make_predictor(cfg.predictor)

    def reset(self, context: EpisodeContext) -> None:
        spec = context.scenario.ego
        lane_ids = tuple(context.network.route_lanes(spec.edges, spec.lane_index))
        self.layer = static_layer(context.network, lane_ids, self.cfg)
        self.route = context.route
        self.goal_s = context.goal_s
        self.predictor.reset()

    def observe(self, observation: WorldState) -> None:
        """Feed the step's observation to the predictor (every step, planned or not)."""
        self.predictor.update(observation)

    def predictions(self) -> dict:
        if "predicted" not in self.variants:
            return {}
        return self.predictor.predict(self.cfg.prediction_horizon, self.cfg.prediction_dt)

    # --- one plan ---------------------------------------------------------------------------------------
    def plan(self, observation: WorldState) -> PlanResult:
        cfg = self.cfg
        preds = self.predictions()
        obstacles = observed_obstacles(observation, preds, cfg)
        maps = CostMaps(self.layer, obstacles)
        maps.add_moving(observation, cfg)
        objects = self.risk_objects(observation, preds)
        cands = []
        for v in self.variants:
            if maps.same_as_normal.get(v) and cands and cands[0].variant == "normal":
                c0 = cands[0]  # same map, same search: reuse it
                cands.append(Candidate(v, c0.path, replace(c0.info, name=v), c0.goal_s, 0.0, 0, c0.shortcut))
                continue
            cands.append(self._candidate(v, maps[v], observation, objects, maps.occupancy))
        if cfg.yield_to_moving and cands[0].info.blocked and maps.occupancy is not None:
            # the normal map is blocked only by moving traffic when it is free without it: yield (hold
            # on the lane) rather than take the sidewalk or a gap that traffic will close
            alone = self._candidate("normal", maps["normal"], observation, objects, None)
            if not alone.info.blocked:
                return PlanResult(cands, -1, YIELD, "normal path blocked by moving traffic: hold and yield", obstacles)
        if len(cands) == 1:
            c = cands[0]
            return PlanResult(cands, -1 if c.info.blocked else 0, "single path", c.variant, obstacles)
        sel = self.rulebook.select([c.info for c in cands])
        return PlanResult(cands, sel.index, sel.rule, sel.explanation, obstacles)

    def risk_objects(self, observation: WorldState, preds: dict) -> np.ndarray:
        e = observation.ego
        pts = self.layer.risk_points
        r = self.cfg.t_la * 13.89 + 10.0
        near = (np.abs(pts[:, 0] - e.x) <= r) & (np.abs(pts[:, 1] - e.y) <= r)
        return np.vstack([pts[near], riskmod.dynamic_objects(observation.actors, preds, self.cfg)])

    def local_goal(self, s_ego: float, cost: np.ndarray) -> float:
        cfg = self.cfg
        end = self.goal_s
        if end - s_ego <= cfg.local_goal_max:
            return end
        trial = [s_ego + cfg.local_goal_ahead + d for d in np.arange(0.0, cfg.local_goal_max - cfg.local_goal_ahead + 1e-9, 2.0)]
        trial += [s_ego + cfg.local_goal_ahead - d for d in np.arange(2.0, cfg.local_goal_ahead - cfg.local_goal_min + 1e-9, 2.0)]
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

    def hold_point(self, observation: WorldState) -> float:
        """Route arc where the ego should hold when every path is blocked: ``hold_gap`` before the first
        cell of its lane blocked by a standing obstacle (the goal when nothing blocks it)."""
        e = observation.ego
        static = [o for o in observed_obstacles(observation, None, self.cfg) if o.kind == "vehicle"]
        s = np.arange(e.s, min(e.s + self.cfg.local_goal_max, self.goal_s), 0.5)
        x, y, _ = self.route.poses(s)
        first = self.goal_s
        for o in static:
            c, sn = math.cos(o.heading), math.sin(o.heading)
            fx = (x - o.x) * c + (y - o.y) * sn
            fy = -(x - o.x) * sn + (y - o.y) * c
            hit = np.flatnonzero((np.abs(fx) <= o.half_length) & (np.abs(fy) <= o.half_width))
            if hit.size:
                first = min(first, float(s[hit[0]]))
        return max(first - self.cfg.hold_gap, e.s) if first < self.goal_s else self.goal_s

    def _candidate(self, variant: str, cost: np.ndarray, obs: WorldState, objects: np.ndarray, occupancy=None) -> Candidate:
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
            path = self.route.sub(s_ego, goal_s + cfg.path_extension)
            shortcut = True
            found = True
        else:
            res = search(cost, self.layer.shape, self.layer.origin, self.layer.resolution, (e.x, e.y, e.heading),
                         Goal(gx, gy, gh, cfg.goal_lateral_tolerance, cfg.goal_heading_tolerance), e.speed, cfg,
                         occupancy)  # fmt: skip
            expansions = res.expansions
            found = res.found
            path = None
            if found:
                s_end, _ = self.route.project(*res.points[-1])
                tail = self.route.sub(s_end + cfg.join_gap, max(goal_s, s_end) + cfg.path_extension).points
                path = Polyline(np.vstack([res.points, tail]))
        ms = (time.perf_counter() - t0) * 1e3
        if not found:
            info = PathInfo(variant, True, 1.0, math.inf, math.inf, math.inf)
            return Candidate(variant, None, info, goal_s, ms, expansions, shortcut)
        info = self.path_info(variant, path, obs, objects, goal_s)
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


def _points_for_trace(path: Polyline | None, spacing: float = 2.0) -> list[list[float]] | None:
    if path is None:
        return None
    s = np.arange(0.0, path.length, spacing)
    x, y, _ = path.poses(s)
    return np.round(np.column_stack([x, y]), 2).tolist()


class PlannerPath:
    """A path source on the hybrid planner: replans on a period, at once when needed."""

    name = "hybrid"
    variants: tuple[str, ...] = ("normal", "relaxed", "predicted")

    def __init__(self, cfg: PlannerConfig = DEFAULT, rulebook: Rulebook | None = None) -> None:
        self.cfg = cfg
        self.planner = HybridPlanner(self.variants, cfg, rulebook)

    def reset(self, context: EpisodeContext) -> None:
        self.planner.reset(context)
        self.route = context.route
        self._path: Polyline = context.route
        self._last_t = -math.inf
        self._seen: frozenset[str] = frozenset()
        self._result: PlanResult | None = None
        self._blocked = False
        self._stop_s = None
        self.plan_calls = 0
        self.plan_ms: list[float] = []

    def _observed_ids(self, obs: WorldState) -> frozenset[str]:
        a = obs.actors
        return frozenset(a.ids[i] for i in range(len(a)) if a.kind[i] == 1 or a.visible[i])

    def _path_blocked(self, obs: WorldState) -> bool:
        if self._result is None:
            return False
        obstacles = observed_obstacles(obs, None, self.cfg)
        if not obstacles:
            return False
        e = obs.ego
        s0, _ = self._path.project(e.x, e.y)
        s = np.arange(s0, s0 + self.cfg.blocked_check_ahead, 1.0)
        px, py, _ = self._path.poses(s)
        for o in obstacles:
            c, sn = math.cos(o.heading), math.sin(o.heading)
            dx, dy = px - o.x, py - o.y
            fx = dx * c + dy * sn
            fy = -dx * sn + dy * c
            if np.any((np.abs(fx) <= o.half_length) & (np.abs(fy) <= o.half_width)):
                return True
        return False

    def plan(self, observation: WorldState) -> PathPlan:
        cfg = self.cfg
        self.planner.observe(observation)
        ids = self._observed_ids(observation)
        due = observation.time - self._last_t >= cfg.replan_period - 1e-9
        new = bool(ids - self._seen)
        replanned = False
        if due or new or self._blocked or self._path_blocked(observation):
            t0 = time.perf_counter()
            self._result = self.planner.plan(observation)
            self.plan_ms.append((time.perf_counter() - t0) * 1e3)
            self.plan_calls += 1
            self._last_t = observation.time
            self._seen = ids
            replanned = True
            r = self._result
            self._blocked = r.chosen < 0
            if not self._blocked:
                self._path = r.candidates[r.chosen].path
                self._stop_s = None
            else:  # hold on the lane short of the block, where the ego can still pull out later
                self._path = self.route
                self._stop_s = self.planner.hold_point(observation)
        r = self._result
        e = observation.ego
        if replanned:
            chosen_risk = None if r.chosen < 0 else r.candidates[r.chosen].info.risk
        else:
            chosen_risk = None
        if chosen_risk is None:  # refresh the risk of the path being followed
            objects = self.planner.risk_objects(observation, self.planner.predictions())
            s0, _ = self._path.project(e.x, e.y)
            chosen_risk = riskmod.path_risk(self._path, s0, e.speed, objects, cfg)
        variant = "lane" if r.chosen < 0 else r.candidates[r.chosen].variant
        info = {"path_variant": variant, "replanned": replanned, "explanation": r.explanation}
        if self._blocked:
            info["stop_s"] = self._stop_s
        if replanned:
            info["candidates"] = [
                {"variant": c.variant, "blocked": c.info.blocked, "risk": round(c.info.risk, 4),
                 "sidewalk_m": c.info.sidewalk_m, "outside_lane_m": c.info.outside_lane_m, "length": c.info.length,
                 "points": _points_for_trace(c.path)}
                for c in r.candidates
            ]  # fmt: skip
            info["plan_ms"] = round(self.plan_ms[-1], 3)
        cands = tuple(c.path for c in r.candidates if c.path is not None)
        return PathPlan(self._path, risk=float(min(max(chosen_risk, 0.0), 1.0)), rule=r.rule, blocked=self._blocked,
                        candidates=cands, info=info)  # fmt: skip


class HybridPath(PlannerPath):
    """``hybrid``: three paths (normal, relaxed sidewalk, predicted), their risk, the rulebook's choice."""

    name = "hybrid"
    variants = ("normal", "relaxed", "predicted")


class AStarPath(PlannerPath):
    """``astar``: one hybrid A* path on the normal cost map, as the "-p" baselines use."""

    name = "astar"
    variants = ("normal",)
