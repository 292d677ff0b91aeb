"""Issue 12: CPU cost per episode (process time, so the machine's load does not count) and the shares
of the benchmark's perceived risk and the swept crash check in it (docs/benchmarks.md).

constant and ttc on every 5th quick-split scene (103), is-despot-p on the middle scene of each
scenario (12); one JSON line per method. Methods named on the command line (as for ``bench --methods``,
options included: ``ttc:path=hybrid``) run instead, each on the middle scene of each scenario; a
learned method from its shipped weights.

    PYTHONPATH=. python scripts/episode_cost.py [METHOD ...]
"""

import json
import sys
import time

import numpy as np

from hylear_sumo.agents import make_agent
from hylear_sumo.metrics import perceived_risk as pr
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.runner.methods import parse_agent
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.sim import safety
from hylear_sumo.sim.session import Session

cpu = time.process_time
acc = {"sweep": 0.0, "risk": 0.0}
orig_sw, orig_tr = safety.swept_crash, pr.trace_risks


def sw(*a, **k):
    t = cpu()
    r = orig_sw(*a, **k)
    acc["sweep"] += cpu() - t
    return r


def tr(*a, **k):
    t = cpu()
    r = orig_tr(*a, **k)
    acc["risk"] += cpu() - t
    return r


safety.swept_crash, pr.trace_risks = sw, tr
quick = split_scenes("quick")
by = {}
for sc in quick:
    by.setdefault(sc.scenario, []).append(sc)
middle = [g[len(g) // 2] for g in by.values()]
plan = [("constant", quick[::5]), ("ttc", quick[::5]), ("is-despot-p", middle)]
if sys.argv[1:]:
    plan = [(name, middle) for name in sys.argv[1:]]
s = Session()
run_episode(quick[0], make_agent("constant"), s)  # warm the layouts
for name, scenes in plan:
    acc.update(sweep=0.0, risk=0.0)
    agent = parse_agent(name).make()
    c0, w0, per = cpu(), time.perf_counter(), {}
    for sc in scenes:
        c = cpu()
        run_episode(sc, agent, s)
        per.setdefault(sc.scenario, []).append(cpu() - c)
    c, w = cpu() - c0, time.perf_counter() - w0
    out = {
        "method": name,
        "episodes": len(scenes),
        "cpu_s": round(c, 1),
        "wall_s": round(w, 1),
        "cpu_s_per_episode": round(c / len(scenes), 3),
        "risk_share": round(acc["risk"] / c, 3),
        "sweep_share": round(acc["sweep"] / c, 3),
        "per_scenario_cpu_s": {k: round(float(np.mean(v)), 3) for k, v in per.items()},
    }
    print(json.dumps(out), flush=True)
