"""The compiled speed-model kernels (issue 20) against the numpy reference they replace: bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.pomdp.model import ModelParams, Rows, SpeedModel


def _model(seed: int, peds: int, vehicles: int, governed: bool, params: ModelParams | None = None) -> SpeedModel:
    rng = np.random.default_rng(seed)
    xs = np.linspace(0.0, 200.0, 41)
    path = Polyline(np.column_stack([xs, 3.0 * np.sin(xs / 30.0)]))
    s0 = float(rng.uniform(5.0, 60.0))
    veh = np.column_stack(
        [
            rng.uniform(s0, s0 + 60.0, vehicles),
            rng.uniform(-3.0, 3.0, vehicles),
            rng.uniform(-np.pi, np.pi, vehicles),
            rng.uniform(-8.0, 8.0, vehicles),
            rng.uniform(-2.0, 2.0, vehicles),
            np.full(vehicles, 4.5),
            np.full(vehicles, 1.8),
        ]
    )
    k = 40
    model = SpeedModel(
        params or ModelParams(),
        path,
        s0,
        d_goal=float(rng.uniform(10.0, 90.0)),
        route_length=150.0,
        vehicles=veh,
        n_scenarios=k,
        rng=rng,
        speed_band=(2.0, 11.0) if governed else None,
        curve_speed=(lambda s: 6.0 + 4.0 * np.cos(s / 15.0)) if governed else None,
    )
    x0 = rng.uniform(s0, s0 + 40.0, (k, peds))
    y0 = rng.uniform(-6.0, 6.0, (k, peds))
    model.set_pedestrians(x0, y0, rng.uniform(-np.pi, np.pi, (k, peds)), rng.uniform(0.0, 2.5, (k, peds)))
    return model


def _rows(model: SpeedModel, rng, n: int) -> Rows:
    # a few distinct (s, v) pairs, as in a node, and some at the speed limit or standing
    pairs = np.column_stack([model.s0 + rng.uniform(0.0, 30.0, 6), rng.choice([0.0, 3.3, 7.1, config.SPEED_LIMIT], 6)])
    pick = rng.integers(0, len(pairs), n)
    return Rows(
        rng.integers(0, model.n_scenarios, n),
        pairs[pick, 0].copy(),
        pairs[pick, 1].copy(),
        rng.integers(0, 3, n).astype(np.intp),
    )


@pytest.mark.parametrize("seed", range(12))
def test_kernels_match_numpy_reference(seed):
    rng = np.random.default_rng(100 + seed)
    model = _model(seed, peds=seed % 4, vehicles=seed % 3, governed=seed % 2 == 0)
    for depth in (0, 7, 19):
        rows = _rows(model, rng, 150)
        actions = rng.integers(0, 3, len(rows)).astype(np.intp)
        got, want = model.step(rows, actions, depth), model.step_reference(rows, actions, depth)
        for name in ("reward", "terminal", "crash"):
            np.testing.assert_array_equal(getattr(got, name), getattr(want, name), err_msg=name)
        np.testing.assert_array_equal(got.rows.s.view(np.uint64), want.rows.s.view(np.uint64))
        np.testing.assert_array_equal(got.rows.v.view(np.uint64), want.rows.v.view(np.uint64))
        steps = (0, 2, 4, 8, 20)
        np.testing.assert_array_equal(
            model.profile_values(rows, depth, steps).view(np.uint64),
            model.profile_values_reference(rows, depth, steps).view(np.uint64),
        )


def test_compiled_hybrid_astar_matches_python_loop(session, monkeypatch):
    """Every search of a hybrid-planner episode (a crossing and a car scene), compiled and in Python."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.planning import hybrid_astar, planner
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene

    calls = []

    def both(*args, **kwargs):
        fast = hybrid_astar.search(*args, **kwargs)
        slow = hybrid_astar.search(*args, **kwargs, python_loop=True)
        calls.append(fast.found)
        assert (fast.found, fast.cost, fast.expansions, fast.epsilon, fast.rounds) == (
            slow.found,
            slow.cost,
            slow.expansions,
            slow.epsilon,
            slow.rounds,
        )
        np.testing.assert_array_equal(fast.points, slow.points)
        return fast

    monkeypatch.setattr(planner, "search", both)
    for scene in (Scene("07", ped_speed=1.5, trigger=25.0), Scene("11", car_speed_kmh=16.0)):
        run_episode(scene, make_agent("ttc", path="hybrid"), session)
    assert len(calls) > 20 and any(calls)


