"""The hyperparameters of every learner, as typed, ranged dataclasses, without torch: the command line
checks ``train --set`` and a checkpoint's settings against them before any network is built (and
answers a bad value at once, tests/test_cli_imports.py). Each algorithm's module (``navsac.py``,
``a2c.py``, ``hyleap.py``) imports its config from here, so it still reads as one file per algorithm."""

from __future__ import annotations

import math
from dataclasses import dataclass

from hylear_sumo import config
from hylear_sumo.actions import N_ACTIONS
from hylear_sumo.learning.hyperparameters import Hyperparameters, Range
from hylear_sumo.observation.image_spec import LAYERED_IMAGE, LEARNER_IMAGE, ImageSpec

IMAGE_RANGES = {
    "image_height": Range(36, config.MAX_IMAGE_PX),  # 36: the least the CNN's three convolutions take
    "image_width": Range(36, config.MAX_IMAGE_PX),
    "image_resolution": Range(0.0, 10.0, lo_open=True),
    "image_ego_row": Range(0, config.MAX_IMAGE_PX - 1),
    "image_ped_radius": Range(0.0, 10.0),
}
IMAGE_CHOICES = {"observation": ("layers", "rgb")}


@dataclass(frozen=True)
class ImageConfig(Hyperparameters):
    """The observation image, the first fields of every learner's config, as an :class:`ImageSpec`;
    its ranges (:data:`IMAGE_RANGES`) hold for every learner alike.

    The defaults are the layered image (issue 21, :data:`LAYERED_IMAGE`). A config written before it
    (a checkpoint or JSON file that gives the image's size but no ``observation``) is the RGB picture:
    :meth:`from_dict` reads it so, and the shipped weights of that time load as they were trained."""

    RANGES = IMAGE_RANGES
    CHOICES = IMAGE_CHOICES

    observation: str = "layers"
    """``layers``: one quantity per channel (observation/layers.py: ground, route, vehicles, pedestrians
    and their velocity, unseen cells) and no previous action in the vector; ``rgb``: the RGB picture of
    benchmark.md section 7 with the previous action."""
    image_height: int = LAYERED_IMAGE.height
    """Observation image height, px (the layered 60 x 40 crop at 1.0 m/px; RGB weights: 48 x 48 at 0.8)."""
    image_width: int = LAYERED_IMAGE.width
    """Observation image width, px."""
    image_resolution: float = LAYERED_IMAGE.resolution
    """Metres per pixel of the observation image."""
    image_ego_row: int = LAYERED_IMAGE.ego_row
    """Image row of the ego's centre (rows above it show the road ahead)."""
    image_ped_radius: float = LAYERED_IMAGE.ped_draw_radius
    """Smallest radius a pedestrian is drawn with, m."""

    def check_more(self) -> None:
        if self.image_ego_row >= self.image_height:
            self.refuse("image_ego_row", f"must be below image_height={self.image_height}")

    @classmethod
    def from_dict(cls, data: dict):
        if isinstance(data, dict) and "image_height" in data and "observation" not in data:
            data = {**data, "observation": "rgb"}  # written before the layered image existed
        return super().from_dict(data)

    @property
    def image(self) -> ImageSpec:
        layers = self.observation == "layers"
        return ImageSpec(
            height=self.image_height,
            width=self.image_width,
            resolution=self.image_resolution,
            ego_row=self.image_ego_row,
            ped_draw_radius=self.image_ped_radius,
            planned_length=(LAYERED_IMAGE if layers else LEARNER_IMAGE).planned_length,
            layers=layers,
        )


