"""One observation encoder for the env and for policy agents (benchmark.md section 7).

The Gymnasium env and an agent that runs a trained policy in ``hylear-sumo run`` / ``bench`` must
show the network the same arrays: so both feed this encoder with what they see each step and ask it
for the observation. It keeps the episode's history (the ego's past positions, each pedestrian's
positions while it was visible) and the last step's reward and action.

Protocol, per episode::

    enc.reset(road_map, state, planned)          # the observed state after reset, the plan to follow
    enc.update(state, planned, action, reward)   # after every environment step
    obs = enc.encode()                           # whenever an observation is needed

``state`` is what the agent may observe (``WorldState.observed()``): every vehicle and the pedestrians
in line of sight. ``planned`` is the path the next step follows. Encoding is the costly part (the
image); history is recorded every step, so encoding only at decision steps is cheap and exact.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import N_ACTIONS
from hylear_sumo.geometry import Polyline
from hylear_sumo.observation.image import (
    OBSERVATION_IMAGE,
    BirdsEyeRenderer,
    ImageSpec,
    Predictor,
    constant_velocity_prediction,
)
from hylear_sumo.observation.layers import LayerRenderer
from hylear_sumo.observation.reward import reward_after_step
from hylear_sumo.sim.network import RoadMap
from hylear_sumo.sim.world import WorldState

#: The parts of the default observation (the env's and NavSAC's).
OBSERVATION_PARTS = ("image", "vector")
#: Parts an observation may hold besides: ``pedestrians``, the CADRL-style features of A2C-CADRL-p.
EXTRA_PARTS = ("pedestrians",)
VECTOR_SIZE = 2 + N_ACTIONS
#: Bounds of the vector part: last reward (a crash at the limit earns -1.1 plus shaping), speed, one-hot.
VECTOR_LOW = np.array([-2.0, 0.0] + [0.0] * N_ACTIONS, dtype=np.float32)
VECTOR_HIGH = np.array([2.0, 1.0] + [1.0] * N_ACTIONS, dtype=np.float32)
#: The ``pedestrians`` part (CADRL, Chen et al. 2017): one row per nearest visible pedestrian, nearest
#: first, zeros where there are fewer: position and velocity relative to the ego in the ego's frame
#: (x ahead, y to the left; the velocity is the pedestrian's minus the ego's), its radius, and 1 for a
#: row that holds a pedestrian.
CADRL_PEDESTRIANS = 3
PEDESTRIAN_FEATURES = ("x", "y", "vx", "vy", "radius", "present")
CADRL_POSITION_SCALE = 20.0  # m per unit of x, y
CADRL_VELOCITY_SCALE = config.SPEED_LIMIT  # m/s per unit of vx, vy
PEDESTRIANS_LOW = np.array([-5.0, -5.0, -3.0, -3.0, 0.0, 0.0], dtype=np.float32)
PEDESTRIANS_HIGH = np.array([5.0, 5.0, 3.0, 3.0, 2.0, 1.0], dtype=np.float32)


@dataclass(frozen=True)
class ObservationSpec:
    """Which parts an observation holds and how its image is drawn."""

    parts: tuple[str, ...] = OBSERVATION_PARTS
    image: ImageSpec = OBSERVATION_IMAGE
    #: Whether the vector shows the previous action (one-hot): None = as the image's kind says, yes for
    #: the RGB picture, no for the layered image (a policy that sees its own last brake can hold it for
    #: ever: docs/learning.md, "The layered observation"). Its entries stay, at zero, so that every
    #: network reads the same vector size.
    previous_action: bool | None = None

    def __post_init__(self) -> None:
        if self.previous_action is None:
            object.__setattr__(self, "previous_action", not self.image.layers)
        parts = (self.parts,) if isinstance(self.parts, str) else tuple(self.parts)
        allowed = OBSERVATION_PARTS + EXTRA_PARTS
        bad = [p for p in parts if p not in allowed]
        if bad or not parts or len(set(parts)) != len(parts):
            raise ValueError(f"observation must name some of {allowed} once each, got {parts}")
        object.__setattr__(self, "parts", parts)


class ObservationEncoder:
    """Turns the observed world states of one episode into the observations of section 7."""

    def __init__(self, spec: ObservationSpec = ObservationSpec(), predictor: Predictor = constant_velocity_prediction):
        self.spec = spec
        self.predictor = predictor
        self._renderers: dict[int, tuple[RoadMap, BirdsEyeRenderer]] = {}
        #: the last (image spec, road map, renderer) asked for: the usual next answer, without hashing
        self._last_renderer: tuple | None = None
        self._road_map: RoadMap | None = None
        self._state: WorldState | None = None

    # --- the protocol --------------------------------------------------------------------------------------
    def reset(self, road_map: RoadMap, state: WorldState, planned: Polyline | None) -> None:
        self._road_map = road_map
        self._ego_hist = np.zeros((config.MAX_STEPS + 1, 2))
        self._n = 0
        #: each pedestrian's positions while visible: a buffer (grown by doubling) and its row count
        self._ped_hist: dict[str, list] = {}
        self.last_reward = 0.0
        self.previous_action: int | None = None
        self._record(state, planned)

    def update(self, state: WorldState, planned: Polyline | None, action: int, reward: float) -> None:
        if self._state is None:
            raise RuntimeError("ObservationEncoder.update before reset")
        self.last_reward = float(reward)
        self.previous_action = int(action)
        self._record(state, planned)

    def encode(self) -> dict[str, np.ndarray]:
        if self._state is None:
            raise RuntimeError("ObservationEncoder.encode before reset")
        obs = {}
        if "image" in self.spec.parts:
            obs["image"] = self.draw(self.spec.image)
        if "vector" in self.spec.parts:
            obs["vector"] = self.vector()
        if "pedestrians" in self.spec.parts:
            obs["pedestrians"] = self.pedestrians()
        return obs

    # --- parts ----------------------------------------------------------------------------------------------
    def vector(self) -> np.ndarray:
        vec = np.zeros(VECTOR_SIZE, dtype=np.float32)
        vec[0] = np.clip(self.last_reward, VECTOR_LOW[0], VECTOR_HIGH[0])
        vec[1] = min(max(self._state.ego.speed / config.SPEED_LIMIT, 0.0), 1.0)
        if self.previous_action is not None and self.spec.previous_action:
            vec[2 + self.previous_action] = 1.0
        return vec

    def pedestrians(self) -> np.ndarray:
        """The CADRL features of the nearest visible pedestrians, (CADRL_PEDESTRIANS, 6) float32."""
        state = self._state
        e, a = state.ego, state.actors
        out = np.zeros((CADRL_PEDESTRIANS, len(PEDESTRIAN_FEATURES)), dtype=np.float32)
        idx = np.flatnonzero(a.pedestrians & a.visible)
        if not idx.size:
            return out
        c, sn = np.cos(e.heading), np.sin(e.heading)
        d = a.xy[idx] - (e.x, e.y)
        rel_v = a.velocity[idx] - e.speed * np.array([c, sn])
        near = np.argsort(np.hypot(d[:, 0], d[:, 1]), kind="stable")[:CADRL_PEDESTRIANS]
        d, rel_v = d[near], rel_v[near]
        n = len(near)
        out[:n, 0] = (d[:, 0] * c + d[:, 1] * sn) / CADRL_POSITION_SCALE
        out[:n, 1] = (d[:, 1] * c - d[:, 0] * sn) / CADRL_POSITION_SCALE
        out[:n, 2] = (rel_v[:, 0] * c + rel_v[:, 1] * sn) / CADRL_VELOCITY_SCALE
        out[:n, 3] = (rel_v[:, 1] * c - rel_v[:, 0] * sn) / CADRL_VELOCITY_SCALE
        out[:n, 4] = config.PEDESTRIAN_RADIUS
        out[:n, 5] = 1.0
        return np.clip(out, PEDESTRIANS_LOW, PEDESTRIANS_HIGH)

    def draw(self, image: ImageSpec) -> np.ndarray:
        """The bird's-eye image of the last recorded state, drawn with ``image`` (also for ``render``)."""
        state = self._state
        e = state.ego
        actors = state.actors
        if image.layers:
            return self.renderer(image).draw((e.x, e.y, e.heading), actors=actors, planned=self._planned)
        peds = np.flatnonzero(actors.pedestrians)
        past = [self.pedestrian_history(actors.ids[i]) for i in peds]
        predicted = self.predictor(actors.subset(actors.pedestrians), image.prediction_horizon) if peds.size else []
        return self.renderer(image).draw(
            (e.x, e.y, e.heading),
            actors=actors,
            ego_past=self._ego_hist[: self._n],
            planned=self._planned,
            ped_past=past,
            ped_predicted=predicted,
        )

    def _record(self, state: WorldState, planned: Polyline | None) -> None:
        if self._n >= len(self._ego_hist):  # an episode longer than the benchmark's cap (live runs)
            self._ego_hist = np.concatenate([self._ego_hist, np.zeros_like(self._ego_hist)])
        self._ego_hist[self._n] = (state.ego.x, state.ego.y)
        self._n += 1
        a = state.actors
        for i in np.flatnonzero(a.pedestrians & a.visible):
            hist = self._ped_hist.get(a.ids[i])
            if hist is None:
                hist = self._ped_hist[a.ids[i]] = [np.empty((config.PED_HISTORY_ROWS, 2)), 0]
            elif hist[1] == len(hist[0]):
                hist[0] = np.concatenate([hist[0], np.empty_like(hist[0])])
            hist[0][hist[1]] = a.xy[i]
            hist[1] += 1
        self._state = state
        self._planned = planned

    def pedestrian_history(self, ped_id: str) -> np.ndarray:
        """(n, 2) positions of pedestrian ``ped_id`` at the steps it was visible, oldest first."""
        buf, n = self._ped_hist[ped_id]
        return buf[:n]

    def renderer(self, image: ImageSpec) -> BirdsEyeRenderer:
        last = self._last_renderer
        if last is not None and last[0] is image and last[1] is self._road_map:
            return last[2]
        key = hash((id(self._road_map), image))
        hit = self._renderers.get(key)
        if hit is None or hit[0] is not self._road_map:
            kind = LayerRenderer if image.layers else BirdsEyeRenderer
            hit = (self._road_map, kind(self._road_map, image))
            self._renderers[key] = hit
        self._last_renderer = (image, self._road_map, hit[1])
        return hit[1]