def test_compiled_hypot_and_modulo_are_pythons():
    import math

    from hylear_sumo.planning.astar_kernel import py_hypot, py_mod

    rng = np.random.default_rng(3)
    for x, y in rng.uniform(-200.0, 200.0, (20000, 2)):
        assert py_hypot(x, y) == math.hypot(x, y)
        assert py_mod(x, 2.0 * math.pi) == x % (2.0 * math.pi)
    assert py_hypot(0.0, 0.0) == 0.0 and py_hypot(-3.0, 4.0) == 5.0


@pytest.mark.parametrize("seed", range(8))
def test_node_features_match_numpy_reference(seed):
    from hylear_sumo.pomdp.learned import node_features, node_features_reference

    rng = np.random.default_rng(200 + seed)
    model = _model(seed, peds=seed % 4, vehicles=(0, 1, 2, 5)[seed % 4], governed=seed % 2 == 1)
    for depth in (0, 9, 20):
        rows = _rows(model, rng, 120)
        got, want = node_features(model, rows, depth), node_features_reference(model, rows, depth)
        assert got.dtype == want.dtype == np.float32
        np.testing.assert_array_equal(got.view(np.uint32), want.view(np.uint32))  # to the bit, signs of zero too


@pytest.mark.parametrize("seed", range(6))
def test_compiled_search_matches_numpy_search(seed):
    """The whole search, expansions compiled or in numpy: the same tree, bounds and action."""
    from hylear_sumo.pomdp.despot import Despot, DespotParams
    from hylear_sumo.pomdp.model import rows_for

    model = _model(seed, peds=1 + seed % 3, vehicles=seed % 3, governed=seed % 2 == 0)
    w = np.random.default_rng(seed).uniform(0.5, 1.5, model.n_scenarios)
    rows = rows_for(model.n_scenarios, model.s0, (0.0, 4.0, 9.0)[seed % 3], seed % 3)
    params = DespotParams(scenarios=model.n_scenarios, max_trials=8)
    fast = Despot(params).search(model, rows, w)
    slow = Despot(params, compiled=False).search(model, rows, w)
    assert (fast.action, fast.trials, fast.nodes) == (slow.action, slow.trials, slow.nodes)
    assert fast.action_lower == slow.action_lower and fast.action_upper == slow.action_upper
    assert (fast.root_lower, fast.root_upper) == (slow.root_lower, slow.root_upper)
    assert fast.nodes > 10


def test_compiled_box_cells_match_numpy(session):
    from hylear_sumo.planning.costmap import box_cells, box_cells_reference, static_layer
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.sim.context import EpisodeContext

    session.reset(Scene("11", car_speed_kmh=16.0))
    ctx = EpisodeContext.of(session, 0)
    spec = ctx.scenario.ego
    layer = static_layer(ctx.network, tuple(ctx.network.route_lanes(spec.edges, spec.lane_index)))
    rng = np.random.default_rng(5)
    (x0, y0), (ny, nx) = layer.origin, layer.shape
    for _ in range(300):
        x = x0 + rng.uniform(-5.0, nx * layer.resolution + 5.0)
        y = y0 + rng.uniform(-5.0, ny * layer.resolution + 5.0)
        args = (layer, x, y, rng.uniform(-4.0, 4.0), rng.uniform(0.2, 4.0), rng.uniform(0.2, 2.0))
        np.testing.assert_array_equal(box_cells(*args), box_cells_reference(*args))


class _LinearHead:
    """A node head in numpy (a fixed random linear map of the features): value and three logits."""

    def __init__(self, seed: int) -> None:
        from hylear_sumo.pomdp.learned import N_FEATURES

        rng = np.random.default_rng(seed)
        self.w = rng.normal(0.0, 0.3, (N_FEATURES, 4))
        self.calls = 0

    def evaluate(self, features):
        self.calls += 1
        out = features.astype(float) @ self.w
        return 0.5 + out[:, 0], out[:, 1:]


def _both_trees(params, model, rows, w, bounds=None):
    from hylear_sumo.pomdp.despot import Despot

    kw = {} if bounds is None else dict(zip(("lower", "upper"), bounds()))
    fast = Despot(params, **kw).search(model, rows, w)
    kw2 = {} if bounds is None else dict(zip(("lower", "upper"), bounds()))
    slow = Despot(params, compiled_tree=False, **kw2).search(model, rows, w)
    assert (fast.action, fast.trials, fast.nodes) == (slow.action, slow.trials, slow.nodes)
    for a, b in ((fast.action_lower, slow.action_lower), (fast.action_upper, slow.action_upper)):
        assert [type(x) for x in a] == [type(x) for x in b]  # np.float64: the traces round them alike
        np.testing.assert_array_equal(np.array(a).view(np.uint64), np.array(b).view(np.uint64))
    assert (fast.root_lower, fast.root_upper) == (slow.root_lower, slow.root_upper)
    return fast, kw, kw2


