"""The Gymnasium env: registration, API conformance, determinism, vector envs, SB3, the image."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import time

import gymnasium as gym
import numpy as np
import pytest
from actor_helpers import crafted_actors
from gymnasium.utils.env_checker import check_env

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.envs import ENV_ID, CTSEnv, SharedSimulationError, make_vector_env
from hylear_sumo.observation.image import (
    COLOUR_EGO,
    COLOUR_PEDESTRIAN,
    COLOUR_ROAD,
    COLOUR_SIDEWALK,
    OBSERVATION_IMAGE,
    BirdsEyeRenderer,
)
from hylear_sumo.observation.reward import REWARD, step_reward
from hylear_sumo.planning.paths import PathSourceError
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.catalogue import ScenarioError
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.network import Network
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE

SCENE_01 = Scene("01", ped_speed=1.5, trigger=20.0)


def test_make_works_in_a_fresh_interpreter_without_importing_the_package():
    code = (
        "import gymnasium as gym\n"
        f"env = gym.make({ENV_ID!r}, scenario='01', split='train', path='lane', render_mode=None)\n"
        "obs, info = env.reset(seed=0)\n"
        "print(type(env.unwrapped).__name__, sorted(obs), info['scene']['scenario'])\n"
        "env.close()\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd="/")
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split() == ["CTSEnv", "['image',", "'vector']", "01"]


def test_check_env_passes():
    env = gym.make(ENV_ID, scenario="01", render_mode="rgb_array")
    check_env(env.unwrapped)
    env.close()


def test_spaces_and_options():
    env = CTSEnv(scenario=["1", "03"], observation="vector", max_steps=20)
    assert set(env.observation_space.spaces) == {"vector"}
    assert env.action_space == gym.spaces.Discrete(3)
    assert {s.scenario for s in env.scenes} == {"01", "03"}
    obs, info = env.reset(seed=3)
    assert obs["vector"].dtype == np.float32 and obs["vector"].shape == (5,)
    assert not obs["vector"].any()  # no reward yet, standing, no previous action
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(2)  # brake at standstill: stays put
    assert truncated and not terminated
    assert info["metrics"]["steps"] == 20 and not info["metrics"]["crash"]
    assert obs["vector"][0] == pytest.approx(reward)
    assert list(obs["vector"][2:]) == [0.0, 0.0, 1.0]
    assert info["reward_terms"]["pointless_action"] == -REWARD.pointless_action
    with pytest.raises(RuntimeError):
        env.step(0)
    env.close()


def test_bad_options_give_clear_errors():
    with pytest.raises(PathSourceError, match="unknown path source"):
        CTSEnv(scenario="01", path="nope")
    with pytest.raises(ScenarioError, match="test and quick"):
        CTSEnv(scenario="10", split="train")
    with pytest.raises(ValueError, match="observation"):
        CTSEnv(scenario="01", observation=("image", "lidar"))
    with pytest.raises(ValueError, match="max_steps"):
        CTSEnv(scenario="01", max_steps=config.MAX_STEPS + 1)


def _rollout(seed: int, actions: np.ndarray) -> list[dict]:
    env = CTSEnv(split="train")
    obs, info = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, _, terminated, truncated, info = env.step(int(a))
        out.append(obs)
        if terminated or truncated:
            obs, info = env.reset()
            out.append(obs)
    env.close()
    return out


def test_same_seed_same_observations():
    actions = np.random.default_rng(7).integers(0, 3, size=150)
    a, b = _rollout(11, actions), _rollout(11, actions)
    assert len(a) == len(b)
    for oa, ob in zip(a, b, strict=True):
        assert np.array_equal(oa["image"], ob["image"]) and np.array_equal(oa["vector"], ob["vector"])
    c = _rollout(12, actions[:5])
    assert not all(np.array_equal(x["image"], y["image"]) for x, y in zip(a, c, strict=False))


def test_episode_metrics_match_the_runner():
    """The same actions give the metrics that ``hylear-sumo run`` reports (exec time aside)."""
    env = CTSEnv(scenes=[SCENE_01])
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, info = env.step(0)
        done = terminated or truncated
    env.close()
    from hylear_sumo.sim.session import Session

    with Session() as session:
        ref = run_episode(SCENE_01, make_agent("constant"), session).metrics.to_dict()
    got = info["metrics"]
    for key in ("exec_ms", "exec_ms_p50", "exec_ms_p95"):
        ref.pop(key), got.pop(key)
    assert got == ref
    assert got["goal"] == terminated


def test_interleaving_two_envs_in_one_process_raises():
    a = CTSEnv(scenario="01")
    b = CTSEnv(scenario="02")
    a.reset(seed=0)
    a.step(0)
    b.reset(seed=0)
    b.step(0)
    with pytest.raises(SharedSimulationError, match="subprocesses"):
        a.step(0)
    a.reset(seed=0)  # a reset takes the simulation back
    a.step(0)
    a.close()
    b.close()


def test_vector_env_of_two_subprocesses_steps_in_parallel():
    envs = make_vector_env(2, scenario="01", observation=("image", "vector"))
    try:
        obs, info = envs.reset(seed=[1, 2])
        assert obs["image"].shape == (2, *OBSERVATION_IMAGE.shape)
        pids = envs.get_attr("sim_pid")
        assert len(set(pids)) == 2 and os.getpid() not in pids
        for _ in range(30):
            envs.step_async(np.array([0, 2]))  # both workers step at once
            obs, reward, terminated, truncated, info = envs.step_wait()
        assert reward.shape == (2,)
        speeds = obs["vector"][:, 1] * config.SPEED_LIMIT
        assert speeds[0] == pytest.approx(30 * config.STEP_LENGTH * config.ACCELERATE_ACCEL, abs=1e-5)
        assert speeds[1] == 0.0  # each worker ran its own actions
        assert list(info["scene"]["scenario"]) == ["01", "01"]
    finally:
        envs.close()


def test_make_vec_defaults_to_subprocesses():
    envs = gym.make_vec(ENV_ID, num_envs=2, scenario="01", observation="vector")
    try:
        assert isinstance(envs, gym.vector.AsyncVectorEnv)
    finally:
        envs.close()


def test_stable_baselines3_trains_on_it():
    """PPO with the MultiInputPolicy (NatureCNN on the image, MLP on the vector) for 2,048 steps."""
    sb3 = pytest.importorskip("stable_baselines3")
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # small batches: more threads only contend (10x slower on 2 busy cores)
    try:
        env = CTSEnv(scenario="01", max_steps=200)
        t0 = time.perf_counter()
        model = sb3.PPO("MultiInputPolicy", env, n_steps=256, batch_size=128, n_epochs=2, seed=0, device="cpu")
        before = [p.detach().clone() for p in model.policy.parameters()]
        model.learn(total_timesteps=2048)
        assert model.num_timesteps >= 2048
        # it learned from the env: the policy's weights moved, and its episodes (200 steps at most) are
        # the env's, with returns within what the reward allows (a crash costs at most 1.1, each step
        # at most 0.0012 + 0.0025 + 0.001 + 0.00005, a goal earns 1)
        assert any(not torch.equal(a, b.detach()) for a, b in zip(before, model.policy.parameters()))
        episodes = list(model.ep_info_buffer)
        assert len(episodes) >= 2048 // 200
        worst = -(1.1 + 200 * (0.0012 + 0.0025 + 0.001 + 0.00005))
        assert all(e["l"] <= 200 and worst <= e["r"] <= 1.0 for e in episodes)
        # the trained policy drives a whole episode through the env, which reports its metrics
        obs, _ = env.reset(seed=0)
        steps, done = 0, False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            assert env.action_space.contains(int(action))
            obs, _, terminated, truncated, info = env.step(int(action))
            steps, done = steps + 1, terminated or truncated
        assert steps <= 200 and info["metrics"]["steps"] == steps
        env.close()
        assert time.perf_counter() - t0 < 120
    finally:
        torch.set_num_threads(threads)


# --- the image ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("heading", [0.0, 0.6, math.pi])
def test_image_shows_the_pedestrian_in_front_of_the_ego(heading):
    """A pedestrian 10 m ahead of the ego sits 20 px above it, whatever the heading (heading up)."""
    renderer = BirdsEyeRenderer(Network("straight").road_map, OBSERVATION_IMAGE)
    ego = (60.0, -2.0, heading)
    ahead = (ego[0] + 10.0 * math.cos(heading), ego[1] + 10.0 * math.sin(heading))
    img = renderer.draw(ego, actors=crafted_actors([PEDESTRIAN], [ahead], [0.0]))
    sp = OBSERVATION_IMAGE
    assert tuple(img[sp.ego_row - 20, sp.ego_col]) == COLOUR_PEDESTRIAN
    assert tuple(img[sp.ego_row, sp.ego_col]) == COLOUR_EGO
    assert (img == COLOUR_PEDESTRIAN).all(axis=-1).sum() <= 9  # a small disc, nothing else red
    assert renderer.pixel_of(ego, ahead) == (sp.ego_row - 20, sp.ego_col)


def test_image_ground_is_heading_up_with_the_sidewalk_to_the_right():
    renderer = BirdsEyeRenderer(Network("straight").road_map, OBSERVATION_IMAGE)
    sp = OBSERVATION_IMAGE
    img = renderer.draw((60.0, -2.0, 0.0))
    # the ego drives on the right lane (centre 2 m right of the road centre); the right sidewalk
    # begins 2 m to its right, the left one 6 m to its left
    assert tuple(img[sp.ego_row - 30, sp.ego_col + 6]) == COLOUR_SIDEWALK
    assert tuple(img[sp.ego_row - 30, sp.ego_col - 8]) == COLOUR_ROAD
    assert tuple(img[sp.ego_row - 30, sp.ego_col - 16]) == COLOUR_SIDEWALK
    flipped = renderer.draw((60.0, 2.0, math.pi))  # the other lane, the other way: the mirror image
    assert tuple(flipped[sp.ego_row - 30, sp.ego_col + 6]) == COLOUR_SIDEWALK


def test_env_image_shows_a_visible_pedestrian_and_hides_a_hidden_one():
    env = CTSEnv(scenes=[SCENE_01])
    env.reset(seed=0)
    for _ in range(110):  # 38 m driven in 5.5 s: the pedestrian 32 m ahead on the far kerb, in view
        obs, *_ = env.step(0)
    state = env.state
    ped = int(np.flatnonzero(state.actors.kind == PEDESTRIAN)[0])
    assert state.actors.visible[ped]
    renderer = env.encoder.renderer(env.image_spec)
    px = renderer.pixel_of((state.ego.x, state.ego.y, state.ego.heading), state.actors.xy[ped])
    assert px is not None and tuple(obs["image"][px]) == COLOUR_PEDESTRIAN
    env.close()
    hidden = CTSEnv(scenes=[Scene("03", ped_speed=1.0, trigger=0.0)])  # never steps out from behind the car
    hidden.reset(seed=0)
    for _ in range(110):
        obs, *_ = hidden.step(0 if hidden.state.ego.speed < 8.0 else 1)
    st = hidden.state
    assert not st.actors.visible[st.actors.kind == PEDESTRIAN].any()
    assert (st.actors.kind == VEHICLE).any()
    assert not (obs["image"] == COLOUR_PEDESTRIAN).all(axis=-1).any()
    hidden.close()


def test_render_returns_rgb_frames():
    env = CTSEnv(scenario="02", render_mode="rgb_array")
    assert env.render() is None  # nothing to show before reset
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    env.close()


# --- the reward ---------------------------------------------------------------------------------------------
def _reward(**kw):
    base = dict(
        crash=False,
        goal=False,
        impact_speed=0.0,
        d_goal=50.0,
        route_length=100.0,
        on_sidewalk=False,
        action=1,
        previous_action=1,
        speed_before=5.0,
    )
    base.update(kw)
    return step_reward(**base)


def test_reward_terms_of_section_7():
    r, terms = _reward()
    assert r == pytest.approx(-0.0012 * 0.5**0.8)
    r, terms = _reward(crash=True, impact_speed=config.SPEED_LIMIT)
    assert terms["crash"] == pytest.approx(-1.1)
    assert _reward(goal=True, d_goal=0.0)[0] == pytest.approx(1.0)
    assert _reward(on_sidewalk=True)[1]["sidewalk"] == -0.0025
    assert _reward(action=2, speed_before=0.0)[1]["pointless_action"] == -0.001
    assert _reward(action=0, speed_before=config.SPEED_LIMIT)[1]["pointless_action"] == -0.001
    assert _reward(action=0, speed_before=5.0)[1]["pointless_action"] == 0.0
    assert _reward(action=1, previous_action=0)[1]["switch"] == -0.00005
    assert _reward(action=2, previous_action=0)[1]["switch"] == -0.00005
    assert _reward(action=0, previous_action=1)[1]["switch"] == 0.0
