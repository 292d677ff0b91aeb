"""Issue 20: ``perf planner``'s figures in process time (the machine's load does not count), for the
checkout on PYTHONPATH; one JSON line. Run it alternately from two checkouts for a before/after.

    PYTHONPATH=. python scripts/planner_perf_ab.py
"""

import json
import time
import types

from hylear_sumo.perf import planner as perf_planner

perf_planner.time = types.SimpleNamespace(perf_counter=time.process_time)  # its clock: this process's CPU
r = perf_planner.measure_planner()
keep = ("planning_call_ms", "search_ms", "per_step_ms_in_episodes")
print(json.dumps({"states": r["states"], **{k: {m: round(v, 3) for m, v in r[k].items()} for k in keep}}))