@pytest.mark.parametrize("seed", range(10))
def test_compiled_tree_matches_python_tree(seed):
    """The compiled tree and trial loop (``search_kernel``) against the Python tree (``Node``), both with
    the compiled expansion: the same trials, nodes and values to the bit, with the default bounds (all
    compiled) and with pluggable bounds (a head in numpy, asked from Python for each expanded node)."""
    from hylear_sumo.pomdp.despot import DespotParams
    from hylear_sumo.pomdp.learned import learned_bounds
    from hylear_sumo.pomdp.model import rows_for

    model = _model(seed, peds=seed % 4, vehicles=seed % 3, governed=seed % 2 == 0)
    w = np.random.default_rng(seed).uniform(0.5, 1.5, model.n_scenarios)
    rows = rows_for(model.n_scenarios, model.s0, (0.0, 4.0, 9.0, 13.0)[seed % 4], seed % 3)
    depth = (20, 6, 20, 12)[seed % 4]
    params = DespotParams(scenarios=model.n_scenarios, depth=depth, max_trials=(5, 12, 30)[seed % 3])
    fast, _, _ = _both_trees(params, model, rows, w)
    assert fast.nodes > (10 if seed % 4 else 1)  # with pedestrians, a tree of many observations
    fast, kw, kw2 = _both_trees(params, model, rows, w, lambda: learned_bounds(_LinearHead(seed), 3))
    assert kw["upper"].evaluator.head.calls == kw2["upper"].evaluator.head.calls > 0
    assert kw["upper"].clipped == kw2["upper"].clipped


@pytest.mark.parametrize("seed", range(8))
def test_fused_learned_rollout_matches_generic_rollout(seed):
    """HyLEAP's lower bound with the fused rollout step (``kernels.rollout_step``) against the generic
    ``RolloutLowerBound``: the same values to the bit and the same head calls, both leaves."""
    from hylear_sumo.pomdp.learned import LearnedLowerBound, LearnedUpperBound, NodeEvaluator

    rng = np.random.default_rng(300 + seed)
    model = _model(seed, peds=seed % 4, vehicles=seed % 3, governed=seed % 2 == 1)
    for leaf in ("profiles", "value"):
        for depth, steps in ((0, 3), (5, 6), (18, 4), (20, 2)):
            rows = _rows(model, rng, 90)
            got = []
            for fused in (True, False):
                head = _LinearHead(seed)
                upper = LearnedUpperBound(NodeEvaluator(head))
                upper.value(model, rows, depth)  # as the search asks: the upper bound first
                lower = LearnedLowerBound(upper, steps, profiles=seed % 2 == 0, leaf=leaf, fused=fused)
                got.append((lower.value(model, rows, depth), head.calls, upper.clipped))
            (a, calls_a, clip_a), (b, calls_b, clip_b) = got
            assert a.shape == b.shape and (calls_a, clip_a) == (calls_b, clip_b)
            np.testing.assert_array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.fixture
def one_torch_thread():
    """torch on one thread, as a HyLEAP agent runs it (MKL splits a batch's rows over threads, and the
    summation order with them)."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def _mlp_head(seed: int, hidden: int = 64):
    """A HyLEAP node head (learning/hyleap.py NodeHeadMLP) with random weights and a random context."""
    from hylear_sumo.learning.hyleap import NodeHeadMLP
    from hylear_sumo.pomdp.learned import N_FEATURES

    rng = np.random.default_rng(500 + seed)
    c = 8
    shapes = ((hidden, N_FEATURES), (hidden, c), (hidden,), (hidden, hidden), (hidden,), (4, hidden), (4,))
    head = NodeHeadMLP(*(rng.normal(0.0, 0.3, s) for s in shapes))
    head.set_context(rng.normal(0.0, 1.0, c))
    return head


def _features(rng, n: int) -> np.ndarray:
    """Rows of node features within their clip, some actor slots empty (zeros), as the search makes."""
    from hylear_sumo.pomdp.learned import FEATURE_HIGH, FEATURE_LOW

    x = rng.uniform(FEATURE_LOW, FEATURE_HIGH, (n, len(FEATURE_LOW)))
    x[rng.random(x.shape) < 0.3] = 0.0
    return x.astype(np.float32)


def _assert_same_head(head, x) -> None:
    """The head's answer, and the compiled kernel's on any batch size, are the torch head's bits."""
    from hylear_sumo.pomdp.kernels import head_forward

    v, logits = head.evaluate(x)
    v0, logits0 = head.evaluate_reference(x)
    assert v.dtype == v0.dtype and logits.dtype == logits0.dtype and logits.shape == logits0.shape
    np.testing.assert_array_equal(v.view(np.uint64), v0.view(np.uint64))
    np.testing.assert_array_equal(np.ascontiguousarray(logits).view(np.uint32), logits0.view(np.uint32))
    if head.compiled:
        out = head_forward(x, *head.kernel_head())
        np.testing.assert_array_equal(out[:, 1:].view(np.uint32), logits0.view(np.uint32))
        np.testing.assert_array_equal(out[:, 0].astype(float).view(np.uint64), v0.view(np.uint64))


