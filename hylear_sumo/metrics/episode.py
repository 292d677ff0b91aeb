"""Episode metrics of benchmark.md section 6, computed from an episode's trace.

``perceived_risk`` (R) is the benchmark's own, the same for every method (``metrics.perceived_risk``:
the driver risk field along what the ego drove); ``comfort`` = 1 / (J + R) for every episode.
``agent_risk`` is the mean of what the agent said of its own path's risk, where it says something
every step (a diagnostic: the paper's "risk of the planned trajectory"). ``sumo_collision`` is
SUMO's own collision report (docs/decisions.md says what it measures); no metric or table uses it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from hylear_sumo import config


@dataclass(frozen=True)
class EpisodeMetrics:
    crash: bool
    crash_with: str  # actor id, "offroad", or ""
    near_miss: bool  # only without a crash
    goal: bool
    ttg: float | None  # s, time to goal when reached
    duration: float  # s simulated
    steps: int
    jerk: float  # mean absolute longitudinal jerk, m/s^3
    jerk_norm: float  # J: jerk / 4.13, clipped to 1
    perceived_risk: float | None  # R: the benchmark's mean risk of the driven path (None without a context)
    comfort: float | None  # 1 / (J + R), when R is known
    min_ped_distance: float | None  # m, clearance between footprint and disc
    min_ped_ttc: float | None  # s, None when never on a collision course
    impact_speed: float | None  # m/s at the crash
    sidewalk_time: float  # s with part of the footprint on the sidewalk
    oncoming_time: float  # s in the oncoming lane
    exec_ms: float  # mean wall-clock ms of the agent's decisions
    exec_ms_p50: float
    exec_ms_p95: float
    sumo_collision: bool  # SUMO's own report (lane-based, docs/decisions.md); not a check of ``crash``
    agent_risk: float | None = None  # mean of the agent's own estimate of its path's risk, when it gives one

    def to_dict(self) -> dict:
        return asdict(self)


def _finite_min(values) -> float | None:
    arr = np.asarray(values, dtype=float)
    arr = arr[np.isfinite(arr)]
    return float(arr.min()) if arr.size else None


def comfort_score(jerk_norm: float, risk: float | None) -> float | None:
    if risk is None:
        return None
    total = jerk_norm + risk
    return math.inf if total == 0.0 else 1.0 / total


def episode_metrics(trace) -> EpisodeMetrics:
    """Metrics from a :class:`~hylear_sumo.metrics.trace.Trace` (row 0 is the initial state)."""
    dt = config.STEP_LENGTH
    crash_rows = np.flatnonzero(trace.crash)
    crash = crash_rows.size > 0
    steps = len(trace.time) - 1
    accel = np.asarray(trace.accel, dtype=float)  # accel[0] = 0: the ego starts without acceleration
    jerk = float(np.mean(np.abs(np.diff(accel)) / dt)) if steps > 0 else 0.0
    jerk_norm = min(jerk / config.JERK_COMFORT_BOUND, 1.0)
    own = [r for r in trace.agent_risk[1:] if r is not None]
    agent_risk = float(np.mean(own)) if own and len(own) == steps else None
    rows = trace.perceived_risks()  # one per row; rows 0 .. T-1 are the decisions' poses
    risk = None if rows is None else (float(np.mean(rows[:-1])) if steps > 0 else 0.0)
    goal_rows = np.flatnonzero(trace.goal)
    goal = bool(goal_rows.size) and not crash
    exec_ms = np.asarray(trace.exec_ms[1:], dtype=float)
    return EpisodeMetrics(
        crash=crash,
        crash_with=trace.crash_with[int(crash_rows[0])] if crash else "",
        near_miss=not crash and bool(np.any(trace.near_miss)),
        goal=goal,
        ttg=float(trace.time[int(goal_rows[0])]) if goal else None,
        duration=float(trace.time[-1]),
        steps=steps,
        jerk=jerk,
        jerk_norm=jerk_norm,
        perceived_risk=risk,
        comfort=comfort_score(jerk_norm, risk),
        min_ped_distance=_finite_min(trace.min_ped_distance),
        min_ped_ttc=_finite_min(trace.min_ped_ttc),
        impact_speed=float(trace.speed_before[int(crash_rows[0])]) if crash else None,
        sidewalk_time=float(np.sum(trace.on_sidewalk[1:]) * dt),
        oncoming_time=float(np.sum(trace.in_oncoming[1:]) * dt),
        exec_ms=float(exec_ms.mean()) if exec_ms.size else 0.0,
        exec_ms_p50=float(np.percentile(exec_ms, 50)) if exec_ms.size else 0.0,
        exec_ms_p95=float(np.percentile(exec_ms, 95)) if exec_ms.size else 0.0,
        sumo_collision=bool(np.any(trace.sumo_collision)),
        agent_risk=agent_risk,
    )