def observation_spaces(spec: ObservationSpec):
    """The Gymnasium ``Dict`` space of observations of ``spec``."""
    from gymnasium import spaces

    out = {}
    if "image" in spec.parts:
        out["image"] = spaces.Box(0, 255, spec.image.shape, dtype=np.uint8)
    if "vector" in spec.parts:
        out["vector"] = spaces.Box(VECTOR_LOW, VECTOR_HIGH, dtype=np.float32)
    if "pedestrians" in spec.parts:
        low = np.tile(PEDESTRIANS_LOW, (CADRL_PEDESTRIANS, 1))
        out["pedestrians"] = spaces.Box(low, np.tile(PEDESTRIANS_HIGH, (CADRL_PEDESTRIANS, 1)), dtype=np.float32)
    return spaces.Dict(out)


__all__: Sequence[str] = (
    "CADRL_PEDESTRIANS",
    "EXTRA_PARTS",
    "N_ACTIONS",
    "OBSERVATION_PARTS",
    "VECTOR_HIGH",
    "VECTOR_LOW",
    "VECTOR_SIZE",
    "ObservationEncoder",
    "ObservationSpec",
    "observation_spaces",
)


class ObservationFeed:
    """The agent's side of the encoder: fed every step with what the agent observes, plans and did, it
    recomputes the step's reward from consecutive observations exactly as the env pays it
    (:func:`~hylear_sumo.observation.reward.reward_after_step`) and keeps the encoder up to date."""

    def __init__(self, encoder: ObservationEncoder) -> None:
        self.encoder = encoder
        self.previous: WorldState | None = None
        self.last_reward = 0.0

    def reset(self, road_map: RoadMap) -> None:
        self.road_map = road_map
        self.previous = None
        self.last_reward = 0.0
        self._action: int | None = None
        self._before: int | None = None

    def see(self, state: WorldState, planned: Polyline | None) -> None:
        """Record ``state`` (observed) and the plan the next step follows."""
        if self.previous is None:
            self.encoder.reset(self.road_map, state, planned)
        else:
            self.last_reward, _ = reward_after_step(self.previous, state, self._action, self._before)
            self.encoder.update(state, planned, self._action, self.last_reward)
        self.previous = state

    def acted(self, action: int) -> None:
        """The action the agent returned for the step that follows the last ``see``."""
        self._before, self._action = self._action, int(action)
