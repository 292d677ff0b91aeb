"""The DESPOT search's tree and trial loop, compiled (numba; issue 20): the bookkeeping that
``Despot``'s Python tree (:class:`~hylear_sumo.pomdp.despot.Node`) does, on flat arrays.

A tree is a tuple of arrays (:func:`new_tree`): per node the floats (l0, lower, upper, weight, ρ of
each action), the ints (depth, expanded, the node's rows in the row pool, each action's children as
a range of node ids) and the row pool (scenario, previous action, s, v, weight). A node's children are
made group after group as ``Despot._expand`` makes them (action after action, then by observation), so
each action's children are one contiguous range in the order the Python tree lists them, and every
sum below runs in that order: the values are the Python tree's to the bit.

:func:`advance` runs trials (the descent by the upper bound and the weighted excess uncertainty, the
backups) until the search ends, until a node must be expanded by bounds that are not compiled (the
learned ones: the caller expands it, :func:`insert_children`, and calls again), or, in the anytime
mode, after each trial (the caller checks its clock). With the default bounds (the open-loop profiles
and the optimistic value) the expansion runs here too: one call per search. :func:`advance_learned` is
the same loop with HyLEAP's learned bounds compiled (``kernels.learned_bounds``): one call per search too.

numba's cache keys each kernel on its own source file: after an edit of ``kernels.py`` alone, delete this
module's cached kernels (``__pycache__/search_kernel.*.nbi`` and ``.nbc``), or they keep the compiled code
of the kernels they call from before the edit.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hylear_sumo import jit_cache
from hylear_sumo.pomdp.kernels import (
    borrowed,
    expand_step,
    group_sums,
    learned_bounds,
    optimistic_values,
    profile_values,
    unique_sv,
)

jit_cache.ensure_fresh()  # before any cached kernel loads: a callee's edit must not leave a stale caller

_JIT = {"cache": True, "nogil": True}
#: the per-node helpers, inlined by LLVM (no reference counting of the tree's arrays per call)
_FORCE = {**_JIT, "forceinline": True}

# node float columns
L0, LOWER, UPPER, WEIGHT, RHO = 0, 1, 2, 3, 4
N_FLOAT = RHO + 3
# node int columns
DEPTH, EXPANDED, ROW_LO, ROW_HI, CH_LO, CH_HI = 0, 1, 2, 3, 4, 7
N_INT = CH_HI + 3
# state (st): nodes made, rows in the pool, trials, in a trial, current node, path length
S_NODES, S_ROWS, S_TRIALS, S_IN_TRIAL, S_CUR, S_PATH = 0, 1, 2, 3, 4, 5
N_STATE = 6
# what advance returns
DONE, EXPAND, TRIAL = 0, 1, 2


def new_tree(idx, prev, s, v, w, l0: float, u0: float, weight: float, depth_limit: int):
    """A tree with the root (rows, weights, l0, u0 and W as ``Despot.search`` computes them), its state
    and its path; room grows as the search needs."""
    n = len(s)
    cap_nodes, cap_rows = 256, max(4 * n, 256)
    nf = np.zeros((cap_nodes, N_FLOAT))
    ni = np.zeros((cap_nodes, N_INT), dtype=np.int64)
    ridx = np.empty(cap_rows, dtype=np.int64)
    rprev = np.empty(cap_rows, dtype=np.int64)
    rs, rv, rw = np.empty(cap_rows), np.empty(cap_rows), np.empty(cap_rows)
    ridx[:n], rprev[:n], rs[:n], rv[:n], rw[:n] = idx, prev, s, v, w
    nf[0, L0], nf[0, LOWER], nf[0, UPPER], nf[0, WEIGHT] = l0, l0, max(u0, l0), weight
    ni[0, DEPTH], ni[0, ROW_LO], ni[0, ROW_HI] = 0, 0, n
    st = np.zeros(N_STATE, dtype=np.int64)
    st[S_NODES], st[S_ROWS] = 1, n
    stf = np.zeros(1)  # the trial's root gap
    path = np.zeros(depth_limit + 2, dtype=np.int64)
    return (nf, ni, ridx, rprev, rs, rv, rw), st, stf, path


@njit(**_JIT)
def _grow_rows2(a, need):
    if a.shape[0] >= need:
        return a
    b = np.zeros((max(need, 2 * a.shape[0]), a.shape[1]), dtype=a.dtype)
    b[: a.shape[0]] = a
    return b


@njit(**_JIT)
def _grow1(a, need):
    if a.shape[0] >= need:
        return a
    b = np.empty(max(need, 2 * a.shape[0]), dtype=a.dtype)
    b[: a.shape[0]] = a
    return b


@njit(**_JIT)
def insert_children(
    tree, st, node, disc, k, lam, idx, s, v, actions, cw, rho, order, starts, group_action, best, upper, weight
):
    """``Despot._expand`` after the bounds: ``node``'s ρ, its children (group g: rows
    ``order[starts[g]:starts[g + 1]]`` of the live rows, action ``group_action[g]``) with their l0, u0
    and W from the group sums; returns the tree (its arrays may have grown)."""
    nf, ni, ridx, rprev, rs, rv, rw = tree
    depth = ni[node, DEPTH]
    d = disc[depth]
    scale = d / k
    for a in range(3):
        nf[node, RHO + a] = rho[a] * scale - lam
    ni[node, EXPANDED] = 1
    n_groups = len(group_action)
    n0 = st[S_NODES]
    for a in range(3):
        ni[node, CH_LO + a] = n0
        ni[node, CH_HI + a] = n0
    if n_groups == 0 or len(s) == 0:
        return tree
    n_live = len(order)
    r0 = st[S_ROWS]
    nf = _grow_rows2(nf, n0 + n_groups)
    ni = _grow_rows2(ni, n0 + n_groups)
    ridx, rprev = _grow1(ridx, r0 + n_live), _grow1(rprev, r0 + n_live)
    rs, rv, rw = _grow1(rs, r0 + n_live), _grow1(rv, r0 + n_live), _grow1(rw, r0 + n_live)
    for t in range(n_live):
        r = order[t]
        ridx[r0 + t], rprev[r0 + t], rs[r0 + t], rv[r0 + t], rw[r0 + t] = idx[r], actions[r], s[r], v[r], cw[r]
    cdisc = d * disc[1] / k
    for g in range(n_groups):
        c = n0 + g
        l0 = best[g] * cdisc
        u0 = upper[g] * cdisc
        nf[c, L0], nf[c, LOWER], nf[c, WEIGHT] = l0, l0, weight[g] / k
        nf[c, UPPER] = l0 if l0 > u0 else u0
        for a in range(3):
            nf[c, RHO + a] = 0.0
        ni[c, DEPTH], ni[c, EXPANDED] = depth + 1, 0
        ni[c, ROW_LO], ni[c, ROW_HI] = r0 + starts[g], r0 + starts[g + 1]
        for a in range(3):
            ni[c, CH_LO + a] = ni[c, CH_HI + a] = 0
    # each action's children: the groups are in action order
    for g in range(n_groups):
        a = group_action[g]
        if ni[node, CH_HI + a] == ni[node, CH_LO + a]:
            ni[node, CH_LO + a] = n0 + g
        ni[node, CH_HI + a] = n0 + g + 1
    st[S_NODES] = n0 + n_groups
    st[S_ROWS] = r0 + n_live
    return (nf, ni, ridx, rprev, rs, rv, rw)


@njit(**_JIT)
def default_bounds(m, idx, s, v, depth, model_depth, brake_steps):
    """``Despot._bounds`` with the default bounds (``OpenLoopLowerBound``, ``OptimisticUpperBound``):
    the per-row lower bounds (n, profiles) and upper bounds (n,)."""
    up = optimistic_values(m, s, v)
    if depth >= model_depth:
        return up.reshape((len(up), 1)).copy(), up
    us, uv, inv = unique_sv(s, v)
    lo = profile_values(m, us, uv, inv, idx, depth, brake_steps, model_depth - depth)
    for r in range(len(up)):
        best = lo[r, 0]
        for c in range(1, lo.shape[1]):
            if lo[r, c] > best:
                best = lo[r, c]
        if best > up[r]:
            up[r] = best
    return lo, up


@njit(**_JIT)
def _expand_default(m, tree, st, node, disc, k, lam, model_depth, obs_resolution, brake_steps):
    nf, ni, ridx, rprev, rs, rv, rw = tree
    lo_r, hi_r = ni[node, ROW_LO], ni[node, ROW_HI]
    depth = ni[node, DEPTH]
    idx, s, v, actions, cw, rho, order, starts, group_action = expand_step(
        m, ridx[lo_r:hi_r], rs[lo_r:hi_r], rv[lo_r:hi_r], rprev[lo_r:hi_r], rw[lo_r:hi_r], depth, 3, obs_resolution
    )
    if len(s) == 0:
        empty = np.zeros(0)
        return insert_children(
            tree,
            st,
            node,
            disc,
            k,
            lam,
            idx,
            s,
            v,
            actions,
            cw,
            rho,
            order,
            starts,
            group_action[:0],
            empty,
            empty,
            empty,
        ), 0
    lo, up = default_bounds(m, idx, s, v, depth + 1, model_depth, brake_steps)
    best, upper, weight = group_sums(order, starts, cw, lo, up)
    tree = insert_children(
        tree, st, node, disc, k, lam, idx, s, v, actions, cw, rho, order, starts, group_action, best, upper, weight
    )
    return tree, len(group_action)


@njit(**_FORCE)
def _action_value(nf, ni, node, a, col):
    total = 0.0
    for c in range(ni[node, CH_LO + a], ni[node, CH_HI + a]):
        total += nf[c, col]
    return nf[node, RHO + a] + total


@njit(**_JIT)
def action_values(tree, node, col):
    """``Node.action_upper`` (col UPPER) or ``action_lower`` (col LOWER) of every action."""
    nf, ni = tree[0], tree[1]
    out = np.empty(3)
    for a in range(3):
        out[a] = _action_value(nf, ni, node, a, col)
    return out


@njit(**_FORCE)
def _backup(nf, ni, node):
    for col in (UPPER, LOWER):
        best = _action_value(nf, ni, node, 0, col)
        for a in range(1, 3):
            x = _action_value(nf, ni, node, a, col)
            if x > best:
                best = x
        nf[node, col] = best if best > nf[node, L0] else nf[node, L0]


@njit(**_FORCE)
def _begin_trial(nf, st, stf, path, max_trials):
    """A new trial from the root; True when the search is done instead (its trial cap, or a root whose
    bounds met)."""
    trials = st[S_TRIALS]
    if trials > 0:
        if max_trials >= 0 and trials >= max_trials:
            return True
        if nf[0, UPPER] - nf[0, LOWER] <= 1e-6:
            return True
    st[S_TRIALS] = trials + 1
    stf[0] = nf[0, UPPER] - nf[0, LOWER]
    st[S_IN_TRIAL] = 1
    st[S_CUR] = 0
    path[0] = 0
    st[S_PATH] = 1
    return False


@njit(**_FORCE)
def _pick_child(nf, ni, node, xi, gap0):
    """The descent's next node: the child of the action with the best upper bound that has the largest
    weighted excess uncertainty; -1 where the trial ends (no child, or no excess)."""
    a = 0
    best = _action_value(nf, ni, node, 0, UPPER)
    for b in range(1, 3):
        x = _action_value(nf, ni, node, b, UPPER)
        if x > best:
            a, best = b, x
    c_lo, c_hi = ni[node, CH_LO + a], ni[node, CH_HI + a]
    if c_hi == c_lo:
        return -1
    pick = c_lo
    ex_best = nf[c_lo, UPPER] - nf[c_lo, LOWER] - xi * nf[c_lo, WEIGHT] * gap0
    for c in range(c_lo + 1, c_hi):
        ex = nf[c, UPPER] - nf[c, LOWER] - xi * nf[c, WEIGHT] * gap0
        if ex > ex_best:
            pick, ex_best = c, ex
    if ex_best <= 0.0:
        return -1
    return pick


@njit(**_FORCE)
def _end_trial(nf, ni, st, path):
    """The trial's backups, from its deepest node to the root."""
    for q in range(st[S_PATH] - 1, -1, -1):
        b = path[q]
        if ni[b, EXPANDED]:
            _backup(nf, ni, b)
    st[S_IN_TRIAL] = 0