@pytest.mark.parametrize("hidden", [16, 32, 64, 128])
def test_compiled_head_is_torchs(hidden, one_torch_thread):
    """HyLEAP's compiled node head (``kernels.head_forward``) gives torch's ``addmm`` bits on every batch
    size up to past the compiled limit (the fused-sum order from 4 rows, the plain one below and in the
    output layer), for each width it runs for."""
    from hylear_sumo.learning.hyleap import TORCH_FUSED_MIN_ROWS

    head = _mlp_head(hidden, hidden)
    assert head.compiled
    rng = np.random.default_rng(hidden)
    sizes = list(range(1, 2 * TORCH_FUSED_MIN_ROWS + 3)) + [31, 64, 111, 300, 448, config.HEAD_COMPILED_MAX_ROWS, 2000]
    for n in sizes:
        _assert_same_head(head, _features(rng, n))
    assert head.kernel_head() is not None


def test_compiled_head_is_torchs_with_shipped_weights(one_torch_thread):
    """The same with the shipped HyLEAP weights and contexts of real observations' scale."""
    from hylear_sumo.agents.learned import ALGORITHMS, load_policy, resolve_checkpoint

    policy = load_policy(resolve_checkpoint("hyleap", None), ALGORITHMS["hyleap"])
    head = policy.net.node_head()
    assert head.compiled
    rng = np.random.default_rng(7)
    for _ in range(4):
        head.set_context(rng.normal(0.0, 0.5, policy.net.context_size).astype(np.float32))
        for n in range(1, 200, 3):
            _assert_same_head(head, _features(rng, n))


def test_head_widths_not_checked_run_in_torch(one_torch_thread):
    """A head of a width whose torch bits were not checked (8) is not compiled: the torch head runs."""
    head = _mlp_head(0, hidden=8)
    assert not head.compiled and head.kernel_head() is None
    x = _features(np.random.default_rng(0), 9)
    _assert_same_head(head, x)


@pytest.mark.parametrize("seed", range(8))
def test_compiled_learned_rollout_matches_generic_rollout(seed, one_torch_thread):
    """HyLEAP's lower bound with the compiled head, its rollout loop in one kernel
    (``kernels.learned_rollout``), against the generic ``RolloutLowerBound`` with the torch head: the
    same values to the bit, the same rows through the head, both leaves, row counts beside the limit."""
    from hylear_sumo.pomdp.learned import LearnedLowerBound, LearnedUpperBound, NodeEvaluator

    rng = np.random.default_rng(700 + seed)
    model = _model(seed, peds=seed % 4, vehicles=seed % 3, governed=seed % 2 == 1)
    for leaf in ("profiles", "value"):
        for (depth, steps), n in zip(
            ((0, 3), (5, 6), (18, 4), (20, 2), (0, 3)), (90, 3, 40, 7, config.HEAD_COMPILED_MAX_ROWS + 2)
        ):
            rows = _rows(model, rng, n)
            got = []
            for compiled in (True, False):
                head = _mlp_head(seed)
                head.compiled = compiled
                upper = LearnedUpperBound(NodeEvaluator(head))
                upper.value(model, rows, depth)
                lower = LearnedLowerBound(upper, steps, profiles=seed % 2 == 0, leaf=leaf, fused=compiled)
                got.append((lower.value(model, rows, depth), head.rows, upper.clipped))
            (a, rows_a, clip_a), (b, rows_b, clip_b) = got
            assert a.shape == b.shape and clip_a == clip_b
            assert rows_a <= rows_b  # the generic rollout asks the head again about the rows it just had
            np.testing.assert_array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("hidden", [16, 32, 64, 128])
