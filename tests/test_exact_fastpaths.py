"""The env step's fast paths give the very bits of the numpy code they stand for (issue 20, item 3).

Each fast path is compared with the general code on random inputs and on the edge cases that tell
(signed zeros, points on a box's edge, ties between samples): byte for byte, not approximately.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from hylear_sumo import config, geometry, geometry_kernel
from hylear_sumo.metrics import perceived_risk as pr
from hylear_sumo.sim import safety


def _bits(a) -> tuple:
    a = np.asarray(a)
    return a.dtype.str, a.shape, a.tobytes()


@pytest.fixture
def numpy_only(monkeypatch):
    """Switches the plain-Python paths off: every call takes the numpy code."""

    def use_numpy(on: bool) -> None:
        monkeypatch.setattr(config, "SCALAR_PATH_MAX", -1 if on else 4)

    return use_numpy


def test_ray_box_entry_time_few_points_as_numpy(numpy_only):
    hl, hw = 2.6, 1.2
    cases = list(
        itertools.product(
            [0.0, -0.0, hl, -hl, 1.5, -4.0],
            [0.0, -0.0, hw, -hw, 5.0],
            [0.0, -0.0, 1.0, -2.5, 1e-300],
            [0.0, -0.0, -0.7],
        )
    )
    cases += [tuple(r) for r in np.random.default_rng(1).normal(0, 3, (400, 4))]
    for case in cases:
        args = [np.array([v]) for v in case]
        numpy_only(False)
        fast = geometry.ray_box_entry_time(*args, hl, hw)
        numpy_only(True)
        assert _bits(fast) == _bits(geometry.ray_box_entry_time(*args, hl, hw)), case


def test_pedestrian_checks_few_as_numpy(numpy_only):
    rng = np.random.default_rng(0)
    for i in range(1500):
        n = int(rng.integers(0, 5))
        x, y, h = rng.normal(0, 10), rng.normal(0, 3), 0.0 if i % 4 == 0 else rng.uniform(-np.pi, np.pi)
        speed = float(rng.choice([0.0, 0.05, 5.0, rng.uniform(0, 14)]))
        xy = np.column_stack([x + rng.normal(0, 3, n), y + rng.normal(0, 2, n)])
        if i % 3 == 0:  # on the grid of the footprint's and the near-miss box's edges
            xy, x, y = np.round(xy * 4) / 4, round(x * 4) / 4, round(y * 4) / 4
        vel = rng.normal(0, 1.5, (n, 2)) * (rng.random((n, 1)) > 0.3)
        numpy_only(False)
        fast = safety.pedestrian_checks(x, y, h, speed, xy, vel)
        numpy_only(True)
        ref = safety.pedestrian_checks(x, y, h, speed, xy, vel)
        for name in ("clearance", "hit", "ttc"):
            assert _bits(getattr(fast, name)) == _bits(getattr(ref, name)), (i, name)
        assert fast.near_miss == ref.near_miss


def test_scalar_heading_wrap_as_numpy():
    rng = np.random.default_rng(0)
    values = [*rng.normal(0, 4, 5000), *rng.uniform(-1e-3, 1e-3, 500), 0.0, -0.0, math.pi, -math.pi, 3 * math.pi]
    for v in values:
        assert _bits(np.float64(safety.wrap_angle(float(v)))) == _bits(np.float64(safety._wrap(v))), v


def test_nearest_samples_is_the_full_argmin():
    rng = np.random.default_rng(0)
    for trial in range(300):
        rows, objs, n = int(rng.integers(1, 12)), int(rng.integers(0, 40)), int(rng.integers(2, 75))
        bend = rng.choice([0.0, 0.001, 0.01, 0.3, 1.5])
        h = np.cumsum(rng.normal(0, bend, (rows, n)), axis=1) + rng.uniform(-3, 3, (rows, 1))
        ds = rng.uniform(0.2, 1.0, rows)[:, None]
        px, py = np.cumsum(np.cos(h) * ds, axis=1), np.cumsum(np.sin(h) * ds, axis=1)
        ox, oy = rng.normal(0, 30, (rows, objs)) + px[:, :1], rng.normal(0, 10, (rows, objs)) + py[:, :1]
        if trial % 3 == 0:  # ties: samples and objects on a half-metre grid
            px, py, ox, oy = (np.round(a * 2) / 2 for a in (px, py, ox, oy))
        if trial % 4 == 0 and objs:  # objects on samples
            j = rng.integers(0, n, (rows, objs))
            ox, oy = np.take_along_axis(px, j, 1), np.take_along_axis(py, j, 1)
        valid = np.arange(n)[None, :] < rng.integers(2, n + 1, rows)[:, None]
        fx, fy = np.where(valid, px, pr._FAR), np.where(valid, py, pr._FAR)
        full = np.argmin(pr._squared_distances(ox, oy, fx[:, None, :], fy[:, None, :]), axis=2)
        assert np.array_equal(pr.nearest_samples(ox, oy, fx, fy, valid), full), trial


def test_objects_in_boxes_as_the_row_loop():
    rng = np.random.default_rng(0)
    for _ in range(200):
        ns = int(rng.integers(0, 200))
        static = np.column_stack([np.round(rng.uniform(0, 50, ns)), np.round(rng.uniform(-10, 10, ns)), np.ones(ns)])
        static = static[np.argsort(static[:, 0], kind="stable")]
        rows = int(rng.integers(1, 20))
        x_lo, y_lo = np.round(rng.uniform(-5, 45, rows)), np.round(rng.uniform(-12, 5, rows))
        box = np.column_stack([x_lo, x_lo + rng.choice([0, 1, 5, 20], rows), y_lo, y_lo + rng.choice([0, 2, 10], rows)])
        dynamic = [
            np.column_stack([rng.uniform(-5, 50, m), rng.uniform(-10, 10, m), np.full(m, 0.5)])
            for m in rng.integers(0, 4, rows)
        ]
        got = pr._objects_in_boxes(box, static, dynamic)
        for (xl, xh, yl, yh), d, g in zip(box, dynamic, got):  # the loop the function replaced
            lo, hi = np.searchsorted(static[:, 0], (xl, xh))
            cand = np.vstack([static[lo:hi], d]) if len(d) else static[lo:hi]
            keep = (cand[:, 0] >= xl) & (cand[:, 0] <= xh) & (cand[:, 1] >= yl) & (cand[:, 1] <= yh)
            assert _bits(g) == _bits(cand[keep])


def test_compiled_within_is_the_hypot_test():
    rng = np.random.default_rng(0)
    cases = [(3.0, 4.0, 5.0), (30.0, 40.0, 50.0), (-30.0, 40.0, 50.0), (50.0, 0.0, 50.0), (0.0, -0.0, 0.0)]
    cases += [(30.0, 40.0, math.nextafter(50.0, 0.0)), (30.0, 40.0, math.nextafter(50.0, 99.0)), (1e-200, 1e-200, 0.0)]
    cases += [(math.nan, 1.0, 5.0), (math.inf, 0.0, 5.0)]
    for dx, dy in rng.normal(0, 30, (3000, 2)):
        r = math.hypot(dx, dy)
        cases += [(dx, dy, r), (dx, dy, math.nextafter(r, 0.0)), (dx, dy, math.nextafter(r, 1e9)), (dx, dy, 50.0)]
    for dx, dy, r in cases:
        got = geometry_kernel.within(float(dx), float(dy), float(r), config.SQUARED_DISTANCE_BAND)
        assert got == bool(np.hypot(dx, dy) <= r), (dx, dy, r)


def _visibility_scene(rng, i: int):
    from hylear_sumo.sim.world import Actors

    n_ped, n_veh = int(rng.integers(1, 5)), int(rng.integers(0, 5))
    x, y, h = rng.normal(0, 5), rng.normal(0, 2), 0.0 if i % 4 == 0 else rng.uniform(-np.pi, np.pi)
    ex, ey = safety.driver_eye(x, y, h)
    ped = np.column_stack([ex + rng.normal(8, 12, n_ped), ey + rng.normal(0, 6, n_ped)])
    if i % 5 == 0:  # a pedestrian at the visibility range, to the bit
        a = rng.uniform(-np.pi, np.pi)
        ped[0] = ex + config.VISIBILITY_RANGE * math.cos(a), ey + config.VISIBILITY_RANGE * math.sin(a)
    # vehicles between the eye and the pedestrians, some on their sight lines
    f = rng.uniform(0.2, 0.8, n_veh)[:, None]
    veh = np.array([ex, ey]) + f * (ped[rng.integers(0, n_ped, n_veh)] - np.array([ex, ey]))
    veh += rng.normal(0, 1.5, (n_veh, 2)) * (rng.random((n_veh, 1)) > 0.4)
    n = n_ped + n_veh
    kind = np.array([0] * n_ped + [1] * n_veh, dtype=np.int8)
    order = rng.permutation(n)
    length = np.concatenate([np.full(n_ped, 0.5), np.full(n_veh, config.CAR_LENGTH)])
    width = np.concatenate([np.full(n_ped, 0.5), np.full(n_veh, config.CAR_WIDTH)])
    actors = Actors(
        tuple(f"a{k}" for k in range(n)),
        tuple("pedestrian" if k == 0 else "vehicle" for k in kind[order]),
        kind[order],
        np.vstack([ped, veh])[order],
        rng.uniform(-np.pi, np.pi, n),
        np.zeros((n, 2)),
        length[order],
        width[order],
        np.ones(n, dtype=bool),
    )
    return x, y, h, actors


def test_pedestrian_visibility_few_as_numpy(numpy_only):
    rng = np.random.default_rng(0)
    hidden = 0
    for i in range(1500):
        x, y, h, actors = _visibility_scene(rng, i)
        numpy_only(False)
        fast = safety.pedestrian_visibility(x, y, h, actors)
        numpy_only(True)
        ref = safety.pedestrian_visibility(x, y, h, actors)
        assert _bits(fast) == _bits(ref), i
        hidden += int((~ref).sum())
    assert hidden > 100  # the scenes hide pedestrians: the exact test runs on the fast path too


def test_pedestrian_checks_of_actors_as_numpy(numpy_only):
    """The checks of a scene's pedestrians read from the actors' rows (no selection first) give the bits
    of the numpy code on the selected rows."""
    rng = np.random.default_rng(3)
    for i in range(800):
        x, y, h, actors = _visibility_scene(rng, i)
        actors.velocity[:] = rng.normal(0, 1.5, actors.velocity.shape) * (rng.random((len(actors), 1)) > 0.3)
        speed = float(rng.choice([0.0, 0.05, 5.0, rng.uniform(0, 14)]))
        numpy_only(False)
        fast = safety.actors_pedestrian_checks(x, y, h, speed, actors)
        numpy_only(True)
        peds = actors.pedestrians
        ref = safety.pedestrian_checks(x, y, h, speed, actors.xy[peds], actors.velocity[peds])
        for name in ("clearance", "hit", "ttc"):
            assert _bits(getattr(fast, name)) == _bits(getattr(ref, name)), (i, name)
        assert fast.near_miss == ref.near_miss


def test_lookup_cells_as_the_array_lookup():
    from hylear_sumo.sim.network import RoadMap

    rng = np.random.default_rng(0)
    road = RoadMap(rng.integers(0, 3, (40, 60)).astype(np.uint8), (-7.25, 3.5), 0.5)
    for i in range(500):
        pts = rng.uniform(-15, 40, (int(rng.integers(0, 70)), 2))
        if i % 3 == 0:  # on cell edges and the grid's borders
            pts = np.round(pts * 2) / 2 + np.array([0.25, 0.0])
        if i % 7 == 0 and len(pts):
            pts[0] = np.nan, 1.0
        offset = None if i % 2 else (float(rng.normal(0, 2)), float(rng.normal(0, 2)))
        moved = pts if offset is None else pts + offset
        with np.errstate(invalid="ignore"):  # NaN to int in the array code
            ref = road.lookup_points_reference(moved)
            assert _bits(ref) == _bits(road.lookup(moved[:, 0], moved[:, 1])), i
        assert _bits(road.lookup_points(pts, offset=offset)) == _bits(ref), i


def test_cts_prefilters_keep_every_contact():
    """The CTS session's pre-filters (Session._prefilters) leave out only what cannot touch the ego: every
    vehicle the full crash check finds is in the mask, and every swept contact has ``sweep`` set."""
    from hylear_sumo.sim.ego import EgoKinematics
    from hylear_sumo.sim.session import Session
    from hylear_sumo.sim.world import Actors

    rng = np.random.default_rng(0)
    session = Session.__new__(Session)  # no simulation: only the poses the pre-filters read
    crashes = sweeps = 0
    for i in range(3000):
        n = int(rng.integers(1, 5))
        x0, y0, h0 = rng.normal(0, 1), rng.normal(0, 1), rng.uniform(-np.pi, np.pi)
        step = rng.normal(0, 0.4, 3) * (i % 3 > 0)
        session.ego = EgoKinematics(x0 + step[0], y0 + step[1], h0 + 0.2 * step[2], 5.0)
        session._prev_pose = (x0, y0, h0)
        session.step_count = int(i % 5 > 0)
        kind = rng.integers(0, 2, n).astype(np.int8)
        xy = rng.normal(0, 4, (n, 2))
        heading = rng.uniform(-np.pi, np.pi, n)
        prev_xy = xy - rng.normal(0, 0.3, (n, 2))
        prev_heading = heading - rng.normal(0, 0.1, n)
        length = np.where(kind == 1, config.CAR_LENGTH, 0.5)
        width = np.where(kind == 1, config.CAR_WIDTH, 0.5)
        session._xy, session._prev_xy, session._heading, session._prev_heading = xy, prev_xy, heading, prev_heading
        session._kind, session._length, session._width = kind, length, width
        mask, sweep = session._prefilters()
        roles = tuple("pedestrian" if k == 0 else "vehicle" for k in kind)
        actors = Actors(
            tuple(f"a{k}" for k in range(n)),
            roles,
            kind,
            xy,
            heading,
            np.zeros((n, 2)),
            length,
            width,
            np.ones(n, dtype=bool),
        )
        e = session.ego
        hit = safety.crash_check(e.x, e.y, e.heading, actors, np.ones(4, dtype=np.uint8))
        if hit and kind[int(hit[1:])] == 1:
            crashes += 1
            assert mask[int(hit[1:])], i
            continue
        if session.step_count and not hit:
            swept = safety.swept_crash(session._prev_pose, (e.x, e.y, e.heading), actors, prev_xy, prev_heading)
            if swept:
                sweeps += 1
                assert sweep, i
    assert crashes > 50 and sweeps > 20
