"""The layered observation image (issue 21): what the speed decision needs, one quantity per channel.

The RGB picture of section 7 shows a pedestrian as 2-5 red pixels and its speed only as the length of
a predicted-path line; it says nothing of what the driver cannot see. A learner had to read all that
out of colours. Here each channel holds one quantity, drawn on the same heading-up grid as the picture
(:class:`~hylear_sumo.observation.image.BirdsEyeRenderer`), uint8 (h, w, 7):

``ground``       off-road, road, sidewalk cells at ``config.LAYER_GROUND_LEVELS``;
``route``        the planned path ahead (``spec.planned_length`` metres), at ``LAYER_FULL``;
``vehicles``     other vehicles' footprints at ``LAYER_FULL``, the ego's at ``LAYER_EGO``;
``pedestrians``  each visible pedestrian's disc (at least ``spec.ped_draw_radius``) at ``LAYER_FULL``;
``ped_forward``  on each disc, the pedestrian's velocity along the ego's heading, and
``ped_left``     to the ego's left, each ``LAYER_ZERO_VELOCITY + LAYER_VELOCITY_SCALE · v`` (m/s), clipped
                 to 0..255; ``LAYER_ZERO_VELOCITY`` (0 m/s) everywhere else;
``unseen``       ``LAYER_FULL`` where the driver cannot see the cell's centre: beyond the visibility range
                 from the driver's eye, or behind (or inside) a vehicle — the sight-line test the
                 simulation uses for pedestrians (``sim.safety.pedestrian_visibility``).

Velocities are the pedestrians' own (over the ground), in the ego's frame: a standing walker reads 0
whatever the ego does; the ego's speed is in the vector part.

The frame is drawn by the compiled loops of :mod:`hylear_sumo.observation.draw_kernel` (issue 20); the
numpy drawing before them stays as :meth:`LayerRenderer.draw_reference` (the same bytes:
tests/test_observation_drawing.py).
"""

from __future__ import annotations

import math

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline, segments_hit_boxes
from hylear_sumo.observation.image import LAYER_NAMES, BirdsEyeRenderer, ImageSpec, draw_kernel
from hylear_sumo.sim.network import OFFROAD, ROAD, SIDEWALK, RoadMap
from hylear_sumo.sim.safety import driver_eye, vehicle_boxes
from hylear_sumo.sim.world import Actors

GROUND, ROUTE, VEHICLES, PEDESTRIANS, PED_FORWARD, PED_LEFT, UNSEEN = range(len(LAYER_NAMES))

#: ``ground`` level by road-raster class.
GROUND_LEVELS = np.zeros(256, dtype=np.uint8)
for _cls, _level in zip((OFFROAD, ROAD, SIDEWALK), config.LAYER_GROUND_LEVELS, strict=True):
    GROUND_LEVELS[_cls] = _level


def velocity_level(v: np.ndarray | float) -> np.ndarray:
    """The uint8 level that encodes a velocity component ``v`` (m/s)."""
    level = np.rint(config.LAYER_ZERO_VELOCITY + config.LAYER_VELOCITY_SCALE * np.asarray(v, dtype=float))
    return np.clip(level, 0, 255).astype(np.uint8)


def level_velocity(level: np.ndarray | int) -> np.ndarray:
    """The velocity component (m/s) a level encodes: the inverse of :func:`velocity_level`."""
    return (np.asarray(level, dtype=float) - config.LAYER_ZERO_VELOCITY) / config.LAYER_VELOCITY_SCALE