def test_vector_head_is_the_scalar_head(hidden):
    """The compiled head's vector blocks (``kernels._fma_block``, ``_out4_block``: eight or four outputs
    at a time) against its scalar loops (``head_forward_scalar``): the same bits on every batch size,
    with both sum orders (FMAs from 4 rows, the plain loop below), features in any memory layout, and
    NaN, infinities and signed zeros among them."""
    from hylear_sumo.pomdp.kernels import head_forward, head_forward_scalar

    head = _mlp_head(hidden, hidden)
    *weights, min_rows = head.kernel_head()
    rng = np.random.default_rng(900 + hidden)
    for n in [*range(1, 20), 31, 64, 127, 300, config.HEAD_COMPILED_MAX_ROWS]:
        x = _features(rng, n)
        if n > 5:
            x[rng.integers(0, n, 3), rng.integers(0, x.shape[1], 3)] = (np.nan, np.inf, -0.0)
        for fused_from in (min_rows, 1, 10**6):
            want = head_forward_scalar(x, *weights, fused_from)
            for layout in (x, np.asfortranarray(x)):
                got = head_forward(layout, *weights, fused_from)
                assert got.shape == want.shape == (n, 4)
                np.testing.assert_array_equal(got.view(np.uint32), want.view(np.uint32))


def _learned(seed: int, steps, leaf: str, profiles: bool, margin: float):
    from hylear_sumo.pomdp.learned import learned_bounds

    head = _mlp_head(seed)
    return (head, *learned_bounds(head, steps, profiles, margin, leaf))


@pytest.mark.parametrize("seed", range(8))
def test_compiled_learned_bounds_are_the_python_bounds(seed, one_torch_thread):
    """HyLEAP's bounds of a node batch in one kernel (``kernels.learned_bounds``) against the search's
    Python calls (``Despot._bounds`` with ``LearnedLowerBound`` on ``LearnedUpperBound``): the same
    columns and values to the bit and the same counters, both leaves, with and without the profile
    column, rollouts capped, uncapped and of no step, depths up to the horizon."""
    from hylear_sumo.pomdp import kernels
    from hylear_sumo.pomdp.despot import Despot, DespotParams

    rng = np.random.default_rng(1100 + seed)
    model = _model(seed, peds=seed % 4, vehicles=(0, 1, 2, 5)[seed % 4], governed=seed % 2 == 0)
    leaf, profiles, margin = ("profiles", "value")[seed % 2], seed % 4 < 2, (0.0, 0.4, -0.3)[seed % 3]
    for steps in (3, 0, None, 6):
        for depth in (0, 5, 17, 19, 20):
            rows = _rows(model, rng, int(rng.integers(1, 121)))
            head, lower, upper = _learned(seed, steps, leaf, profiles, margin)
            want_lo, want_up = Despot(DespotParams(scenarios=model.n_scenarios), lower, upper)._bounds(
                model, rows, depth
            )
            head2, lower2, upper2 = _learned(seed, steps, leaf, profiles, margin)
            args = lower2.kernel_args(model, upper2, model.n_scenarios)
            counts = np.zeros(kernels.N_COUNTS, dtype=np.int64)
            lo, up = kernels.learned_bounds(
                model.kernel_model, args, rows.idx, rows.s, rows.v, rows.prev, depth, model.p.depth, counts
            )
            lower2.add_kernel_counts(upper2, counts)
            assert lo.shape == want_lo.shape and up.shape == want_up.shape
            np.testing.assert_array_equal(lo.view(np.uint64), want_lo.view(np.uint64))
            np.testing.assert_array_equal(up.view(np.uint64), want_up.view(np.uint64))
            assert (upper2.rows, upper2.clipped, head2.rows) == (upper.rows, upper.clipped, head.rows)


