"""The risk field (:mod:`hylear_sumo.planning.risk`) compiled with numba (issue 20): the path samples
with their curvature, the objects near them with their nearest sample, and the static objects near the
ego, with the arithmetic of the numpy code they replace, element by element in the same order, so the
results are the same to the bit (``risk.raw_risk_reference``, tests/test_kernels.py).

numpy's ``arctan``, ``cos``, ``sin`` and ``exp`` stay numpy calls between the kernels (numpy may
compute them on SIMD paths that round differently from the C library numba calls); numpy's
``linspace``, ``unwrap`` (its float modulo) and ``argmin`` (the first minimum) are re-created here.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from hylear_sumo import jit_cache
from hylear_sumo.geometry_kernel import segment_index
from hylear_sumo.planning.astar_kernel import py_mod

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller

_JIT = {"cache": True, "nogil": True}


@njit(**_JIT)
def samples(p, u, cum, heading, s0, d_la, n, wheelbase):
    """The field's ``n`` samples: arcs ``s`` (``linspace(0, d_la, n + 1)[:-1]``), the path's points and
    headings at ``s0 + s`` (``Polyline.poses``) and ``wheelbase`` times the curvature (the heading's
    change per metre of ``np.unwrap``-ped headings, the last repeated)."""
    s = np.empty(n)
    px, py, ph = np.empty(n), np.empty(n), np.empty(n)
    step = d_la / n
    for k in range(n):
        s[k] = float(k) * step + 0.0
        q = s0 + s[k]
        i = segment_index(cum, q)
        d = q - cum[i]
        px[k] = p[i, 0] + d * u[i, 0]
        py[k] = p[i, 1] + d * u[i, 1]
        ph[k] = heading[i]
    period = 2.0 * math.pi
    high = period / 2.0
    low = -high
    wk = np.empty(n)
    acc = 0.0
    prev_up = ph[0]
    for k in range(n - 1):
        dd = ph[k + 1] - ph[k]
        ddmod = py_mod(dd - low, period) + low
        if ddmod == low and dd > 0.0:
            ddmod = high
        corr = ddmod - dd
        if abs(dd) < high:
            corr = 0.0
        acc = corr if k == 0 else acc + corr
        up = ph[k + 1] + acc
        dh = up - prev_up
        prev_up = up
        ds = s[k + 1] - s[k]
        if ds < 1e-9:  # np.maximum(ds, 1e-9)
            ds = 1e-9
        wk[k] = wheelbase * (dh / ds)
        if k == n - 2:
            wk[n - 1] = wheelbase * (dh / ds)
    return s, px, py, ph, wk


@njit(**_JIT)
def field_terms(s, px, py, cos_h, sin_h, delta, objects, d_la, c, m, k_out, k_in, p):
    """The objects near the sampled path (a box ``6 (c + (m + k_out max|delta|) d_la)`` around it), each
    with its nearest sample j (the first of equal distances): the height ``a``, the Gaussian's exponent
    ``-l^2 / (2 sigma^2)`` and the object's cost, as ``risk.raw_risk_reference`` computes them."""
    n = len(s)
    amax = abs(delta[0])
    xmin, xmax, ymin, ymax = px[0], px[0], py[0], py[0]
    for k in range(1, n):
        ad = abs(delta[k])
        if ad > amax or ad != ad:
            amax = ad
        xmin, xmax = min(xmin, px[k]), max(xmax, px[k])
        ymin, ymax = min(ymin, py[k]), max(ymax, py[k])
    r = 6.0 * (c + (m + k_out * amax) * d_la)
    x0, x1, y0, y1 = xmin - r, xmax + r, ymin - r, ymax + r
    no = len(objects)
    a = np.empty(no)
    arg = np.empty(no)
    cost = np.empty(no)
    kept = 0
    for o in range(no):
        ox, oy = objects[o, 0], objects[o, 1]
        if not ((ox >= x0) & (ox <= x1) & (oy >= y0) & (oy <= y1)):
            continue
        best, j = np.inf, -1
        for k in range(n):
            dx = ox - px[k]
            dy = oy - py[k]
            d2 = dx * dx + dy * dy
            if d2 < best or j < 0 or d2 != d2:
                best, j = d2, k
                if d2 != d2:
                    break
        dx = ox - px[j]
        dy = oy - py[j]
        cross = cos_h[j] * dy - sin_h[j] * dx
        dj = delta[j]
        kk = k_out if (cross * dj) < 0.0 else k_in
        sj = s[j]
        sigma = c + (m + kk * abs(dj)) * sj
        t = sj - d_la
        a[kept] = p * (t * t)
        arg[kept] = -best / (2.0 * sigma * sigma)
        cost[kept] = objects[o, 2]
        kept += 1
    return a[:kept], arg[:kept], cost[:kept]


@njit(**_JIT)
def near_rows(points, x, y, r):
    """The rows of ``points`` (x, y, ...) within ``r`` of (x, y) in both coordinates, in order."""
    n = len(points)
    keep = np.empty(n, dtype=np.intp)
    kept = 0
    for i in range(n):
        if abs(points[i, 0] - x) <= r and abs(points[i, 1] - y) <= r:
            keep[kept] = i
            kept += 1
    out = np.empty((kept, points.shape[1]))
    for k in range(kept):
        out[k] = points[keep[k]]
    return out
