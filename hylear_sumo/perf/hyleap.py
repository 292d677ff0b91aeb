"""``hylear-sumo perf hyleap``: what HyLEAP's learned bounds cost per node, beside IS-DESPOT's defaults.

The recorded states of ``perf despot`` (real episodes, the lane path, so that only the speed planner
is timed) are replayed through ``is-despot-p`` and ``hyleap`` (same K, D and trial cap), interleaved,
on one core, twice. The first pass times each decision as the agent runs it (the searches compiled
whole, the learned bounds inside the trial loop: ``search`` p50 / p95). The second wraps each agent's
bounds in a stopwatch where the search calls them (one call bounds every new node of an expansion); a
wrapped bound is not compiled into the search, so this pass runs the per-node Python path, and its
figures (per new node and per row of those nodes, ``timed_search``) say what the bounds cost there,
not what the agent spends.
"""

from __future__ import annotations

import platform
import time

from hylear_sumo.agents import make_agent
from hylear_sumo.perf.despot import PERF_SCENES, latency_stats, record_states, replay


class _Timed:
    """A bound with a stopwatch: calls, rows and seconds spent in ``value``."""

    def __init__(self, bound) -> None:
        self.bound, self.calls, self.rows, self.seconds = bound, 0, 0, 0.0

    def value(self, model, rows, depth):
        t0 = time.perf_counter()
        out = self.bound.value(model, rows, depth)
        self.seconds += time.perf_counter() - t0
        self.calls += 1
        self.rows += len(rows)
        return out


def _agents(checkpoint: str, options: dict) -> dict:
    return {
        "is-despot-p": make_agent("is-despot-p", path="lane", **options),
        "hyleap": make_agent("hyleap", path="lane", checkpoint=str(checkpoint), **options),
    }


def _searches(states: list, agents: dict) -> tuple[dict, dict, dict]:
    """Each agent's search times (ms), nodes and searches over the replayed states."""
    ms = {k: [] for k in agents}
    nodes = {k: 0 for k in agents}
    searches = {k: 0 for k in agents}
    for key, d, elapsed in replay(states, agents):
        if "despot_trials" in d.info:
            ms[key].append(elapsed)
            nodes[key] += int(d.info["despot_nodes"])
            searches[key] += 1
    return ms, nodes, searches


def measure_hyleap(checkpoint: str, states: list | None = None, **options) -> dict:
    states = states if states is not None else record_states()
    agents = _agents(checkpoint, options)
    ms, nodes, searches = _searches(states, agents)  # as the agents run
    timed = _agents(checkpoint, options)
    timers = {}
    for key, agent in timed.items():
        agent.despot.lower_bound = lo = _Timed(agent.despot.lower_bound)
        agent.despot.upper_bound = up = _Timed(agent.despot.upper_bound)
        timers[key] = (lo, up)
    timed_ms, timed_nodes, _ = _searches(states, timed)
    out = {
        "states": len(states),
        "scenes": [s.key for s in PERF_SCENES],
        "checkpoint": str(checkpoint),
        "options": agents["hyleap"].describe()["options"],
        "methods": {},
    }
    for key in agents:
        lo, up = timers[key]
        n = max(timed_nodes[key], 1)
        out["methods"][key] = {
            "search": latency_stats(ms[key]),
            "nodes_per_search": round(nodes[key] / max(searches[key], 1), 1),
            "timed_search": latency_stats(timed_ms[key]),
            "rows_per_node": round(up.rows / n, 1),
            "upper_us_per_node": round(up.seconds / n * 1e6, 1),
            "lower_us_per_node": round(lo.seconds / n * 1e6, 1),
            "bounds_share_of_timed_search": round((up.seconds + lo.seconds) / max(sum(timed_ms[key]) / 1e3, 1e-9), 3),
        }
    out["python"] = platform.python_version()
    out["machine"] = platform.machine()
    return out


def format_hyleap(r: dict) -> str:
    lines = [
        f"HyLEAP's learned bounds beside IS-DESPOT's on {r['states']} recorded states ({', '.join(r['scenes'])}), "
        f"one core; checkpoint {r['checkpoint']}",
        "p50 / p95: the searches as the agents run them; the bounds' figures: a second pass with the bounds "
        "timed, which runs the per-node Python path (timed p50)",
        f"{'method':<12} {'searches':>8} {'p50 ms':>8} {'p95 ms':>8} {'nodes':>7} {'timed p50':>9} {'rows/node':>9} "
        f"{'upper µs/node':>13} {'lower µs/node':>13} {'bounds share':>12}",
    ]
    for key, m in r["methods"].items():
        s = m["search"]
        if not s["n"]:
            lines.append(f"{key:<12} {0:>8}")
            continue
        lines.append(
            f"{key:<12} {s['n']:>8} {s['p50_ms']:>8.2f} {s['p95_ms']:>8.2f} {m['nodes_per_search']:>7.1f} "
            f"{m['timed_search']['p50_ms']:>9.2f} {m['rows_per_node']:>9.1f} {m['upper_us_per_node']:>13.1f} "
            f"{m['lower_us_per_node']:>13.1f} {m['bounds_share_of_timed_search']:>12.2f}"
        )
    return "\n".join(lines)