@njit(**_JIT)
def advance(
    m,
    tree,
    st,
    stf,
    path,
    disc,
    k,
    lam,
    xi,
    depth_limit,
    model_depth,
    max_trials,
    obs_resolution,
    brake_steps,
    compiled_bounds,
    one_trial,
):
    """Run ``Despot.search``'s trials (see the module docstring): returns (status, node, nodes made by
    the compiled expansions, tree). ``max_trials`` < 0: none (the anytime mode, with ``one_trial``)."""
    m = borrowed(m)  # kernels.borrowed: the model outlives the call
    made = 0
    while True:
        nf, ni = tree[0], tree[1]
        if st[S_IN_TRIAL] == 0 and _begin_trial(nf, st, stf, path, max_trials):
            return DONE, -1, made, tree
        gap0 = stf[0]
        node = st[S_CUR]
        while ni[node, DEPTH] < depth_limit:
            if ni[node, EXPANDED] == 0:
                if not compiled_bounds:
                    st[S_CUR] = node
                    return EXPAND, node, made, tree
                tree, n_new = _expand_default(m, tree, st, node, disc, k, lam, model_depth, obs_resolution, brake_steps)
                made += n_new
                nf, ni = tree[0], tree[1]
            node = _pick_child(nf, ni, node, xi, gap0)
            if node < 0:
                break
            path[st[S_PATH]] = node
            st[S_PATH] += 1
        _end_trial(nf, ni, st, path)
        if one_trial:
            return TRIAL, -1, made, tree


