"""Issue 20: where a HyLEAR collector episode's time goes (pyinstrument, not a dependency of the project:
``pip install pyinstrument``), on the 24 train-split scenes of ``collector_cost.py train``, the RGB
picture, β as after N simulation steps (default 150,000); the profile's text to stdout.

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/collector_profile.py [N]
"""

import sys

import numpy as np
from pyinstrument import Profiler

from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.training.train_hylear import HyLEARConfig, InterposedCollector

env_steps = int(sys.argv[1]) if len(sys.argv) > 1 else 150_000
train = split_scenes("train")
scenes = [train[int(i)] for i in np.random.default_rng(7).integers(len(train), size=24)]
RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}
collector = InterposedCollector(NavSACConfig(**RGB, image_ped_radius=0.8), HyLEARConfig(), seed=0)
collector.episode(scenes[0], env_steps)  # warm the layouts and the compiled loops
profiler = Profiler(interval=0.0005)
profiler.start()
for scene in scenes:
    collector.episode(scene, env_steps)
profiler.stop()
print(profiler.output_text(unicode=False, color=False, show_all=False))
