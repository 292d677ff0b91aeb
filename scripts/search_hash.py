"""Issue 20: a hash of every search a method makes on the quick split's middle scene of each scenario
(the 12 episodes of ``scripts/episode_cost.py``): each search's action, trials, nodes, root bounds and
per-action bounds (their bits), each episode's decisions and ego states, and HyLEAP's learned-bound counters. Two
checkouts with the same hash made the same searches to the bit (docs/benchmarks.md).

    PYTHONPATH=. python scripts/search_hash.py [METHOD]     # default hyleap
"""

import hashlib
import json
import struct
import sys

from hylear_sumo.agents import make_agent
from hylear_sumo.pomdp import despot
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.sim.session import Session

h = hashlib.sha256()
searches = [0]
original = despot.Despot.search


def search(self, *args, **kwargs):
    r = original(self, *args, **kwargs)
    searches[0] += 1
    floats = [r.root_lower, r.root_upper, *r.action_lower, *r.action_upper]
    h.update(struct.pack(f"<3q{len(floats)}d", r.action, r.trials, r.nodes, *floats))
    return r


despot.Despot.search = search
name = sys.argv[1] if len(sys.argv) > 1 else "hyleap"
quick = split_scenes("quick")
by = {}
for sc in quick:
    by.setdefault(sc.scenario, []).append(sc)
middle = [g[len(g) // 2] for g in by.values()]
agent = make_agent(name)
steps = 0
with Session() as s:
    for sc in middle:
        result = run_episode(sc, agent, s)
        t = result.trace
        steps += len(t.action_agent)
        h.update(json.dumps([t.action_agent, t.action_exec, t.ego]).encode())
counters = {}
upper = getattr(agent, "upper", None)
if upper is not None:
    counters = {"upper_rows": upper.rows, "clipped": upper.clipped, "head_rows": agent.head.rows}
    h.update(json.dumps(counters, sort_keys=True).encode())
out = {"method": name, "episodes": len(middle), "steps": steps, "searches": searches[0], **counters}
print(json.dumps({**out, "sha256": h.hexdigest()}))
