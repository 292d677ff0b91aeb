"""The layered observation (issue 21): reach, pedestrians' velocity, unseen cells, no previous action."""

from __future__ import annotations

import math

import numpy as np
import pytest
from actor_helpers import crafted_actors

from hylear_sumo import config
from hylear_sumo.learning.configs import A2CConfig, HyLEAPConfig, ImageConfig, NavSACConfig
from hylear_sumo.observation.encoder import ObservationSpec
from hylear_sumo.observation.image import LAYER_NAMES, LAYERED_IMAGE, OBSERVATION_IMAGE
from hylear_sumo.observation.layers import (
    GROUND,
    PED_FORWARD,
    PED_LEFT,
    PEDESTRIANS,
    ROUTE,
    UNSEEN,
    VEHICLES,
    LayerRenderer,
    level_velocity,
    velocity_level,
)
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.network import Network
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE

SP = LAYERED_IMAGE


@pytest.fixture(scope="module")
def renderer() -> LayerRenderer:
    return LayerRenderer(Network("straight").road_map, SP)


def _ahead(ego, forward, left=0.0):
    x, y, h = ego
    return (x + forward * math.cos(h) - left * math.sin(h), y + forward * math.sin(h) + left * math.cos(h))


def test_the_view_reaches_beyond_the_visibility_range():
    assert SP.ego_row * SP.resolution >= 50.0 >= config.VISIBILITY_RANGE - 1e-9
    assert SP.shape == (60, 40, len(LAYER_NAMES))


@pytest.mark.parametrize("heading", [0.0, 0.7, math.pi])
def test_a_pedestrian_45_m_ahead_is_in_the_image(renderer, heading):
    ego = (20.0, -2.0, heading) if heading != math.pi else (120.0, 2.0, heading)
    ped = _ahead(ego, 45.0)
    img = renderer.draw(ego, actors=crafted_actors([PEDESTRIAN], [ped]))
    row, col = renderer.pixel_of(ego, ped)
    assert row == SP.ego_row - 45 and col == SP.ego_col
    assert img[row, col, PEDESTRIANS] == config.LAYER_FULL
    assert 1 <= (img[..., PEDESTRIANS] > 0).sum() <= 9  # one small disc
    assert img[row, col, UNSEEN] == 0  # 45 m from the eye, nothing in between: seen


@pytest.mark.parametrize("heading", [0.0, 0.7, -2.0])
@pytest.mark.parametrize("velocity", [(0.0, 1.3), (-0.55, 0.0), (2.85, -1.0)])
def test_a_pedestrians_velocity_is_recoverable_in_the_egos_frame(renderer, heading, velocity):
    ego = (60.0, -2.0, heading)
    ped = _ahead(ego, 20.0, 3.0)
    img = renderer.draw(ego, actors=crafted_actors([PEDESTRIAN], [ped], velocity=[velocity]))
    disc = img[..., PEDESTRIANS] > 0
    assert disc.any()
    c, s = math.cos(heading), math.sin(heading)
    fwd, left = velocity[0] * c + velocity[1] * s, -velocity[0] * s + velocity[1] * c
    got_fwd = level_velocity(img[..., PED_FORWARD][disc])
    got_left = level_velocity(img[..., PED_LEFT][disc])
    step = 0.5 / config.LAYER_VELOCITY_SCALE  # half a level
    assert np.allclose(got_fwd, fwd, atol=step) and np.allclose(got_left, left, atol=step)
    # away from the disc the velocity channels read 0 m/s
    assert (level_velocity(img[..., PED_FORWARD][~disc]) == 0.0).all()


def test_velocity_levels_round_trip_and_clip():
    v = np.array([-3.2, -1.0, 0.0, 0.025, 2.85, 3.1])
    assert np.allclose(level_velocity(velocity_level(v)), v, atol=0.5 / config.LAYER_VELOCITY_SCALE)
    assert velocity_level(100.0) == 255 and velocity_level(-100.0) == 0


