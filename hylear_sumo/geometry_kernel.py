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
