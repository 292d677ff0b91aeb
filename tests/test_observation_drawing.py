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

import numpy as np
import pytest
from actor_helpers import crafted_actors

from hylear_sumo.geometry import Polyline
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE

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


# --- constructed frames against the numpy reference ----------------------------------------------------------
def _random_walk(rng, start, n, step, stops=True) -> np.ndarray:
    """``n`` points from ``start``, steps of up to ``step`` metres, some repeated (a stop)."""
    moves = rng.normal(size=(n - 1, 2)) * step
    if stops:
        moves[rng.random(n - 1) < 0.3] = 0.0
    return np.vstack([start, start + np.cumsum(moves, axis=0)])


def _random_frame(rng, road_map, k: int) -> dict:
    """A frame: the ego anywhere on the raster or beyond, actors near and far, histories and a plan."""
    ny, nx = road_map.classes.shape
    ox, oy = road_map.origin
    lo = np.array([ox - 20.0, oy - 20.0])
    hi = np.array([ox + nx * road_map.resolution + 20.0, oy + ny * road_map.resolution + 20.0])
    x, y = rng.uniform(lo, hi)
    if k % 4 == 0:  # a heading along the axes: points on pixel centres and edges, ties of rint
        h = float(rng.integers(-4, 5)) * np.pi / 2
        x, y = np.round((x, y), 1)
    else:
        h = float(rng.uniform(-4.0, 4.0))
    n = int(rng.integers(0, 12))
    kinds = rng.choice([PEDESTRIAN, VEHICLE], n)
    xy = np.array([x, y]) + rng.normal(size=(n, 2)) * rng.choice([3.0, 15.0, 60.0], (n, 1))
    actors = crafted_actors(
        list(kinds),
        xy,
        heading=rng.uniform(-4.0, 4.0, n),
        velocity=rng.normal(size=(n, 2)) * 2.5,  # some beyond the velocity levels' range
        length=np.where(kinds == PEDESTRIAN, 0.5, rng.uniform(0.5, 12.0, n)),
        width=np.where(kinds == PEDESTRIAN, 0.5, rng.uniform(0.5, 3.0, n)),
    )
    ego_past = _random_walk(rng, (x, y), int(rng.integers(1, 400)), 0.6) if k % 5 else np.zeros((0, 2))
    peds = np.flatnonzero(actors.pedestrians)
    ped_past = [_random_walk(rng, actors.xy[i], int(rng.integers(1, 60)), 0.1) for i in peds]
    planned = None
    if k % 3:
        pts = _random_walk(rng, (x, y) + rng.normal(size=2) * 3.0, int(rng.integers(2, 30)), 4.0, stops=False)
        planned = Polyline(pts)
    return {"ego": (x, y, h), "actors": actors, "ego_past": ego_past, "ped_past": ped_past, "planned": planned}


@pytest.mark.parametrize("spec_name", ["OBSERVATION_IMAGE", "LEARNER_IMAGE", "RENDER_IMAGE", "LAYERED_IMAGE"])
def test_constructed_frames_equal_the_numpy_reference(spec_name):
    from hylear_sumo.observation import image
    from hylear_sumo.observation.image import BirdsEyeRenderer, constant_velocity_prediction
    from hylear_sumo.observation.layers import LayerRenderer
    from hylear_sumo.sim.network import Network

    spec = getattr(image, spec_name)
    rng = np.random.default_rng(20)
    frames = 0
    for layout in ("straight", "tjunction"):
        road_map = Network(layout).road_map
        renderer = (LayerRenderer if spec.layers else BirdsEyeRenderer)(road_map, spec)
        for k in range(60 if spec_name != "RENDER_IMAGE" else 15):
            fr = _random_frame(rng, road_map, k)
            if spec.layers:
                args = {"actors": fr["actors"], "planned": fr["planned"]}
            else:
                seen = fr["actors"].subset(fr["actors"].pedestrians)
                predicted = constant_velocity_prediction(seen, spec.prediction_horizon) if len(seen) else []
                args = {**fr, "ped_predicted": predicted}
                del args["ego"]
            got = renderer.draw(fr["ego"], **args)
            want = renderer.draw_reference(fr["ego"], **args)
            assert got.dtype == want.dtype and got.shape == want.shape
            assert np.array_equal(got, want), (spec_name, layout, k, int((got != want).any(axis=-1).sum()))
            frames += 1
        assert np.array_equal(
            renderer.ground(*fr["ego"]),
            renderer.ground_reference(*fr["ego"]).squeeze(-1) if spec.layers else renderer.ground_reference(*fr["ego"]),
        )
    assert frames > 0


