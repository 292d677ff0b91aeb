"""The per-step trace of an episode and its helpers: what the metrics, the store and the replays read.

:class:`Trace` is recorded by the episode loop (``runner.episode.drive``) and by the Gymnasium envs;
:func:`trace_frame` turns an episode result into the frame the results store keeps (with the paths a
:class:`PathRecorder` kept), which the replays draw.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from hylear_sumo.metrics import perceived_risk
from hylear_sumo.sim.world import Actors, WorldState

#: Planned paths kept in a trace are thinned to at most this many points per step.
TRACE_PATH_POINTS = 40
_min = np.minimum.reduce
EGO_COLUMNS = ("x", "y", "heading", "speed", "accel", "steer", "s", "lat")


@dataclass
class Trace:
    """Per-step record; row 0 is the state before the first action (actions -1 there)."""

    actor_ids: tuple[str, ...] = ()
    time: list[float] = field(default_factory=list)
    ego: list[tuple[float, ...]] = field(default_factory=list)
    speed_before: list[float] = field(default_factory=list)
    action_agent: list[int] = field(default_factory=list)
    action_exec: list[int] = field(default_factory=list)
    exec_ms: list[float] = field(default_factory=list)
    actors_xy: list[np.ndarray] = field(default_factory=list)
    actors_heading: list[np.ndarray] = field(default_factory=list)
    visible: list[np.ndarray] = field(default_factory=list)
    crash: list[bool] = field(default_factory=list)
    crash_with: list[str] = field(default_factory=list)
    near_miss: list[bool] = field(default_factory=list)
    goal: list[bool] = field(default_factory=list)
    on_sidewalk: list[bool] = field(default_factory=list)
    in_oncoming: list[bool] = field(default_factory=list)
    sumo_collision: list[bool] = field(default_factory=list)
    triggered: list[bool] = field(default_factory=list)
    min_ped_distance: list[float] = field(default_factory=list)
    min_ped_ttc: list[float] = field(default_factory=list)
    agent_risk: list[float | None] = field(default_factory=list)  # the agent's own estimate of its path's risk
    info: list[dict] = field(default_factory=list)
    actors: list[Actors] = field(default_factory=list)  # every row's actors, for the benchmark's risk
    #: (n, 3) x, y, cost of the episode's static risk-field objects (``metrics.perceived_risk``); None
    #: leaves the perceived risk and comfort unknown
    static_risk: np.ndarray | None = None
    _risk_cache: tuple | None = field(default=None, repr=False, compare=False)

    def record(
        self,
        state: WorldState,
        speed_before: float,
        agent_action: int,
        executed: int,
        exec_ms: float,
        info: dict | None = None,
    ) -> None:
        e = state.ego
        sf = state.safety
        self.time.append(state.time)
        self.ego.append((e.x, e.y, e.heading, e.speed, e.accel, e.steer, e.s, e.lat))
        self.speed_before.append(speed_before)
        self.action_agent.append(agent_action)
        self.action_exec.append(executed)
        self.exec_ms.append(exec_ms)
        self.actors_xy.append(state.actors.xy)
        self.actors_heading.append(state.actors.heading)
        self.visible.append(state.actors.visible)
        self.crash.append(sf.crash)
        self.crash_with.append(sf.crash_with)
        self.near_miss.append(sf.near_miss)
        self.goal.append(state.goal)
        self.on_sidewalk.append(sf.on_sidewalk)
        self.in_oncoming.append(sf.in_oncoming)
        self.sumo_collision.append(sf.sumo_collision)
        self.triggered.append(state.triggered)
        # np.minimum.reduce is ndarray.min without its Python wrapper (the same reduction)
        self.min_ped_distance.append(float(_min(sf.ped_distance)) if sf.ped_distance.size else np.inf)
        self.min_ped_ttc.append(float(_min(sf.ped_ttc)) if sf.ped_ttc.size else np.inf)
        info = info or {}
        self.agent_risk.append(info.get("risk"))
        self.info.append(info)
        self.actors.append(state.actors)

    def perceived_risks(self) -> np.ndarray | None:
        """The benchmark's perceived risk at every row (``metrics.perceived_risk``), computed once per length."""
        if self._risk_cache is None or self._risk_cache[0] != len(self.ego):
            self._risk_cache = (len(self.ego), perceived_risk.trace_risks(self))
        return self._risk_cache[1]

    @property
    def accel(self) -> list[float]:
        return [row[4] for row in self.ego]

    def to_frame(self) -> pd.DataFrame:
        """One row per step: ego columns, actions, flags, then x, y, heading, visible per actor."""
        df = pd.DataFrame(self.ego, columns=list(EGO_COLUMNS))
        df.insert(0, "time", self.time)
        df.insert(0, "step", np.arange(len(self.time)))
        df["action_agent"] = self.action_agent
        df["action_exec"] = self.action_exec
        df["exec_ms"] = self.exec_ms
        for name in ("crash", "near_miss", "goal", "on_sidewalk", "in_oncoming", "sumo_collision", "triggered"):
            df[name] = getattr(self, name)
        df["crash_with"] = self.crash_with
        df["min_ped_distance"] = self.min_ped_distance
        df["min_ped_ttc"] = self.min_ped_ttc
        df["agent_risk"] = [np.nan if r is None else r for r in self.agent_risk]
        risk = self.perceived_risks()
        df["perceived_risk"] = np.nan if risk is None else risk
        if self.actor_ids:
            xy = np.stack(self.actors_xy)
            heading = np.stack(self.actors_heading)
            visible = np.stack(self.visible)
            cols = {}
            for i, aid in enumerate(self.actor_ids):
                cols[f"{aid}_x"] = xy[:, i, 0]
                cols[f"{aid}_y"] = xy[:, i, 1]
                cols[f"{aid}_heading"] = heading[:, i]
                cols[f"{aid}_visible"] = visible[:, i]
            df = pd.concat([df, pd.DataFrame(cols)], axis=1)
        return df


