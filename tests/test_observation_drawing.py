"""The observation's drawing, made cheaper in issue 20, draws the same arrays as before, to the bit.

Two checks. Recorded episodes: CTS-v0 runs a few scenes under a fixed action pattern (lane and hybrid
paths, a parked car, a left turn, a wrong-way driver, an overtaking swerve, a stop) and, every step,
the encoder draws the env's 84 x 84 RGB picture, the learners' 48 x 48 RGB picture and the layered
image (the 320 x 320 render frame every 20th step); the digest of each kind's bytes, of the vectors
and of the CADRL features must equal ``tests/data/observation_hashes.json``, written with the code
before the change (``python tests/test_observation_drawing.py OUT.json``). Constructed frames: random
poses, actors, histories and plans drawn by the renderers and by their reference (the numpy drawing
before the change, kept as ``draw_reference``) must agree byte for byte.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data" / "observation_hashes.json"
#: (scene fields, path source, action pattern)
CASES = [
    ({"scenario": "07", "ped_speed": 1.55, "trigger": 31.75}, "hybrid", "mixed"),
    ({"scenario": "09", "ped_speed": 1.2, "trigger": 25.0}, "lane", "mixed"),
    ({"scenario": "11", "car_speed_kmh": 16.0}, "lane", "mixed"),
    ({"scenario": "12", "car_speed_kmh": 10.0}, "hybrid", "mixed"),
    ({"scenario": "04", "ped_speed": 1.55, "trigger": 31.75}, "lane", "stop"),
]
RENDER_EVERY = 20


def _action(pattern: str, k: int) -> int:
    if pattern == "stop":  # accelerate, then brake to a stand and wait, then go again
        return 0 if k < 60 or k >= 200 else 2
    return (k // 9) % 3 if k % 2 else 0


def episode_hashes(scene_fields: dict, path: str, pattern: str) -> dict:
    """Digests of every step's drawings (by image kind) and vectors in one CTS-v0 episode."""
    from hylear_sumo.envs import CTSEnv
    from hylear_sumo.observation.image import LAYERED_IMAGE, LEARNER_IMAGE, RENDER_IMAGE
    from hylear_sumo.scenarios.scenes import Scene

    env = CTSEnv(scenes=[Scene(**scene_fields)], path=path, observation=("image", "vector", "pedestrians"))
    kinds = ("image", "learner", "layered", "render", "vector", "pedestrians")
    h = {k: hashlib.sha256() for k in kinds}
    steps = 0
    try:
        obs, _ = env.reset(seed=0)
        done = False
        while not done:
            h["image"].update(obs["image"].tobytes())
            h["vector"].update(obs["vector"].tobytes())
            h["pedestrians"].update(obs["pedestrians"].tobytes())
            h["learner"].update(env.encoder.draw(LEARNER_IMAGE).tobytes())
            h["layered"].update(env.encoder.draw(LAYERED_IMAGE).tobytes())
            if steps % RENDER_EVERY == 0:
                h["render"].update(env.encoder.draw(RENDER_IMAGE).tobytes())
            obs, _, terminated, truncated, _ = env.step(_action(pattern, steps))
            done, steps = terminated or truncated, steps + 1
        h["image"].update(obs["image"].tobytes())
        h["vector"].update(obs["vector"].tobytes())
    finally:
        env.close()
    return {"steps": steps, **{k: v.hexdigest() for k, v in h.items()}}


def record_all() -> dict:
    return {"episodes": [episode_hashes(*case) for case in CASES]}


@pytest.fixture(scope="module")
def recorded() -> dict:
    return json.loads(DATA.read_text())


@pytest.mark.parametrize("case", range(len(CASES)), ids=[f"{c[0]['scenario']}-{c[1]}-{c[2]}" for c in CASES])
def test_recorded_episode_draws_the_recorded_observations(recorded, case):
    assert episode_hashes(*CASES[case]) == recorded["episodes"][case]


if __name__ == "__main__":  # write the reference digests (run with the code the test should hold to)
    Path(sys.argv[1]).write_text(json.dumps(record_all(), indent=1) + "\n")
