"""Networks of the learners: a small CNN over the bird's-eye image joined with the scalar vector.

The trunk is shared by every head (cpu-learning.md: a separate encoder per head costs 2-4x per
update on a CPU for no measured gain). Images arrive as uint8 (N, H, W, 3) and are scaled here.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import ClassVar

import torch
from torch import nn

from hylear_sumo.observation.image import LEARNER_IMAGE, ImageSpec


@dataclass(frozen=True)
class ImageConfig:
    """The observation image, the first fields of every learner's config, and what every such config
    does alike: the image as an :class:`ImageSpec`, its range check and a JSON round trip (tuples as
    lists) that refuses unknown keys."""

    #: what the config's fields are called in the error for an unknown key
    KIND: ClassVar[str] = "hyperparameters"

    image_height: int = LEARNER_IMAGE.height
    """Observation image height, px (the learners' 48 x 48 crop at 0.8 m/px)."""
    image_width: int = LEARNER_IMAGE.width
    """Observation image width, px."""
    image_resolution: float = LEARNER_IMAGE.resolution
    """Metres per pixel of the observation image."""
    image_ego_row: int = LEARNER_IMAGE.ego_row
    """Image row of the ego's centre (rows above it show the road ahead)."""
    image_ped_radius: float = LEARNER_IMAGE.ped_draw_radius
    """Smallest radius a pedestrian is drawn with, m."""

    @property
    def image(self) -> ImageSpec:
        return ImageSpec(
            height=self.image_height,
            width=self.image_width,
            resolution=self.image_resolution,
            ego_row=self.image_ego_row,
            ped_draw_radius=self.image_ped_radius,
        )

    def check_ranges(self, checks: dict[str, bool]) -> None:
        """``ValueError`` naming every field whose check is false."""
        bad = [k for k, ok in checks.items() if not ok]
        if bad:
            values = ", ".join(f"{k}={getattr(self, k)!r}" for k in bad)
            raise ValueError(f"{type(self).__name__}: out of range: {values}")

    def to_dict(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, data: dict):
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(data) - set(known))
        if unknown:
            raise ValueError(f"unknown {cls.KIND}: {', '.join(unknown)}")
        return cls(**{k: tuple(v) if isinstance(known[k].default, tuple) else v for k, v in data.items()})


class ImageVectorTrunk(nn.Module):
    """Conv 32·8×8/4, 64·4×4/2, 64·3×3/1 (the Nature-CNN shape, methods.md section 3), flattened and
    joined with the vector, then one dense layer of ``features`` units."""

    def __init__(self, image_shape: tuple[int, int, int], vector_size: int, features: int = 256) -> None:
        super().__init__()
        h, w, c = image_shape
        self.conv = nn.Sequential(
            nn.Conv2d(c, 32, 8, stride=4),
            nn.ReLU(),
            nn.Conv2d(32, 64, 4, stride=2),
            nn.ReLU(),
            nn.Conv2d(64, 64, 3, stride=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        with torch.no_grad():
            n_conv = self.conv(torch.zeros(1, c, h, w)).shape[1]
        self.dense = nn.Sequential(nn.Linear(n_conv + vector_size, features), nn.ReLU())
        self.features = features

    def forward(self, image: torch.Tensor, vector: torch.Tensor) -> torch.Tensor:
        x = image.permute(0, 3, 1, 2).float().div_(255.0)
        return self.dense(torch.cat([self.conv(x), vector], dim=1))


class Head(nn.Module):
    """A small MLP on the trunk's features."""

    def __init__(self, features: int, out: int, hidden: int = 128) -> None:
        super().__init__()
        self.net = nn.Sequential(nn.Linear(features, hidden), nn.ReLU(), nn.Linear(hidden, out))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x)