class PathRecorder:
    """Wraps an agent to keep the path of every decision (for traces); adds no work to ``act``."""

    def __init__(self, agent) -> None:
        self.agent = agent
        self.name = agent.name
        self.paths: list = []
        self.route = None

    def reset(self, context) -> None:
        self.paths = []
        self.route = context.route
        self.agent.reset(context)

    def act(self, observation):
        decision = self.agent.act(observation)
        self.paths.append(decision.path)
        return decision


def trace_frame(result, recorder: PathRecorder | None) -> pd.DataFrame:
    """The stored trace of an episode result: :meth:`Trace.to_frame` plus the rule, the hybrid planner's
    candidates and, with a ``recorder``, the path of every decision (thinned to ``TRACE_PATH_POINTS``)."""
    df = result.trace.to_frame()
    info = result.trace.info
    df["rule"] = [i.get("rule") if isinstance(i, dict) else None for i in info]
    # the hybrid planner's alternative paths, on the steps it replanned (JSON: variant, blocked, risk, points)
    df["candidates"] = [candidates_json(i) for i in info]
    if recorder is not None:
        xs, ys = [], []
        for i in range(len(df)):
            path = recorder.paths[i] if i < len(recorder.paths) else None
            if path is None or path is recorder.route:
                xs.append(None)
                ys.append(None)
                continue
            pts = np.asarray(path.points, dtype=float)
            if len(pts) > TRACE_PATH_POINTS:
                pts = pts[np.linspace(0, len(pts) - 1, TRACE_PATH_POINTS).round().astype(int)]
            xs.append(pts[:, 0].round(3).tolist())
            ys.append(pts[:, 1].round(3).tolist())
        df["path_x"] = xs
        df["path_y"] = ys
    return df


def candidates_json(info) -> str | None:
    cands = info.get("candidates") if isinstance(info, dict) else None
    if not cands:
        return None
    keep = ("variant", "blocked", "risk", "points")
    return json.dumps([{k: c.get(k) for k in keep} for c in cands], separators=(",", ":"))
