"""The path sources on the hybrid planner (methods.md 1): ``astar`` (one hybrid A* path on the normal cost
map, for the "-p" baselines) and ``hybrid`` (three paths, their risk and the rulebook's choice, for
HyLEAR). :mod:`hylear_sumo.planning.paths` registers them (imported when first asked for: the planner
is the heavy part of the planning package).

A source replans every ``replan_period`` seconds, and at once when a new obstacle is observed or the
current path becomes blocked; between plans it keeps the path and refreshes its risk every step
(the trace's ``risk``). When every candidate is blocked the plan is ``blocked=True`` and the ego keeps
its lane centre line, holding at ``info["stop_s"]`` (the agent's speed rule stops it there).

Trace keys in ``PathPlan.info`` (also ``Decision.info``): ``path_variant``, ``replanned``,
``explanation``, ``stop_s`` (when blocked), and on a replan ``candidates`` (per candidate: variant,
blocked, risk, sidewalk and outside-lane metres, length and ``points``, a list of [x, y] every 2 m for
drawing) and ``plan_ms``; ``PathPlan.trace_info`` adds ``risk``, ``rule`` and ``blocked``.
"""

from __future__ import annotations

import math
import time

import numpy as np

from hylear_sumo.geometry import Polyline
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.costmap import observed_obstacles
from hylear_sumo.planning.plan import PathPlan
from hylear_sumo.planning.planner import HybridPlanner, PlanResult
from hylear_sumo.planning.rulebook import PEDESTRIAN_RULE, Rulebook
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.planning.yielding import YIELD
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import WorldState

KEEP = "keep the current path (nothing found from here, the path is still clear)"


def points_for_trace(path: Polyline | None, spacing: float = 2.0) -> list[list[float]] | None:
    if path is None:
        return None
    s = np.arange(0.0, path.length, spacing)
    x, y, _ = path.poses(s)
    return np.round(np.column_stack([x, y]), 2).tolist()


class PlannerPath:
    """A path source on the hybrid planner: replans on a period, at once when needed."""

    name = "hybrid"
    variants: tuple[str, ...] = ("normal", "relaxed", "predicted")
    #: Whether the plans carry what only traces read: the risk of the path being followed, refreshed on
    #: the steps without a replan (``PathPlan.risk``, the trace's ``risk``), and on a replan the
    #: candidates' drawn points (``info["candidates"]``). A caller that reads only the path, ``blocked``
    #: and ``stop_s`` (HyLEAR's collector) turns it off: ``risk`` is then None between replans and the
    #: candidates are not drawn. The paths and every other field are the same.
    for_traces = True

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
        self._variant = "lane"
        self._stop_s = None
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
        replanned = kept = False
        # a yield waits on the period (the traffic it waits for is predicted); a plain block replans at once
        yielding = self._blocked and self._result is not None and self._result.rule == YIELD
        if due or new or (self._blocked and not yielding) or (not yielding and self._path_blocked(observation)):
            t0 = time.perf_counter()
            self._result = self.planner.plan(observation)
            self.plan_ms.append((time.perf_counter() - t0) * 1e3)
            self._last_t = observation.time
            self._seen = ids
            replanned = True
            r = self._result
            if (
                r.chosen < 0
                and r.rule not in (YIELD, PEDESTRIAN_RULE)
                and self._variant != "lane"
                and not self._path_blocked(observation)
            ):
                # nothing found from the current pose (the lattice's turns are coarse, the tracker lags),
                # but the path being followed is still clear: keep it rather than stop on the lane
                kept = True
                self._blocked = False
                self._stop_s = None
            else:
                self._blocked = r.chosen < 0
                if not self._blocked:
                    self._path = r.candidates[r.chosen].path
                    self._variant = r.candidates[r.chosen].variant
                    self._stop_s = None
                else:  # hold on the lane short of the block, where the ego can still pull out later
                    self._path = self.route
                    self._variant = "lane"
                    self._stop_s = r.stop_s if r.stop_s is not None else self.planner.hold_point(observation)
        r = self._result
        e = observation.ego
        chosen_risk = None if not replanned or r.chosen < 0 else r.candidates[r.chosen].info.risk
        if chosen_risk is None and self.for_traces:  # refresh the risk of the path being followed
            objects = self.planner.risk_objects(observation, self.planner.predictions())
            s0, _ = self._path.project(e.x, e.y)
            chosen_risk = riskmod.path_risk(self._path, s0, e.speed, objects, cfg)
        info = {"path_variant": self._variant, "replanned": replanned, "explanation": r.explanation}
        if kept:
            info["explanation"] = f"{KEEP} | {r.explanation}"
        if self._blocked:
            info["stop_s"] = self._stop_s
        if replanned and self.for_traces:
            drawn: dict[int, list | None] = {}  # candidates that reuse a path share its points

            def points(path: Polyline | None) -> list[list[float]] | None:
                if id(path) not in drawn:
                    drawn[id(path)] = points_for_trace(path)
                return drawn[id(path)]

            info["candidates"] = [
                {
                    "variant": c.variant,
                    "blocked": c.info.blocked,
                    "risk": round(c.info.risk, 4),
                    "sidewalk_m": c.info.sidewalk_m,
                    "outside_lane_m": c.info.outside_lane_m,
                    "length": c.info.length,
                    "points": points(c.path),
                }
                for c in r.candidates
            ]
        if replanned:
            info["plan_ms"] = round(self.plan_ms[-1], 3)
        cands = tuple(c.path for c in r.candidates if c.path is not None)
        rule = KEEP if kept else r.rule
        return PathPlan(
            self._path,
            risk=None if chosen_risk is None else float(min(max(chosen_risk, 0.0), 1.0)),
            rule=rule,
            blocked=self._blocked,
            candidates=cands,
            info=info,
        )


class HybridPath(PlannerPath):
    """``hybrid``: three paths (normal, relaxed sidewalk, predicted), their risk, the rulebook's choice."""

    name = "hybrid"
    variants = ("normal", "relaxed", "predicted")


class AStarPath(PlannerPath):
    """``astar``: one hybrid A* path on the normal cost map, as the "-p" baselines use."""

    name = "astar"
    variants = ("normal",)
