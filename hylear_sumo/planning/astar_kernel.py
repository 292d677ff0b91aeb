"""Hybrid A*'s search loop compiled with numba (issue 20): :func:`hybrid_astar.search` in one call;
and the cost map's box rasteriser (:func:`box_cells`).

The loop is the same as the Python one, step for step: the same heap of (f, g, node) with the same
tie-breaking (numba's heapq is CPython's algorithm), the same closed set and best-g table (keyed by
one integer per (x bin, y bin, heading bin)), and CPython's own ``math.hypot`` (:func:`py_hypot`: the
C library's, which numba calls, rounds differently in about 0.6 % of cases), so the paths found are
the same to the bit (tests/test_traces.py, tests/test_planning.py's comparison with the Python loop).
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from numba import njit

from hylear_sumo import jit_cache
from hylear_sumo.geometry_kernel import offset_points, segment_index

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller

_JIT = {"cache": True, "nogil": True}
#: offset and width of each bin index in the closed set's integer key
_KEY_OFFSET = 1 << 20
_KEY_BITS = 21


@njit(**_JIT)
def _split(x):
    t = x * 134217729.0  # Veltkamp's constant, 2**27 + 1 (Dekker's split)
    hi = t - (t - x)
    return hi, x - hi


@njit(**_JIT)
def _mul(x, y):
    xh, xl = _split(x)
    yh, yl = _split(y)
    p = xh * yh
    q = xh * yl + xl * yh
    z = p + q
    return z, p - z + q + xl * yl


@njit(**_JIT)
def _fast_sum(a, b):
    x = a + b
    return x, (a - x) + b


@njit(**_JIT)
def py_hypot(x, y):
    """CPython 3.11's ``math.hypot(x, y)`` (Modules/mathmodule.c, vector_norm) for finite x, y."""
    ax, ay = abs(x), abs(y)
    mx = max(ax, ay)
    if mx == 0.0:
        return mx
    _, max_e = math.frexp(mx)
    scale = math.ldexp(1.0, -max_e)
    csum, frac1, frac2 = 1.0, 0.0, 0.0
    for v in (ax, ay):
        v *= scale
        hi, lo = _mul(v, v)
        csum, extra = _fast_sum(csum, hi)
        frac1 += lo
        frac2 += extra
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _mul(-h, h)
    csum, extra = _fast_sum(csum, hi)
    frac1 += lo
    frac2 += extra
    x = csum - 1.0 + (frac1 + frac2)
    h += x / (2.0 * h)
    return h / scale


@njit(**_JIT)
def py_mod(x, y):
    """Python's float ``x % y`` (the sign of ``y``), as CPython's float_rem."""
    mod = np.fmod(x, y)
    if mod != 0.0:
        if (y < 0.0) != (mod < 0.0):
            mod += y
    else:
        mod = math.copysign(0.0, y)
    return mod


@njit(**_JIT)
def _key(x, y, hb, xyb):
    ix = int(x * xyb) + _KEY_OFFSET
    iy = int(y * xyb) + _KEY_OFFSET
    return (ix << (2 * _KEY_BITS)) | (iy << _KEY_BITS) | hb


@njit(**_JIT)
def _to_array(values, dtype):
    out = np.empty(len(values), dtype=dtype)
    for i in range(len(values)):
        out[i] = values[i]
    return out