def test_a_cell_behind_a_parked_car_is_marked_unseen(renderer):
    ego = (40.0, -2.0, 0.0)
    car = _ahead(ego, 15.0, -3.5)  # parked on the right, 15 m ahead
    img = renderer.draw(ego, actors=crafted_actors([VEHICLE], [car]))
    behind = renderer.pixel_of(ego, _ahead(ego, 30.0, -7.0))  # beyond the car on the eye's line to it
    beside = renderer.pixel_of(ego, _ahead(ego, 30.0, 4.0))  # the open road to the left
    assert img[behind + (UNSEEN,)] == config.LAYER_FULL
    assert img[beside + (UNSEEN,)] == 0
    assert img[renderer.pixel_of(ego, car) + (VEHICLES,)] == config.LAYER_FULL
    # on an empty road only what lies beyond the visibility range is unseen
    empty = renderer.draw(ego)
    assert empty[behind + (UNSEEN,)] == 0
    assert empty[0, SP.ego_col, UNSEEN] == config.LAYER_FULL  # 55 m ahead of the centre: out of range
    assert empty[10, SP.ego_col, UNSEEN] == 0  # 45 m: in range


def test_ground_route_and_ego(renderer):
    from hylear_sumo.geometry import Polyline

    ego = (60.0, -2.0, 0.0)
    path = Polyline(np.array([[0.0, -2.0], [200.0, -2.0]]))
    img = renderer.draw(ego, planned=path)
    assert img[SP.ego_row - 30, SP.ego_col + 3, GROUND] == config.LAYER_GROUND_LEVELS[2]  # 3 m right: sidewalk
    assert img[SP.ego_row - 30, SP.ego_col - 4, GROUND] == config.LAYER_GROUND_LEVELS[1]  # 4 m left: road
    assert img[SP.ego_row - 50, SP.ego_col, ROUTE] == config.LAYER_FULL  # the plan, 50 m ahead
    assert img[SP.ego_row, SP.ego_col, VEHICLES] == config.LAYER_EGO
    assert img[SP.ego_row - 30, SP.ego_col + 10, ROUTE] == 0


def test_the_layered_vector_leaves_the_previous_action_out():
    from hylear_sumo.envs import CTSEnv

    for image, shows in ((SP, False), (OBSERVATION_IMAGE, True)):
        spec = ObservationSpec(image=image)
        assert spec.previous_action is shows
        env = CTSEnv(scenes=[Scene("01", ped_speed=1.5, trigger=20.0)], image=image)
        obs, _ = env.reset(seed=0)
        obs, *_ = env.step(2)  # brake
        assert obs["image"].shape == image.shape
        assert bool(obs["vector"][2:].sum() == 1.0) is shows
        env.close()
    assert ObservationSpec(image=SP, previous_action=True).previous_action is True


def test_learners_default_to_the_layered_image_and_old_configs_read_as_rgb():
    for cls in (NavSACConfig, A2CConfig, HyLEAPConfig):
        cfg = cls()
        assert cfg.observation == "layers" and cfg.image.layers and cfg.image.shape == SP.shape
        old = {k: v for k, v in cfg.to_dict().items() if k != "observation"}
        old.update(image_height=48, image_width=48, image_resolution=0.8, image_ego_row=42, image_ped_radius=0.8)
        legacy = cls.from_dict(old)
        assert legacy.observation == "rgb" and legacy.image.shape == (48, 48, 3)
        assert cls.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(ValueError, match="observation must be one of"):
        ImageConfig(observation="depth")


def test_the_env_draws_layers_from_observed_states():
    from hylear_sumo.envs import CTSEnv

    env = CTSEnv(scenes=[Scene("03", ped_speed=1.0, trigger=0.0)], image=SP)  # a walker behind a parked car
    env.reset(seed=0)
    for _ in range(100):  # the parked car 84 m down the road comes within 50 m
        obs, *_ = env.step(0)
    img = obs["image"]
    assert img.shape == SP.shape
    assert (img[..., VEHICLES] == config.LAYER_FULL).any()  # the parked car
    shadow = (img[..., UNSEEN] == config.LAYER_FULL) & (img[..., VEHICLES] == 0) & (np.arange(SP.height) > 10)[:, None]
    assert shadow.any()  # cells in range hidden behind it
    assert not img[..., PEDESTRIANS].any()  # the hidden walker is not drawn
    env.close()