class LayerRenderer(BirdsEyeRenderer):
    """Draws layered crops of one layout's road raster (``spec.layers`` must be set)."""

    ground_palette = GROUND_LEVELS[:, None]  # ground() returns (h, w) levels

    def __init__(self, road_map: RoadMap, spec: ImageSpec) -> None:
        if not spec.layers:
            raise ValueError("LayerRenderer draws layered images: spec.layers must be True")
        super().__init__(road_map, spec)
        self._fwd_flat = self._fwd.reshape(-1)
        self._left_flat = self._left.reshape(-1)
        #: a frame before drawing: every channel 0 but the velocities at their zero level
        self._blank = np.zeros(spec.shape, dtype=np.uint8)
        self._blank[..., PED_FORWARD] = config.LAYER_ZERO_VELOCITY
        self._blank[..., PED_LEFT] = config.LAYER_ZERO_VELOCITY
        self._full = np.array([config.LAYER_FULL], dtype=np.uint8)
        self._ego_level = np.array([config.LAYER_EGO], dtype=np.uint8)
        self._no_boxes = np.zeros(0)

    def ground(self, x: float, y: float, heading: float) -> np.ndarray:
        """The road raster's ``ground`` levels around pose (x, y, heading), (h, w) uint8."""
        return super().ground(x, y, heading)[..., 0]

    def draw(
        self,
        ego: tuple[float, float, float],
        actors: Actors | None = None,
        planned: Polyline | None = None,
    ) -> np.ndarray:
        """One layered frame, (h, w, 7) uint8. ``actors``: what the agent observes."""
        x, y, h = float(ego[0]), float(ego[1]), float(ego[2])
        img = self._blank.copy()
        self._ground_into(img, x, y, h)  # GROUND is channel 0
        frame = self._frame(x, y, h)
        if planned is not None:
            self._planned_into(img, ego, planned, frame, ROUTE, self._full)
        if actors is not None and len(actors):
            self._vehicles_into(img, frame, h, actors, VEHICLES, self._full)
            peds = np.flatnonzero(actors.pedestrians)
            if peds.size:
                c, s_ = frame[2], frame[3]
                vx, vy = actors.velocity[peds, 0], actors.velocity[peds, 1]
                levels = np.empty((peds.size, 3), dtype=np.uint8)  # PEDESTRIANS, PED_FORWARD, PED_LEFT
                levels[:, 0] = config.LAYER_FULL
                levels[:, 1] = velocity_level(vx * c + vy * s_)
                levels[:, 2] = velocity_level(-vx * s_ + vy * c)
                self._discs_into(img, frame, actors, peds, PEDESTRIANS, levels)
        self._ego_into(img, frame, h, VEHICLES, self._ego_level)
        self._unseen_into(img, UNSEEN, ego, actors)
        return img

    def unseen(self, ego: tuple[float, float, float], actors: Actors | None) -> np.ndarray:
        """(h, w) uint8: ``LAYER_FULL`` where the driver's line of sight to the cell's centre is out of
        range or crosses a vehicle."""
        out = np.empty((self.spec.height, self.spec.width, 1), dtype=np.uint8)
        self._unseen_into(out, 0, ego, actors)
        return out[..., 0]

    def _unseen_into(self, img: np.ndarray, ch: int, ego: tuple[float, float, float], actors: Actors | None) -> None:
        """:meth:`unseen_reference` into channel ``ch`` of ``img``: the vehicles near enough to hide a cell
        chosen as there, their headings' cosines and sines numpy's (``segments_hit_boxes``)."""
        x, y, h = ego
        ex, ey = driver_eye(x, y, h)
        c, s = math.cos(h), math.sin(h)
        bx = by = bc = bs = half_l = half_w = self._no_boxes  # no vehicle near enough
        if actors is not None and actors.vehicles.any():
            boxes = vehicle_boxes(actors)
            reach = config.VISIBILITY_RANGE + 0.5 * np.hypot(boxes[:, 3], boxes[:, 4])
            boxes = boxes[np.hypot(boxes[:, 0] - ex, boxes[:, 1] - ey) <= reach]
            if boxes.shape[0]:
                heading = boxes[:, 2][:, None]
                bc, bs = np.cos(heading)[:, 0].copy(), np.sin(heading)[:, 0].copy()
                bx, by = boxes[:, 0].copy(), boxes[:, 1].copy()
                half_l, half_w = boxes[:, 3] / 2.0, boxes[:, 4] / 2.0
        draw_kernel.unseen(
            img, ch, self._fwd, self._left, float(x), float(y), c, s, ex, ey, config.VISIBILITY_RANGE,
            bx, by, bc, bs, half_l, half_w, config.LAYER_FULL,
        )  # fmt: skip

    # --- the numpy drawing before issue 20's kernels (the reference the tests hold them to) ---------------
    def draw_reference(
        self,
        ego: tuple[float, float, float],
        actors: Actors | None = None,
        planned: Polyline | None = None,
    ) -> np.ndarray:
        """:meth:`draw` in numpy."""
        x, y, h = ego
        sp = self.spec
        img = np.zeros(sp.shape, dtype=np.uint8)
        img[..., GROUND] = self.ground_reference(x, y, h)[..., 0]
        img[..., PED_FORWARD] = config.LAYER_ZERO_VELOCITY
        img[..., PED_LEFT] = config.LAYER_ZERO_VELOCITY
        if planned is not None:
            self._draw_points(img[..., ROUTE], ego, self._planned_points(ego, planned), config.LAYER_FULL)
        vehicles = img[..., VEHICLES]
        if actors is not None and len(actors):
            for i in np.flatnonzero(actors.vehicles):
                self._draw_box(
                    vehicles, ego, actors.xy[i], actors.heading[i], actors.length[i], actors.width[i], config.LAYER_FULL
                )
            c, s_ = math.cos(h), math.sin(h)
            radius = max(sp.ped_draw_radius, config.PEDESTRIAN_RADIUS)
            for i in np.flatnonzero(actors.pedestrians):
                hit = self._disc(ego, actors.xy[i], radius)
                if hit is None or not hit[1].any():
                    continue
                win, mask = hit
                vx, vy = actors.velocity[i]
                img[win + (PEDESTRIANS,)][mask] = config.LAYER_FULL
                img[win + (PED_FORWARD,)][mask] = velocity_level(vx * c + vy * s_)
                img[win + (PED_LEFT,)][mask] = velocity_level(-vx * s_ + vy * c)
        self._draw_box(vehicles, ego, (x, y), h, config.EGO_LENGTH, config.EGO_WIDTH, config.LAYER_EGO)
        img[..., UNSEEN] = self.unseen_reference(ego, actors)
        return img

    def unseen_reference(self, ego: tuple[float, float, float], actors: Actors | None) -> np.ndarray:
        """:meth:`unseen` in numpy."""
        x, y, h = ego
        ex, ey = driver_eye(x, y, h)
        c, s = math.cos(h), math.sin(h)
        wx = x + self._fwd_flat * c - self._left_flat * s
        wy = y + self._fwd_flat * s + self._left_flat * c
        hidden = np.hypot(wx - ex, wy - ey) > config.VISIBILITY_RANGE
        if actors is not None and actors.vehicles.any():
            boxes = vehicle_boxes(actors)
            reach = config.VISIBILITY_RANGE + 0.5 * np.hypot(boxes[:, 3], boxes[:, 4])
            boxes = boxes[np.hypot(boxes[:, 0] - ex, boxes[:, 1] - ey) <= reach]
            look = np.flatnonzero(~hidden)
            if boxes.shape[0] and look.size:
                targets = np.column_stack([wx[look], wy[look]])
                eye = np.broadcast_to(np.array([ex, ey]), targets.shape)
                hidden[look[segments_hit_boxes(eye, targets, boxes)]] = True
        out = np.zeros(hidden.shape, dtype=np.uint8)
        out[hidden] = config.LAYER_FULL
        return out.reshape(self.spec.height, self.spec.width)