@njit(**_JIT)
def search_loop(
    grid,
    nx,
    ny,
    ox,
    oy,
    inv,
    samples,
    body,
    ends,
    turns,
    nbins,
    bin_w,
    length,
    step_len,
    w_change,
    w_steer,
    gx,
    gy,
    gux,
    guy,
    goal_heading,
    lat_tol,
    head_tol,
    past,
    xyb,
    occ,
    t_enter,
    t_exit,
    inv_fast,
    inv_slow,
    tau,
    ego_len,
    sx,
    sy,
    hb0,
    epsilons,
    max_expansions,
):
    """The rounds of :func:`hybrid_astar.search` (no wall-clock cap): (best node, its cost, its round's
    epsilon, expansions, rounds, and the nodes' x, y, heading bin, parent and turn)."""
    inf = np.inf
    nxs, nys, nhb, npar, nturn, ngoal, ndist = [sx], [sy], [hb0], [-1], [0], [False], [0.0]
    best_cost, best_node, best_eps = inf, -1, inf
    expansions = 0
    rounds = 0
    n_samples, n_body = samples.shape[2], body.shape[2]
    for eps in epsilons:
        if expansions >= max_expansions:
            break
        rounds += 1
        h0 = py_hypot(gx - sx, gy - sy)
        open_list = [(eps * h0, 0.0, 0.0)]
        best_g = {_key(sx, sy, hb0, xyb): 0.0}
        closed = {_key(sx, sy, hb0, xyb): True}
        closed.clear()
        found_this_round = False
        while len(open_list) > 0:
            if expansions >= max_expansions:
                break
            _, g, fidx = heapq.heappop(open_list)
            idx = int(fidx)
            if ngoal[idx]:
                if g < best_cost:
                    best_cost, best_node, best_eps = g, idx, eps
                found_this_round = True
                break
            x, y, hb = nxs[idx], nys[idx], nhb[idx]
            key = _key(x, y, hb, xyb)
            if key in closed:
                continue
            closed[key] = True
            expansions += 1
            prev_turn = nturn[idx]
            dist0 = ndist[idx]
            for p in range(len(turns)):
                c = 0.0
                ok = True
                d = dist0
                for i in range(n_samples):
                    col = int((x + samples[hb, p, i, 0] - ox) * inv)
                    row = int((y + samples[hb, p, i, 1] - oy) * inv)
                    if col < 0 or row < 0 or col >= nx or row >= ny:
                        ok = False
                        break
                    cell = row * nx + col
                    v = grid[cell]
                    if v == inf:
                        ok = False
                        break
                    c += v
                    if occ:
                        d += step_len
                        te = t_enter[cell]
                        if te != inf and te <= (d + ego_len) * inv_slow + tau and t_exit[cell] >= d * inv_fast - tau:
                            ok = False
                            break
                if not ok:
                    continue
                for i in range(n_body):
                    col = int((x + body[hb, p, i, 0] - ox) * inv)
                    row = int((y + body[hb, p, i, 1] - oy) * inv)
                    if col < 0 or row < 0 or col >= nx or row >= ny or grid[row * nx + col] == inf:
                        ok = False
                        break
                if not ok:
                    continue
                turn = turns[p]
                g2 = g + c * step_len + w_change * abs(turn - prev_turn) + w_steer * abs(turn)
                ex, ey = x + ends[hb, p, 0], y + ends[hb, p, 1]
                hb2 = ((hb + turn) % nbins + nbins) % nbins
                h2 = py_hypot(gx - ex, gy - ey)
                if g2 + h2 >= best_cost:
                    continue
                rx, ry = ex - gx, ey - gy
                a1 = rx * gux + ry * guy
                at_goal = False
                if a1 >= 0.0:
                    a0 = (x - gx) * gux + (y - gy) * guy
                    if past:
                        at_goal = abs(rx * guy - ry * gux) <= lat_tol
                    elif a0 < 0.0:
                        f = -a0 / (a1 - a0)
                        cx, cy = x - gx + f * (rx - x + gx), y - gy + f * (ry - y + gy)
                        at_goal = abs(cx * guy - cy * gux) <= lat_tol and abs(rx * guy - ry * gux) <= lat_tol
                if at_goal:
                    dh = py_mod(hb2 * bin_w - goal_heading + math.pi, 2.0 * math.pi) - math.pi
                    at_goal = abs(dh) <= head_tol
                key2 = _key(ex, ey, hb2, xyb)
                if not at_goal:
                    if key2 in closed or best_g.get(key2, inf) <= g2:
                        continue
                    best_g[key2] = g2
                nxs.append(ex)
                nys.append(ey)
                nhb.append(hb2)
                npar.append(idx)
                nturn.append(turn)
                ngoal.append(at_goal)
                ndist.append(dist0 + length)
                heapq.heappush(open_list, (g2 + (0.0 if at_goal else eps * h2), g2, float(len(nxs) - 1)))
        if not found_this_round and best_node < 0 and len(open_list) == 0:
            break
    return (
        best_node,
        best_cost,
        best_eps,
        expansions,
        rounds,
        _to_array(nxs, np.float64),
        _to_array(nys, np.float64),
        _to_array(nhb, np.int64),
        _to_array(npar, np.int64),
        _to_array(nturn, np.int64),
    )


@njit(**_JIT)
def box_cells(ox, oy, res, nx, c0, c1, r0, r1, x, y, c, s, hl, hw):
    """``costmap.box_cells``'s cell test over the window [r0, r1) x [c0, c1), row after row (the order of
    ``np.nonzero``): the flat indices of the cells whose centres lie in the box."""
    out = np.empty((r1 - r0) * (c1 - c0), dtype=np.int64)
    n = 0
    for row in range(r0, r1):
        cy = oy + (row + 0.5) * res - y
        for col in range(c0, c1):
            cx = ox + (col + 0.5) * res - x
            if abs(cx * c + cy * s) <= hl and abs(-cx * s + cy * c) <= hw:
                out[n] = row * nx + col
                n += 1
    return out[:n]


