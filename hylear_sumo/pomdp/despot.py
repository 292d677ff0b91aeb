"""DESPOT (Ye et al., JAIR 2017) with importance sampling (Luo et al., IJRR 2019), vectorised.

K scenarios are drawn from the belief (with importance sampling: from a proposal that over-represents
critical scenarios, each weighted by p/q, self-normalised to mean 1). The tree's nodes hold the rows
(scenario states) that reach them; expanding a node steps all its rows under all three actions in one
numpy pass, groups them by observation into children, and bounds every child in one more vectorised
pass: the lower bound by a rollout of the default policy to the horizon, the upper bound by the
optimistic time-to-goal value. Values are weighted and discounted as in DESPOT:

- ρ(b, a) = Σ_{φ∈Φ_b} w_φ γ^Δ(b) R(s_φ, a) / K − λ,
- l0(b) = Σ w_φ γ^Δ L(s_φ) / K and u0(b) likewise with U,
- μ(b) = max(l0(b), max_a ρ(b, a) + Σ_b' μ(b')), l(b) = max(l0(b), max_a ρ(b, a) + Σ_b' l(b')).

Trials descend by the upper bound and the largest weighted excess uncertainty
E(b) = μ(b) − l(b) − ξ·W(b)·(μ(b0) − l(b0)), anytime within a time budget and a trial cap; the root
action is the one with the best lower bound. The bounds and the default policy are pluggable
(:class:`UpperBound`, :class:`LowerBound`, :class:`DefaultPolicy`): HyLEAP plugs a learned network in.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE, MAINTAIN, N_ACTIONS
from hylear_sumo.lazy import lazy_import
from hylear_sumo.pomdp.model import Rows, SpeedModel, unique_pairs
from hylear_sumo.pomdp.params import DespotParams, ModelParams  # noqa: F401 - numpy-free there, imported from here too

kernels = lazy_import("hylear_sumo.pomdp.kernels")  # numba (and scipy) load when a search first runs
search_kernel = lazy_import("hylear_sumo.pomdp.search_kernel")

# --- pluggable parts -----------------------------------------------------------------------------------


class DefaultPolicy(Protocol):
    def actions(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray: ...


class UpperBound(Protocol):
    """Per-row optimistic value from ``depth`` on: shape (n,)."""

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray: ...


class LowerBound(Protocol):
    """Per-row value of default policies from ``depth`` on: shape (n,) for one policy, or (n, m) for m
    alternative policies, of which each node takes the best (a node's lower bound is the value of one
    policy for all of its scenarios, so it stays a lower bound)."""

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray: ...


class TTCRulePolicy:
    """The time-to-collision rule inside the model: brake for a predicted conflict, else accelerate
    (maintain at the speed limit)."""

    def __init__(self, horizon: float = config.TTC_HORIZON) -> None:
        self.horizon = horizon

    def actions(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        conflict = model.conflict(rows, depth, horizon=self.horizon)
        at_limit = rows.v >= config.SPEED_LIMIT - 1e-6
        return np.where(conflict, BRAKE, np.where(at_limit, MAINTAIN, ACCELERATE))


class OptimisticUpperBound:
    """The goal reward discounted by the time to goal at full acceleration, ignoring obstacles."""

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        return model.optimistic_values(rows.s, rows.v)


class OpenLoopLowerBound:
    """The best of a few open-loop speed profiles (brake for 0, 0.5, 1, 2 or 5 s then accelerate;
    hold the speed), each evaluated over the whole horizon in one vectorised pass (no loop over time)."""

    def __init__(self, brake_steps: tuple[int, ...] = (0, 2, 4, 8, 20)) -> None:
        self.brake_steps = brake_steps

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        return model.profile_values(rows, depth, self.brake_steps)


class RolloutLowerBound:
    """The default policy's discounted return to the horizon, plus the optimistic value at the leaf.

    The rows advance together; rows that end (crash, goal) drop out. ``max_steps`` caps the rollout.
    A ``leaf`` may give several values per row (m, P), one per policy that takes over after the
    rollout (e.g. the open-loop profiles): the result is then (n, P), one column per such policy.
    """

    def __init__(
        self, policy: DefaultPolicy | None = None, leaf: UpperBound | None = None, max_steps: int | None = None
    ) -> None:
        self.policy = policy or TTCRulePolicy()
        self.leaf = leaf or OptimisticUpperBound()
        self.max_steps = max_steps

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        n = len(rows)
        total = np.zeros(n)
        alive = np.arange(n)
        disc = 1.0
        steps = model.p.depth - depth
        if self.max_steps is not None:
            steps = min(steps, self.max_steps)
        cur = rows
        for j in range(steps):  # over time steps, not scenarios
            if not len(alive):
                return total
            a = self.policy.actions(model, cur, depth + j)
            res = model.step(cur, a, depth + j)
            total[alive] += disc * res.reward
            keep = ~res.terminal
            alive = alive[keep]
            cur = res.rows.take(keep)
            disc *= model.gamma
        if len(alive):
            tail = self.leaf.value(model, cur, depth + steps)
            if tail.ndim == 2:
                out = np.repeat(total[:, None], tail.shape[1], axis=1)
                out[alive] += disc * tail
                return out
            total[alive] += disc * tail
        return total


# --- scenarios ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PedestrianPrior:
    """One tracked pedestrian for the sampler: its position, its particles and which are critical."""

    x: float
    y: float
    directions: np.ndarray  # (H,) world walking direction of each particle
    speeds: np.ndarray  # (H,)
    weights: np.ndarray  # (H,) belief p
    critical: np.ndarray  # (H,) bool: this hypothesis brings the pedestrian into the ego's path
    velocity: tuple[float, float] = (0.0, 0.0)  # observed (m/s, world frame); HyLEAP's real-state features


def proposal(p: np.ndarray, critical: np.ndarray, alpha: float) -> np.ndarray:
    """q = (1 − α) p + α p·c / Σ p·c: at least ``alpha`` of the mass on the critical hypotheses."""
    pc = p * critical
    mass = pc.sum()
    if alpha <= 0.0 or mass <= 1e-12 or mass >= 1.0 - 1e-12:
        return p
    return (1.0 - alpha) * p + alpha * pc / mass


def sample_scenarios(
    peds: list[PedestrianPrior], model: SpeedModel, rng: np.random.Generator, importance: bool, alpha: float
) -> np.ndarray:
    """Draw the K scenarios' pedestrians into ``model``; return the weights w = p/q (mean 1)."""
    k = model.n_scenarios
    n_p = len(peds)
    x0, y0, dirs, speeds = (np.zeros((k, n_p)) for _ in range(4))
    logw = np.zeros(k)
    for j, ped in enumerate(peds):  # over pedestrians (at most 3), not scenarios
        p = ped.weights / ped.weights.sum()
        q = proposal(p, ped.critical, alpha) if importance else p
        pick = rng.choice(len(p), size=k, p=q)
        x0[:, j], y0[:, j] = ped.x, ped.y
        dirs[:, j] = ped.directions[pick]
        speeds[:, j] = ped.speeds[pick]
        logw += np.log(p[pick]) - np.log(q[pick])
    model.set_pedestrians(x0, y0, dirs, speeds)
    w = np.exp(logw - logw.max())
    return w * (k / w.sum())


