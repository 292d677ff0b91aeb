"""Compiled (numba) drawing of the observation images (issue 20): the ground crop, paths, boxes, discs and
the layered image's unseen cells, each a loop over pixels or points with, per element, exactly the
arithmetic of the numpy drawing it replaces (``BirdsEyeRenderer.draw_reference``,
``LayerRenderer.draw_reference``), so every image is the same to the bit (tests/test_observation_drawing.py).

No transcendental function runs here: the cosines and sines of headings come in as arguments, computed
by the caller as the numpy drawing computed them (``math.cos`` of the ego's heading, numpy's ``cos`` of
the vehicles' in the sight-line test), and so do the boxes' radii (Python's ``math.hypot``). ``hypot``
of two floats is libm's here and in numpy. Every constant comes in as an argument too (a cached kernel
must not keep a constant of an older config). Loaded on first use (``lazy.lazy_import``): numba costs
about a second to import.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from hylear_sumo import jit_cache
from hylear_sumo.geometry_kernel import segment_index

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller

_JIT = {"cache": True, "nogil": True}
_INLINE = {**_JIT, "inline": "always"}


@njit(**_JIT)
def ground(classes, blocks, shift, fwd_cells, left_cells, cos_h, sin_h, off_x, off_y, border, palette, img):
    """The road raster's class under every pixel, through ``palette`` (256, k), into ``img[..., :k]``.

    ``blocks`` holds the class of each block of 2**shift x 2**shift cells whose cells share one, -1
    where they differ (:func:`uniform_blocks`): most pixels read their cell's class there, from a table
    that stays in cache, and only those in a mixed block read the raster itself.

    ``fwd_cells``, ``left_cells`` (float32) are the pixels' ego-frame offsets in raster cells; ``cos_h``,
    ``sin_h``, ``off_x``, ``off_y`` (the pose's offsets in cells of a raster padded by one border cell)
    come as float64 and are rounded to float32 here, as ``np.float32`` rounds them; then the float32
    products and sums of the numpy version, truncated toward zero; a cell outside the raster (the padded
    border, where numpy clipped) reads ``border``."""
    c = np.float32(cos_h)
    s = np.float32(sin_h)
    ox = np.float32(off_x)
    oy = np.float32(off_y)
    ny, nx = classes.shape
    h, w = fwd_cells.shape
    k = palette.shape[1]
    for r in range(h):
        for q in range(w):
            f = fwd_cells[r, q]
            left = left_cells[r, q]
            cx = f * c
            cx = cx - left * s
            cx = cx + ox
            cy = f * s
            cy = cy + left * c
            cy = cy + oy
            col = int(cx)
            row = int(cy)
            if col < 1 or col > nx or row < 1 or row > ny:
                cls = border
            else:
                cls = blocks[(row - 1) >> shift, (col - 1) >> shift]
                if cls < 0:
                    cls = classes[row - 1, col - 1]
            for j in range(k):
                img[r, q, j] = palette[cls, j]


@njit(**_JIT)
def uniform_blocks(classes, shift):
    """(ceil(ny / b), ceil(nx / b)) int16, b = 2**shift: the class shared by all cells of each b x b block
    of ``classes`` (a block at the raster's far edges holds only the cells there are), -1 where they
    differ. One pass over the raster, made once per renderer."""
    ny, nx = classes.shape
    b = 1 << shift
    out = np.empty(((ny + b - 1) >> shift, (nx + b - 1) >> shift), dtype=np.int16)
    for i in range(out.shape[0]):
        for j in range(out.shape[1]):
            out[i, j] = classes[i << shift, j << shift]
    for r in range(ny):
        for q in range(nx):
            i, j = r >> shift, q >> shift
            if out[i, j] >= 0 and classes[r, q] != out[i, j]:
                out[i, j] = -1
    return out


@njit(**_INLINE)
def _interval(xv, xp, j):
    """The interval of ``np.interp(xv, xp, ...)``: the last ``j`` with ``xp[j] <= xv`` (``xp``
    non-decreasing; ``j`` a lower bound of it, so that increasing ``xv`` walk forward)."""
    n = xp.shape[0]
    while j < n - 1 and xp[j + 1] <= xv:
        j += 1
    return j


@njit(**_INLINE)
def _interp(xv, xp, fp, col, j):
    """``np.interp(xv, xp, fp[:, col])`` in interval ``j`` (:func:`_interval`): numpy's formula and its
    special cases (the end values beyond the ends and at the last point, ``fp[j]`` at ``xp[j]``, the
    other end's formula for a NaN)."""
    n = xp.shape[0]
    if xv > xp[n - 1] or j == n - 1:
        return fp[n - 1, col]
    if xv < xp[0]:
        return fp[0, col]
    if xp[j] == xv:
        return fp[j, col]
    slope = (fp[j + 1, col] - fp[j, col]) / (xp[j + 1] - xp[j])
    out = slope * (xv - xp[j]) + fp[j, col]
    if out != out:
        out = slope * (xv - xp[j + 1]) + fp[j + 1, col]
        if out != out and fp[j, col] == fp[j + 1, col]:
            out = fp[j, col]
    return out


@njit(**_INLINE)
def _paint(img, px, py, x, y, c, s, ego_row, ego_col, res, ch0, colour):
    """Paint the nearest pixel of world point (px, py), if it is in the image (``_pixels``)."""
    dx = px - x
    dy = py - y
    f = dx * c + dy * s
    left = -dx * s + dy * c
    row = np.rint(ego_row - f / res)
    col = np.rint(ego_col - left / res)
    if row >= 0.0 and row < img.shape[0] and col >= 0.0 and col < img.shape[1]:
        r, q = int(row), int(col)
        for j in range(colour.shape[0]):
            img[r, q, ch0 + j] = colour[j]


@njit(**_JIT)
def path(img, pts, resample, spacing, x, y, c, s, ego_row, ego_col, res, ch0, colour):
    """The points ``pts`` (n, 2), or with ``resample`` the polyline through them resampled every
    ``spacing`` metres of arc and at its end (``_draw_path``: numpy's ``hypot``, ``cumsum``, ``arange``
    and ``interp``), each painted on its nearest pixel."""
    n = pts.shape[0]
    if not resample or n < 2:
        for i in range(n):
            _paint(img, pts[i, 0], pts[i, 1], x, y, c, s, ego_row, ego_col, res, ch0, colour)
        return
    cum = np.empty(n)
    cum[0] = 0.0
    cum[1] = math.hypot(pts[1, 0] - pts[0, 0], pts[1, 1] - pts[0, 1])
    for i in range(2, n):
        cum[i] = cum[i - 1] + math.hypot(pts[i, 0] - pts[i - 1, 0], pts[i, 1] - pts[i - 1, 1])
    length = cum[n - 1]
    m = max(int(math.ceil(length / spacing)), 0)  # np.arange(0.0, length, spacing).size
    j = 0
    for i in range(m + 1):
        sv = i * spacing if i < m else length
        j = _interval(sv, cum, j)
        px = _interp(sv, cum, pts, 0, j)
        py = _interp(sv, cum, pts, 1, j)
        _paint(img, px, py, x, y, c, s, ego_row, ego_col, res, ch0, colour)


@njit(**_JIT)
def planned(img, p, u, cum, s0, stop, spacing, x, y, c, s, ego_row, ego_col, res, ch0, colour):
    """The planned path's points at arcs ``np.arange(s0, stop, spacing)`` (numpy's elements: ``s0``,
    ``s0 + spacing``, then ``s0 + i * delta`` with ``delta`` the difference of those two), each at
    ``Polyline.poses`` of its arc (the polyline's kernel arrays ``p``, ``u``, ``cum``), painted on its
    nearest pixel (``_planned_points`` and ``_draw_points``)."""
    m = int(math.ceil((stop - s0) / spacing))
    second = s0 + spacing
    delta = second - s0
    for i in range(m):
        sv = s0 if i == 0 else (second if i == 1 else s0 + i * delta)
        k = segment_index(cum, sv)
        d = sv - cum[k]
        _paint(img, p[k, 0] + d * u[k, 0], p[k, 1] + d * u[k, 1], x, y, c, s, ego_row, ego_col, res, ch0, colour)


@njit(**_INLINE)
def _window(f, left, radius, ego_row, ego_col, res, h, w):
    """Row and column bounds of the pixels within ``radius`` of ego-frame point (f, left) (``_window``)."""
    r_pix = radius / res
    rc = ego_row - f / res
    cc = ego_col - left / res
    r0 = max(math.floor(rc - r_pix), 0)
    r1 = min(math.ceil(rc + r_pix) + 1, h)
    c0 = max(math.floor(cc - r_pix), 0)
    c1 = min(math.ceil(cc + r_pix) + 1, w)
    return r0, r1, c0, c1


@njit(**_JIT)
def box(img, bx, by, cr, sr, half_l, half_w, radius, x, y, c, s, fwd, lft, ego_row, ego_col, res, ch0, colour):
    """An oriented box centred at (bx, by), its heading relative to the ego's (cosine ``cr``, sine ``sr``),
    half length and width ``half_l``, ``half_w``, window radius ``radius`` (``_draw_box``)."""
    dx = bx - x
    dy = by - y
    f = dx * c + dy * s
    left = -dx * s + dy * c
    r0, r1, c0, c1 = _window(f, left, radius, ego_row, ego_col, res, img.shape[0], img.shape[1])
    for r in range(r0, r1):
        for q in range(c0, c1):
            df = fwd[r, q] - f
            dl = lft[r, q] - left
            along = df * cr + dl * sr
            across = -df * sr + dl * cr
            if abs(along) <= half_l and abs(across) <= half_w:
                for j in range(colour.shape[0]):
                    img[r, q, ch0 + j] = colour[j]


@njit(**_JIT)
def boxes(img, xy, geo, x, y, c, s, fwd, lft, ego_row, ego_col, res, ch0, colour):
    """:func:`box` of each of n boxes in order, in one colour: centres ``xy`` (n, 2), ``geo`` (n, 5) the
    relative heading's cosine and sine, the half length and width and the window radius."""
    for i in range(xy.shape[0]):
        box(img, xy[i, 0], xy[i, 1], geo[i, 0], geo[i, 1], geo[i, 2], geo[i, 3], geo[i, 4], x, y, c, s, fwd, lft,
            ego_row, ego_col, res, ch0, colour)  # fmt: skip


@njit(**_JIT)
def discs(img, xy, radius, x, y, c, s, fwd, lft, ego_row, ego_col, res, ch0, colours):
    """Discs of ``radius`` at world points ``xy`` (n, 2), the i-th in ``colours[i]`` (``_draw_disc``)."""
    rr = radius * radius
    for i in range(xy.shape[0]):
        dx = xy[i, 0] - x
        dy = xy[i, 1] - y
        f = dx * c + dy * s
        left = -dx * s + dy * c
        r0, r1, c0, c1 = _window(f, left, radius, ego_row, ego_col, res, img.shape[0], img.shape[1])
        for r in range(r0, r1):
            for q in range(c0, c1):
                a = fwd[r, q] - f
                b = lft[r, q] - left
                if a * a + b * b <= rr:
                    for j in range(colours.shape[1]):
                        img[r, q, ch0 + j] = colours[i, j]


@njit(**_INLINE)
def _nan_max(a, b):
    """``np.maximum(a, b)`` (NaN if either is)."""
    if a != a or b != b:
        return math.nan
    return a if a >= b else b


@njit(**_INLINE)
def _nan_min(a, b):
    """``np.minimum(a, b)`` (NaN if either is)."""
    if a != a or b != b:
        return math.nan
    return a if a <= b else b


@njit(**_INLINE)
def _slab(a, d, half, t0, t1):
    """One slab of ``segments_hit_boxes``: the segment's entry and exit times narrowed to it."""
    if d == 0.0:
        if abs(a) <= half:
            lo, hi = -math.inf, math.inf
        else:
            lo, hi = math.inf, -math.inf
    else:
        ta = (-half - a) / d
        tb = (half - a) / d
        lo = _nan_min(ta, tb)
        hi = _nan_max(ta, tb)
    return _nan_max(t0, lo), _nan_min(t1, hi)


@njit(**_INLINE)
def _beyond(dx, dy, limit, lo2, hi2):
    """``math.hypot(dx, dy) > limit``, with libm's ``hypot`` only where the squared distance is within a
    relative 1e-12 of ``limit`` squared (``lo2``, ``hi2``): elsewhere the rounding errors of both (a few
    units in the last place, 1e-16 each) cannot reach across the margin, so the answer is the same."""
    d2 = dx * dx + dy * dy
    if d2 < lo2:
        return False
    if d2 > hi2:
        return True
    return math.hypot(dx, dy) > limit


@njit(**_JIT)
def unseen(img, ch, fwd, lft, x, y, c, s, ex, ey, visibility_range, bx, by, bc, bs, half_l, half_w, level):
    """``level`` into ``img[..., ch]`` where the sight line from the eye (ex, ey) to the pixel's centre is
    longer than ``visibility_range`` or crosses one of the boxes (centres ``bx``, ``by``, heading cosines
    and sines ``bc``, ``bs`` as numpy computes them, half sizes), 0 elsewhere (``LayerRenderer.unseen``:
    ``segments_hit_boxes``, its slab clipping in each box's frame)."""
    h, w = fwd.shape
    nb = bx.shape[0]
    lo2 = visibility_range * visibility_range * (1.0 - 1e-12)
    hi2 = visibility_range * visibility_range * (1.0 + 1e-12)
    # the eye in each box's frame (``to_local`` of the segments' common start)
    ax = np.empty(nb)
    ay = np.empty(nb)
    for b in range(nb):
        dx = ex - bx[b]
        dy = ey - by[b]
        ax[b] = dx * bc[b] + dy * bs[b]
        ay[b] = -dx * bs[b] + dy * bc[b]
    for r in range(h):
        for q in range(w):
            f = fwd[r, q]
            left = lft[r, q]
            wx = x + f * c - left * s
            wy = y + f * s + left * c
            hidden = _beyond(wx - ex, wy - ey, visibility_range, lo2, hi2)
            if not hidden:
                for b in range(nb):
                    dx = wx - bx[b]
                    dy = wy - by[b]
                    qx = dx * bc[b] + dy * bs[b]
                    qy = -dx * bs[b] + dy * bc[b]
                    t0, t1 = _slab(ax[b], qx - ax[b], half_l[b], 0.0, 1.0)
                    t0, t1 = _slab(ay[b], qy - ay[b], half_w[b], t0, t1)
                    if t0 <= t1:
                        hidden = True
                        break
            img[r, q, ch] = level if hidden else 0
