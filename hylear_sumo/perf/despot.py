"""``hylear-sumo perf despot``: IS-DESPOT decision time on recorded states, with and without IS.

States are recorded from real episodes (the agent driving, on the lane path so that only the speed
planner is timed), then every recorded decision is replayed with the default K, D and trial cap,
once with importance sampling and once without, interleaved, on one core. Decisions that skip the
search (nothing in the way: the upper-bound policy is optimal) are reported apart.
"""

from __future__ import annotations

import platform
import time

import numpy as np

from hylear_sumo.agents import make_agent
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.session import Session

PERF_SCENES = (
    Scene("01", ped_speed=1.5, trigger=30.0),
    Scene("03", ped_speed=1.0, trigger=25.0),
    Scene("04", ped_speed=1.2, trigger=30.0),
    Scene("10", ped_speed=1.2, trigger=30.0),
    Scene("12", car_speed_kmh=15.0),
)


class _Recorder:
    def __init__(self, agent, sink: list) -> None:
        self.agent, self.sink, self.name = agent, sink, agent.name

    def reset(self, context) -> None:
        self.context = context
        self.agent.reset(context)

    def act(self, observation):
        self.sink.append((self.context, observation))
        return self.agent.act(observation)


def record_states(scenes=PERF_SCENES, max_per_scene: int = 150, session: Session | None = None) -> list:
    """(context, observation) pairs of real episodes, every second step, at most ``max_per_scene`` each
    (in ``session``, or a session of its own)."""
    if session is None:
        with Session() as own:
            return record_states(scenes, max_per_scene, own)
    out = []
    for scene in scenes:
        states: list = []
        run_episode(scene, _Recorder(make_agent("is-despot-p", path="lane", K=30, trials=3), states), session)
        out.extend(states[::2][:max_per_scene])
    return out


def latency_stats(ms: list[float]) -> dict:
    """n, mean, p50, p95 and max of a list of milliseconds (n 0 for none)."""
    a = np.asarray(ms)
    if not a.size:
        return {"n": 0}
    return {
        "n": int(a.size),
        "mean_ms": round(float(a.mean()), 3),
        "p50_ms": round(float(np.percentile(a, 50)), 3),
        "p95_ms": round(float(np.percentile(a, 95)), 3),
        "max_ms": round(float(a.max()), 3),
    }


def replay(states: list, agents: dict):
    """Every recorded (context, observation) through every agent in turn, interleaved so that all see
    the same machine, each made to decide on every state: yields (key, decision, elapsed ms)."""
    contexts = {}
    clock = time.perf_counter
    for ctx, obs in states:
        for key, agent in agents.items():
            if contexts.get(key) is not ctx:
                agent.reset(ctx)
                contexts[key] = ctx
            agent.decide_next_step()
            t0 = clock()
            decision = agent.act(obs)
            yield key, decision, (clock() - t0) * 1e3


def measure_despot(states: list | None = None, **options) -> dict:
    states = states if states is not None else record_states()
    agents = {
        "is": make_agent("is-despot-p", path="lane", **options),
        "no_is": make_agent("is-despot-p", path="lane", **{**options, "is": False}),
    }
    timings = {k: {"search": [], "skip": [], "trials": []} for k in agents}
    for key, d, ms in replay(states, agents):
        if "despot_trials" in d.info:
            timings[key]["search"].append(ms)
            timings[key]["trials"].append(d.info["despot_trials"])
        else:
            timings[key]["skip"].append(ms)
    desc = agents["is"].describe()["options"]
    out = {
        "states": len(states),
        "scenes": [s.key for s in PERF_SCENES],
        "K": desc["K"],
        "D": desc["D"],
        "budget_ms": desc["budget_ms"],
        "trial_cap": desc["trials"] or None,
    }
    for key, t in timings.items():
        out[key] = {
            "search": latency_stats(t["search"]),
            "all": latency_stats(t["search"] + t["skip"]),
            "mean_trials": round(float(np.mean(t["trials"])), 2) if t["trials"] else 0.0,
        }
    out["python"] = platform.python_version()
    out["machine"] = platform.machine()
    return out


def format_despot(r: dict) -> str:
    lines = [
        f"IS-DESPOT decision time on {r['states']} recorded states ({', '.join(r['scenes'])}), one core",
        f"  K {r['K']}, D {r['D']}, budget {r['budget_ms']} ms, trial cap {r['trial_cap']}",
    ]
    for key, label in (("is", "with importance sampling"), ("no_is", "without importance sampling")):
        s, a = r[key]["search"], r[key]["all"]
        lines.append(f"  {label}:")
        if s["n"]:
            lines.append(
                f"    searched decisions ({s['n']}): mean {s['mean_ms']:.2f}  p50 {s['p50_ms']:.2f}  "
                f"p95 {s['p95_ms']:.2f}  max {s['max_ms']:.2f} ms, "
                f"{r[key]['mean_trials']} trials each"
            )
        lines.append(
            f"    all decisions ({a['n']}):      mean {a['mean_ms']:.2f}  p50 {a['p50_ms']:.2f}  "
            f"p95 {a['p95_ms']:.2f} ms"
        )
    return "\n".join(lines)