@pytest.mark.parametrize("seed", range(8))
def test_compiled_learned_search_matches_python_bounds(seed, one_torch_thread):
    """HyLEAP's whole search with its bounds compiled into the trial loop (``search_kernel.advance_learned``,
    one kernel call per search) against the same search asking the bounds from Python for each node
    (``Despot(fused_bounds=False)``) and on the Python tree: the same trials, nodes, root and action
    values to the bit and the same counters; a model of 8 steps for half the seeds, so that nodes reach
    the horizon and rollouts end at it."""
    from hylear_sumo.pomdp.despot import Despot, DespotParams
    from hylear_sumo.pomdp.model import rows_for

    short = seed % 2 == 1
    params = ModelParams(depth=8) if short else None
    model = _model(seed, peds=1 + seed % 3, vehicles=seed % 3, governed=seed % 4 < 2, params=params)
    w = np.random.default_rng(seed).uniform(0.5, 1.5, model.n_scenarios)
    rows = rows_for(model.n_scenarios, model.s0, (0.0, 4.0, 9.0, 13.0)[seed % 4], seed % 3)
    depth = 8 if short else (20, 12)[seed % 4 // 2]
    params = DespotParams(scenarios=model.n_scenarios, depth=depth, max_trials=(5, 30, 12)[seed % 3])
    leaf, profiles, margin = ("profiles", "value")[seed // 2 % 2], seed % 3 > 0, (0.0, 0.4, -0.3)[seed % 3]
    steps = (3, 6, None, 0)[seed % 4]
    got = []
    for kw in ({}, {"fused_bounds": False}, {"compiled_tree": False}):
        head, lower, upper = _learned(seed, steps, leaf, profiles, margin)
        despot = Despot(params, lower=lower, upper=upper, **kw)
        assert (despot._learned_args(model) is not None) == (not kw)
        r = despot.search(model, rows, w)
        got.append((r, (upper.rows, upper.clipped, head.rows)))
    (fast, counts), *others = got
    assert fast.nodes > 10 and counts[0] > 0
    for slow, slow_counts in others:
        assert (fast.action, fast.trials, fast.nodes) == (slow.action, slow.trials, slow.nodes)
        for a, b in ((fast.action_lower, slow.action_lower), (fast.action_upper, slow.action_upper)):
            assert [type(x) for x in a] == [type(x) for x in b]
            np.testing.assert_array_equal(np.array(a).view(np.uint64), np.array(b).view(np.uint64))
        assert (fast.root_lower, fast.root_upper) == (slow.root_lower, slow.root_upper)
        assert counts == slow_counts


def test_learned_bounds_left_to_python_where_not_compiled(one_torch_thread):
    """The compiled search takes HyLEAP's bounds only as they are: a wrapped bound (``perf hyleap``'s
    stopwatch), a head without a compiled form, the generic rollout, or more scenarios than the compiled
    head's batch limit allows keep the per-node Python calls."""
    from hylear_sumo.pomdp.despot import Despot, DespotParams

    model = _model(0, peds=1, vehicles=1, governed=False)
    k = model.n_scenarios
    head, lower, upper = _learned(0, 3, "profiles", True, 0.0)
    assert lower.kernel_args(model, upper, k) is not None
    assert lower.kernel_args(model, upper, config.HEAD_COMPILED_MAX_ROWS // 3 + 1) is None
    lower.fused = False
    assert lower.kernel_args(model, upper, k) is None
    lower.fused = True
    head.compiled = False
    assert lower.kernel_args(model, upper, k) is None

    class Wrapped:
        def __init__(self, bound):
            self.bound = bound

        def value(self, model, rows, depth):
            return self.bound.value(model, rows, depth)

    head.compiled = True
    assert Despot(DespotParams(scenarios=k), Wrapped(lower), upper)._learned_args(model) is None
    assert Despot(DespotParams(scenarios=k), lower, Wrapped(upper))._learned_args(model) is None


def test_unique_sv_is_unique_pairs():
    from hylear_sumo.pomdp.kernels import unique_sv
    from hylear_sumo.pomdp.model import unique_pairs

    rng = np.random.default_rng(5)
    for n in (0, 1, 7, 300):
        s = rng.choice([1.0, 2.5, 2.5 + 1e-12, 7.0], n)
        v = rng.choice([0.0, 3.0, 13.89], n)
        us, uv, inv = unique_sv(s, v)
        sv, inv2 = unique_pairs(s, v)
        np.testing.assert_array_equal(np.column_stack([us, uv]).reshape(-1, 2), sv.reshape(-1, 2))
        np.testing.assert_array_equal(inv, inv2)


def test_compiled_projection_is_the_python_loop():
    """``Polyline.project`` (compiled) against ``project_reference`` (the Python loop): the same arc and
    lateral to the bit, and the same types (float, or np.float64 where the loop gives one)."""
    rng = np.random.default_rng(11)
    for trial in range(30):
        n = int(rng.integers(2, 40))
        pts = np.cumsum(rng.normal(0.0, 3.0, (n, 2)), axis=0)
        if trial % 3 == 0:
            pts[:, 1] = np.round(pts[:, 1])  # axis-parallel pieces: ties between segments
        line = Polyline(pts)
        for x, y in rng.uniform(pts.min() - 10.0, pts.max() + 10.0, (60, 2)):
            for qx, qy in ((float(x), float(y)), (np.float64(x), float(y)), (float(x), np.float64(y))):
                got, want = line.project(qx, qy), line.project_reference(qx, qy)
                assert [type(g) for g in got] == [type(w) for w in want]
                np.testing.assert_array_equal(np.array(got).view(np.uint64), np.array(want).view(np.uint64))
        for q in line.points[:: max(1, n // 5)]:  # on the vertices: the clamped branches
            got, want = line.project(q[0], q[1]), line.project_reference(q[0], q[1])
            assert [type(g) for g in got] == [type(w) for w in want] and got == want


def test_compiled_rejoin_curve_matches_numpy():
    """``LaneRejoin.curve`` (the lengths tried by ``astar_kernel.rejoin_curve``) against
    ``curve_reference``: the same length chosen (or none), the same samples to the bit."""
    from hylear_sumo.planning.rejoin import LaneRejoin
    from hylear_sumo.planning.settings import PlannerConfig

    rng = np.random.default_rng(12)
    route = Polyline(np.column_stack([np.linspace(0.0, 300.0, 61), np.zeros(61)]))
    rejoin = LaneRejoin(route, None, PlannerConfig(), 250.0)
    found = none = 0
    for _ in range(400):
        s0 = float(rng.uniform(0.0, 200.0))
        d0 = float(rng.choice([0.0, 0.03, rng.uniform(-4.0, 4.0)]))
        slope = float(rng.choice([0.0, rng.uniform(-1.5, 1.5)]))
        rejoin.end = None if rng.random() < 0.5 else s0 + float(rng.uniform(0.0, 30.0))
        if rng.random() < 0.3:
            s0, d0 = np.float64(s0), np.float64(d0)  # as the projection may give them
        for strict in (True, False):
            got, want = rejoin.curve(s0, d0, slope, strict), rejoin.curve_reference(s0, d0, slope, strict)
            if want is None:
                assert got is None
                none += 1
                continue
            found += 1
            for g, w in zip(got, want):
                assert g.dtype == w.dtype and g.shape == w.shape
                np.testing.assert_array_equal(g.view(np.uint64), w.view(np.uint64))
    assert found > 100 and none > 10


def test_compiled_poses_are_numpys():
    """``Polyline.poses`` (compiled, the segment headings computed once) against ``poses_reference``
    (numpy's searchsorted and arctan2 on the gathered unit vectors), and ``offset_points`` (the segments'
    sine and cosine computed once) against numpy's on the gathered headings: the same points and
    headings to the bit, inside, beyond both ends and on the vertices."""
    rng = np.random.default_rng(13)
    for trial in range(200):
        n = int(rng.integers(2, 60))
        pts = np.cumsum(rng.normal(0.0, 3.0, (n, 2)), axis=0)
        if trial % 4 == 0:
            pts[:, 1] = np.round(pts[:, 1])  # axis-parallel pieces: headings 0, ±pi/2, pi
        line = Polyline(pts)
        m = int(rng.integers(0, 300))
        s = np.concatenate([rng.uniform(-20.0, line.length + 20.0, m), line.cumulative, [-0.0, line.length]])
        rng.shuffle(s)
        got, want = line.poses(s), line.poses_reference(s)
        for g, w in zip(got, want):
            assert g.shape == w.shape and g.dtype == w.dtype
            np.testing.assert_array_equal(g.view(np.uint64), w.view(np.uint64))
        d = rng.choice([0.0, -0.0, rng.uniform(-4.0, 4.0)], len(s))  # the rejoin's lateral offsets
        got, want = line.offset_points(s, d), line.offset_points_reference(s, d)
        assert got.shape == want.shape
        np.testing.assert_array_equal(got.view(np.uint64), want.view(np.uint64))
    line = Polyline(np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 0.0]]))
    for s in (np.array([]), np.array([np.nan, 0.5]), np.arange(0.0, 4.0, 0.5)):
        for g, w in zip(line.poses(s), line.poses_reference(s)):
            np.testing.assert_array_equal(g, w)


def test_compiled_risk_field_is_numpys():
    """``risk.raw_risk`` (the samples, their curvature and the objects' nearest samples compiled) against
    ``raw_risk_reference`` on random paths (sharp turns: the headings' unwrapping), speeds and objects:
    the same value to the bit."""
    from hylear_sumo.planning import risk
    from hylear_sumo.planning.settings import PlannerConfig

    rng = np.random.default_rng(14)
    cfgs = (PlannerConfig(), PlannerConfig(drf_k_in=0.1, risk_sample_spacing=0.7))
    nonzero = 0
    for trial in range(300):
        n = int(rng.integers(2, 30))
        step = rng.normal(0.0, 3.0, (n, 2)) if trial % 2 else np.column_stack([np.full(n, 4.0), rng.normal(0, 1, n)])
        pts = np.cumsum(step, axis=0)
        line = Polyline(pts)
        k = int(rng.integers(0, 80))
        objects = np.column_stack(
            [
                rng.uniform(pts[:, 0].min() - 10, pts[:, 0].max() + 10, k),
                rng.uniform(pts[:, 1].min() - 10, pts[:, 1].max() + 10, k),
                rng.choice([0.2, 1.0, 3.0], k),
            ]
        )
        if trial % 5 == 0 and k:
            objects[: k // 2, :2] = line.points[rng.integers(0, len(line.points), k // 2)]  # on the samples
        s0 = float(rng.uniform(-5.0, line.length))
        speed = float(rng.choice([0.0, 1e-5, rng.uniform(0.0, 14.0)]))
        for cfg in cfgs:
            got, want = (
                risk.raw_risk(line, s0, speed, objects, cfg),
                risk.raw_risk_reference(line, s0, speed, objects, cfg),
            )
            assert type(got) is type(want) and np.float64(got).view(np.uint64) == np.float64(want).view(np.uint64)
            nonzero += want > 0.0
    assert nonzero > 120


def test_compiled_risk_objects_are_numpys(session, monkeypatch):
    """The planner's risk objects (the static ones near the ego by a kernel, the vehicles' samples
    broadcast) against the numpy reference, and every risk of the path source, on every call of two
    hybrid-path episodes (a crossing with a parked car, a car scene)."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.planning import planner, risk
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene

    seen = {"objects": 0, "vehicles": 0, "risk": 0}
    objects, raw = planner.HybridPlanner.risk_objects, risk.raw_risk

    def both_objects(self, observation, preds):
        got, want = objects(self, observation, preds), self.risk_objects_reference(observation, preds)
        assert got.shape == want.shape
        np.testing.assert_array_equal(got.view(np.uint64), want.view(np.uint64))
        seen["objects"] += 1
        seen["vehicles"] += bool(observation.actors.vehicles.any())
        return got

    def both_risk(path, s0, speed, objs, cfg=risk.DEFAULT):
        got, want = raw(path, s0, speed, objs, cfg), risk.raw_risk_reference(path, s0, speed, objs, cfg)
        assert np.float64(got).view(np.uint64) == np.float64(want).view(np.uint64)
        seen["risk"] += 1
        return got

    monkeypatch.setattr(planner.HybridPlanner, "risk_objects", both_objects)
    monkeypatch.setattr(risk, "raw_risk", both_risk)
    for scene in (Scene("07", ped_speed=1.5, trigger=25.0), Scene("11", car_speed_kmh=16.0)):
        run_episode(scene, make_agent("ttc", path="hybrid"), session)
    assert seen["objects"] > 100 and seen["vehicles"] > 50 and seen["risk"] > 100


def test_compiled_rejoin_scan_is_the_numpy_join(session, monkeypatch):
    """``LaneRejoin.join`` (the scan over the search samples compiled: heading, curve, points, cells)
    against ``join_reference`` on every rejoin of hybrid-path episodes (crossings, a parked car, moving
    cars): the same path to the bit and the same remembered curve end, from the same start state."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.planning.rejoin import LaneRejoin
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene

    seen = {"joins": 0, "free": 0, "again": 0}
    join = LaneRejoin.join

    def both(self, pts, cost, occupancy, speed, goal_s):
        end = self.end
        want = self.join_reference(pts, cost, occupancy, speed, goal_s)
        end_want, self.end = self.end, end
        got = join(self, pts, cost, occupancy, speed, goal_s)
        assert self.end == end_want and got.points.shape == want.points.shape
        np.testing.assert_array_equal(got.points.view(np.uint64), want.points.view(np.uint64))
        seen["joins"] += 1
        seen["free"] += self.end is not None
        seen["again"] += end is not None
        return got

    monkeypatch.setattr(LaneRejoin, "join", both)
    scenes = (
        Scene("07", ped_speed=1.5, trigger=25.0),
        Scene("11", car_speed_kmh=16.0),
        Scene("09", ped_speed=1.2, trigger=30.0),
    )
    for scene in scenes:
        run_episode(scene, make_agent("ttc", path="hybrid"), session)
    assert seen["joins"] > 30 and seen["free"] > 10 and seen["again"] > 5, seen
