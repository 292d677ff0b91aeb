"""Planar geometry on numpy arrays: polylines with arc length, oriented boxes, discs, rays.

Headings are radians, counter-clockwise from +x (SUMO's angles are converted at the session edge).
"Lateral" offsets are positive to the right of the direction of travel, as in the benchmark spec.
"""

from __future__ import annotations

import bisect
import functools
import math
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.lazy import lazy_import

geometry_kernel = lazy_import("hylear_sumo.geometry_kernel")  # numba loads on the first projection


@dataclass(frozen=True)
class Polyline:
    """A path as points with cumulative arc length; the lane centre line of a route, for instance.

    The per-step queries (``pose``, ``project``) run in plain Python on cached lists: paths have few
    segments near the query, and numpy's call overhead would dominate. The lists are made on the first
    such query: most of a planner's paths are only measured by the compiled kernels, which read the
    arrays.
    """

    points: np.ndarray  # (n, 2)

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=float)
        keep = np.ones(len(pts), dtype=bool)
        keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-9
        pts = pts[keep]
        if len(pts) < 2:
            raise ValueError("a polyline needs two distinct points")
        seg = np.diff(pts, axis=0)
        seg_len = np.linalg.norm(seg, axis=1)
        unit = seg / seg_len[:, None]
        cum = np.concatenate([[0.0], np.cumsum(seg_len)])
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "_s", cum)
        object.__setattr__(self, "_unit", unit)
        object.__setattr__(self, "_seg_len", seg_len)
        object.__setattr__(self, "_length", float(cum[-1]))

    @property
    def length(self) -> float:
        return self._length

    @functools.cached_property
    def _s_list(self) -> list[float]:
        return self._s.tolist()

    @functools.cached_property
    def _p_list(self) -> list[list[float]]:
        return self.points.tolist()

    @functools.cached_property
    def _u_list(self) -> list[list[float]]:
        return self._unit.tolist()

    @functools.cached_property
    def _len_list(self) -> list[float]:
        return self._seg_len.tolist()

    @property
    def cumulative(self) -> np.ndarray:
        return self._s

    def pose(self, s: float) -> tuple[float, float, float]:
        """Point and heading at arc length ``s`` (extrapolated straight beyond both ends)."""
        n = len(self._u_list)
        i = min(max(bisect.bisect_right(self._s_list, s) - 1, 0), n - 1)
        ux, uy = self._u_list[i]
        px, py = self._p_list[i]
        d = s - self._s_list[i]
        return px + d * ux, py + d * uy, math.atan2(uy, ux)

    def poses(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vectorised :meth:`pose` for an array of arc lengths.

        Compiled (``geometry_kernel.poses``) for a 1-D float64 array, with the values of
        :meth:`poses_reference` to the bit: the same points, and each segment's heading from numpy's
        ``arctan2`` on the unit vectors once per polyline (an element's ``arctan2`` does not depend on
        the array around it; ``tests/test_kernels.py`` checks both)."""
        if type(s) is np.ndarray and s.ndim == 1 and s.dtype == np.float64:
            p, u, _, heading = self.kernel_arrays()
            return geometry_kernel.poses(p, u, self._s, heading, s)
        return self.poses_reference(s)

    def poses_reference(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`poses` in numpy."""
        i = np.clip(np.searchsorted(self._s, s, side="right") - 1, 0, len(self._unit) - 1)
        u = self._unit[i]
        p = self.points[i] + (s - self._s[i])[:, None] * u
        return p[:, 0], p[:, 1], np.arctan2(u[:, 1], u[:, 0])

    def offset_points(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        """Points (n, 2) ``d`` metres right of the path at arcs ``s`` (1-D float64 arrays of one length):
        compiled (``geometry_kernel.offset_points``), the values of :meth:`offset_points_reference`."""
        p, u, _, _ = self.kernel_arrays()
        sin_h, cos_h = self.segment_sin_cos()
        return geometry_kernel.offset_points(p, u, self._s, sin_h, cos_h, s, d)

    def segment_sin_cos(self) -> tuple[np.ndarray, np.ndarray]:
        """numpy's sine and cosine of each segment's heading (made once)."""
        if not hasattr(self, "_ksin"):
            heading = self.kernel_arrays()[3]
            object.__setattr__(self, "_ksin", np.sin(heading))
            object.__setattr__(self, "_kcos", np.cos(heading))
        return self._ksin, self._kcos

    def offset_points_reference(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        """:meth:`offset_points` in numpy."""
        x, y, h = self.poses_reference(s)
        return np.column_stack([x + d * np.sin(h), y - d * np.cos(h)])

    def kernel_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(points, unit vectors, segment lengths, segment headings) as contiguous arrays, made once."""
        if not hasattr(self, "_kp"):
            object.__setattr__(self, "_kp", np.ascontiguousarray(self.points))
            object.__setattr__(self, "_kh", np.arctan2(self._unit[:, 1], self._unit[:, 0]))
        return self._kp, self._unit, self._seg_len, self._kh

    def to_world(self, s: float, lateral: float) -> tuple[float, float, float]:
        """World point ``lateral`` metres right of the path at arc ``s``, with the path's heading."""
        x, y, h = self.pose(s)
        return x + lateral * math.sin(h), y - lateral * math.cos(h), h

    def project(self, x: float, y: float) -> tuple[float, float]:
        """Arc length and lateral offset (positive right) of the nearest point on the path.

        Beyond either end the arc length is extrapolated along the end segment. Compiled
        (``geometry_kernel.project``) for Python and numpy float64 coordinates, with the values and the
        types (np.float64 where the Python loop gives one) of :meth:`project_reference`.
        """
        tx, ty = type(x), type(y)
        if (tx is float or tx is np.float64) and (ty is float or ty is np.float64):
            p, u, seg_len, _ = self.kernel_arrays()
            s, lat, free = geometry_kernel.project(p, u, seg_len, self._s, x, y)
            if tx is np.float64 or ty is np.float64:
                return (np.float64(s) if free else s), np.float64(lat)
            return s, lat
        return self.project_reference(x, y)

    def project_reference(self, x: float, y: float) -> tuple[float, float]:
        """:meth:`project` in Python (any coordinates)."""
        best = (math.inf, 0.0, 0.0)
        last = len(self._u_list) - 1
        for i, ((px, py), (ux, uy), seg_len) in enumerate(zip(self._p_list, self._u_list, self._len_list)):
            rx, ry = x - px, y - py
            along = rx * ux + ry * uy
            t = along if (i == 0 and along < 0.0) or (i == last and along > seg_len) else min(max(along, 0.0), seg_len)
            fx, fy = rx - t * ux, ry - t * uy
            d2 = fx * fx + fy * fy
            if d2 < best[0] - 1e-12:
                best = (d2, self._s_list[i] + t, uy * rx - ux * ry)
        return best[1], best[2]

    def sub(self, s0: float, s1: float) -> Polyline:
        """The part between arc lengths ``s0`` and ``s1``."""
        inner = self.points[(self._s > s0) & (self._s < s1)]
        a = np.array(self.pose(s0)[:2])
        b = np.array(self.pose(s1)[:2])
        return Polyline(np.vstack([a, inner, b]))


def box_corners(x: np.ndarray, y: np.ndarray, heading: np.ndarray, length, width) -> np.ndarray:
    """Corners (..., 4, 2) of oriented boxes centred at (x, y)."""
    c, s = np.cos(heading), np.sin(heading)
    hl, hw = np.asarray(length) / 2.0, np.asarray(width) / 2.0
    signs = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]], dtype=float)
    lx = signs[:, 0] * np.asarray(hl)[..., None]
    ly = signs[:, 1] * np.asarray(hw)[..., None]
    cx = np.asarray(x)[..., None] + lx * np.asarray(c)[..., None] - ly * np.asarray(s)[..., None]
    cy = np.asarray(y)[..., None] + lx * np.asarray(s)[..., None] + ly * np.asarray(c)[..., None]
    return np.stack([cx, cy], axis=-1)


