"""A/B for issue 12: is-despot-p with numpy's row unique (the reference) and with ``unique_pairs``.

Runs each of 24 quick-split scenes (the middle and the first quarter of each scenario's grid) twice in
one process, interleaved, and prints per scene whether actions and ego trajectory are identical and the
episode and decision times (docs/benchmarks.md, "Cheaper planner episodes").

    PYTHONPATH=. python scripts/unique_pairs_ab.py
"""

import json
import time

import numpy as np

import hylear_sumo.pomdp.despot as despot
import hylear_sumo.pomdp.model as model
from hylear_sumo.agents import make_agent
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.sim.session import Session

fast = model.unique_pairs


def reference(a, b):
    u, inv = np.unique(np.stack([a, b], axis=1), axis=0, return_inverse=True)
    return u, inv.reshape(-1)


quick = split_scenes("quick")
by = {}
for sc in quick:
    by.setdefault(sc.scenario, []).append(sc)
scenes = [g[len(g) // 2] for g in by.values()] + [g[len(g) // 4] for g in by.values()]
s = Session()
out = []
for sc in scenes:
    res = {}
    for name, fn in (("ref", reference), ("new", fast)):
        model.unique_pairs = fn
        despot.unique_pairs = fn
        agent = make_agent("is-despot-p")
        t = time.perf_counter()
        r = run_episode(sc, agent, s)
        w = time.perf_counter() - t
        tr = r.trace
        res[name] = (list(tr.action_agent), np.asarray(tr.ego), w, float(np.sum(tr.exec_ms)))
    same = res["ref"][0] == res["new"][0] and np.array_equal(res["ref"][1], res["new"][1])
    out.append(
        {
            "scene": sc.key,
            "steps": len(res["ref"][0]) - 1,
            "same": bool(same),
            "ref_s": round(res["ref"][2], 2),
            "new_s": round(res["new"][2], 2),
            "ref_decide_s": round(res["ref"][3] / 1e3, 2),
            "new_decide_s": round(res["new"][3] / 1e3, 2),
        }
    )
    print(json.dumps(out[-1]), flush=True)
tot = {k: sum(o[k] for o in out) for k in ("ref_s", "new_s", "ref_decide_s", "new_decide_s")}
print("ALL SAME", all(o["same"] for o in out), "episodes", len(out), json.dumps(tot))
