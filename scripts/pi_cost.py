"""Issue 20 item 2: the policy's π(·|s) for one observation, torch's forward pass against the collectors'
compiled one (hylear_sumo/learning/policy_kernel.py), in process time per call, warm (the same call 300
times) and cold (32 MB of other memory traffic between calls, as the simulation and the planners make
in a collector); for the 48 x 48 RGB picture of the shipped HyLEAR and the layered default.

    OMP_NUM_THREADS=1 PYTHONPATH=. python scripts/pi_cost.py
"""

import time

import numpy as np
import torch

from hylear_sumo.learning.configs import NavSACConfig
from hylear_sumo.learning.navsac import NavSACPolicy
from hylear_sumo.learning.policy_kernel import CompiledPolicy
from hylear_sumo.observation.encoder import VECTOR_SIZE

torch.set_num_threads(1)
RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}
junk = np.zeros(4_000_000)


@torch.inference_mode()
def with_torch(net, image, vector):
    return torch.softmax(net.logits(torch.from_numpy(image)[None], torch.from_numpy(vector)[None]), 1)[0].numpy()


def compiled_pi(compiled, image, vector):
    return compiled.probabilities(image, vector)


for name, kw in (("rgb 48x48", {**RGB, "image_ped_radius": 0.8}), ("layered", {})):
    cfg = NavSACConfig(**kw)
    torch.manual_seed(0)
    net = NavSACPolicy(cfg).eval()
    compiled = CompiledPolicy(net)
    rng = np.random.default_rng(0)
    image = rng.integers(0, 255, cfg.image.shape, dtype=np.uint8)
    vector = rng.standard_normal(VECTOR_SIZE).astype(np.float32)
    compiled_pi(compiled, image, vector)  # compile (or load the cache)
    for rnd in (1, 2):
        for label, f, model in (("torch", with_torch, net), ("compiled", compiled_pi, compiled)):
            for cold in (False, True):
                total = 0.0
                for _ in range(300):
                    if cold:
                        junk += 1.0
                    t0 = time.process_time()
                    f(model, image, vector)
                    total += time.process_time() - t0
                print(f"{name} round {rnd} {label:8s} {'cold' if cold else 'warm'} {total / 300 * 1e3:.3f} ms")