@dataclass(frozen=True)
class NavSACConfig(ImageConfig):
    """Every hyperparameter of NavSAC. Defaults are this project's (docs/learning.md says why)."""

    KIND = "NavSAC hyperparameters"

    decision_period: int = 5
    """Simulation steps (0.05 s each) per decision: 5 = 0.25 s, IS-DESPOT's model step."""
    act_period: int = config.POLICY_ACT_PERIOD
    """Simulation steps between decisions when the trained policy drives: in validation (so the kept
    checkpoint is the best at it) and at test time (the agent's default ``period``); 0 = ``decision_period``,
    which weights written before this field existed read as. Training's transitions keep ``decision_period``."""
    gamma: float = 0.98
    """Discount per decision (0.98 per 0.25 s = 0.996 per 0.05 s step; 15 s ahead still weighs 0.30)."""
    batch_size: int = 64
    """Transitions per update (64: about 50 ms per update on one core for the 48 x 48 net)."""
    learning_rate: float = 3e-4
    """Adam step size of the networks."""
    alpha_learning_rate: float = 1e-3
    """Adam step size of log α."""
    alpha_init: float = 1e-3
    """Initial entropy weight (of the order of the per-step reward, not 1)."""
    alpha_min: float = 1e-4
    """Floor of the entropy weight (0: none): without one α of the shipped HyLEAR fell to about 1e-6 by
    50k steps and the entropy term was off for the rest of the run (issue 21)."""
    target_entropy_fraction: float = 0.3
    """Target entropy as a fraction of the uniform policy's ln 3."""
    tau: float = 0.005
    """Polyak rate of the V target per update (a slow target; time constant 200 updates)."""
    buffer_size: int = 100_000
    """Replay capacity in decisions: 500k env steps, about an hour of training (1.4 GB of 48 x 48 images,
    both ends of each transition)."""
    warmup_decisions: int = 2_000
    """Decisions taken by the warm-up behaviour before the first update."""
    warmup_probabilities: tuple[float, float, float] = (0.6, 0.25, 0.15)
    """Action probabilities of the warm-up behaviour: uniform ones would leave the ego standing (the
    mean acceleration of a uniform choice is negative), and it would never meet a pedestrian."""
    updates_per_decision: float = 1.0
    """Gradient updates per decision after the warm-up (fractions allowed: 0.5 = every 2nd)."""
    features: int = 256
    """Width of the trunk's dense layer."""
    head_hidden: int = 128
    """Hidden units of each head."""
    grad_clip: float = 10.0
    """Gradient-norm clip of the network update."""
    imitation_weight: float = 0.0
    """Weight of the cross-entropy of π toward the transition's label action (0: none; HyLEAR's
    option)."""
    recovery_fraction: float = 0.0
    """Least share of each batch drawn from standstill transitions (the ego slower than
    ``recovery_speed``), where the buffer has any (0: uniform batches). A stopped ego's decision to go
    again is rare in a uniform batch once the policy drives; a recovery-heavy batch (issue 21, item 5)
    keeps it in every update."""
    recovery_speed: float = config.RECOVERY_SPEED
    """Ego speed, m/s, below which a transition counts as a standstill for ``recovery_fraction``."""
    threads: int = 1
    """torch threads: 1 leaves the other core to the environment and planner."""

    RANGES = {
        **IMAGE_RANGES,
        "decision_period": Range(1, config.MAX_STEPS),
        "act_period": Range(0, config.MAX_STEPS),
        "gamma": Range(0.0, 1.0, hi_open=True),
        "batch_size": Range(1, config.MAX_BATCH),
        "learning_rate": Range(0.0, 1.0, lo_open=True),
        "alpha_learning_rate": Range(0.0, 1.0),
        "alpha_init": Range(0.0, 100.0, lo_open=True),
        "alpha_min": Range(0.0, 100.0),
        "target_entropy_fraction": Range(0.0, 1.0),
        "tau": Range(0.0, 1.0, lo_open=True),
        "buffer_size": Range(1, config.MAX_REPLAY_DECISIONS),
        "warmup_decisions": Range(0, config.MAX_TRAINING_COUNT),
        "warmup_probabilities": Range(0.0, 1.0),
        "updates_per_decision": Range(0.0, 64.0, lo_open=True),
        "features": Range(1, config.MAX_LAYER_WIDTH),
        "head_hidden": Range(1, config.MAX_LAYER_WIDTH),
        "grad_clip": Range(0.0, 1e6, lo_open=True),
        "imitation_weight": Range(0.0, 100.0),
        "recovery_fraction": Range(0.0, 1.0, hi_open=True),
        "recovery_speed": Range(0.0, config.SPEED_LIMIT, lo_open=True),
        "threads": Range(1, config.MAX_TORCH_THREADS),
    }

    @classmethod
    def from_dict(cls, data: dict):
        if isinstance(data, dict) and "decision_period" in data and "act_period" not in data:
            data = {**data, "act_period": 0}  # written before act_period existed: it acted as it was trained
        return super().from_dict(data)

    @property
    def acting_period(self) -> int:
        """Simulation steps between decisions when the policy drives (validation, test time)."""
        return self.act_period or self.decision_period

    def check_more(self) -> None:
        super().check_more()
        if self.buffer_size < self.batch_size:
            self.refuse("buffer_size", f"must hold a batch (batch_size={self.batch_size})")
        if not math.isclose(sum(self.warmup_probabilities), 1.0, abs_tol=1e-6):
            self.refuse("warmup_probabilities", f"must be {N_ACTIONS} probabilities that sum to 1")


