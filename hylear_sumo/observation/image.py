"""The bird's-eye observation image of benchmark.md section 7, drawn in numpy.

A heading-up crop of the layout's road raster around the ego (ego near the bottom, looking up the
image), with vehicles' footprints, the visible pedestrians, the ego, its past and planned path, and the
pedestrians' past and predicted paths drawn over it.

Pixel ``(row, col)`` has its centre at ``forward = (ego_row - row) * resolution`` metres ahead of the
ego's footprint centre and ``right = (col - ego_col) * resolution`` metres to its right. The sampling
grid of the crop is computed once per renderer; each frame rotates it by the ego's heading, looks the
points up in the 0.1 m road raster (nearest cell) and paints objects on the small sub-windows they
cover. The loops over pixels and points are compiled (:mod:`hylear_sumo.observation.draw_kernel`, issue
20), with the arithmetic of the numpy drawing before them, which stays as :meth:`BirdsEyeRenderer.draw_reference`
(tests/test_observation_drawing.py holds the two to the same bytes).

Drawing order (later wins): ground (off-road, road, sidewalk), ego past path, planned path, pedestrians'
past paths, pedestrians' predicted paths, vehicles, pedestrians, ego.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.lazy import lazy_import
from hylear_sumo.observation.image_spec import (  # noqa: F401 - defined numpy-free there, imported from here too
    LAYER_NAMES,
    LAYERED_IMAGE,
    LEARNER_IMAGE,
    OBSERVATION_IMAGE,
    RENDER_IMAGE,
    ImageSpec,
)
from hylear_sumo.sim.network import OFFROAD, ROAD, SIDEWALK, RoadMap
from hylear_sumo.sim.world import Actors

draw_kernel = lazy_import("hylear_sumo.observation.draw_kernel")  # numba loads when a frame is first drawn

# --- colours (RGB, uint8) -------------------------------------------------------------------------------
COLOUR_OFFROAD = (30, 30, 30)
COLOUR_ROAD = (110, 110, 110)
COLOUR_SIDEWALK = (190, 175, 140)
COLOUR_VEHICLE = (40, 90, 255)
COLOUR_PEDESTRIAN = (255, 0, 0)
COLOUR_EGO = (0, 220, 0)
COLOUR_EGO_PAST = (0, 110, 60)
COLOUR_PLANNED = (255, 255, 0)
COLOUR_PED_PAST = (255, 140, 200)
COLOUR_PED_PREDICTED = (255, 140, 0)

#: Ground colour by road-raster class (OFFROAD, ROAD, SIDEWALK are 0, 1, 2).
GROUND_PALETTE = np.zeros((256, 3), dtype=np.uint8)
GROUND_PALETTE[OFFROAD] = COLOUR_OFFROAD
GROUND_PALETTE[ROAD] = COLOUR_ROAD
GROUND_PALETTE[SIDEWALK] = COLOUR_SIDEWALK


#: A predictor maps the visible pedestrians (an Actors subset) to one (k, 2) future path each.
Predictor = Callable[[Actors, float], list[np.ndarray]]


def constant_velocity_prediction(pedestrians: Actors, horizon: float, dt: float = 0.25) -> list[np.ndarray]:
    """Each pedestrian's constant-velocity path over ``horizon`` seconds (the stand-in predictor): all in
    one array operation, row ``i`` of each path ``xy + t_i * velocity`` as before."""
    t = np.arange(0.0, horizon + 1e-9, dt)
    return list(pedestrians.xy[:, None, :] + t[None, :, None] * pedestrians.velocity[:, None, :])


class BirdsEyeRenderer:
    """Draws heading-up crops of one layout's road raster with the scene on top."""

    #: The ground's value per road-raster class, (256, channels it fills).
    ground_palette: np.ndarray = GROUND_PALETTE

    def __init__(self, road_map: RoadMap, spec: ImageSpec = OBSERVATION_IMAGE) -> None:
        self.spec = spec
        self.road_map = road_map
        rows = np.arange(spec.height, dtype=np.float64)
        cols = np.arange(spec.width, dtype=np.float64)
        #: Ego-frame coordinates (forward, left) of every pixel centre, (h, w) each.
        self._fwd = np.repeat(((spec.ego_row - rows) * spec.resolution)[:, None], spec.width, axis=1)
        self._left = np.repeat(((spec.ego_col - cols) * spec.resolution)[None, :], spec.height, axis=0)
        self._classes = np.ascontiguousarray(road_map.classes)
        self._blocks = draw_kernel.uniform_blocks(self._classes, config.GROUND_BLOCK_SHIFT)
        # the grid in raster cells (float32 halves the memory traffic per frame)
        self._fwd_cells = (self._fwd / road_map.resolution).astype(np.float32)
        self._left_cells = (self._left / road_map.resolution).astype(np.float32)
        self._spacing = spec.resolution * spec.path_spacing
        self._ped_radius = max(spec.ped_draw_radius, config.PEDESTRIAN_RADIUS)
        self._ego_radius = math.hypot(config.EGO_LENGTH, config.EGO_WIDTH) / 2.0

    # --- frames ------------------------------------------------------------------------------------------
    def ground(self, x: float, y: float, heading: float) -> np.ndarray:
        """The road raster cut around pose (x, y, heading), coloured, (h, w, 3) uint8."""
        img = np.empty((self.spec.height, self.spec.width, self.ground_palette.shape[1]), dtype=np.uint8)
        self._ground_into(img, x, y, heading)
        return img

    def _ground_into(self, img: np.ndarray, x: float, y: float, heading: float) -> None:
        """The ground into the first channels of ``img``; the float32 grid arithmetic of
        :meth:`ground_reference` (a sampling point off the raster reads off-road)."""
        ox, oy = self.road_map.origin
        res = self.road_map.resolution
        c, s = math.cos(heading), math.sin(heading)  # rounded to float32 in the kernel
        off_x, off_y = (x - ox) / res + 1.0, (y - oy) / res + 1.0
        draw_kernel.ground(
            self._classes, self._blocks, config.GROUND_BLOCK_SHIFT, self._fwd_cells, self._left_cells,
            c, s, off_x, off_y, OFFROAD, self.ground_palette, img,
        )  # fmt: skip

    def draw(
        self,
        ego: tuple[float, float, float],
        actors: Actors | None = None,
        ego_past: np.ndarray | None = None,
        planned: Polyline | None = None,
        ped_past: Sequence[np.ndarray] = (),
        ped_predicted: Sequence[np.ndarray] = (),
    ) -> np.ndarray:
        """One frame. ``actors`` should hold only what the agent observes (vehicles, visible pedestrians)."""
        sp = self.spec
        x, y, h = float(ego[0]), float(ego[1]), float(ego[2])
        img = np.empty(sp.shape, dtype=np.uint8)
        self._ground_into(img, x, y, h)
        frame = self._frame(x, y, h)
        path = draw_kernel.path
        if ego_past is not None and len(ego_past):
            path(img, np.asarray(ego_past, dtype=float), True, self._spacing, *frame, 0, _RGB_EGO_PAST)
        if planned is not None:
            self._planned_into(img, ego, planned, frame, 0, _RGB_PLANNED)
        for pts in ped_past:
            path(img, np.asarray(pts, dtype=float), True, self._spacing, *frame, 0, _RGB_PED_PAST)
        for pts in ped_predicted:
            path(img, np.asarray(pts, dtype=float), True, self._spacing, *frame, 0, _RGB_PED_PREDICTED)
        if actors is not None and len(actors):
            self._vehicles_into(img, frame, h, actors, 0, _RGB_VEHICLE)
            peds = np.flatnonzero(actors.pedestrians)
            if peds.size:
                colours = np.tile(_RGB_PEDESTRIAN, (peds.size, 1))
                self._discs_into(img, frame, actors, peds, 0, colours)
        self._ego_into(img, frame, h, 0, _RGB_EGO)
        return img

    # --- compiled primitives -----------------------------------------------------------------------------
    def _frame(self, x: float, y: float, h: float) -> tuple:
        """The pose arguments of the kernels: (x, y, cos h, sin h, ego row, ego column, resolution)."""
        sp = self.spec
        return (x, y, math.cos(h), math.sin(h), sp.ego_row, sp.ego_col, sp.resolution)

    def _vehicles_into(self, img: np.ndarray, frame: tuple, h: float, actors: Actors, ch0: int, colour) -> None:
        """The vehicles' footprints, in order (``_draw_box`` of each): their relative headings' cosines and
        sines and their window radii come from Python's ``math``, as there."""
        idx = np.flatnonzero(actors.vehicles)
        if not idx.size:
            return
        geo = np.array(
            [
                (math.cos(hd - h), math.sin(hd - h), ln / 2.0, wd / 2.0, math.hypot(ln, wd) / 2.0)
                for hd, ln, wd in zip(
                    actors.heading[idx].tolist(), actors.length[idx].tolist(), actors.width[idx].tolist(), strict=True
                )
            ]
        )
        x, y, c, s, ego_row, ego_col, res = frame
        draw_kernel.boxes(
            img, actors.xy[idx], geo, x, y, c, s, self._fwd, self._left, ego_row, ego_col, res, ch0, colour
        )

    def _ego_into(self, img: np.ndarray, frame: tuple, h: float, ch0: int, colour) -> None:
        rel = h - h
        x, y, c, s, ego_row, ego_col, res = frame
        draw_kernel.box(
            img, x, y, math.cos(rel), math.sin(rel), config.EGO_LENGTH / 2.0, config.EGO_WIDTH / 2.0,
            self._ego_radius, x, y, c, s, self._fwd, self._left, ego_row, ego_col, res, ch0, colour,
        )  # fmt: skip

    def _discs_into(self, img: np.ndarray, frame: tuple, actors: Actors, peds: np.ndarray, ch0: int, colours) -> None:
        """The pedestrians ``peds`` (indices) as discs, the i-th in ``colours[i]`` from channel ``ch0`` on."""
        x, y, c, s, ego_row, ego_col, res = frame
        draw_kernel.discs(
            img, actors.xy[peds], self._ped_radius, x, y, c, s, self._fwd, self._left, ego_row, ego_col, res, ch0,
            colours,
        )  # fmt: skip

    def _planned_into(self, img: np.ndarray, ego, planned: Polyline, frame: tuple, ch0: int, colour) -> None:
        """:meth:`_planned_points`, each painted on its pixel, in one compiled call."""
        s0, _ = planned.project(ego[0], ego[1])
        stop = min(s0 + self.spec.planned_length, planned.length) + 1e-9
        p, u, _, _ = planned.kernel_arrays()
        draw_kernel.planned(img, p, u, planned.cumulative, float(s0), float(stop), self._spacing, *frame, ch0, colour)

    def _planned_points(self, ego, planned: Polyline) -> np.ndarray:
        """(k, 2) points along ``planned`` from the ego's projection, ``spec.planned_length`` ahead, spaced
        so that no pixel is skipped."""
        sp = self.spec
        s0, _ = planned.project(ego[0], ego[1])
        s = np.arange(s0, min(s0 + sp.planned_length, planned.length) + 1e-9, sp.resolution * sp.path_spacing)
        if not s.size:
            return np.zeros((0, 2))
        px, py, _ = planned.poses(s)
        return np.column_stack([px, py])

    def pixel_of(self, ego: tuple[float, float, float], point) -> tuple[int, int] | None:
        """The (row, col) pixel that shows world ``point`` in a frame of pose ``ego``, None if outside."""
        f, l_ = self._to_ego(ego, np.asarray(point, dtype=float)[None, :])
        row, col = self._pixels(f, l_)
        return (int(row[0]), int(col[0])) if row.size else None

    # --- the numpy drawing before issue 20's kernels (the reference the tests hold them to) ---------------
    def _reference_colours(self) -> np.ndarray:
        """The raster coloured once, with a one-cell off-road border (points beyond the raster are
        clipped onto it), flat: (cells, channels)."""
        if not hasattr(self, "_colours"):
            classes = np.pad(self.road_map.classes, 1, constant_values=OFFROAD)
            self._ny, self._nx = classes.shape
            self._colours = self.ground_palette[classes].reshape(-1, self.ground_palette.shape[1])
        return self._colours

    def ground_reference(self, x: float, y: float, heading: float) -> np.ndarray:
        """:meth:`ground` in numpy, (h, w, channels)."""
        colours = self._reference_colours()
        c, s = np.float32(math.cos(heading)), np.float32(math.sin(heading))
        ox, oy = self.road_map.origin
        res = self.road_map.resolution
        # world = ego + forward * (c, s) + left * (-s, c), in cells of the padded raster
        cx = self._fwd_cells * c
        cx -= self._left_cells * s
        cx += np.float32((x - ox) / res + 1.0)
        cy = self._fwd_cells * s
        cy += self._left_cells * c
        cy += np.float32((y - oy) / res + 1.0)
        # truncation toward zero sends (-1, 0) to cell 0, which is the off-road border as well
        col = cx.astype(np.intp)
        np.clip(col, 0, self._nx - 1, out=col)
        idx = cy.astype(np.intp)
        np.clip(idx, 0, self._ny - 1, out=idx)
        idx *= self._nx
        idx += col
        return colours.take(idx, axis=0)

    def draw_reference(
        self,
        ego: tuple[float, float, float],
        actors: Actors | None = None,
        ego_past: np.ndarray | None = None,
        planned: Polyline | None = None,
        ped_past: Sequence[np.ndarray] = (),
        ped_predicted: Sequence[np.ndarray] = (),
    ) -> np.ndarray:
        """:meth:`draw` in numpy."""
        x, y, h = ego
        img = self.ground_reference(x, y, h)
        sp = self.spec
        if ego_past is not None and len(ego_past):
            self._draw_path(img, ego, np.asarray(ego_past, dtype=float), COLOUR_EGO_PAST)
        if planned is not None:
            self._draw_points(img, ego, self._planned_points(ego, planned), COLOUR_PLANNED)
        for path in ped_past:
            self._draw_path(img, ego, path, COLOUR_PED_PAST)
        for path in ped_predicted:
            self._draw_path(img, ego, path, COLOUR_PED_PREDICTED)
        if actors is not None and len(actors):
            for i in np.flatnonzero(actors.vehicles):
                self._draw_box(
                    img, ego, actors.xy[i], actors.heading[i], actors.length[i], actors.width[i], COLOUR_VEHICLE
                )
            for i in np.flatnonzero(actors.pedestrians):
                self._draw_disc(
                    img, ego, actors.xy[i], max(sp.ped_draw_radius, config.PEDESTRIAN_RADIUS), COLOUR_PEDESTRIAN
                )
        self._draw_box(img, ego, (x, y), h, config.EGO_LENGTH, config.EGO_WIDTH, COLOUR_EGO)
        return img

    # --- numpy primitives (the reference, pixel_of) ------------------------------------------------------
    def _to_ego(self, ego, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x, y, h = ego
        c, s = math.cos(h), math.sin(h)
        dx, dy = pts[..., 0] - x, pts[..., 1] - y
        return dx * c + dy * s, -dx * s + dy * c

    def _pixels(self, fwd: np.ndarray, left: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Nearest pixel (row, col) of ego-frame points, and whether it lies in the image."""
        sp = self.spec
        row = np.rint(sp.ego_row - fwd / sp.resolution).astype(np.intp)
        col = np.rint(sp.ego_col - left / sp.resolution).astype(np.intp)
        ok = (row >= 0) & (row < sp.height) & (col >= 0) & (col < sp.width)
        return row[ok], col[ok]

    def _draw_points(self, img: np.ndarray, ego, pts: np.ndarray, colour) -> None:
        if len(pts) == 0:
            return
        f, l_ = self._to_ego(ego, pts)
        row, col = self._pixels(f, l_)
        img[row, col] = colour

    def _draw_path(self, img: np.ndarray, ego, pts: np.ndarray, colour) -> None:
        """A polyline through ``pts``, resampled by arc length so that no pixel is skipped."""
        if len(pts) > 1:
            seg = np.hypot(np.diff(pts[:, 0]), np.diff(pts[:, 1]))
            cum = np.empty(len(pts))
            cum[0] = 0.0
            np.cumsum(seg, out=cum[1:])
            s = np.append(np.arange(0.0, cum[-1], self.spec.resolution * self.spec.path_spacing), cum[-1])
            pts = np.column_stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])])
        self._draw_points(img, ego, pts, colour)

    def _window(self, f: float, l_: float, radius: float):
        """Row and column slices of the pixels within ``radius`` of ego-frame point (f, l_), or None."""
        sp = self.spec
        r_pix = radius / sp.resolution
        rc = sp.ego_row - f / sp.resolution
        cc = sp.ego_col - l_ / sp.resolution
        r0, r1 = max(int(math.floor(rc - r_pix)), 0), min(int(math.ceil(rc + r_pix)) + 1, sp.height)
        c0, c1 = max(int(math.floor(cc - r_pix)), 0), min(int(math.ceil(cc + r_pix)) + 1, sp.width)
        if r0 >= r1 or c0 >= c1:
            return None
        return slice(r0, r1), slice(c0, c1)

    def _draw_box(self, img: np.ndarray, ego, centre, heading: float, length: float, width: float, colour) -> None:
        f, l_ = self._to_ego(ego, np.asarray(centre, dtype=float))
        win = self._window(float(f), float(l_), math.hypot(length, width) / 2.0)
        if win is None:
            return
        rel = heading - ego[2]
        c, s = math.cos(rel), math.sin(rel)
        df = self._fwd[win] - f
        dl = self._left[win] - l_
        along = df * c + dl * s
        across = -df * s + dl * c
        mask = (np.abs(along) <= length / 2.0) & (np.abs(across) <= width / 2.0)
        img[win][mask] = colour

    def _disc(self, ego, centre, radius: float):
        """The window and mask of the pixels within ``radius`` of world point ``centre``, or None."""
        f, l_ = self._to_ego(ego, np.asarray(centre, dtype=float))
        win = self._window(float(f), float(l_), radius)
        if win is None:
            return None
        return win, (self._fwd[win] - f) ** 2 + (self._left[win] - l_) ** 2 <= radius * radius

    def _draw_disc(self, img: np.ndarray, ego, centre, radius: float, colour) -> None:
        hit = self._disc(ego, centre, radius)
        if hit is not None:
            win, mask = hit
            img[win][mask] = colour


_RGB_EGO_PAST, _RGB_PLANNED, _RGB_PED_PAST, _RGB_PED_PREDICTED, _RGB_VEHICLE, _RGB_PEDESTRIAN, _RGB_EGO = (
    np.array(c, dtype=np.uint8)
    for c in (
        COLOUR_EGO_PAST, COLOUR_PLANNED, COLOUR_PED_PAST, COLOUR_PED_PREDICTED, COLOUR_VEHICLE, COLOUR_PEDESTRIAN,
        COLOUR_EGO,
    )
)  # fmt: skip
