"""Learned bounds and default policy for the DESPOT search (HyLEAP, methods.md section 5), in numpy.

A *node head* maps the model state of every row of a node (one scenario each) to a value and three
action logits: ``head.evaluate(features) -> (value (n,), logits (n, 3))``. HyLEAP's head is a small
MLP whose first layer also takes a context computed once per decision from the real observation
history (:class:`hylear_sumo.learning.hyleap.NodeHeadMLP`); here it is only a function of the rows'
features, so the search stays vectorised over rows (no per-row or per-node Python loop).

- :func:`node_features`: the model state of rows at a depth, as a fixed-length vector per row (the
  ego's speed, speed cap, distance to go and previous action; the model's pedestrians and the two
  nearest vehicles relative to the ego, in its frame).
- :class:`NodeEvaluator`: the head on the features of a node batch's rows (the last answer kept).
- :class:`LearnedUpperBound`: the head's value, **repaired** to be usable as an upper bound: never
  above the optimistic time-to-goal value (a true upper bound of every row), and the search keeps
  every node's upper bound at least its lower bound (``Despot._bounds`` and ``Node``); the share of
  rows cut down to the optimistic value is counted in ``clipped_share``.
- :class:`LearnedPolicy`: the head's greedy action per row, the rollouts' default policy.
- :class:`LearnedLowerBound`: the best (per node) of IS-DESPOT's open-loop profiles and a rollout of
  the learned policy for ``rollout_steps`` model steps, after which the open-loop profiles take over
  (``leaf="profiles"``, the default: every column is then the value of a policy, so the bound stays a
  lower bound) or the learned value ends it (``leaf="value"``: no lower bound, the value may be
  optimistic, and the root's action is chosen by the lower bounds).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import N_ACTIONS
from hylear_sumo.lazy import lazy_import
from hylear_sumo.pomdp.despot import OpenLoopLowerBound, RolloutLowerBound
from hylear_sumo.pomdp.model import Rows, SpeedModel

kernels = lazy_import("hylear_sumo.pomdp.kernels")  # numba (and scipy) load when a search first runs

#: pedestrians and vehicles in a node's features (the model holds at most ModelParams.max_peds = 3)
FEATURE_PEDESTRIANS = 3
FEATURE_VEHICLES = 2
#: per actor: x ahead, y to the left (ego frame, / POSITION_SCALE), vx, vy relative to the ego
#: (/ VELOCITY_SCALE), 1 where the slot holds an actor
ACTOR_FEATURES = 5
EGO_FEATURES = 3 + N_ACTIONS  # speed, speed cap, distance to go, previous action one-hot
N_FEATURES = EGO_FEATURES + ACTOR_FEATURES * (FEATURE_PEDESTRIANS + FEATURE_VEHICLES)
POSITION_SCALE = 20.0  # m per unit
VELOCITY_SCALE = config.SPEED_LIMIT  # m/s per unit
DISTANCE_SCALE = 100.0  # m per unit of the distance to go
POSITION_CLIP = 5.0
VELOCITY_CLIP = 3.0
DISTANCE_CLIP = 3.0


class NodeHead(Protocol):
    def evaluate(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...


#: per-column bounds of the features (the clip of :func:`node_features`)
_ACTOR_LOW = [-POSITION_CLIP, -POSITION_CLIP, -VELOCITY_CLIP, -VELOCITY_CLIP, 0.0]
_ACTOR_HIGH = [POSITION_CLIP, POSITION_CLIP, VELOCITY_CLIP, VELOCITY_CLIP, 1.0]
_SLOTS = FEATURE_PEDESTRIANS + FEATURE_VEHICLES
FEATURE_LOW = np.array([0.0, 0.0, 0.0] + [0.0] * N_ACTIONS + _ACTOR_LOW * _SLOTS)
FEATURE_HIGH = np.array([VELOCITY_CLIP, VELOCITY_CLIP, DISTANCE_CLIP] + [1.0] * N_ACTIONS + _ACTOR_HIGH * _SLOTS)
_ACTOR_SCALE = np.array([1 / POSITION_SCALE, 1 / POSITION_SCALE, 1 / VELOCITY_SCALE, 1 / VELOCITY_SCALE, 1.0])
_ONE_HOT = np.eye(N_ACTIONS)


def node_features(model: SpeedModel, rows: Rows, depth: int, ped_velocity: np.ndarray | None = None) -> np.ndarray:
    """(n, N_FEATURES) float32: the model state of ``rows`` at the start of the step taken at ``depth``
    (see :func:`node_features_reference`); the search's calls run compiled (``kernels.node_features``)."""
    if ped_velocity is not None:
        return node_features_reference(model, rows, depth, ped_velocity)
    return kernels.node_features(
        model.kernel_model,
        *_feature_tables(model),
        rows.idx,
        rows.s,
        rows.v,
        rows.prev,
        int(depth),
        *_feature_args(model),
    )


