"""Compiled (numba) loops of the speed model's hot path (issue 20): one model step of many rows and the
open-loop profile values, the two calls that made up most of IS-DESPOT's search.

Each kernel does, per row, exactly the arithmetic of the numpy expressions it replaces
(:meth:`SpeedModel.step` and :meth:`SpeedModel.profile_values` kept the same order of operations), so
the search's values and decisions are bit-for-bit those of the vectorised version
(tests/test_traces.py, tests/test_despot.py's comparison with the numpy reference). Powers use a float
exponent (libm's ``pow``, as numpy's), never an integer one (numba multiplies those out). Every
constant comes in as an argument: a cached kernel must not keep a constant of an older config.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

from hylear_sumo import jit_cache

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller

_JIT = {"cache": True, "nogil": True}
#: the helpers, inlined into the kernels (no call passing the whole model tuple)
_INLINE = {**_JIT, "inline": "always"}
#: helpers that take arrays, inlined by LLVM instead (numba's own inlining copies each array argument,
#: and with it counts a reference up and down, an atomic operation, on every call: in a per-row loop
#: that cost more than the arithmetic; docs/benchmarks.md, "fifth pass")
_FORCE = {**_JIT, "forceinline": True}


@intrinsic
def borrowed(typingctx, tup):
    """``tup`` (a tuple or named tuple, the kernels' model) with its arrays' references taken out: the
    same arrays (data, shape, strides) without meminfo or parent, so that the copies numba makes of
    them in a kernel (for each helper's arguments, in every loop) count no reference up and down, an
    atomic operation each, whose cost in the per-row loops was larger than the arithmetic's. Only for a
    kernel's argument, which outlives the call; an array of the result must never be returned."""
    if not isinstance(tup, types.BaseTuple):
        return None
    sig = tup(tup)

    def codegen(context, builder, signature, args):
        (value,) = args
        out = value
        for i, t in enumerate(signature.args[0].types):
            if isinstance(t, types.Array):
                ary = context.make_array(t)(context, builder, builder.extract_value(value, i))
                ary.meminfo = ir.Constant(ary.meminfo.type, None)
                ary.parent = ir.Constant(ary.parent.type, None)
                out = builder.insert_value(out, ary._getvalue(), i)
        return out

    return sig, codegen


@njit(**_INLINE)
def _pose_index(s, s_lo, inv_res, gmax):
    i = int((s - s_lo) * inv_res + 0.5)
    if i < 0:
        return 0
    if i > gmax:
        return gmax
    return i


@njit(**_INLINE)
def _advance(v, acc, t, vmin, vmax):
    """(distance, speed) of ``SpeedModel.advance`` for one row."""
    if acc > 0:
        tc = (vmax - v) / acc
    elif acc < 0:
        tc = (v - vmin) / -acc
    else:
        tc = np.inf
    t1 = max(min(t, tc), 0.0)
    v_end = v + acc * t1
    return v * t1 + 0.5 * acc * t1 * t1 + v_end * (t - t1), v_end


@njit(**_FORCE)
def _ped_hit(px, py, j, k, ex, ey, c, sn, rx, ry):
    """Whether any pedestrian of scenario ``k`` at half step ``j`` is in the ego's grown box."""
    for q in range(px.shape[2]):
        dx = px[j, k, q] - ex
        dy = py[j, k, q] - ey
        fx = dx * c + dy * sn
        fy = dy * c - dx * sn
        if abs(fx) <= rx and abs(fy) <= ry:
            return True
    return False


@njit(**_FORCE)
def _veh_hit(vx, vy, vc, vs, vhl, vhw, j, ex, ey, c, sn, grow_x, grow_y):
    """Whether any vehicle box at half step ``j`` meets the ego's footprint (grown by ``grow_x/y``)."""
    for q in range(vx.shape[1]):
        dx = vx[j, q] - ex
        dy = vy[j, q] - ey
        fx = dx * c + dy * sn
        fy = dy * c - dx * sn
        cd = abs(vc[q] * c + vs[q] * sn)
        sd = abs(vs[q] * c - vc[q] * sn)
        if abs(fx) <= cd * vhl[q] + sd * vhw[q] + grow_x and abs(fy) <= sd * vhl[q] + cd * vhw[q] + grow_y:
            return True
    return False


class KernelModel(NamedTuple):
    """A :class:`SpeedModel`'s tables and constants for the kernels (built once per decision)."""

    fail_u: np.ndarray  # (D + 1, K)
    action_failure: float
    acc_table: np.ndarray  # acceleration of each action
    gx: np.ndarray  # the path's poses on the fine grid
    gy: np.ndarray
    gc: np.ndarray
    gs: np.ndarray
    gcap: np.ndarray  # the governor's speed on the grid (unused without ``has_cap``)
    s_lo: float
    inv_res: float
    gmax: int
    has_cap: bool
    v_lo: float
    v_hi: float
    curve_tolerance: float
    brake_accel: float
    accelerate_accel: float
    speed_limit: float
    dt: float
    px: np.ndarray  # (n_half, K, P) pedestrians
    py: np.ndarray
    ped_rx: float
    ped_ry: float
    vx: np.ndarray  # (n_half, m) vehicles
    vy: np.ndarray
    vc: np.ndarray
    vs: np.ndarray
    vhl: np.ndarray
    vhw: np.ndarray
    veh_grow_x: float
    veh_grow_y: float
    d_goal: float
    s0: float
    inv_route_length: float
    goal_tolerance: float
    progress_coef: float  # −progress_scale · env steps
    progress_exponent: float
    pointless_coef: float  # pointless_action · env steps
    switch_cost: float
    crash_scale: float
    crash_offset: float
    goal_reward: float
    gamma: float
    brake: int
    accelerate: int
    maintain: int


@njit(**_FORCE)
def _cap_at(gcap, has_cap, v_hi, s_lo, inv_res, gmax, s):
    """The governor's speed at arc ``s`` (``SpeedModel.speed_cap``), from the model's arrays."""
    return gcap[_pose_index(s, s_lo, inv_res, gmax)] if has_cap else v_hi


@njit(**_FORCE)
def _collides_at(gx, gy, gc, gs, px, py, vx, vy, vc, vs, vhl, vhw, s_lo, inv_res, gmax, m, s, k, j):
    """``SpeedModel.collides`` for one row: scenario ``k``, arc ``s``, half step ``j``, on the model's
    arrays taken once per call (``m`` for its scalars)."""
    i = _pose_index(s, s_lo, inv_res, gmax)
    ex, ey, c, sn = gx[i], gy[i], gc[i], gs[i]
    if px.shape[2] > 0 and _ped_hit(px, py, j, k, ex, ey, c, sn, m.ped_rx, m.ped_ry):
        return True
    return vx.shape[1] > 0 and _veh_hit(vx, vy, vc, vs, vhl, vhw, j, ex, ey, c, sn, m.veh_grow_x, m.veh_grow_y)


@njit(**_JIT)
def model_step(m, idx, s, v, prev, actions, depth):
    """One model step of every row (:meth:`SpeedModel.step`): (s, v, reward, terminal, crash)."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    s_out = np.empty(n)
    v_out = np.empty(n)
    reward = np.empty(n)
    terminal = np.empty(n, dtype=np.bool_)
    crash = np.empty(n, dtype=np.bool_)
    # the model's arrays once (see _FORCE)
    gx, gy, gc, gs, gcap, px, py = m.gx, m.gy, m.gc, m.gs, m.gcap, m.px, m.py
    vx, vy, vc, vs, vhl, vhw = m.vx, m.vy, m.vc, m.vs, m.vhl, m.vhw
    fail_u, acc_table = m.fail_u, m.acc_table
    s_lo, inv_res, gmax = m.s_lo, m.inv_res, m.gmax
    for r in range(n):
        k, vr, sr, a = idx[r], v[r], s[r], actions[r]
        acc = acc_table[a]
        if fail_u[depth, k] < m.action_failure:
            acc = 0.0
        cap = _cap_at(gcap, m.has_cap, m.v_hi, s_lo, inv_res, gmax, sr)
        if vr > cap + m.curve_tolerance:
            acc = m.brake_accel
        if vr < m.v_lo - 1e-9:
            acc = m.accelerate_accel
        vmin = min(vr, m.v_lo)
        vmax = max(min(cap, m.speed_limit), 0.0 if acc > 0 else vr)
        d_half, v_half = _advance(vr, acc, m.dt / 2.0, vmin, vmax)
        d_full, v_full = _advance(vr, acc, m.dt, vmin, vmax)
        s_full = sr + d_full
        hit_half = _collides_at(
            gx, gy, gc, gs, px, py, vx, vy, vc, vs, vhl, vhw, s_lo, inv_res, gmax, m, sr + d_half, k, 2 * depth + 1
        )
        hit_full = (not hit_half) and _collides_at(
            gx, gy, gc, gs, px, py, vx, vy, vc, vs, vhl, vhw, s_lo, inv_res, gmax, m, s_full, k, 2 * depth + 2
        )
        remaining = m.d_goal - (s_full - m.s0)
        frac = max(remaining, 0.0) * m.inv_route_length
        rw = m.progress_coef * frac**m.progress_exponent
        useless = (a == m.brake and vr <= 1e-6) or (a == m.accelerate and vr >= m.speed_limit - 1e-6)
        rw -= m.pointless_coef * (1.0 if useless else 0.0)
        rw -= m.switch_cost * (1.0 if (a != prev[r] and prev[r] != m.maintain) else 0.0)
        crashed = hit_half or hit_full
        goal = (not crashed) and remaining <= m.goal_tolerance
        x = -(v_half / m.crash_scale + m.crash_offset) if hit_half else 0.0
        y = -(v_full / m.crash_scale + m.crash_offset) if hit_full else 0.0
        rw += x + y
        rw += m.goal_reward * (1.0 if goal else 0.0)
        s_out[r], v_out[r], reward[r] = s_full, v_full, rw
        terminal[r] = crashed or goal
        crash[r] = crashed
    return s_out, v_out, reward, terminal, crash


@njit(**_FORCE)
def _optimistic(m, s, v):
    """``SpeedModel.optimistic_value`` of one row."""
    d = max(m.d_goal - (s - m.s0) - m.goal_tolerance, 0.0)
    ta = (m.speed_limit - v) / m.accelerate_accel
    da = v * ta + 0.5 * m.accelerate_accel * ta * ta
    if d <= da:
        t = (np.sqrt(v * v + 2.0 * m.accelerate_accel * d) - v) / m.accelerate_accel
    else:
        t = ta + (d - da) / m.speed_limit
    n = np.ceil(t / m.dt - 1e-9)
    return m.goal_reward * m.gamma ** max(n - 1.0, 0.0)


@njit(**_JIT)
def profile_values(m, us, uv, inv, idx, depth, brake_steps, steps):
    """:meth:`SpeedModel.profile_values` for ``steps`` > 0 model steps: the ego's part once per distinct
    (s, v) (``us``, ``uv``; row r has pair ``inv[r]``), then the pedestrians and the end per row."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n_u, n_b, n_t = len(us), len(brake_steps), steps
    n_p = n_b + 1
    shape = (n_u, n_p, n_t)
    ex, ey, ec, es = np.empty(shape), np.empty(shape), np.empty(shape), np.empty(shape)
    vel, cum = np.empty(shape), np.empty(shape)
    veh_hit = np.zeros(shape, dtype=np.bool_)
    goal = np.empty(shape, dtype=np.bool_)
    leaf = np.empty((n_u, n_p))
    dist = np.empty(n_t)
    has_veh = m.vx.shape[1] > 0
    # the model's arrays once (see _FORCE)
    gx, gy, gc, gs, gcap, px, py = m.gx, m.gy, m.gc, m.gs, m.gcap, m.px, m.py
    vx, vy, vc, vs, vhl, vhw = m.vx, m.vy, m.vc, m.vs, m.vhl, m.vhw
    s_lo, inv_res, gmax = m.s_lo, m.inv_res, m.gmax
    j0 = 2 * depth + 2
    gk = np.empty(n_t + 1)  # γ^k, each the same power as computed in place
    for k in range(n_t + 1):
        gk[k] = m.gamma ** float(k)
    for u in range(n_u):
        v0, su = uv[u], us[u]
        vmin = min(v0, m.v_lo)
        for i in range(n_p):
            for k in range(n_t):
                t = (k + 1) * m.dt
                if i < n_b:
                    b = float(brake_steps[i]) * m.dt
                    d_b, v_b = _advance(v0, m.brake_accel, min(t, b), vmin, m.speed_limit)
                    d_a, v_a = _advance(v_b, m.accelerate_accel, max(t - b, 0.0), 0.0, m.speed_limit)
                    dist[k], vel[u, i, k] = d_b + d_a, v_a
                else:
                    dist[k], vel[u, i, k] = v0 * t, v0
            if m.has_cap:
                for k in range(n_t):
                    vel[u, i, k] = min(vel[u, i, k], _cap_at(gcap, True, m.v_hi, s_lo, inv_res, gmax, su + dist[k]))
                acc = 0.0
                for k in range(n_t):
                    acc += 0.5 * ((v0 if k == 0 else vel[u, i, k - 1]) + vel[u, i, k]) * m.dt
                    dist[k] = acc
            total = 0.0
            for k in range(n_t):
                s = su + dist[k]
                g = _pose_index(s, s_lo, inv_res, gmax)
                ex[u, i, k], ey[u, i, k], ec[u, i, k], es[u, i, k] = gx[g], gy[g], gc[g], gs[g]
                if has_veh:
                    veh_hit[u, i, k] = _veh_hit(
                        vx,
                        vy,
                        vc,
                        vs,
                        vhl,
                        vhw,
                        j0 + 2 * k,
                        ex[u, i, k],
                        ey[u, i, k],
                        ec[u, i, k],
                        es[u, i, k],
                        m.veh_grow_x,
                        m.veh_grow_y,
                    )
                remaining = m.d_goal - (s - m.s0)
                goal[u, i, k] = remaining <= m.goal_tolerance
                v_start = v0 if k == 0 else vel[u, i, k - 1]
                if i == n_b:
                    act = m.maintain
                else:
                    act = m.brake if k < brake_steps[i] else m.accelerate
                frac = max(remaining, 0.0) * m.inv_route_length
                cost = m.progress_coef * frac**m.progress_exponent
                useless = (act == m.brake and v_start <= 1e-6) or (
                    act == m.accelerate and v_start >= m.speed_limit - 1e-6
                )
                cost = (cost - m.pointless_coef * (1.0 if useless else 0.0)) * gk[k]
                total = cost if k == 0 else total + cost
                cum[u, i, k] = total
            leaf[u, i] = _optimistic(m, su + dist[n_t - 1], vel[u, i, n_t - 1]) * gk[n_t]
    n = len(inv)
    out = np.empty((n, n_p))
    has_peds = px.shape[2] > 0
    for r in range(n):
        u, sc = inv[r], idx[r]
        for i in range(n_p):
            q, ended, hit = n_t - 1, False, False
            for k in range(n_t):
                hit = veh_hit[u, i, k] or (
                    has_peds
                    and _ped_hit(
                        px,
                        py,
                        j0 + 2 * k,
                        sc,
                        ex[u, i, k],
                        ey[u, i, k],
                        ec[u, i, k],
                        es[u, i, k],
                        m.ped_rx,
                        m.ped_ry,
                    )
                )
                if hit or goal[u, i, k]:
                    q, ended = k, True
                    break
            total = cum[u, i, q]
            disc = gk[q]
            if ended and hit:
                total += -(vel[u, i, q] / m.crash_scale + m.crash_offset) * disc
            elif ended:
                total += m.goal_reward * disc
            else:
                total += leaf[u, i]
            out[r, i] = total
    return out


@njit(**_JIT)
def unique_sv(s, v):
    """Distinct (s, v) pairs (the first row of each, in a stable sort by s then v) and each row's pair,
    as ``model.unique_pairs`` groups them (the profile kernel's values depend only on the pair)."""
    n = len(s)
    order = np.argsort(s, kind="mergesort")
    inv = np.empty(n, dtype=np.intp)
    us = np.empty(n)
    uv = np.empty(n)
    n_u = 0
    lo = 0
    while lo < n:
        hi = lo
        while hi < n and s[order[hi]] == s[order[lo]]:
            hi += 1
        sub = order[lo:hi]
        sv = np.empty(hi - lo)
        for t in range(hi - lo):
            sv[t] = v[sub[t]]
        o2 = np.argsort(sv, kind="mergesort")
        for t in range(hi - lo):
            r = sub[o2[t]]
            if t == 0 or v[r] != v[sub[o2[t - 1]]]:
                us[n_u], uv[n_u] = s[r], v[r]
                n_u += 1
            inv[r] = n_u - 1
        lo = hi
    return us[:n_u].copy(), uv[:n_u].copy(), inv


@njit(**_INLINE)
def _clip(x, lo, hi):
    """numpy's clip: max(x, lo) then min(·, hi), each keeping x unless strictly beyond."""
    x = x if x > lo else lo
    return x if x < hi else hi


@njit(**_JIT)
def node_features(m, pvx, pvy, vvx, vvy, idx, s, v, prev, depth, n_peds, n_veh, scale, low, high, v_scale, d_scale):
    """``learned.node_features`` (its docstring says what the columns are) for rows without an observed
    pedestrian velocity: ``n_peds`` pedestrian and ``n_veh`` vehicle slots filled of the 3 + 2."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    n_slots = 5
    out = np.empty((n, 6 + 5 * n_slots), dtype=np.float32)
    j = min(2 * depth, m.px.shape[0] - 1)
    ax, ay, avx, avy, present = (
        np.empty(n_slots),
        np.empty(n_slots),
        np.empty(n_slots),
        np.empty(n_slots),
        np.empty(n_slots),
    )
    feats = np.empty(6 + 5 * n_slots)
    n_all_veh = m.vx.shape[1]
    # the model's arrays once (see _FORCE)
    gx, gy, gc, gs, gcap, px, py, vx, vy = m.gx, m.gy, m.gc, m.gs, m.gcap, m.px, m.py, m.vx, m.vy
    s_lo, inv_res, gmax = m.s_lo, m.inv_res, m.gmax
    for r in range(n):
        g = _pose_index(s[r], s_lo, inv_res, gmax)
        ex, ey, c, sn = gx[g], gy[g], gc[g], gs[g]
        vr, k = v[r], idx[r]
        for q in range(n_slots):
            ax[q] = ay[q] = avx[q] = avy[q] = present[q] = 0.0
        for q in range(n_peds):
            ax[q], ay[q] = px[j, k, q], py[j, k, q]
            avx[q], avy[q] = pvx[k, q], pvy[k, q]
            present[q] = 1.0
        # the nearest vehicles, in the order of a stable sort by squared distance
        taken = -1
        for q in range(n_veh):
            best, best_d = -1, 0.0
            for w in range(n_all_veh):
                if w == taken:
                    continue
                d = (vx[j, w] - ex) ** 2 + (vy[j, w] - ey) ** 2
                if best < 0 or d < best_d:
                    best, best_d = w, d
            taken = best
            slot = 3 + q
            ax[slot], ay[slot], avx[slot], avy[slot] = vx[j, best], vy[j, best], vvx[best], vvy[best]
            present[slot] = 1.0
        vc, vs = vr * c, vr * sn
        feats[0] = vr / v_scale
        feats[1] = _cap_at(gcap, m.has_cap, m.v_hi, s_lo, inv_res, gmax, s[r]) / v_scale
        feats[2] = (m.d_goal - (s[r] - m.s0)) / d_scale
        for a in range(3):
            feats[3 + a] = 1.0 if prev[r] == a else 0.0
        for q in range(n_slots):
            dx, dy = ax[q] - ex, ay[q] - ey
            rvx, rvy = avx[q] - vc, avy[q] - vs
            o = 6 + 5 * q
            feats[o] = (dx * c + dy * sn) * (scale[0] * present[q])
            feats[o + 1] = (dy * c - dx * sn) * (scale[1] * present[q])
            feats[o + 2] = (rvx * c + rvy * sn) * (scale[2] * present[q])
            feats[o + 3] = (rvy * c - rvx * sn) * (scale[3] * present[q])
            feats[o + 4] = present[q] * (scale[4] * present[q])
        for f in range(len(feats)):
            out[r, f] = np.float32(_clip(feats[f], low[f], high[f]))
    return out


@njit(**_JIT)
def optimistic_values(m, s, v):
    """``SpeedModel.optimistic_value`` of every row."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    out = np.empty(len(s))
    for r in range(len(s)):
        out[r] = _optimistic(m, s[r], v[r])
    return out


@njit(**_JIT)
def expand_step(m, idx, s, v, prev, w, depth, n_actions, obs_resolution):
    """The step of ``Despot._expand``: every row under every action (the rows tiled, action after
    action) and each action's weighted reward sum (the numpy search's ``np.bincount``, in the same
    order); then the live rows (not terminal: scenario, s, v, action, weight) grouped by (action,
    observation key) as ``unique_pairs`` groups them (keys as ``SpeedModel.observation_keys``):
    ``order`` lists the live rows group after group (each group's in their live order), ``starts``
    (n_groups + 1) the group bounds, ``group_action`` each group's action."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    tiled_idx = np.empty(n * n_actions, dtype=idx.dtype)
    tiled_s = np.empty(n * n_actions)
    tiled_v = np.empty(n * n_actions)
    tiled_prev = np.empty(n * n_actions, dtype=prev.dtype)
    actions = np.empty(n * n_actions, dtype=np.intp)
    for a in range(n_actions):
        for r in range(n):
            i = a * n + r
            tiled_idx[i], tiled_s[i], tiled_v[i], tiled_prev[i], actions[i] = idx[r], s[r], v[r], prev[r], a
    s2, v2, reward, terminal, _ = model_step(m, tiled_idx, tiled_s, tiled_v, tiled_prev, actions, depth)
    rho = np.zeros(n_actions)
    n_live = 0
    for i in range(n * n_actions):
        rho[actions[i]] += w[i % n] * reward[i]
        if not terminal[i]:
            n_live += 1
    live = np.empty(n_live, dtype=np.intp)
    keys = np.empty(n_live, dtype=np.uint64)
    px, py = m.px, m.py
    n_peds = px.shape[2]
    j = 2 * depth + 2
    q = 0
    for i in range(n * n_actions):
        if terminal[i]:
            continue
        live[q] = i
        key = np.uint64(np.rint(v2[i] * 100.0))
        k = tiled_idx[i]
        for p in range(n_peds):
            ix = np.uint64(np.int64(np.floor(px[j, k, p] / obs_resolution)))
            iy = np.uint64(np.int64(np.floor(py[j, k, p] / obs_resolution)))
            key = key * np.uint64(1_000_003) + ix
            key = key * np.uint64(998_244_353) + iy
        keys[q] = key
        q += 1
    # groups: live rows are in action order already; within an action, a stable sort by key
    order = np.empty(n_live, dtype=np.intp)
    starts = np.empty(n_live + 1, dtype=np.intp)
    group_action = np.empty(n_live, dtype=np.intp)
    n_groups = 0
    lo = 0
    while lo < n_live:
        a = actions[live[lo]]
        hi = lo
        while hi < n_live and actions[live[hi]] == a:
            hi += 1
        sub = np.argsort(keys[lo:hi], kind="mergesort")
        for t in range(hi - lo):
            order[lo + t] = lo + sub[t]
            if t == 0 or keys[lo + sub[t]] != keys[lo + sub[t - 1]]:
                starts[n_groups] = lo + t
                group_action[n_groups] = a
                n_groups += 1
        lo = hi
    starts[n_groups] = n_live
    w_live = np.empty(n_live)
    for q in range(n_live):
        w_live[q] = w[live[q] % n]
    return (
        tiled_idx[live],
        s2[live],
        v2[live],
        actions[live],
        w_live,
        rho,
        order,
        starts[: n_groups + 1].copy(),
        group_action[:n_groups].copy(),
    )


@njit(**_JIT)
def group_sums(order, starts, cw, lo, up):
    """Per group: the best column's weighted lower-bound sum, the weighted upper-bound sum and the weight
    sum, each summed over the group's rows in their order (as ``np.bincount`` sums)."""
    n_groups = len(starts) - 1
    best = np.empty(n_groups)
    upper = np.empty(n_groups)
    weight = np.empty(n_groups)
    for g in range(n_groups):
        u, wsum = 0.0, 0.0
        for t in range(starts[g], starts[g + 1]):
            r = order[t]
            u += cw[r] * up[r]
            wsum += cw[r]
        for c in range(lo.shape[1]):
            total = 0.0
            for t in range(starts[g], starts[g + 1]):
                r = order[t]
                total += cw[r] * lo[r, c]
            if c == 0 or total > best[g]:
                best[g] = total
        upper[g], weight[g] = u, wsum
    return best, upper, weight


@njit(**_JIT)
def rollout_step(m, idx, s, v, prev, logits, depth, alive, total, disc):
    """One step of ``RolloutLowerBound.value`` with the learned policy (``LearnedPolicy``): each row's
    greedy action (``logits.argmax(axis=1)``: the first largest, the first NaN if any), the model step,
    ``total[alive] += disc * reward`` and the rows that go on (not terminal): (idx, s, v, action, alive)
    of those; ``total`` is updated in place."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    actions = np.empty(n, dtype=np.intp)
    for r in range(n):
        best = 0
        x = logits[r, 0]
        if not np.isnan(x):
            for c in range(1, logits.shape[1]):
                y = logits[r, c]
                if np.isnan(y):
                    best = c
                    break
                if y > x:
                    best, x = c, y
        actions[r] = best
    s2, v2, reward, terminal, _ = model_step(m, idx, s, v, prev, actions, depth)
    n_keep = 0
    for r in range(n):
        total[alive[r]] += disc * reward[r]
        if not terminal[r]:
            n_keep += 1
    k_idx = np.empty(n_keep, dtype=idx.dtype)
    k_s, k_v = np.empty(n_keep), np.empty(n_keep)
    k_a = np.empty(n_keep, dtype=np.intp)
    k_alive = np.empty(n_keep, dtype=alive.dtype)
    q = 0
    for r in range(n):
        if not terminal[r]:
            k_idx[q], k_s[q], k_v[q], k_a[q], k_alive[q] = idx[r], s2[r], v2[r], actions[r], alive[r]
            q += 1
    return k_idx, k_s, k_v, k_a, k_alive


# --- HyLEAP's node head (learning/hyleap.py NodeHeadMLP) -------------------------------------------------
@intrinsic
def _fma32(typingctx, a, b, c):
    """float32 a * b + c rounded once (LLVM's ``llvm.fma.f32``: the FMA instruction, or libm's exact
    ``fmaf`` where the CPU has none)."""
    sig = types.float32(types.float32, types.float32, types.float32)

    def codegen(context, builder, signature, args):
        f32 = ir.FloatType()
        fn = builder.module.declare_intrinsic("llvm.fma", [f32], ir.FunctionType(f32, [f32, f32, f32]))
        return builder.call(fn, args)

    return sig, codegen


@njit(**_INLINE)
def _fma_rows4(o0, o1, o2, o3, x, i, k, w0, w1, w2, w3):
    """Rows i..i+3 of the output (o0..o3) += their four k terms, by FMAs in k order (one pass)."""
    x00, x01, x02, x03 = x[i, k], x[i, k + 1], x[i, k + 2], x[i, k + 3]
    x10, x11, x12, x13 = x[i + 1, k], x[i + 1, k + 1], x[i + 1, k + 2], x[i + 1, k + 3]
    x20, x21, x22, x23 = x[i + 2, k], x[i + 2, k + 1], x[i + 2, k + 2], x[i + 2, k + 3]
    x30, x31, x32, x33 = x[i + 3, k], x[i + 3, k + 1], x[i + 3, k + 2], x[i + 3, k + 3]
    for j in range(o0.shape[0]):
        a0, a1, a2, a3 = w0[j], w1[j], w2[j], w3[j]
        o0[j] = _fma32(x03, a3, _fma32(x02, a2, _fma32(x01, a1, _fma32(x00, a0, o0[j]))))
        o1[j] = _fma32(x13, a3, _fma32(x12, a2, _fma32(x11, a1, _fma32(x10, a0, o1[j]))))
        o2[j] = _fma32(x23, a3, _fma32(x22, a2, _fma32(x21, a1, _fma32(x20, a0, o2[j]))))
        o3[j] = _fma32(x33, a3, _fma32(x32, a2, _fma32(x31, a1, _fma32(x30, a0, o3[j]))))


@njit(**_INLINE)
def _fma_row(o, x0, w0):
    for j in range(o.shape[0]):
        o[j] = _fma32(x0, w0[j], o[j])


@njit(**_INLINE)
def _fused_layer(x, w, b, out, relu):
    """out = x @ w + b as MKL's kernel sums it: per output, FMAs over k in order from 0, then + b
    (four rows and four k at a time, the same order per output); ``relu``: then max(·, 0)."""
    n, k_dim = x.shape
    out[:] = np.float32(0.0)
    i = 0
    while i + 4 <= n:
        k = 0
        while k + 4 <= k_dim:
            _fma_rows4(out[i], out[i + 1], out[i + 2], out[i + 3], x, i, k, w[k], w[k + 1], w[k + 2], w[k + 3])
            k += 4
        while k < k_dim:
            for q in range(i, i + 4):
                _fma_row(out[q], x[q, k], w[k])
            k += 1
        i += 4
    while i < n:
        for k in range(k_dim):
            _fma_row(out[i], x[i, k], w[k])
        i += 1
    _bias_relu(out, b, relu)


@njit(**_INLINE)
def _bias_relu(out, b, relu):
    for i in range(out.shape[0]):
        o = out[i]
        for j in range(o.shape[0]):
            y = o[j] + b[j]
            if relu and y < np.float32(0.0):
                y = np.float32(0.0)
            o[j] = y


@njit(**_INLINE)
def _plain_layer(x, w, b, out, relu):
    """out = x @ w + b as torch's small-matrix loop sums it: per output from b, each product rounded
    and added in k order; ``relu``: then max(·, 0)."""
    n, k_dim = x.shape
    for i in range(n):
        o = out[i]
        for j in range(o.shape[0]):
            o[j] = b[j]
        for k in range(k_dim):
            xk = x[i, k]
            wk = w[k]
            for j in range(o.shape[0]):
                o[j] = o[j] + xk * wk[j]
        if relu:
            for j in range(o.shape[0]):
                if o[j] < np.float32(0.0):
                    o[j] = np.float32(0.0)


@njit(**_INLINE)
def _plain_out4(x, w, b, out):
    """``_plain_layer`` for a 4-column output layer, two rows at a time (eight independent sums)."""
    n, k_dim = x.shape
    i = 0
    while i < n:
        i2 = min(i + 1, n - 1)
        c0, c1, c2, c3 = b[0], b[1], b[2], b[3]
        d0, d1, d2, d3 = b[0], b[1], b[2], b[3]
        for k in range(k_dim):
            xk, yk = x[i, k], x[i2, k]
            w0, w1, w2, w3 = w[k, 0], w[k, 1], w[k, 2], w[k, 3]
            c0, c1, c2, c3 = c0 + xk * w0, c1 + xk * w1, c2 + xk * w2, c3 + xk * w3
            d0, d1, d2, d3 = d0 + yk * w0, d1 + yk * w1, d2 + yk * w2, d3 + yk * w3
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = c0, c1, c2, c3
        out[i2, 0], out[i2, 1], out[i2, 2], out[i2, 3] = d0, d1, d2, d3
        i += 2


#: the vector head's blocks: rows x columns of a hidden layer's FMA block (two vectors of eight), and rows
#: of the 4-column output layer's block
_FMA_ROWS, _LANES, _OUT_ROWS = 4, 8, 8


def _c_array_f32(t, ndim: int) -> bool:
    return isinstance(t, types.Array) and t.dtype == types.float32 and t.ndim == ndim and t.layout == "C"


def _vec_load(builder, vec, ptr, offset):
    """An unaligned vector load of ``vec`` float32 from ``ptr[offset]``."""
    return builder.load(builder.bitcast(builder.gep(ptr, [offset]), vec.as_pointer()), align=4)


def _vec_store(builder, value, ptr, offset):
    builder.store(value, builder.bitcast(builder.gep(ptr, [offset]), value.type.as_pointer()), align=4)


def _broadcast(builder, vec, scalar):
    undef = ir.Constant(vec, ir.Undefined)
    one = builder.insert_element(undef, scalar, ir.Constant(ir.IntType(32), 0))
    return builder.shuffle_vector(one, undef, ir.Constant(ir.VectorType(ir.IntType(32), vec.count), [0] * vec.count))


def _k_loop(builder, n_k, inits, body):
    """A loop over k = 0 .. n_k - 1 (n_k >= 1) carrying the values ``inits`` (phi nodes): ``body(k, values)``
    returns the next values; returns the values after the last k."""
    i64 = ir.IntType(64)
    pre = builder.block
    loop = builder.append_basic_block("head.k")
    after = builder.append_basic_block("head.k.end")
    builder.branch(loop)
    builder.position_at_end(loop)
    k = builder.phi(i64)
    acc = [builder.phi(v.type) for v in inits]
    k.add_incoming(ir.Constant(i64, 0), pre)
    for a, v in zip(acc, inits):
        a.add_incoming(v, pre)
    new = body(k, acc)
    k1 = builder.add(k, ir.Constant(i64, 1))
    end = builder.block
    k.add_incoming(k1, end)
    for a, v in zip(acc, new):
        a.add_incoming(v, end)
    builder.cbranch(builder.icmp_signed("<", k1, n_k), loop, after)
    builder.position_at_end(after)
    return new


@intrinsic
def _fma_block(typingctx, x, w, b, out, i, j):
    """out[i:i+4, j:j+16] = max(Σ_k x[i+r, k] w[k, j:j+16] + b[j:j+16], 0): per output one FMA chain over
    k in order from 0.0, then + b, then the ReLU (``y < 0`` -> 0), as ``_fused_layer`` does each output
    (the same IEEE operations on eight outputs at a time: ``llvm.fma.v8f32`` is the FMA per lane). All
    four float32 arrays C-contiguous; rows i..i+3 and columns j..j+15 must exist."""
    if not (_c_array_f32(x, 2) and _c_array_f32(w, 2) and _c_array_f32(b, 1) and _c_array_f32(out, 2)):
        return None
    sig = types.void(x, w, b, out, types.intp, types.intp)

    def codegen(context, builder, signature, args):
        xa, wa, ba, oa = (context.make_array(t)(context, builder, a) for t, a in zip(signature.args[:4], args[:4]))
        i0, j0 = args[4], args[5]
        i64 = ir.IntType(64)
        vec = ir.VectorType(ir.FloatType(), _LANES)
        fma = cgutils.get_or_insert_function(builder.module, ir.FunctionType(vec, [vec] * 3), "llvm.fma.v8f32")
        n_k = builder.extract_value(xa.shape, 1)
        n_j = builder.extract_value(wa.shape, 1)
        n_o = builder.extract_value(oa.shape, 1)
        lane = ir.Constant(i64, _LANES)
        x_rows = [builder.mul(builder.add(i0, ir.Constant(i64, r)), n_k) for r in range(_FMA_ROWS)]
        zero = ir.Constant(vec, [0.0] * _LANES)

        def body(k, acc):
            w_at = builder.add(builder.mul(k, n_j), j0)
            w0 = _vec_load(builder, vec, wa.data, w_at)
            w1 = _vec_load(builder, vec, wa.data, builder.add(w_at, lane))
            new = []
            for r in range(_FMA_ROWS):
                xr = _broadcast(builder, vec, builder.load(builder.gep(xa.data, [builder.add(x_rows[r], k)]), align=4))
                new += [builder.call(fma, [xr, w0, acc[2 * r]]), builder.call(fma, [xr, w1, acc[2 * r + 1]])]
            return new

        acc = _k_loop(builder, n_k, [zero] * (2 * _FMA_ROWS), body)
        bias = (_vec_load(builder, vec, ba.data, j0), _vec_load(builder, vec, ba.data, builder.add(j0, lane)))
        for r in range(_FMA_ROWS):
            row = builder.add(builder.mul(builder.add(i0, ir.Constant(i64, r)), n_o), j0)
            for h in range(2):
                y = builder.fadd(acc[2 * r + h], bias[h])
                y = builder.select(builder.fcmp_ordered("<", y, zero), zero, y)
                _vec_store(builder, y, oa.data, builder.add(row, ir.Constant(i64, h * _LANES)))
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _out4_block(typingctx, h, w, b, out, i):
    """out[i:i+8, 0:4] = b + Σ_k h[i+r, k] w[k, 0:4]: per output from the bias, each product rounded and
    added in k order (no FMA), as ``_plain_out4`` sums each output (four outputs of a row per vector).
    All float32 arrays C-contiguous, ``w`` and ``out`` of 4 columns; rows i..i+7 must exist."""
    if not (_c_array_f32(h, 2) and _c_array_f32(w, 2) and _c_array_f32(b, 1) and _c_array_f32(out, 2)):
        return None
    sig = types.void(h, w, b, out, types.intp)

    def codegen(context, builder, signature, args):
        ha, wa, ba, oa = (context.make_array(t)(context, builder, a) for t, a in zip(signature.args[:4], args[:4]))
        i0 = args[4]
        i64 = ir.IntType(64)
        vec = ir.VectorType(ir.FloatType(), 4)
        n_k = builder.extract_value(ha.shape, 1)
        h_rows = [builder.mul(builder.add(i0, ir.Constant(i64, r)), n_k) for r in range(_OUT_ROWS)]
        bias = _vec_load(builder, vec, ba.data, ir.Constant(i64, 0))

        def body(k, acc):
            wk = _vec_load(builder, vec, wa.data, builder.mul(k, ir.Constant(i64, 4)))
            new = []
            for r in range(_OUT_ROWS):
                hr = _broadcast(builder, vec, builder.load(builder.gep(ha.data, [builder.add(h_rows[r], k)]), align=4))
                new.append(builder.fadd(acc[r], builder.fmul(hr, wk)))
            return new

        acc = _k_loop(builder, n_k, [bias] * _OUT_ROWS, body)
        for r in range(_OUT_ROWS):
            _vec_store(builder, acc[r], oa.data, builder.mul(builder.add(i0, ir.Constant(i64, r)), ir.Constant(i64, 4)))
        return context.get_dummy_value()

    return sig, codegen


@njit(**_INLINE)
def _vector_head(x, w1, w2, w3):
    """Whether ``_head_vector`` runs this head: hidden widths in whole FMA blocks, a 4-column output."""
    block = 2 * _LANES
    return (
        x.shape[1] > 0
        and w1.shape[0] == x.shape[1]
        and w1.shape[1] % block == 0
        and w2.shape[1] % block == 0
        and w2.shape[0] == w1.shape[1]
        and w3.shape[0] == w2.shape[1]
        and w3.shape[1] == 4
    )


@njit(**_JIT)
def _head_vector(x, w1, b1, w2, b2, w3, b3, fused):
    """``head_forward`` by the vector blocks: the rows padded with zeros to whole blocks (each row's
    outputs depend on its own features only, so the padding changes no bit of the others)."""
    n = x.shape[0]
    n_pad = (n + _OUT_ROWS - 1) // _OUT_ROWS * _OUT_ROWS
    h2 = np.zeros((n_pad, w2.shape[1]), dtype=np.float32)
    if fused:
        xp = np.zeros((n_pad, x.shape[1]), dtype=np.float32)
        xp[:n] = x
        h1 = np.empty((n_pad, w1.shape[1]), dtype=np.float32)
        for i in range(0, n_pad, _FMA_ROWS):
            for j in range(0, w1.shape[1], 2 * _LANES):
                _fma_block(xp, w1, b1, h1, i, j)
        for i in range(0, n_pad, _FMA_ROWS):
            for j in range(0, w2.shape[1], 2 * _LANES):
                _fma_block(h1, w2, b2, h2, i, j)
    else:
        h1 = np.empty((n, w1.shape[1]), dtype=np.float32)
        _plain_layer(x, w1, b1, h1, True)
        _plain_layer(h1, w2, b2, h2[:n], True)
    out = np.empty((n_pad, 4), dtype=np.float32)
    for i in range(0, n_pad, _OUT_ROWS):
        _out4_block(h2, w3, b3, out, i)
    return out[:n]


@njit(**_JIT)
def head_forward(x, w1, b1, w2, b2, w3, b3, min_fused_rows):
    """HyLEAP's node head on feature rows ``x`` (n, K) float32: relu(x w1 + b1) -> relu(· w2 + b2) ->
    · w3 + b3, (n, outputs) float32, the weights transposed (in, out) and contiguous.

    The bits of torch's ``addmm`` on the process's one thread (MKL on this build): for a batch of at
    least ``min_fused_rows`` rows a hidden layer sums by FMAs in k order from 0 and adds the bias last;
    a smaller batch, and the output layer (4 columns) at any batch, start from the bias and add each
    rounded product in k order. Hidden widths in multiples of 16 and a 4-column output run in vector
    blocks (``_fma_block``, ``_out4_block``: the same operations per output, eight or four outputs at a
    time), other shapes in the scalar loops (``head_forward_scalar``). ``NodeHeadMLP.evaluate_reference``
    is the torch head; tests/test_kernels.py compares them bit for bit."""
    n = x.shape[0]
    fused = n >= min_fused_rows
    if n > 0 and _vector_head(x, w1, w2, w3):
        return _head_vector(np.ascontiguousarray(x), w1, b1, w2, b2, w3, b3, fused)
    return head_forward_scalar(x, w1, b1, w2, b2, w3, b3, min_fused_rows)


@njit(**_JIT)
def head_forward_scalar(x, w1, b1, w2, b2, w3, b3, min_fused_rows):
    """``head_forward`` in scalar loops (any widths; the vector blocks' reference in tests/test_kernels.py)."""
    n = x.shape[0]
    fused = n >= min_fused_rows
    h1 = np.empty((n, w1.shape[1]), dtype=np.float32)
    h2 = np.empty((n, w2.shape[1]), dtype=np.float32)
    if fused:
        _fused_layer(x, w1, b1, h1, True)
        _fused_layer(h1, w2, b2, h2, True)
    else:
        _plain_layer(x, w1, b1, h1, True)
        _plain_layer(h1, w2, b2, h2, True)
    out = np.empty((n, w3.shape[1]), dtype=np.float32)
    if w3.shape[1] == 4:
        _plain_out4(h2, w3, b3, out)
    else:
        _plain_layer(h2, w3, b3, out, False)
    return out


@njit(**_JIT)
def learned_rollout(
    m, pvx, pvy, vvx, vvy, idx, s, v, prev, logits, depth, steps, gamma,
    n_peds, n_veh, scale, low, high, v_scale, d_scale, w1, b1, w2, b2, w3, b3, min_fused_rows,
):  # fmt: skip
    """``LearnedLowerBound._rollout``'s loop in one call: ``steps`` steps of ``rollout_step``, the first
    on the given ``logits`` (the head's on these rows), each later one on the head's logits
    (``head_forward``) of the survivors' features (``node_features``): the same calls on the same
    arrays, so the same bits. Returns (total, alive, idx, s, v, prev, disc, rows the head evaluated);
    it stops early where no row is left."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    total = np.zeros(n)
    alive = np.arange(n)
    disc = 1.0
    evaluated = 0
    for j in range(steps):
        if len(alive) == 0:
            break
        if j > 0:
            feats = node_features(
                m, pvx, pvy, vvx, vvy, idx, s, v, prev, depth + j, n_peds, n_veh, scale, low, high, v_scale, d_scale
            )
            logits = head_forward(feats, w1, b1, w2, b2, w3, b3, min_fused_rows)[:, 1:]
            evaluated += len(s)
        idx, s, v, prev, alive = rollout_step(m, idx, s, v, prev, logits, depth + j, alive, total, disc)
        disc *= gamma
    return total, alive, idx, s, v, prev, disc, evaluated


# --- HyLEAP's learned bounds in one call (learned.py LearnedUpperBound, LearnedLowerBound) ---------------
class LearnedArgs(NamedTuple):
    """A search's learned bounds for the kernels (``LearnedLowerBound.kernel_args``, built once per
    search): the node features' tables and scales, the compiled head's weights, and the bounds' settings."""

    pvx: np.ndarray  # (K, P) the pedestrians' intended velocity
    pvy: np.ndarray
    vvx: np.ndarray  # (m,) the vehicles' velocity
    vvy: np.ndarray
    n_peds: int  # pedestrian and vehicle slots filled
    n_veh: int
    scale: np.ndarray
    low: np.ndarray
    high: np.ndarray
    v_scale: float
    d_scale: float
    w1: np.ndarray  # the head (``NodeHeadMLP.kernel_head``)
    b1: np.ndarray
    w2: np.ndarray
    b2: np.ndarray
    w3: np.ndarray
    b3: np.ndarray
    min_fused_rows: int
    margin: float  # LearnedUpperBound.margin
    rollout_steps: int  # the rollout's cap (-1: none)
    leaf_value: bool  # the rollout ends with the learned value (else the open-loop profiles)
    profiles: bool  # the open-loop profiles are a column of the lower bound
    column_steps: np.ndarray  # the profiles' braking steps (the column's, the leaf's)
    leaf_steps: np.ndarray
    gamma: float


#: ``learned_bounds``' counters: rows of the upper bound, of them cut to the optimistic value, rows the head ran on
C_UPPER_ROWS, C_CLIPPED, C_HEAD_ROWS = 0, 1, 2
N_COUNTS = 3


@njit(**_INLINE)
def _np_minimum(a, b):
    """``np.minimum`` of two floats (NaN first; a tie gives ``b``, as numpy does)."""
    if np.isnan(a):
        return a
    return a if a < b else b


@njit(**_INLINE)
def _np_maximum(a, b):
    """``np.maximum`` of two floats (NaN first; a tie gives ``b``, as numpy does)."""
    if np.isnan(a):
        return a
    return a if a > b else b


@njit(**_JIT)
def learned_upper(m, la, idx, s, v, prev, depth, counts):
    """``LearnedUpperBound.value`` on the rows: (the bound (n,), the head's output (n, 4)); the rows and the
    cut ones counted in ``counts``."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    feats = node_features(
        m, la.pvx, la.pvy, la.vvx, la.vvy, idx, s, v, prev, depth, la.n_peds, la.n_veh, la.scale, la.low, la.high,
        la.v_scale, la.d_scale,
    )  # fmt: skip
    out = head_forward(feats, la.w1, la.b1, la.w2, la.b2, la.w3, la.b3, la.min_fused_rows)
    counts[C_HEAD_ROWS] += len(s)
    return _upper_of(m, la, s, v, out, counts), out


@njit(**_JIT)
def _upper_of(m, la, s, v, out, counts):
    """``LearnedUpperBound.value`` from the head's output ``out`` on the rows (``NodeEvaluator``'s answer)."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    n = len(s)
    opt = optimistic_values(m, s, v)
    up = np.empty(n)
    clipped = 0
    for r in range(n):
        learned = float(out[r, 0]) + la.margin
        if learned > opt[r]:
            clipped += 1
        up[r] = _np_minimum(learned, opt[r])
    counts[C_UPPER_ROWS] += n
    counts[C_CLIPPED] += clipped
    return up


@njit(**_JIT)
def profiles(m, idx, s, v, depth, model_depth, brake_steps):
    """``SpeedModel.profile_values`` (the optimistic value in every column at the horizon)."""
    m = borrowed(m)  # see borrowed: the model outlives the call
    steps = model_depth - depth
    if steps <= 0:
        out = np.empty((len(s), len(brake_steps) + 1))
        for r in range(len(s)):
            o = _optimistic(m, s[r], v[r])
            for c in range(out.shape[1]):
                out[r, c] = o
        return out
    us, uv, inv = unique_sv(s, v)
    return profile_values(m, us, uv, inv, idx, depth, brake_steps, steps)


@njit(**_JIT)
def learned_bounds(m, la, idx, s, v, prev, depth, model_depth, counts):
    """``Despot._bounds`` with HyLEAP's bounds (``LearnedLowerBound`` on ``LearnedUpperBound``, one head):
    the per-row lower bounds (n, columns) and upper bounds (n,), the same values, columns and counts as
    the Python calls (tests/test_kernels.py). The head runs compiled: every batch must be within
    ``config.HEAD_COMPILED_MAX_ROWS`` (the caller checks: a search's batches have at most 3 K rows)."""
    m, la = borrowed(m), borrowed(la)  # see borrowed: both outlive the call
    up, out = learned_upper(m, la, idx, s, v, prev, depth, counts)
    n = len(s)
    if depth >= model_depth:
        return up.reshape((n, 1)).copy(), up
    steps = model_depth - depth
    if 0 <= la.rollout_steps < steps:
        steps = la.rollout_steps
    total = np.zeros(n)
    alive = np.arange(n)
    ci, cs, cv, cp = idx, s, v, prev
    disc = 1.0
    if steps > 0:
        total, alive, ci, cs, cv, cp, disc, evaluated = learned_rollout(
            m, la.pvx, la.pvy, la.vvx, la.vvy, idx, s, v, prev, out[:, 1:], depth, steps, la.gamma,
            la.n_peds, la.n_veh, la.scale, la.low, la.high, la.v_scale, la.d_scale,
            la.w1, la.b1, la.w2, la.b2, la.w3, la.b3, la.min_fused_rows,
        )  # fmt: skip
        counts[C_HEAD_ROWS] += evaluated
    end = depth + steps
    if len(alive) == 0:
        rollout = total.reshape((n, 1)).copy()
    elif la.leaf_value:
        if steps == 0:  # the same rows at the same depth: the evaluator's last answer, no head call
            tail = _upper_of(m, la, cs, cv, out, counts)
        else:
            tail, _ = learned_upper(m, la, ci, cs, cv, cp, end, counts)
        for q in range(len(alive)):
            total[alive[q]] += disc * tail[q]
        rollout = total.reshape((n, 1)).copy()
    else:
        tail = profiles(m, ci, cs, cv, end, model_depth, la.leaf_steps)
        rollout = np.empty((n, tail.shape[1]))
        for r in range(n):
            for c in range(tail.shape[1]):
                rollout[r, c] = total[r]
        for q in range(len(alive)):
            for c in range(tail.shape[1]):
                rollout[alive[q], c] += disc * tail[q, c]
    if la.profiles:
        col = profiles(m, idx, s, v, depth, model_depth, la.column_steps)
        lo = np.empty((n, col.shape[1] + rollout.shape[1]))
        lo[:, : col.shape[1]] = col
        lo[:, col.shape[1] :] = rollout
    else:
        lo = rollout
    for r in range(n):
        best = lo[r, 0]
        for c in range(1, lo.shape[1]):
            if np.isnan(best):
                break
            x = lo[r, c]
            best = best if best > x else x  # lo.max(axis=1): NaN first, a tie gives the later column
        up[r] = _np_maximum(up[r], best)
    return lo, up