@njit(cache=True, nogil=True)
def rejoin_curve(d0, slope, lengths, nums, sq_lengths, curvature, overshoot, strict):
    """``LaneRejoin.curve_reference``'s search over the lengths: (the first length that fits, or the
    last when not ``strict``; -1 when none), its ``t`` (numpy's ``linspace(0, 1, num)``: i·(1/(num−1)),
    the end exactly 1) and its lateral ``d``, with the reference's arithmetic, element by element."""
    n_len = len(lengths)
    for n in range(n_len):
        length, num = lengths[n], nums[n]
        step = 1.0 / (num - 1)
        t = np.empty(num)
        d = np.empty(num)
        for i in range(num):
            t[i] = float(i) * step + 0.0
        t[num - 1] = 1.0
        m0 = slope * length
        abs_max, dd_max, neg_max = 0.0, 0.0, 0.0
        c = math.copysign(1.0, d0)
        for i in range(num):
            ti = t[i]
            t2 = ti * ti
            t3 = ti * ti * ti
            di = d0 * (1.0 - 3.0 * t2 + 2.0 * t3) + m0 * (ti - 2.0 * t2 + t3)
            ddi = (d0 * (-6.0 + 12.0 * ti) + m0 * (-4.0 + 6.0 * ti)) / sq_lengths[n]
            d[i] = di
            a, b, e = abs(di), abs(ddi), -di * c
            if i == 0 or a > abs_max:
                abs_max = a
            if i == 0 or b > dd_max:
                dd_max = b
            if i == 0 or e > neg_max:
                neg_max = e
        over1 = abs_max - abs(d0)
        over2 = neg_max if abs(d0) > 0.05 else 0.0
        over = over2 if over2 > over1 else over1
        if (dd_max <= curvature and over <= overshoot) or (n == n_len - 1 and not strict):
            return n, t, d
    return -1, np.empty(0), np.empty(0)


@njit(**_JIT)
def _arange(start, stop, step):
    """numpy's float ``arange(start, stop, step)``: ceil((stop - start) / step) values, the second
    ``start + step`` and the others ``start + i * (second - start)`` (numpy's fill)."""
    q = math.ceil((stop - start) / step)
    n = int(q) if q > 0 else 0
    out = np.empty(n)
    if n > 0:
        out[0] = start
    if n > 1:
        out[1] = start + step
        delta = out[1] - start
        for i in range(2, n):
            out[i] = start + i * delta
    return out


@njit(**_JIT)
def _flat_cells(xy, ox, oy, res, nx, ny):
    """``StaticLayer.flat_index`` of points (n, 2); -1 outside the grid."""
    n = len(xy)
    out = np.empty(n, dtype=np.int64)
    for k in range(n):
        col = np.int64(math.floor((xy[k, 0] - ox) / res))
        row = np.int64(math.floor((xy[k, 1] - oy) / res))
        out[k] = row * nx + col if (col >= 0) & (col < nx) & (row >= 0) & (row < ny) else -1
    return out


@njit(**_JIT)
def rejoin_scan(
    k0,
    pts,
    starts,
    s_i,
    d_i,
    extra,
    extra_num,
    extra_sq,
    route_p,
    route_u,
    route_cum,
    route_sin,
    route_cos,
    lengths,
    nums,
    sq_lengths,
    curvature,
    overshoot,
    max_turn,
    s_end,
    goal_s,
    sp,
    ox,
    oy,
    res,
    nx,
    ny,
    cost,
):
    """``LaneRejoin.join_reference``'s loop over the search samples ``starts[k]`` (k from ``k0``), up to
    the checks that need numpy (the goal line's ``interp``, the body discs' headings): the first k whose
    heading is within ``max_turn`` of the lane's, whose curve fits (:func:`rejoin_curve`, the last plan's
    length ``extra[k]`` first where it is not NaN) and whose curve and lane after it lie on finite cells.
    Returns (k or -1, the curve's s and d, the new points and their cells' costs)."""
    empty1 = np.empty(0)
    for k in range(k0, len(starts)):
        i = starts[k]
        j = min(i + 1, len(pts) - 1)
        ia, ib = (i, j) if j > i else (i - 1, i)
        seg = segment_index(route_cum, s_i[k])
        rh = math.atan2(route_u[seg, 1], route_u[seg, 0])
        dh = py_mod(math.atan2(pts[ib, 1] - pts[ia, 1], pts[ib, 0] - pts[ia, 0]) - rh + math.pi, 2.0 * math.pi)
        dh = dh - math.pi
        if abs(dh) > max_turn:
            continue
        if extra[k] == extra[k]:
            ls = np.concatenate((np.array([extra[k]]), lengths))
            ns = np.concatenate((np.array([extra_num[k]]), nums))
            qs = np.concatenate((np.array([extra_sq[k]]), sq_lengths))
        else:
            ls, ns, qs = lengths, nums, sq_lengths
        n, t, d = rejoin_curve(d_i[k], -math.tan(dh), ls, ns, qs, curvature, overshoot, True)
        if n < 0:
            continue
        s_c = s_i[k] + t * ls[n]
        last = s_c[len(s_c) - 1]
        s_cmp = max(last, s_end, goal_s)
        lane_s = _arange(last + sp, s_cmp + 1e-9, sp)
        curve_xy = offset_points(route_p, route_u, route_cum, route_sin, route_cos, s_c, d)
        lane_xy = offset_points(route_p, route_u, route_cum, route_sin, route_cos, lane_s, np.zeros(len(lane_s)))
        new = np.concatenate((curve_xy, lane_xy))
        cells = _flat_cells(new, ox, oy, res, nx, ny)
        ok = True
        for c in cells:
            if c < 0:
                ok = False
                break
        if not ok:
            continue
        cc = np.empty(len(cells))
        for q in range(len(cells)):
            cc[q] = cost[cells[q]]
            if not np.isfinite(cc[q]):
                ok = False
                break
        if not ok:
            continue
        return k, s_c, d, new, cc
    return -1, empty1, empty1, np.empty((0, 2)), empty1