def _feature_tables(model: SpeedModel) -> tuple:
    """``kernels.node_features``' actor velocities: (pedestrians' vx, vy, vehicles' vx, vy)."""
    return np.ascontiguousarray(model.PVX), np.ascontiguousarray(model.PVY), model._vvx, model._vvy


def _feature_args(model: SpeedModel) -> tuple:
    """``kernels.node_features``' arguments after the depth: slots filled, scales and clips."""
    return (
        min(model.n_peds, FEATURE_PEDESTRIANS),
        min(model.n_veh, FEATURE_VEHICLES),
        _ACTOR_SCALE,
        FEATURE_LOW,
        FEATURE_HIGH,
        float(VELOCITY_SCALE),
        float(DISTANCE_SCALE),
    )


def node_features_reference(
    model: SpeedModel, rows: Rows, depth: int, ped_velocity: np.ndarray | None = None
) -> np.ndarray:
    """(n, N_FEATURES) float32: the model state of ``rows`` at the start of the step taken at ``depth``.

    Pedestrians move with their scenario's intended velocity (the model's hidden state);
    ``ped_velocity`` (P, 2) replaces it by an observed velocity (the real state at the root, for
    training). Vehicles: the two nearest to the ego at that time, with their known velocity. Every
    actor slot is turned into the ego's frame in one pass (a few dozen numpy calls per node batch,
    whatever its number of rows).
    """
    n = len(rows)
    ex, ey, c, sn = model.ego_pose(rows.s)
    v = rows.v
    j = min(2 * depth, model.n_half - 1)
    # world positions and velocities of the actor slots: pedestrians first, then vehicles
    ax, ay, avx, avy, present = (np.zeros((n, _SLOTS)) for _ in range(5))
    p = min(model.n_peds, FEATURE_PEDESTRIANS)
    if p:
        ax[:, :p], ay[:, :p] = model.PX[j, rows.idx, :p], model.PY[j, rows.idx, :p]
        if ped_velocity is None:
            avx[:, :p], avy[:, :p] = model.PVX[rows.idx, :p], model.PVY[rows.idx, :p]
        else:
            pv = np.asarray(ped_velocity, dtype=float).reshape(-1, 2)[:p]
            avx[:, :p], avy[:, :p] = pv[:, 0], pv[:, 1]
        present[:, :p] = 1.0
    k = min(model.n_veh, FEATURE_VEHICLES)
    if k:
        vx, vy = model._vx[j], model._vy[j]
        near = np.argsort((vx - ex[:, None]) ** 2 + (vy - ey[:, None]) ** 2, axis=1)[:, :k]
        q = slice(FEATURE_PEDESTRIANS, FEATURE_PEDESTRIANS + k)
        ax[:, q], ay[:, q], avx[:, q], avy[:, q] = vx[near], vy[near], model._vvx[near], model._vvy[near]
        present[:, q] = 1.0
    c1, s1 = c[:, None], sn[:, None]
    dx, dy = ax - ex[:, None], ay - ey[:, None]
    rvx, rvy = avx - (v * c)[:, None], avy - (v * sn)[:, None]
    actors = np.stack([dx * c1 + dy * s1, dy * c1 - dx * s1, rvx * c1 + rvy * s1, rvy * c1 - rvx * s1, present], -1)
    actors *= _ACTOR_SCALE * present[..., None]
    ego = np.column_stack(
        [
            v / VELOCITY_SCALE,
            model.speed_cap(rows.s) / VELOCITY_SCALE,
            (model.d_goal - (rows.s - model.s0)) / DISTANCE_SCALE,
        ]
    )
    out = np.concatenate([ego, _ONE_HOT[rows.prev], actors.reshape(n, -1)], axis=1)
    return np.clip(out, FEATURE_LOW, FEATURE_HIGH).astype(np.float32)


