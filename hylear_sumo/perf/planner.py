"""``hylear-sumo perf planner``: the hybrid planner's time per planning call on recorded scenario states.

States are recorded from real episodes (``ttc`` on the ``hybrid`` path) of the named scenarios, every
``every``-th step. On each state a planning call (three searches + risk + rulebook) is timed; the
run also reports the planner's average time per simulation step inside those episodes (with the
replan period, so most steps only refresh the risk), and the ``lane`` source on the same states.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from hylear_sumo.agents import make_agent
from hylear_sumo.planning.plan import LanePath
from hylear_sumo.planning.planner import HybridPlanner
from hylear_sumo.planning.settings import DEFAULT
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.session import Session

SCENES = {
    "01": Scene("01", ped_speed=1.5, trigger=20.0),
    "03": Scene("03", ped_speed=1.5, trigger=20.0),
    "11": Scene("11", car_speed_kmh=15.0),
    "12": Scene("12", car_speed_kmh=15.0),
}


def _stats(ms: list[float]) -> dict:
    a = np.asarray(ms, dtype=float)
    p50, p95 = np.percentile(a, [50, 95])
    return {"n": int(a.size), "mean": float(a.mean()), "p50": float(p50), "p95": float(p95), "max": float(a.max())}


def _scene(sid: str) -> Scene:
    if sid in SCENES:
        return SCENES[sid]
    s = Scene(sid, car_speed_kmh=15.0) if sid in ("11", "12") else Scene(sid, ped_speed=1.5, trigger=20.0)
    return s


def measure_planner(scenarios=("01", "03", "11", "12"), every: int = 5, predictor: str = "kalman") -> dict:
    cfg = replace(DEFAULT, predictor=predictor)
    recorded = []  # (context, observation)
    per_step = []
    with Session() as session:
        for sid in scenarios:
            scene = _scene(sid)
            state = session.reset(scene)
            ctx = EpisodeContext.of(session, 0)
            agent = make_agent("ttc", path="hybrid")
            agent.paths.cfg = cfg
            agent.reset(ctx)
            while not session.done:
                obs = state.observed()
                t0 = time.perf_counter()
                d = agent.act(obs)
                per_step.append((time.perf_counter() - t0) * 1e3)
                if state.step % every == 0:
                    recorded.append((ctx, obs))
                state = session.step(d.action, d.path)
    calls, lane = [], []
    searches = []
    planner = HybridPlanner(cfg=cfg)
    lane_src = LanePath()
    last = None
    for ctx, obs in recorded:
        if ctx is not last:
            planner.reset(ctx)
            lane_src.reset(ctx)
            last = ctx
        planner.observe(obs)
        t0 = time.perf_counter()
        res = planner.plan(obs)
        calls.append((time.perf_counter() - t0) * 1e3)
        searches.extend(c.search_ms for c in res.candidates)
        t0 = time.perf_counter()
        lane_src.plan(obs)
        lane.append((time.perf_counter() - t0) * 1e3)
    return {
        "scenarios": list(scenarios),
        "states": len(recorded),
        "predictor": predictor,
        "replan_period_s": cfg.replan_period,
        "max_expansions": cfg.max_expansions,
        "planning_call_ms": _stats(calls),
        "search_ms": _stats(searches),
        "per_step_ms_in_episodes": _stats(per_step),
        "lane_source_ms": _stats(lane),
        "goal": {"p50_ms": 10.0, "p95_ms": 30.0},
    }


def format_planner(r: dict) -> str:
    c, s, p, lane = r["planning_call_ms"], r["search_ms"], r["per_step_ms_in_episodes"], r["lane_source_ms"]
    return "\n".join(
        [
            f"hybrid planner on {r['states']} recorded states of scenarios {','.join(r['scenarios'])} "
            f"(predictor {r['predictor']})",
            f"  planning call (3 searches + risk + rules): mean {c['mean']:.2f} ms  p50 {c['p50']:.2f}  "
            f"p95 {c['p95']:.2f}  max {c['max']:.2f}",
            f"  one search: mean {s['mean']:.2f} ms  p50 {s['p50']:.2f}  p95 {s['p95']:.2f}",
            f"  per simulation step in the episodes (ttc + hybrid, replan every {r['replan_period_s']} s): "
            f"mean {p['mean']:.2f} ms  p50 {p['p50']:.2f}  p95 {p['p95']:.2f}",
            f"  lane source: mean {lane['mean'] * 1e3:.1f} us  p95 {lane['p95'] * 1e3:.1f} us",
            f"  goal: p50 <= {r['goal']['p50_ms']} ms, p95 <= {r['goal']['p95_ms']} ms per planning call",
        ]
    )
