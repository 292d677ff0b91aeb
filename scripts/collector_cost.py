"""Issue 20: HyLEAR's collector (training/train_hylear.py's InterposedCollector, IS-DESPOT labelling every
step) in labelled transitions per CPU second (process time, so that the machine's load does not count),
over the quick split's middle scene of each scenario (as scripts/episode_cost.py); one JSON line.

    PYTHONPATH=. python scripts/collector_cost.py [rgb]

``rgb``: the collector draws the 48 x 48 RGB picture of the shipped HyLEAR (a checkout from before the
layered image draws it anyway), so that both sides of a comparison draw the same observation.
"""

import json
import sys
import time

from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.scenarios.scenes import split_scenes

try:
    from hylear_sumo.training.train_hylear import HyLEARConfig, InterposedCollector
except ImportError:  # a checkout from before the training loops moved to hylear_sumo/training
    from hylear_sumo.learning.hylear import HyLEARConfig, InterposedCollector

quick = split_scenes("quick")
by = {}
for sc in quick:
    by.setdefault(sc.scenario, []).append(sc)
middle = [g[len(g) // 2] for g in by.values()]
RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}
if sys.argv[1:] == ["rgb"] and "observation" in NavSACConfig.__dataclass_fields__:
    cfg = NavSACConfig(**RGB, image_ped_radius=0.8)
else:  # the default; a checkout from before the layered image draws the RGB picture by default
    cfg = NavSACConfig()
collector = InterposedCollector(cfg, HyLEARConfig(), seed=0)
collector.episode(middle[0], 0)  # warm the layouts (and the compiled loops' cache)
c0, steps, transitions = time.process_time(), 0, 0
for sc in middle:
    ep = collector.episode(sc, 0)
    steps += ep.env_steps
    transitions += len(ep.action)
c = time.process_time() - c0
out = {
    "episodes": len(middle),
    "cpu_s": round(c, 1),
    "env_steps": steps,
    "transitions": transitions,
    "env_steps_per_cpu_s": round(steps / c, 2),
    "transitions_per_cpu_hour": round(transitions / c * 3600),
}
print(json.dumps(out), flush=True)