class NodeEvaluator:
    """The head on rows' features, remembering its last answer: the search asks about the same rows
    twice (the new nodes' upper bound, then the first step of their rollout)."""

    def __init__(self, head: NodeHead) -> None:
        self.head = head
        self._last = (None, None, None, None)

    def __call__(self, model: SpeedModel, rows: Rows, depth: int) -> tuple[np.ndarray, np.ndarray]:
        m, r, d, out = self._last
        if model is m and rows is r and depth == d:  # the objects are held here, so no id is reused
            return out
        out = self.head.evaluate(node_features(model, rows, depth))
        self._last = (model, rows, depth, out)
        return out


class LearnedUpperBound:
    """The head's value per row, at most the optimistic time-to-goal value (see the module docstring).

    ``margin`` is added to the learned value before the cut (a positive margin keeps the bound more
    optimistic, so the search explores more)."""

    def __init__(self, evaluator: NodeEvaluator, margin: float = 0.0) -> None:
        self.evaluator = evaluator
        self.margin = float(margin)
        self.rows = 0
        self.clipped = 0

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        learned, _ = self.evaluator(model, rows, depth)
        learned = np.asarray(learned, dtype=float) + self.margin
        optimistic = model.optimistic_values(rows.s, rows.v)
        self.rows += len(rows)
        self.clipped += int((learned > optimistic).sum())
        return np.minimum(learned, optimistic)

    @property
    def clipped_share(self) -> float:
        return self.clipped / max(self.rows, 1)