def to_local(px, py, x: float, y: float, heading: float) -> tuple[np.ndarray, np.ndarray]:
    """Coordinates of points in the frame of a pose (forward, left)."""
    c, s = np.cos(heading), np.sin(heading)
    dx, dy = np.asarray(px) - x, np.asarray(py) - y
    return dx * c + dy * s, -dx * s + dy * c


def disc_box_distance(px, py, x, y, heading, length, width) -> np.ndarray:
    """Distance from points to an oriented box (0 inside)."""
    fx, fy = to_local(px, py, x, y, heading)
    ox = np.maximum(np.abs(fx) - length / 2.0, 0.0)
    oy = np.maximum(np.abs(fy) - width / 2.0, 0.0)
    return np.hypot(ox, oy)


def boxes_overlap(ego_corners: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """Separating-axis test of one box (4, 2) against many boxes (n, 4, 2); True where they overlap."""
    if corners.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    e = ego_corners[None, :, :]
    axes = np.concatenate(
        [
            np.broadcast_to(np.diff(ego_corners[:3], axis=0)[None], (corners.shape[0], 2, 2)),
            np.diff(corners[:, :3], axis=1),
        ],
        axis=1,
    )  # (n, 4, 2): two edge directions of each box
    pa = np.einsum("nad,nkd->nak", axes, np.broadcast_to(e, corners.shape))
    pb = np.einsum("nad,nkd->nak", axes, corners)
    separated = (pa.max(axis=2) < pb.min(axis=2)) | (pb.max(axis=2) < pa.min(axis=2))
    return ~separated.any(axis=1)


def segments_hit_boxes(p0: np.ndarray, p1: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Whether segments p0→p1 (m, 2) cross boxes given as (n, 5) [x, y, heading, length, width].

    Returns (m,) True where a segment passes through any box (slab clipping in each box's frame).
    """
    if boxes.shape[0] == 0:
        return np.zeros(p0.shape[0], dtype=bool)
    bx, by, bh, bl, bw = (boxes[:, i][:, None] for i in range(5))
    ax, ay = to_local(p0[None, :, 0], p0[None, :, 1], bx, by, bh)
    qx, qy = to_local(p1[None, :, 0], p1[None, :, 1], bx, by, bh)
    dx, dy = qx - ax, qy - ay
    t0 = np.zeros_like(ax)
    t1 = np.ones_like(ax)
    for a, d, half in ((ax, dx, bl / 2.0), (ay, dy, bw / 2.0)):
        with np.errstate(divide="ignore", invalid="ignore"):
            ta = (-half - a) / d
            tb = (half - a) / d
        lo = np.where(d == 0.0, np.where(np.abs(a) <= half, -np.inf, np.inf), np.minimum(ta, tb))
        hi = np.where(d == 0.0, np.where(np.abs(a) <= half, np.inf, -np.inf), np.maximum(ta, tb))
        t0 = np.maximum(t0, lo)
        t1 = np.minimum(t1, hi)
    return (t0 <= t1).any(axis=0)


def ray_box_entry_time(rel_x, rel_y, vel_x, vel_y, half_length: float, half_width: float) -> np.ndarray:
    """First time t >= 0 at which points p + v t (in a box's frame) enter the box; inf if never.

    A few points (the pedestrians of a scene) take a plain-Python loop with the same operations in the
    same order (``point_box_entry_time``): numpy's per-call overhead would be most of the cost. More points
    take slab clipping along both axes at once (rows 0 and 1 of the stacked arrays): the entry is the latest
    slab entry (and not before 0), the exit the earliest slab exit.
    """
    rel_x, rel_y = np.asarray(rel_x, dtype=float), np.asarray(rel_y, dtype=float)
    vel_x, vel_y = np.asarray(vel_x, dtype=float), np.asarray(vel_y, dtype=float)
    if rel_x.ndim == 1 and rel_x.size <= config.SCALAR_PATH_MAX and rel_x.shape == vel_x.shape:
        rows = zip(rel_x.tolist(), rel_y.tolist(), vel_x.tolist(), vel_y.tolist())
        hl, hw = float(half_length), float(half_width)
        return np.array([point_box_entry_time(rx, ry, vx, vy, hl, hw) for rx, ry, vx, vy in rows], dtype=float)
    a = np.array([rel_x, rel_y])
    d = np.array([vel_x, vel_y])
    half = np.array([half_length, half_width], dtype=float).reshape((2,) + (1,) * (a.ndim - 1))
    with np.errstate(divide="ignore", invalid="ignore"):
        ta = (-half - a) / d
        tb = (half - a) / d
    inside = np.abs(a) <= half
    still = d == 0.0
    lo = np.where(still, np.where(inside, 0.0, np.inf), np.minimum(ta, tb))
    hi = np.where(still, np.where(inside, np.inf, -np.inf), np.maximum(ta, tb))
    t0 = np.maximum(0.0, lo.max(axis=0))
    t1 = hi.min(axis=0)
    return np.where(t0 <= t1, t0, np.inf)


def point_box_entry_time(rx: float, ry: float, vx: float, vy: float, half_length: float, half_width: float) -> float:
    """:func:`ray_box_entry_time` of one point, with its operations on Python floats (IEEE arithmetic).
    ``np.minimum(a, b)``/``np.maximum(a, b)`` return ``b`` on ties (0.0 against -0.0 tells), so do these."""
    t0, t1 = 0.0, math.inf
    for a, d, half in ((rx, vx, half_length), (ry, vy, half_width)):
        if d == 0.0:
            lo, hi = (0.0, math.inf) if abs(a) <= half else (math.inf, -math.inf)
        else:
            ta = (-half - a) / d
            tb = (half - a) / d
            lo, hi = (ta if ta < tb else tb), (ta if ta > tb else tb)
        t0 = t0 if t0 > lo else lo
        t1 = t1 if t1 < hi else hi
    return t0 if t0 <= t1 else math.inf
