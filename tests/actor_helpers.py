"""Road users built by hand for the tests that draw, check or sense a constructed state."""

from __future__ import annotations

import numpy as np

from hylear_sumo import config
from hylear_sumo.sim.world import PEDESTRIAN, Actors


def crafted_actors(kinds, xy, heading=None, velocity=None, length=None, width=None, visible=None) -> Actors:
    """``kinds`` (PEDESTRIAN or VEHICLE each) at ``xy``: pedestrians 0.5 m across, vehicles parked cars of
    the benchmark's size, standing still, visible, heading 0 unless given."""
    n = len(kinds)
    ped = [k == PEDESTRIAN for k in kinds]
    return Actors(
        ids=tuple(f"a{i}" for i in range(n)),
        roles=tuple("pedestrian" if p else "parked" for p in ped),
        kind=np.array(kinds, dtype=np.int8),
        xy=np.array(xy, dtype=float).reshape(n, 2),
        heading=np.zeros(n) if heading is None else np.array(heading, dtype=float),
        velocity=np.zeros((n, 2)) if velocity is None else np.array(velocity, dtype=float).reshape(n, 2),
        length=np.array(length if length is not None else [0.5 if p else config.CAR_LENGTH for p in ped], dtype=float),
        width=np.array(width if width is not None else [0.5 if p else config.CAR_WIDTH for p in ped], dtype=float),
        visible=np.ones(n, dtype=bool) if visible is None else np.array(visible, dtype=bool),
    )