class LearnedPolicy:
    """The head's greedy action per row (the rollouts' default policy)."""

    def __init__(self, evaluator: NodeEvaluator) -> None:
        self.evaluator = evaluator

    def actions(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        _, logits = self.evaluator(model, rows, depth)
        return np.asarray(logits).argmax(axis=1)


#: what ends the learned policy's rollout in a lower bound (see the module docstring)
ROLLOUT_LEAVES = ("profiles", "value")


class LearnedLowerBound:
    """Per row, the values of IS-DESPOT's open-loop profiles (unless ``profiles`` is off) and of rollouts
    of the learned policy for ``rollout_steps`` model steps, each continued by one open-loop profile
    (``leaf="profiles"``) or ended with the learned value (``leaf="value"``); each node takes the best
    column, as the search does for any set of alternative policies."""

    def __init__(
        self,
        upper: LearnedUpperBound,
        rollout_steps: int,
        profiles: bool = True,
        leaf: str = "profiles",
        fused: bool = True,
    ) -> None:
        """``fused`` False: the rollout by :class:`RolloutLowerBound` (the generic one, the reference of
        the fused :meth:`_rollout`)."""
        if leaf not in ROLLOUT_LEAVES:
            raise ValueError(f"rollout leaf must be one of {ROLLOUT_LEAVES}, not {leaf!r}")
        tail = OpenLoopLowerBound() if leaf == "profiles" else upper
        self.rollout = RolloutLowerBound(LearnedPolicy(upper.evaluator), leaf=tail, max_steps=rollout_steps)
        self.profiles = OpenLoopLowerBound() if profiles else None
        self.fused = fused

    def _rollout(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        """``self.rollout.value``, each step's greedy action, model step, sums and survivors in one
        kernel (``kernels.rollout_step``) and the head on the survivors' features: the same head calls
        on the same features, the same values to the bit (tests/test_kernels.py)."""
        ro = self.rollout
        evaluator = ro.policy.evaluator
        n = len(rows)
        total = np.zeros(n)
        alive = np.arange(n)
        disc = 1.0
        steps = model.p.depth - depth
        if ro.max_steps is not None:
            steps = min(steps, ro.max_steps)
        cur = rows
        km = model.kernel_model
        weights = getattr(evaluator.head, "kernel_head", lambda: None)()
        done = 0
        if weights is not None and 0 < steps and n <= config.HEAD_COMPILED_MAX_ROWS:
            # the whole loop compiled, the head included (the same head, features and steps)
            _, logits = evaluator(model, cur, depth)
            total, alive, idx, s, v, a, disc, evaluated = kernels.learned_rollout(
                km,
                *_feature_tables(model),
                cur.idx,
                cur.s,
                cur.v,
                np.asarray(cur.prev, dtype=np.intp),
                np.asarray(logits),
                int(depth),
                int(steps),
                float(model.gamma),
                *_feature_args(model),
                *weights,
            )
            evaluator.head.rows += evaluated
            if not len(alive):
                return total
            cur = Rows(idx, s, v, a)
            done = steps  # on to the leaf
        for j in range(done, steps):  # over time steps, not scenarios
            if not len(alive):
                return total
            _, logits = evaluator(model, cur, depth + j)
            idx, s, v, a, alive = kernels.rollout_step(
                km, cur.idx, cur.s, cur.v, cur.prev, np.asarray(logits), int(depth + j), alive, total, disc
            )
            cur = Rows(idx, s, v, a)
            disc *= model.gamma
        if len(alive):
            tail = ro.leaf.value(model, cur, depth + steps)
            if tail.ndim == 2:
                out = np.repeat(total[:, None], tail.shape[1], axis=1)
                out[alive] += disc * tail
                return out
            total[alive] += disc * tail
        return total

    def kernel_args(self, model: SpeedModel, upper, scenarios: int):
        """These bounds (this lower bound on ``upper``) for the compiled search of ``model``
        (``kernels.LearnedArgs``, ``search_kernel.advance_learned``), or None where the search must ask
        them from Python: another class or head, a head without a compiled form, or a search whose
        batches (at most 3 ``scenarios`` rows) could exceed ``config.HEAD_COMPILED_MAX_ROWS``."""
        ro = self.rollout
        evaluator = getattr(upper, "evaluator", None)
        if not (
            self.fused
            and type(self) is LearnedLowerBound
            and type(upper) is LearnedUpperBound
            and type(evaluator) is NodeEvaluator
            and type(ro.policy) is LearnedPolicy
            and ro.policy.evaluator is evaluator
            and (self.profiles is None or type(self.profiles) is OpenLoopLowerBound)
            and (ro.leaf is upper or type(ro.leaf) is OpenLoopLowerBound)
            and 3 * scenarios <= config.HEAD_COMPILED_MAX_ROWS
        ):
            return None
        weights = getattr(evaluator.head, "kernel_head", lambda: None)()
        if weights is None:
            return None
        default = OpenLoopLowerBound().brake_steps
        return kernels.LearnedArgs(
            *(np.ascontiguousarray(t) for t in _feature_tables(model)),  # one array type: one compiled search
            *_feature_args(model),
            *weights,
            margin=float(upper.margin),
            rollout_steps=-1 if ro.max_steps is None else int(ro.max_steps),
            leaf_value=ro.leaf is upper,
            profiles=self.profiles is not None,
            column_steps=np.asarray(default if self.profiles is None else self.profiles.brake_steps, dtype=np.intp),
            leaf_steps=np.asarray(default if ro.leaf is upper else ro.leaf.brake_steps, dtype=np.intp),
            gamma=float(model.gamma),
        )

    def add_kernel_counts(self, upper, counts: np.ndarray) -> None:
        """A compiled search's counters (``kernels.C_*``) into the upper bound's and the head's, as the
        Python calls count them."""
        upper.rows += int(counts[kernels.C_UPPER_ROWS])
        upper.clipped += int(counts[kernels.C_CLIPPED])
        upper.evaluator.head.rows += int(counts[kernels.C_HEAD_ROWS])

    def value(self, model: SpeedModel, rows: Rows, depth: int) -> np.ndarray:
        learned = self._rollout(model, rows, depth) if self.fused else self.rollout.value(model, rows, depth)
        learned = learned[:, None] if learned.ndim == 1 else learned
        if self.profiles is None:
            return learned
        return np.concatenate([self.profiles.value(model, rows, depth), learned], axis=1)


def learned_bounds(
    head: NodeHead, rollout_steps: int, profiles: bool = True, margin: float = 0.0, leaf: str = "profiles"
):
    """(lower, upper) bounds of a head for :class:`~hylear_sumo.pomdp.despot.Despot`, sharing one evaluator."""
    upper = LearnedUpperBound(NodeEvaluator(head), margin)
    return LearnedLowerBound(upper, rollout_steps, profiles, leaf), upper