@njit(**_JIT)
def _expand_learned(m, la, tree, st, node, disc, k, lam, model_depth, obs_resolution, counts):
    """``_expand_default`` with HyLEAP's learned bounds (``kernels.learned_bounds``)."""
    nf, ni, ridx, rprev, rs, rv, rw = tree
    lo_r, hi_r = ni[node, ROW_LO], ni[node, ROW_HI]
    depth = ni[node, DEPTH]
    idx, s, v, actions, cw, rho, order, starts, group_action = expand_step(
        m, ridx[lo_r:hi_r], rs[lo_r:hi_r], rv[lo_r:hi_r], rprev[lo_r:hi_r], rw[lo_r:hi_r], depth, 3, obs_resolution
    )
    if len(s) == 0:
        empty = np.zeros(0)
        tree = insert_children(
            tree, st, node, disc, k, lam, idx, s, v, actions, cw, rho, order, starts, group_action[:0], empty, empty,
            empty,
        )  # fmt: skip
        return tree, 0
    lo, up = learned_bounds(m, la, idx, s, v, actions, depth + 1, model_depth, counts)
    best, upper, weight = group_sums(order, starts, cw, lo, up)
    tree = insert_children(
        tree, st, node, disc, k, lam, idx, s, v, actions, cw, rho, order, starts, group_action, best, upper, weight
    )
    return tree, len(group_action)


