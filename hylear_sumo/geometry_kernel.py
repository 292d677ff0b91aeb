"""Compiled (numba) :meth:`Polyline.project <hylear_sumo.geometry.Polyline.project>` (issue 20): the
nearest point of a polyline, segment after segment in the order and with the arithmetic of the Python
loop it replaces (``Polyline.project_reference``), so the results are the same to the bit. Loaded on
first use (``lazy.lazy_import``): numba costs about a second to import.
"""

from __future__ import annotations

import numpy as np
from numba import njit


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
