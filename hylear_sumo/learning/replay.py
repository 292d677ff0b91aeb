"""A uniform replay buffer of (observation, action, reward, next observation, terminal) in numpy.

Observations are dicts of an uint8 image and a float32 vector. The buffer saves to and loads from an
uncompressed ``.npz`` (no pickle: ``allow_pickle=False``), written to a temporary file and renamed, so a
kill during the save leaves the previous file whole.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

FIELDS = ("image", "vector", "action", "reward", "next_image", "next_vector", "terminal", "label")


class ReplayBuffer:
    def __init__(self, capacity: int, image_shape: tuple[int, ...], vector_size: int, seed: int = 0) -> None:
        self.capacity = int(capacity)
        self.image = np.zeros((self.capacity, *image_shape), dtype=np.uint8)
        self.next_image = np.zeros_like(self.image)
        self.vector = np.zeros((self.capacity, vector_size), dtype=np.float32)
        self.next_vector = np.zeros_like(self.vector)
        self.action = np.zeros(self.capacity, dtype=np.int64)
        #: an optional second action per transition (a planner's label; -1 where there is none)
        self.label = np.full(self.capacity, -1, dtype=np.int64)
        self.reward = np.zeros(self.capacity, dtype=np.float32)
        #: 1 where the episode ended at a crash or the goal (no bootstrap); a truncation is not terminal
        self.terminal = np.zeros(self.capacity, dtype=np.float32)
        self.size = 0
        self.pos = 0
        self.rng = np.random.default_rng(seed)

    def __len__(self) -> int:
        return self.size

    def add(self, obs: dict, action: int, reward: float, next_obs: dict, terminal: bool, label: int = -1) -> None:
        i = self.pos
        self.image[i] = obs["image"]
        self.vector[i] = obs["vector"]
        self.action[i] = action
        self.reward[i] = reward
        self.next_image[i] = next_obs["image"]
        self.next_vector[i] = next_obs["vector"]
        self.terminal[i] = float(terminal)
        self.label[i] = label
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample_indices(self, batch_size: int) -> np.ndarray:
        return self.rng.integers(0, self.size, size=batch_size)

    def batch(self, idx: np.ndarray) -> dict[str, np.ndarray]:
        return {name: getattr(self, name)[idx] for name in FIELDS}

    def sample(self, batch_size: int) -> dict[str, np.ndarray]:
        return self.batch(self.sample_indices(batch_size))

    def sample_from(self, pool: np.ndarray, n: int, batch_size: int) -> dict[str, np.ndarray]:
        """A stratified batch: ``n`` transitions drawn from the indices ``pool``, the rest uniformly; the
        uniform sample where ``pool`` is empty or ``n`` is 0."""
        if n == 0 or pool.size == 0:
            return self.sample(batch_size)
        return self.batch(np.concatenate([self.rng.choice(pool, size=n), self.sample_indices(batch_size - n)]))

    # --- persistence -----------------------------------------------------------------------------------------
    def save(self, path: str | Path) -> None:
        path = Path(path)
        tmp = path.with_name(path.name + ".tmp.npz")
        n = self.size
        arrays = {name: getattr(self, name)[:n] for name in FIELDS}
        np.savez(tmp, pos=np.int64(self.pos), capacity=np.int64(self.capacity), **arrays)
        os.replace(tmp, path)

    def load(self, path: str | Path) -> None:
        """Fill this buffer from ``path`` (ValueError if the file does not fit this buffer)."""
        with np.load(path, allow_pickle=False) as data:
            missing = [f for f in FIELDS if f not in data]
            if missing:
                raise ValueError(f"{path}: not a replay buffer (missing {', '.join(missing)})")
            n = len(data["action"])
            if int(data["capacity"]) != self.capacity or n > self.capacity:
                raise ValueError(f"{path}: buffer of capacity {int(data['capacity'])}, expected {self.capacity}")
            if data["image"].shape[1:] != self.image.shape[1:] or data["vector"].shape[1:] != self.vector.shape[1:]:
                raise ValueError(f"{path}: observation shapes {data['image'].shape[1:]} do not fit this learner")
            for name in FIELDS:
                getattr(self, name)[:n] = data[name]
            self.size = n
            self.pos = int(data["pos"])