@njit(**_JIT)
def advance_learned(
    m, la, tree, st, stf, path, disc, k, lam, xi, depth_limit, model_depth, max_trials, obs_resolution, one_trial,
    counts,
):  # fmt: skip
    """:func:`advance` with HyLEAP's learned bounds ``la`` (``kernels.LearnedArgs``) expanding every node
    here (never returns EXPAND); their counters go to ``counts`` (``kernels.C_*``)."""
    m, la = borrowed(m), borrowed(la)  # kernels.borrowed: both outlive the call
    made = 0
    while True:
        nf, ni = tree[0], tree[1]
        if st[S_IN_TRIAL] == 0 and _begin_trial(nf, st, stf, path, max_trials):
            return DONE, -1, made, tree
        gap0 = stf[0]
        node = st[S_CUR]
        while ni[node, DEPTH] < depth_limit:
            if ni[node, EXPANDED] == 0:
                tree, n_new = _expand_learned(m, la, tree, st, node, disc, k, lam, model_depth, obs_resolution, counts)
                made += n_new
                nf, ni = tree[0], tree[1]
            node = _pick_child(nf, ni, node, xi, gap0)
            if node < 0:
                break
            path[st[S_PATH]] = node
            st[S_PATH] += 1
        _end_trial(nf, ni, st, path)
        if one_trial:
            return TRIAL, -1, made, tree
