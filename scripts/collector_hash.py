"""Issue 20 item 2: one hash of HyLEAR's collector's output (InterposedCollector's episodes: images,
vectors, actions, labels, rewards, next observations, terminals) on 24 quick-split scenes at three
points of the mix's anneal, the untrained student seeded, for whichever checkout is on PYTHONPATH: run
it from two checkouts and compare (docs/benchmarks.md, "HyLEAR's collector").

    OMP_NUM_THREADS=1 PYTHONPATH=/work/main python scripts/collector_hash.py   # before
    OMP_NUM_THREADS=1 PYTHONPATH=.          python scripts/collector_hash.py   # after

``rgb``: the collector draws the 48 x 48 RGB picture of the shipped HyLEAR (as ``collector_cost.py rgb``).
"""

import hashlib
import json
import sys

import torch

from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.training.train_hylear import HyLEARConfig, InterposedCollector

by = {}
for sc in split_scenes("quick"):
    by.setdefault(sc.scenario, []).append(sc)
scenes = [g[len(g) // 2] for g in by.values()] + [g[0] for g in by.values()]
torch.manual_seed(0)  # the untrained student's weights
RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}
cfg = NavSACConfig(**RGB, image_ped_radius=0.8) if sys.argv[1:] == ["rgb"] else NavSACConfig()
collector = InterposedCollector(cfg, HyLEARConfig(), seed=0)
h = hashlib.sha256()
steps = 0
for i, sc in enumerate(scenes):
    ep = collector.episode(sc, 50_000 * (i % 3))  # three points of the anneal
    for name in ("image", "vector", "action", "label", "reward", "next_image", "next_vector", "terminal"):
        a = getattr(ep, name)
        h.update(name.encode())
        h.update(str(a.dtype).encode())
        h.update(a.tobytes())
    h.update(repr((ep.env_steps, ep.crash, ep.goal, ep.ret, ep.weights_version)).encode())
    steps += ep.env_steps
print(json.dumps({"scenes": len(scenes), "env_steps": steps, "sha": h.hexdigest()[:16]}))
