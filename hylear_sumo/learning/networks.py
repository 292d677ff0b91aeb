"""Networks of the learners: a small CNN over the bird's-eye image joined with the scalar vector.

The trunk is shared by every head (cpu-learning.md: a separate encoder per head costs 2-4x per
update on a CPU for no measured gain). Images arrive as uint8 (N, H, W, 3) and are scaled here.
"""

from __future__ import annotations

import torch
from torch import nn

from hylear_sumo.learning.configs import IMAGE_RANGES, ImageConfig  # noqa: F401 (re-exported)

#: The observation image's fields and their ranges, the first of every learner's config.


class ImageVectorTrunk(nn.Module):
    """Conv 32·8×8/4, 64·4×4/2, 64·3×3/1 (the Nature-CNN shape, methods.md section 3), flattened and
    joined with the vector, then one dense layer of ``features`` units."""

    def __init__(self, image_shape: tuple[int, int, int], vector_size: int, features: int = 256) -> None:
        super().__init__()
        self.image_shape = tuple(image_shape)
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