# --- the search -------------------------------------------------------------------------------------------


class Node:
    __slots__ = ("depth", "rows", "w", "weight", "l0", "lower", "upper", "rho", "children", "expanded")

    def __init__(self, depth: int, rows: Rows, w: np.ndarray, l0: float, u0: float, weight: float) -> None:
        self.depth = depth
        self.rows = rows
        self.w = w  # the rows' importance weights
        self.weight = weight  # W(b) = Σ w / K
        self.l0 = l0
        self.lower = l0
        self.upper = max(u0, l0)
        self.rho = None
        self.children: list[list[Node]] | None = None
        self.expanded = False

    def action_upper(self, a: int) -> float:
        return self.rho[a] + sum(c.upper for c in self.children[a])

    def action_lower(self, a: int) -> float:
        return self.rho[a] + sum(c.lower for c in self.children[a])


@dataclass
class SearchResult:
    action: int
    trials: int
    nodes: int
    elapsed_ms: float
    root_lower: float
    root_upper: float
    action_lower: list[float] = field(default_factory=list)
    action_upper: list[float] = field(default_factory=list)


class Despot:
    def __init__(
        self,
        params: DespotParams | None = None,
        lower: LowerBound | None = None,
        upper: UpperBound | None = None,
        compiled: bool = True,
        compiled_tree: bool = True,
        fused_bounds: bool = True,
    ) -> None:
        """``compiled`` False: the numpy expansion (:meth:`_expand_reference`) on the Python tree, to
        check the compiled one; ``compiled_tree`` False: the compiled expansion on the Python tree
        (:class:`Node`), to check the compiled tree and trial loop (``search_kernel``);
        ``fused_bounds`` False: pluggable bounds that have a compiled form (HyLEAP's learned ones,
        ``kernel_args``) are asked from Python for each node all the same, to check the compiled form."""
        self.params = params or DespotParams()
        self.compiled_tree = compiled and compiled_tree
        self.fused_bounds = self.compiled_tree and fused_bounds
        if not compiled:
            self._expand = self._expand_reference
        self.lower_bound = lower or OpenLoopLowerBound()
        self.upper_bound = upper or OptimisticUpperBound()

    def _bounds(self, model: SpeedModel, rows: Rows, depth: int) -> tuple[np.ndarray, np.ndarray]:
        """Per-row lower bounds (n, m) and upper bounds (n,)."""
        up = self.upper_bound.value(model, rows, depth)
        if depth >= model.p.depth:
            return up[:, None], up
        lo = self.lower_bound.value(model, rows, depth)
        lo = lo[:, None] if lo.ndim == 1 else lo
        return lo, np.maximum(up, lo.max(axis=1))

    def _expand(self, model: SpeedModel, node: Node) -> int:
        """Children of ``node`` under all actions at once; returns how many were made. The step, the
        observation keys and the grouping run compiled (``kernels.expand_step``); the bounds are the
        pluggable ones, on the live rows in their order; :meth:`_expand_reference` is the numpy one."""
        K = self.params.scenarios
        rows = node.rows
        depth = node.depth
        disc = model.gamma**depth
        idx, s, v, actions, cw, rho, order, starts, group_action = kernels.expand_step(
            model.kernel_model, rows.idx, rows.s, rows.v, rows.prev, node.w, depth, N_ACTIONS, model.p.obs_resolution
        )
        node.rho = rho * (disc / K) - self.params.lam
        node.children = [[] for _ in range(N_ACTIONS)]
        node.expanded = True
        if not len(s):
            return 0
        child_rows = Rows(idx, s, v, actions)
        lo, up = self._bounds(model, child_rows, depth + 1)
        cdisc = disc * model.gamma / K
        best, upper, weight = kernels.group_sums(order, starts, cw, np.ascontiguousarray(lo), up)
        l0, u0, wsum = best * cdisc, upper * cdisc, weight / K
        # the children's rows, group after group: each child's rows are a slice
        g_idx, g_s, g_v, g_a, g_w = idx[order], s[order], v[order], actions[order], cw[order]
        children = node.children
        for g in range(len(group_action)):  # over child nodes
            a, b = starts[g], starts[g + 1]
            child = Node(
                depth + 1,
                Rows(g_idx[a:b], g_s[a:b], g_v[a:b], g_a[a:b]),
                g_w[a:b],
                float(l0[g]),
                float(u0[g]),
                float(wsum[g]),
            )
            children[group_action[g]].append(child)
        return len(group_action)

    def _expand_reference(self, model: SpeedModel, node: Node) -> int:
        """:meth:`_expand` in numpy (the step and the bounds as the model and the bounds give them)."""
        K = self.params.scenarios
        rows = node.rows
        n = len(rows)
        depth = node.depth
        disc = model.gamma**depth
        tiled = rows.tile(N_ACTIONS)
        actions = np.repeat(np.arange(N_ACTIONS), n)
        w = np.tile(node.w, N_ACTIONS)
        res = model.step(tiled, actions, depth)
        node.rho = np.bincount(actions, weights=w * res.reward, minlength=N_ACTIONS) * (disc / K) - self.params.lam
        node.children = [[] for _ in range(N_ACTIONS)]
        node.expanded = True
        live = np.flatnonzero(~res.terminal)
        if not live.size:
            return 0
        keys = model.observation_keys(res.rows.take(live), depth)
        # one group per (action, observation)
        uniq, inverse = unique_pairs(actions[live].astype(np.uint64), keys)
        child_rows = res.rows.take(live)
        cw = w[live]
        lo, up = self._bounds(model, child_rows, depth + 1)
        cdisc = disc * model.gamma / K
        n_groups = len(uniq)
        l0 = (
            np.max(
                [np.bincount(inverse, weights=cw * lo[:, i], minlength=n_groups) for i in range(lo.shape[1])], axis=0
            )
            * cdisc
        )  # the best default policy per child, over the (few) alternatives
        u0 = np.bincount(inverse, weights=cw * up, minlength=n_groups) * cdisc
        wsum = np.bincount(inverse, weights=cw, minlength=n_groups) / K
        order = np.argsort(inverse, kind="stable")
        group_bounds = np.searchsorted(inverse[order], np.arange(n_groups + 1))
        for g in range(n_groups):  # over child nodes
            sel = order[group_bounds[g] : group_bounds[g + 1]]
            child = Node(depth + 1, child_rows.take(sel), cw[sel], float(l0[g]), float(u0[g]), float(wsum[g]))
            node.children[int(uniq[g, 0])].append(child)
        return n_groups

    @staticmethod
    def _backup(node: Node) -> None:
        ups = [node.action_upper(a) for a in range(N_ACTIONS)]
        los = [node.action_lower(a) for a in range(N_ACTIONS)]
        node.upper = max(node.l0, max(ups))
        node.lower = max(node.l0, max(los))

    def search(self, model: SpeedModel, rows: Rows, w: np.ndarray, deadline_clock=time.perf_counter) -> SearchResult:
        """Plan from the K scenarios ``rows`` with weights ``w``; return the root action."""
        p = self.params
        t0 = deadline_clock()
        K = p.scenarios
        learned = self._learned_args(model)
        if learned is not None:  # HyLEAP's bounds compiled: the root's here, the nodes' in the trial loop
            counts = np.zeros(kernels.N_COUNTS, dtype=np.int64)
            prev = np.asarray(rows.prev, dtype=np.intp)
            lo, up = kernels.learned_bounds(
                model.kernel_model, learned, rows.idx, rows.s, rows.v, prev, 0, int(model.p.depth), counts
            )
        else:
            lo, up = self._bounds(model, rows, 0)
        l0, u0, weight = float((w @ lo).max() / K), float((w * up).sum() / K), float(w.sum() / K)
        if learned is not None:
            try:
                return self._search_compiled(model, rows, w, (l0, u0, weight), t0, deadline_clock, learned, counts)
            finally:
                self.lower_bound.add_kernel_counts(self.upper_bound, counts)
        if self.compiled_tree:
            return self._search_compiled(model, rows, w, (l0, u0, weight), t0, deadline_clock)
        root = Node(0, rows, w, l0, u0, weight)
        nodes = 1
        trials = 0
        budget = p.budget_ms / 1e3
        depth_limit = min(p.depth, model.p.depth)
        while True:
            if trials > 0:
                if p.max_trials is not None and trials >= p.max_trials:
                    break
                if p.max_trials is None and deadline_clock() - t0 >= budget:
                    break
                if root.upper - root.lower <= 1e-6:
                    break
            trials += 1
            gap0 = root.upper - root.lower
            node = root
            path = [root]
            while node.depth < depth_limit:
                if not node.expanded:
                    nodes += self._expand(model, node)
                a = int(np.argmax([node.action_upper(b) for b in range(N_ACTIONS)]))
                kids = node.children[a]
                if not kids:
                    break
                excess = [c.upper - c.lower - p.xi * c.weight * gap0 for c in kids]
                i = int(np.argmax(excess))
                if excess[i] <= 0.0:
                    break
                node = kids[i]
                path.append(node)
            for b in reversed(path):
                if b.expanded:
                    self._backup(b)
        al = [root.action_lower(a) for a in range(N_ACTIONS)]
        au = [root.action_upper(a) for a in range(N_ACTIONS)]
        best = int(np.argmax(al))
        return SearchResult(best, trials, nodes, (deadline_clock() - t0) * 1e3, root.lower, root.upper, al, au)

    def _learned_args(self, model: SpeedModel):
        """The lower bound's compiled form for this search (``kernels.LearnedArgs``: HyLEAP's learned
        bounds, ``LearnedLowerBound.kernel_args``), or None where the bounds are asked from Python."""
        if not self.fused_bounds:
            return None
        args = getattr(self.lower_bound, "kernel_args", None)
        return None if args is None else args(model, self.upper_bound, self.params.scenarios)

    def _search_compiled(
        self, model: SpeedModel, rows: Rows, w: np.ndarray, root, t0, deadline_clock, learned=None, counts=None
    ) -> SearchResult:
        """:meth:`search` from the root's values on, on the compiled tree (``search_kernel``): the same
        trials, nodes and values as the Python tree. The default bounds run compiled too (one kernel
        call per search), and so do HyLEAP's (``learned``, their counters into ``counts``); other
        bounds are asked here for each node the trials expand."""
        sk = search_kernel
        p = self.params
        K = p.scenarios
        depth_limit = min(p.depth, model.p.depth)
        tree, st, stf, path = sk.new_tree(
            rows.idx, rows.prev, rows.s, rows.v, w, root[0], root[1], root[2], depth_limit
        )
        disc = np.array([model.gamma**d for d in range(depth_limit + 2)])
        compiled_bounds = (
            type(self.lower_bound) is OpenLoopLowerBound and type(self.upper_bound) is OptimisticUpperBound
        )
        brake_steps = np.asarray(
            self.lower_bound.brake_steps if compiled_bounds else OpenLoopLowerBound().brake_steps, dtype=np.intp
        )
        anytime = p.max_trials is None
        budget = p.budget_ms / 1e3
        m = model.kernel_model
        # the trials' parameters, the same for both loops (after the tree, st, stf and path)
        trial_args = (
            disc,
            float(K),
            float(p.lam),
            float(p.xi),
            int(depth_limit),
            int(model.p.depth),
            -1 if anytime else int(p.max_trials),
            float(model.p.obs_resolution),
        )
        nodes = 1
        while learned is not None:
            status, _, made, tree = sk.advance_learned(
                m,
                learned,
                tree,
                st,
                stf,
                path,
                *trial_args,
                anytime,
                counts,
            )
            nodes += made
            if status != sk.TRIAL or deadline_clock() - t0 >= budget:
                break
        while learned is None:
            status, node, made, tree = sk.advance(
                m,
                tree,
                st,
                stf,
                path,
                *trial_args,
                brake_steps,
                compiled_bounds,
                anytime,
            )
            nodes += made
            if status == sk.EXPAND:
                tree, made = self._expand_into(model, tree, st, node, disc)
                nodes += made
            elif status == sk.TRIAL:
                if deadline_clock() - t0 >= budget:
                    break
            else:
                break
        al = list(sk.action_values(tree, 0, sk.LOWER))
        au = list(sk.action_values(tree, 0, sk.UPPER))
        best = int(np.argmax(al))
        nf = tree[0]
        return SearchResult(
            best, int(st[sk.S_TRIALS]), nodes, (deadline_clock() - t0) * 1e3, nf[0, sk.LOWER], nf[0, sk.UPPER], al, au
        )

    def _expand_into(self, model: SpeedModel, tree, st, node: int, disc: np.ndarray):
        """:meth:`_expand` of the compiled tree's ``node`` with this search's (pluggable) bounds:
        (the tree, the children made)."""
        sk = search_kernel
        K = self.params.scenarios
        nf, ni, ridx, rprev, rs, rv, rw = tree
        a, b = ni[node, sk.ROW_LO], ni[node, sk.ROW_HI]
        depth = int(ni[node, sk.DEPTH])
        idx, s, v, actions, cw, rho, order, starts, group_action = kernels.expand_step(
            model.kernel_model,
            ridx[a:b],
            rs[a:b],
            rv[a:b],
            rprev[a:b],
            rw[a:b],
            depth,
            N_ACTIONS,
            model.p.obs_resolution,
        )
        if len(s):
            lo, up = self._bounds(model, Rows(idx, s, v, actions), depth + 1)
            best, upper, weight = kernels.group_sums(order, starts, cw, np.ascontiguousarray(lo), up)
            groups = group_action
        else:  # every row ended: a leaf without children
            empty = np.zeros(0)
            groups, best, upper, weight = group_action[:0], empty, empty, empty
        tree = sk.insert_children(
            tree,
            st,
            node,
            disc,
            float(K),
            float(self.params.lam),
            idx,
            s,
            v,
            actions,
            cw,
            rho,
            order,
            starts,
            groups,
            best,
            upper,
            weight,
        )
        return tree, len(groups)