@pytest.mark.parametrize("layers", [False, True])
def test_frames_on_pixel_ties_equal_the_numpy_reference(layers):
    """Heading 0 and every coordinate a multiple of 1/8 m on a 0.25 m grid: points fall on pixel edges
    (the ties of ``rint``), disc and box edges through pixel centres (the ``<=`` of their masks), paths
    whose length is a whole number of sample spacings."""
    from hylear_sumo.observation.image import BirdsEyeRenderer, ImageSpec, constant_velocity_prediction
    from hylear_sumo.observation.layers import LayerRenderer
    from hylear_sumo.sim.network import Network

    spec = ImageSpec(height=40, width=40, resolution=0.25, ego_row=30, ped_draw_radius=0.5, layers=layers)
    renderer = (LayerRenderer if layers else BirdsEyeRenderer)(Network("straight").road_map, spec)
    rng = np.random.default_rng(8)
    for k in range(40):
        ego = (30.0 + rng.integers(-40, 40) / 8.0, -2.0 + rng.integers(-16, 16) / 8.0, 0.0)
        n = int(rng.integers(1, 6))
        kinds = rng.choice([PEDESTRIAN, VEHICLE], n)
        xy = np.array(ego[:2]) + rng.integers(-40, 40, (n, 2)) / 8.0
        actors = crafted_actors(
            list(kinds),
            xy,
            heading=np.zeros(n),
            velocity=rng.integers(-16, 16, (n, 2)) / 8.0,
            length=np.where(kinds == PEDESTRIAN, 0.5, rng.integers(2, 16, n) / 4.0),
            width=np.where(kinds == PEDESTRIAN, 0.5, rng.integers(2, 8, n) / 4.0),
        )
        planned = Polyline(np.array([ego[:2], np.array(ego[:2]) + (rng.integers(8, 40) / 8.0, 0.0)]))
        if layers:
            args = {"actors": actors, "planned": planned}
        else:
            corner = np.array(ego[:2]) - (rng.integers(1, 40) / 8.0, 0.0)
            ego_past = np.array([corner - (0.0, rng.integers(0, 16) / 8.0), corner, corner, ego[:2]])
            seen = actors.subset(actors.pedestrians)
            ped_past = [np.array([p - (0.5, 0.0), p - (0.25, 0.0), p]) for p in seen.xy]
            predicted = constant_velocity_prediction(seen, 1.0) if len(seen) else []
            args = {"actors": actors, "ego_past": ego_past, "planned": planned, "ped_past": ped_past}
            args["ped_predicted"] = predicted
        assert np.array_equal(renderer.draw(ego, **args), renderer.draw_reference(ego, **args)), k


def _uniform_blocks_reference(classes: np.ndarray, shift: int) -> np.ndarray:
    b = 1 << shift
    ny, nx = classes.shape
    padded = np.pad(classes, ((0, -ny % b), (0, -nx % b)), mode="edge")
    cells = padded.reshape(padded.shape[0] // b, b, padded.shape[1] // b, b)
    lo, hi = cells.min(axis=(1, 3)), cells.max(axis=(1, 3))
    return np.where(lo == hi, lo.astype(np.int16), np.int16(-1))


def test_uniform_blocks_and_the_ground_of_a_raster_with_mixed_blocks():
    """The block table marks exactly the blocks whose cells differ; on a raster full of them (random
    classes in patches, uniform regions between) the ground crop still equals numpy's, for any block size."""
    from hylear_sumo import config
    from hylear_sumo.observation import draw_kernel
    from hylear_sumo.observation.image import OBSERVATION_IMAGE, BirdsEyeRenderer
    from hylear_sumo.observation.image_spec import LAYERED_IMAGE
    from hylear_sumo.observation.layers import LayerRenderer
    from hylear_sumo.sim.network import RoadMap

    rng = np.random.default_rng(4)
    classes = np.repeat(np.repeat(rng.integers(0, 3, (37, 61)), 3, axis=0), 5, axis=1).astype(np.uint8)
    classes[rng.random(classes.shape) < 0.02] = 2  # single cells of another class
    for shift in range(5):
        assert np.array_equal(draw_kernel.uniform_blocks(classes, shift), _uniform_blocks_reference(classes, shift))
    road_map = RoadMap(classes, (-3.0, 7.0), 0.1)
    assert (draw_kernel.uniform_blocks(classes, config.GROUND_BLOCK_SHIFT) < 0).mean() > 0.3
    for kind, spec in ((BirdsEyeRenderer, OBSERVATION_IMAGE), (LayerRenderer, LAYERED_IMAGE)):
        renderer = kind(road_map, spec)
        for _ in range(30):
            x, y, h = rng.uniform(-8.0, 35.0), rng.uniform(0.0, 20.0), rng.uniform(-4.0, 4.0)
            want = renderer.ground_reference(x, y, h)
            assert np.array_equal(renderer.ground(x, y, h), want[..., 0] if spec.layers else want)


def test_constructed_frames_paint_what_they_show():
    """The constructed frames are not blank: a vehicle's box, a disc, paths and unseen cells appear (so
    the equality above compares drawn pixels, not two empty images)."""
    from hylear_sumo.observation.image import (
        COLOUR_EGO_PAST,
        COLOUR_PED_PREDICTED,
        COLOUR_VEHICLE,
        LEARNER_IMAGE,
        BirdsEyeRenderer,
    )
    from hylear_sumo.sim.network import Network

    renderer = BirdsEyeRenderer(Network("straight").road_map, LEARNER_IMAGE)
    ego = (30.0, -2.0, 0.0)
    actors = crafted_actors([PEDESTRIAN, VEHICLE], [(40.0, 3.0), (50.0, -2.0)], velocity=[(0.0, 1.0), (0.0, 0.0)])
    past = np.array([(45.0, -2.0), (40.0, -2.0), (40.0, -2.0), (31.0, -2.0)])  # drawn ahead, where it shows
    predicted = [np.array([(40.0, 3.0), (40.0, 6.0)])]
    img = renderer.draw(ego, actors=actors, ego_past=past, ped_predicted=predicted)
    assert np.array_equal(img, renderer.draw_reference(ego, actors=actors, ego_past=past, ped_predicted=predicted))
    painted = {c: (img == c).all(axis=-1).sum() for c in (COLOUR_EGO_PAST, COLOUR_PED_PREDICTED, COLOUR_VEHICLE)}
    assert painted[COLOUR_EGO_PAST] >= 10  # 14 m at 0.8 m/px, less what the ego's box covers
    assert painted[COLOUR_PED_PREDICTED] >= 2  # 3 m, less the disc
    assert painted[COLOUR_VEHICLE] >= 10


if __name__ == "__main__":  # write the reference digests (run with the code the test should hold to)
    Path(sys.argv[1]).write_text(json.dumps(record_all(), indent=1) + "\n")