@dataclass(frozen=True)
class A2CConfig(ImageConfig):
    """Every hyperparameter of A2C-CADRL-p (docs/learning.md says why)."""

    KIND = "A2C hyperparameters"

    decision_period: int = 5
    """Simulation steps (0.05 s each) per decision: 0.25 s, as NavSAC-p."""
    gamma: float = 0.98
    """Discount per decision (0.996 per 0.05 s step; docs/learning.md, "Decision period and γ")."""
    n_steps: int = 16
    """n of the n-step return: 16 decisions = 4 s, about the time from seeing a crossing pedestrian
    to meeting it."""
    entropy_coef: float = 0.001
    """Weight of the entropy bonus: small, as the reward is (about 1e-3 a step but at the episode's end).
    Atari's 0.01 (rewards of ±1 a step) kept the policy near uniform here: the entropy rose from 0.90
    to about 1.0 of ln 3 in 0.2 h and the greedy policy never braked (docs/learning.md)."""
    value_coef: float = 0.5
    """Weight of the critic's loss."""
    learning_rate: float = 3e-4
    """Adam step size."""
    grad_clip: float = 0.5
    """Gradient-norm clip of an update."""
    features: int = 256
    """Width of the CNN trunk's dense layer (image + vector)."""
    pedestrian_hidden: int = 64
    """Units of the MLP over the CADRL pedestrian features."""
    lstm_hidden: int = 256
    """LSTM state size."""
    initial_probabilities: tuple[float, float, float] = (0.6, 0.25, 0.15)
    """The actor's output bias starts at the log of these (accelerate / maintain / brake): a uniform
    policy's mean acceleration is negative, so the first episodes would stand at the start and never
    meet a pedestrian (NavSAC's warm-up lesson, docs/learning.md)."""
    rollout_decisions: int = 16
    """Decisions of every collector's episode per update (the n of the n-step return by default); 0:
    whole episodes instead, ``episodes_per_update`` of them."""
    episodes_per_update: int = 4
    """Whole episodes per update, where ``rollout_decisions`` is 0."""
    collectors: int = 2
    """Processes that collect the episodes (each its own libsumo)."""
    threads: int = 1
    """torch threads of the learner."""

    RANGES = {
        **IMAGE_RANGES,
        "decision_period": Range(1, config.MAX_STEPS),
        "gamma": Range(0.0, 1.0, hi_open=True),
        "n_steps": Range(1, config.MAX_STEPS),
        "entropy_coef": Range(0.0, 10.0),
        "value_coef": Range(0.0, 100.0, lo_open=True),
        "learning_rate": Range(0.0, 1.0, lo_open=True),
        "grad_clip": Range(0.0, 1e6, lo_open=True),
        "features": Range(1, config.MAX_LAYER_WIDTH),
        "pedestrian_hidden": Range(1, config.MAX_LAYER_WIDTH),
        "lstm_hidden": Range(1, config.MAX_LAYER_WIDTH),
        "initial_probabilities": Range(0.0, 1.0, lo_open=True),
        "rollout_decisions": Range(0, config.MAX_STEPS),
        "episodes_per_update": Range(1, config.MAX_BATCH),
        "collectors": Range(1, config.MAX_COLLECTORS),
        "threads": Range(1, config.MAX_TORCH_THREADS),
    }

    def check_more(self) -> None:
        super().check_more()
        if not math.isclose(sum(self.initial_probabilities), 1.0, abs_tol=1e-6):
            self.refuse("initial_probabilities", f"must be {N_ACTIONS} positive probabilities that sum to 1")


