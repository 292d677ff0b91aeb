"""Compiled (numba) :meth:`Polyline.project <hylear_sumo.geometry.Polyline.project>` (issue 20): the
nearest point of a polyline, segment after segment in the order and with the arithmetic of the Python
loop it replaces (``Polyline.project_reference``), so the results are the same to the bit. Loaded on
first use (``lazy.lazy_import``): numba costs about a second to import.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from hylear_sumo import jit_cache

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller


@njit(cache=True, nogil=True)
def project(p, u, seg_len, cum, x, y):
    """(arc, lateral, whether the arc's ``t`` is the unclamped projection) of point (x, y)."""
    best_d2, best_s, best_lat, best_free = np.inf, 0.0, 0.0, False
    last = len(seg_len) - 1
    for i in range(len(seg_len)):
        px, py, ux, uy, sl = p[i, 0], p[i, 1], u[i, 0], u[i, 1], seg_len[i]
        rx, ry = x - px, y - py
        along = rx * ux + ry * uy
        if (i == 0 and along < 0.0) or (i == last and along > sl):
            t, free = along, True
        else:
            # Python's min(max(along, 0.0), sl): the first argument unless the second is beyond it
            t, free = along, True
            if 0.0 > t:
                t, free = 0.0, False
            if sl < t:
                t, free = sl, False
        fx, fy = rx - t * ux, ry - t * uy
        d2 = fx * fx + fy * fy
        if d2 < best_d2 - 1e-12:
            best_d2, best_s, best_lat, best_free = d2, cum[i] + t, uy * rx - ux * ry, free
    return best_s, best_lat, best_free


@njit(cache=True, nogil=True)
def segment_index(cum, s):
    """``np.searchsorted(cum, s, side="right") - 1`` clipped to the segments (NaN sorts last)."""
    last = len(cum) - 2
    if s != s:
        return last
    lo, hi = 0, len(cum)
    while lo < hi:
        mid = (lo + hi) // 2
        if cum[mid] <= s:
            lo = mid + 1
        else:
            hi = mid
    return min(max(lo - 1, 0), last)


@njit(cache=True, nogil=True)
def poses(p, u, cum, heading, s):
    """:meth:`Polyline.poses <hylear_sumo.geometry.Polyline.poses>`: each arc's segment by bisection, the
    point ``p[i] + (s - cum[i]) * u[i]`` and the segment's heading (``heading``, numpy's ``arctan2`` of the
    unit vectors, computed once per polyline)."""
    n = len(s)
    x, y, h = np.empty(n), np.empty(n), np.empty(n)
    for k in range(n):
        i = segment_index(cum, s[k])
        d = s[k] - cum[i]
        x[k] = p[i, 0] + d * u[i, 0]
        y[k] = p[i, 1] + d * u[i, 1]
        h[k] = heading[i]
    return x, y, h


@njit(cache=True, nogil=True)
def offset_points(p, u, cum, sin_h, cos_h, s, d):
    """Points ``d[k]`` metres right of the path at arcs ``s[k]``: ``x + d sin(h)``, ``y - d cos(h)`` with
    each segment's sine and cosine (numpy's, once per polyline), as an (n, 2) array."""
    n = len(s)
    out = np.empty((n, 2))
    for k in range(n):
        i = segment_index(cum, s[k])
        q = s[k] - cum[i]
        out[k, 0] = (p[i, 0] + q * u[i, 0]) + d[k] * sin_h[i]
        out[k, 1] = (p[i, 1] + q * u[i, 1]) - d[k] * cos_h[i]
    return out


@njit(cache=True, nogil=True)
def project_rows(p, u, seg_len, cum, xy, rows):
    """:func:`project` of the points ``xy[rows]``: (arcs, laterals)."""
    n = len(rows)
    s, lat = np.empty(n), np.empty(n)
    for k in range(n):
        s[k], lat[k], _ = project(p, u, seg_len, cum, xy[rows[k], 0], xy[rows[k], 1])
    return s, lat


@njit(cache=True, nogil=True)
def lookup_cells(classes, points, dx, dy, ox, oy, resolution):
    """:meth:`RoadMap.lookup_points <hylear_sumo.sim.network.RoadMap.lookup_points>`: the class of the
    cell holding each (n, 2) point moved by (dx, dy), ``floor((point + d - origin) / resolution)`` per
    axis with numpy's arithmetic (adding 0.0 changes no cell), 0 (off-road) for points off the grid (NaN
    included)."""
    ny, nx = classes.shape
    out = np.zeros(points.shape[0], dtype=np.uint8)
    for i in range(points.shape[0]):
        col = np.floor((points[i, 0] + dx - ox) / resolution)
        row = np.floor((points[i, 1] + dy - oy) / resolution)
        if col >= 0.0 and col < nx and row >= 0.0 and row < ny:
            out[i] = classes[int(row), int(col)]
    return out


@njit(cache=True, nogil=True)
def within(dx, dy, r, band):
    """``np.hypot(dx, dy) <= r``, decided by the squared distance where it is clear of ``r`` by more than
    any rounding (the relative ``band``), by libm's ``hypot`` (numpy's) otherwise."""
    d2, r2 = dx * dx + dy * dy, r * r
    if d2 < r2 * (1.0 - band):
        return True
    if d2 > r2 * (1.0 + band):
        return False
    return math.hypot(dx, dy) <= r


@njit(cache=True, nogil=True)
def point_box_entry_time(rx, ry, vx, vy, half_length, half_width):
    """:func:`hylear_sumo.geometry.point_box_entry_time`, the same operations (ties give the second)."""
    t0, t1 = 0.0, np.inf
    for axis in range(2):
        a, d, half = (rx, vx, half_length) if axis == 0 else (ry, vy, half_width)
        if d == 0.0:
            if abs(a) <= half:
                lo, hi = 0.0, np.inf
            else:
                lo, hi = np.inf, -np.inf
        else:
            ta = (-half - a) / d
            tb = (half - a) / d
            lo = ta if ta < tb else tb
            hi = ta if ta > tb else tb
        t0 = t0 if t0 > lo else lo
        t1 = t1 if t1 < hi else hi
    return t0 if t0 <= t1 else np.inf


@njit(cache=True, nogil=True)
def pedestrian_checks(x, y, c, s, speed, kind, xy, vel, half_l, half_w, r, front, back, side):
    """``sim.safety.pedestrian_checks`` of the actors of ``kind`` 0 (pedestrians), in their order, with the
    operations of its plain-Python path: (clearance, hit, inside the near-miss zone, ttc). ``c``, ``s``:
    the heading's cosine and sine; ``half_l``, ``half_w``: the footprint's halves; ``front``, ``back``,
    ``side``: the near-miss zone's edges in the ego's frame."""
    n = 0
    for i in range(kind.shape[0]):
        if kind[i] == 0:
            n += 1
    clearance = np.empty(n)
    hit = np.empty(n, dtype=np.bool_)
    ttc = np.empty(n)
    inside_zone = False
    svx, svy = speed * c, speed * s
    k = 0
    for i in range(kind.shape[0]):
        if kind[i] != 0:
            continue
        dx, dy = xy[i, 0] - x, xy[i, 1] - y
        fx, fy = dx * c + dy * s, -dx * s + dy * c
        ax, ay = abs(fx) - half_l, abs(fy) - half_w
        ax = ax if ax > 0.0 else 0.0
        ay = ay if ay > 0.0 else 0.0
        inside_zone = inside_zone or (fx <= front and fx >= back and abs(fy) <= side)
        rvx, rvy = vel[i, 0] - svx, vel[i, 1] - svy
        ttc[k] = point_box_entry_time(fx, fy, rvx * c + rvy * s, -rvx * s + rvy * c, half_l + r, half_w + r)
        dist = math.hypot(ax, ay)
        gap = dist - r
        clearance[k] = gap if (gap > 0.0 or gap != gap) else 0.0  # np.maximum(gap, 0.0)
        hit[k] = dist <= r
        k += 1
    return clearance, hit, inside_zone, ttc


@njit(cache=True, nogil=True)
def sight_lines(ex, ey, kind, xy, length, width, rng, band, reach):
    """``sim.safety.pedestrian_visibility``'s range test and sight-line pre-filter: for the pedestrians
    (``kind`` 0, in order) whether they are within ``rng`` of the eye (``np.hypot``'s answer, :func:`within`),
    and for those in range the vehicles (``kind`` 1, in order) whose circumscribed disc comes within
    ``reach`` of the segment from the eye to the pedestrian's centre; (in range, near, whether any near)."""
    n_p, n_v = 0, 0
    for i in range(kind.shape[0]):
        if kind[i] == 0:
            n_p += 1
        elif kind[i] == 1:
            n_v += 1
    in_range = np.zeros(n_p, dtype=np.bool_)
    near = np.zeros((n_p, n_v), dtype=np.bool_)
    found = False
    p = 0
    for i in range(kind.shape[0]):
        if kind[i] != 0:
            continue
        dx, dy = xy[i, 0] - ex, xy[i, 1] - ey
        seen = within(dx, dy, rng, band)
        in_range[p] = seen
        if seen:
            d2 = dx * dx + dy * dy
            b = 0
            for j in range(kind.shape[0]):
                if kind[j] != 1:
                    continue
                bx, by = xy[j, 0] - ex, xy[j, 1] - ey
                t = 0.0
                if d2 > 0.0:
                    t = min(max((bx * dx + by * dy) / d2, 0.0), 1.0)
                if math.hypot(bx - t * dx, by - t * dy) - 0.5 * math.hypot(length[j], width[j]) <= reach:
                    near[p, b] = True
                    found = True
                b += 1
        p += 1
    return in_range, near, found
