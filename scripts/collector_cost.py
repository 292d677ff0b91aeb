"""Issue 20: HyLEAR's collector (training/train_hylear.py's InterposedCollector, IS-DESPOT labelling every
step) in labelled transitions per CPU second (process time, so that the machine's load does not count);
one JSON line.

    PYTHONPATH=. python scripts/collector_cost.py [rgb] [train] [steps=N]

By default the scenes are the quick split's middle scene of each scenario (as scripts/episode_cost.py)
and the collector's β is 1 (the planner drives, as at the start of a run). ``train``: 24 train-split
scenes drawn with a fixed RNG, the scenes a collector draws in training (never 10-12). ``steps=N``: the
episodes start as if N simulation steps were collected before, so β is the schedule's there and the
student (untrained weights) drives part of the time, as in a run (docs/benchmarks.md, "Issue 20 item
2, session 12": the default scenes and β = 1 overstate the ratio a training run sees).
``rgb``: the collector draws the 48 x 48 RGB picture of the shipped HyLEAR (a checkout from before the
layered image draws it anyway), so that both sides of a comparison draw the same observation.
"""

import json
import sys
import time

import numpy as np

from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.scenarios.scenes import split_scenes

try:
    from hylear_sumo.training.train_hylear import HyLEARConfig, InterposedCollector
except ImportError:  # a checkout from before the training loops moved to hylear_sumo/training
    from hylear_sumo.learning.hylear import HyLEARConfig, InterposedCollector

args = sys.argv[1:]
env_steps = next((int(a.split("=", 1)[1]) for a in args if a.startswith("steps=")), 0)
if "train" in args:
    train = split_scenes("train")
    scenes = [train[int(i)] for i in np.random.default_rng(7).integers(len(train), size=24)]
else:
    by = {}
    for sc in split_scenes("quick"):
        by.setdefault(sc.scenario, []).append(sc)
    scenes = [g[len(g) // 2] for g in by.values()]
RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}
if "rgb" in args and "observation" in NavSACConfig.__dataclass_fields__:
    cfg = NavSACConfig(**RGB, image_ped_radius=0.8)
else:  # the default; a checkout from before the layered image draws the RGB picture by default
    cfg = NavSACConfig()
collector = InterposedCollector(cfg, HyLEARConfig(), seed=0)
collector.episode(scenes[0], env_steps)  # warm the layouts (and the compiled loops' cache)
c0, steps, transitions = time.process_time(), 0, 0
for sc in scenes:
    ep = collector.episode(sc, env_steps)
    steps += ep.env_steps
    transitions += len(ep.action)
c = time.process_time() - c0
out = {
    "scenes": "train" if "train" in args else "quick-middle",
    "start_env_steps": env_steps,
    "episodes": len(scenes),
    "cpu_s": round(c, 1),
    "env_steps": steps,
    "transitions": transitions,
    "env_steps_per_cpu_s": round(steps / c, 2),
    "transitions_per_cpu_hour": round(transitions / c * 3600),
}
print(json.dumps(out), flush=True)