@dataclass(frozen=True)
class HyLEAPConfig(ImageConfig):
    """Every setting of HyLEAP's network and training (docs/learning.md says why)."""

    KIND = "HyLEAP settings"

    context_period: int = 5
    """Simulation steps between two context updates (and training samples): 5 = the model's 0.25 s
    step. The planner itself decides every step, as is-despot-p."""
    gamma: float = 0.98
    """Discount per model step of the value targets, and the planner's (IS-DESPOT's default)."""
    features: int = 256
    """Width of the CNN trunk's dense layer."""
    context_size: int = 128
    """LSTM state size: the context of a decision."""
    head_hidden: int = 64
    """Units of each of the node head's two hidden layers."""
    rollout_steps: int = 3
    """Model steps of the learned-policy rollout in a new node's lower bound (then the learned value):
    each costs a model step and a head evaluation over the node's rows (docs/learning.md measures it)."""
    rollout_leaf: str = "profiles"
    """What ends the learned rollout in a lower bound: ``profiles`` (IS-DESPOT's open-loop profiles take
    over, so it stays a lower bound) or ``value`` (the learned value: optimistic where the head is;
    docs/learning.md, "HyLEAP's lower bound")."""
    profiles: bool = True
    """Whether a node's lower bound also takes IS-DESPOT's open-loop profiles (the best counts)."""
    value_margin: float = 0.0
    """Added to the learned value before it is cut to the optimistic bound (> 0: more exploration)."""
    policy_temperature: float = 0.005
    """τ of the policy target softmax(Q / τ): root action values differ by about 1e-3 where nothing is
    at stake and by 0.1-1 where a crash is, so the target is near uniform in the first case and near
    one-hot in the second."""
    learning_rate: float = 3e-4
    """Adam step size."""
    value_coef: float = 1.0
    """Weight of the value loss."""
    policy_coef: float = 0.1
    """Weight of the policy loss (the value, the upper bound, matters most to the search)."""
    batch_episodes: int = 8
    """Whole episodes per update (the LSTM runs over each from its start)."""
    grad_clip: float = 1.0
    """Gradient-norm clip."""
    rounds: int = 3
    """Collect -> train rounds; the time budget is split evenly between them."""
    collect_fraction: float = 0.5
    """Share of a round's time spent collecting (the rest trains)."""
    episodes_per_round: int = 0
    """Collected episodes after which a round's collection stops early (0: only its time)."""
    updates_per_round: int = 0
    """Updates after which a round's training stops early (0: only its time)."""
    holdout_every: int = 10
    """Every n-th collected episode is held out of training, for the held-out losses in train.csv."""
    max_decisions: int = 150_000
    """Recorded model steps kept for training (the oldest go first): about 1 GB of images."""
    collectors: int = 2
    """Worker processes that drive the planner's episodes (collection and validation)."""
    threads: int = 1
    """torch threads of the learner."""

    RANGES = {
        **IMAGE_RANGES,
        "context_period": Range(1, config.MAX_STEPS),
        "gamma": Range(0.0, 1.0, lo_open=True, hi_open=True),
        "features": Range(1, config.MAX_LAYER_WIDTH),
        "context_size": Range(1, config.MAX_LAYER_WIDTH),
        "head_hidden": Range(1, config.MAX_LAYER_WIDTH),
        "rollout_steps": Range(0, config.MAX_STEPS),
        "value_margin": Range(-10.0, 10.0),
        "policy_temperature": Range(0.0, 10.0, lo_open=True),
        "learning_rate": Range(0.0, 1.0, lo_open=True),
        "value_coef": Range(0.0, 100.0),
        "policy_coef": Range(0.0, 100.0),
        "batch_episodes": Range(1, config.MAX_BATCH),
        "grad_clip": Range(0.0, 1e6, lo_open=True),
        "rounds": Range(1, config.MAX_TRAINING_COUNT),
        "collect_fraction": Range(0.0, 1.0, lo_open=True, hi_open=True),
        "episodes_per_round": Range(0, config.MAX_TRAINING_COUNT),
        "updates_per_round": Range(0, config.MAX_TRAINING_COUNT),
        "holdout_every": Range(2, config.MAX_TRAINING_COUNT),
        "max_decisions": Range(1, config.MAX_REPLAY_DECISIONS),
        "collectors": Range(1, config.MAX_COLLECTORS),
        "threads": Range(1, config.MAX_TORCH_THREADS),
    }
    CHOICES = {**IMAGE_CHOICES, "rollout_leaf": ("profiles", "value")}

    @property
    def decision_period(self) -> int:
        """Steps per training sample (the learned methods' common name for it)."""
        return self.context_period
