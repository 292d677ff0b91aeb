"""The benchmark's perceived risk (benchmark.md section 6): the driver risk field along what the ego drove.

The same for every method, whatever its path source: at each decision row k of an episode (rows 0 to
T - 1 of the trace) the driver risk field of Kolekar et al. (the planner's, ``planning/risk.py``, with
its constants, object costs and normalisation) is laid along the path the ego actually drove from its
pose at row k on, over the look-ahead arc d_la = t_la * v_k (v_k its speed at row k, as the planner
sizes the field on its planned path), and scored against what there was at row k: the visible
pedestrians, the vehicles (footprints sampled 0.5 m apart) and the static cells (other road and
sidewalk 1 m apart; the ego's own lane costs nothing). Past the episode's last pose the path goes on
straight along the last heading. The episode's perceived risk is the mean of the normalised row risks.

What differs from the planner's own estimate (the paper's "risk of the planned trajectory", kept in
the trace as ``agent_risk``): the path is the executed one, not the plan of the moment, and the
objects carry no predicted pedestrian positions (those are the agent's beliefs, not the benchmark's):
both make the figure independent of the method, so methods without a risk-aware planner get one too.

Vectorised: the path samples of every row come from one call on the executed path; the objects of a
row are the vehicles' points and visible pedestrians of that row plus the static points in the row's
bounding box (found by a sorted-x search), and rows are scored in blocks of padded arrays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.planning import risk as riskmod
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.sim.world import Actors

#: Entries (rows x objects x path samples) of one padded block of rows scored together: bounds its
#: memory (8 bytes each, a few temporaries) while keeping numpy's per-call overhead small.
BLOCK_ELEMENTS = 1 << 18
_FAR = 1e12  # m: where padded path samples are put
#: Samples either side of an object's place along a straight row that the nearest-sample search looks at
#: first (:func:`nearest_samples`: exact whatever its value, which only sets how often it must look further).
NEAREST_WINDOW = 2
#: Relative and absolute (m^2) slack of that search's test that no other sample is as near: far above
#: rounding, so a tie or a near tie always goes to the plain search.
NEAREST_MARGIN = 1e-9
#: The constants of the benchmark's field: the planner's defaults, whatever a method's own settings.
FIELD = DEFAULT


def static_points(context, cfg: PlannerConfig = FIELD) -> np.ndarray:
    """(n, 3) x, y, cost of the static field objects of an episode (other road and sidewalk cells)."""
    from hylear_sumo.planning.costmap import static_layer

    spec = context.scenario.ego
    lanes = tuple(context.network.route_lanes(spec.edges, spec.lane_index))
    return static_layer(context.network, lanes, cfg).risk_points


def _grid_offsets() -> tuple[np.ndarray, np.ndarray]:
    fl = np.arange(-config.CAR_LENGTH / 2 + 0.25, config.CAR_LENGTH / 2, 0.5)
    fw = np.arange(-config.CAR_WIDTH / 2 + 0.25, config.CAR_WIDTH / 2, 0.5)
    gl, gw = (a.ravel() for a in np.meshgrid(fl, fw))
    return gl, gw


_GL, _GW = _grid_offsets()


def dynamic_objects(actors: Actors, cfg: PlannerConfig = FIELD) -> np.ndarray:
    """(n, 3) x, y, cost of the vehicles' sampled footprints and the visible pedestrians of one row.

    The planner's :func:`~hylear_sumo.planning.risk.dynamic_objects` without predictions, vectorised
    over vehicles (tests check the two agree).
    """
    m = np.flatnonzero(actors.vehicles)
    parts = []
    if m.size:
        c, s = np.cos(actors.heading[m])[:, None], np.sin(actors.heading[m])[:, None]
        gl = _GL[None, :] * (actors.length[m] / config.CAR_LENGTH)[:, None]
        gw = _GW[None, :] * (actors.width[m] / config.CAR_WIDTH)[:, None]
        x = actors.xy[m, 0][:, None] + gl * c - gw * s
        y = actors.xy[m, 1][:, None] + gl * s + gw * c
        parts.append(np.column_stack([x.ravel(), y.ravel(), np.full(x.size, cfg.risk_cost_vehicle)]))
    peds = np.flatnonzero(actors.pedestrians & actors.visible)
    if peds.size:
        parts.append(np.column_stack([actors.xy[peds], np.full(peds.size, cfg.risk_cost_pedestrian)]))
    return np.vstack(parts) if parts else np.zeros((0, 3))


def executed_path(xy: np.ndarray, heading: float, cfg: PlannerConfig = FIELD) -> tuple[Polyline, np.ndarray]:
    """The driven path (the poses, then straight on along ``heading`` for the longest look-ahead) and
    the arc length of each pose along it."""
    xy = np.asarray(xy, dtype=float)
    ext = cfg.t_la * config.SPEED_LIMIT + 2.0 * cfg.risk_sample_spacing
    end = xy[-1] + ext * np.array([math.cos(heading), math.sin(heading)])
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    return Polyline(np.vstack([xy, end])), arc


def row_risks(
    xy: np.ndarray,
    heading: np.ndarray,
    speed: np.ndarray,
    objects: Sequence[np.ndarray],
    static: np.ndarray | None,
    cfg: PlannerConfig = FIELD,
) -> np.ndarray:
    """Normalised field risk at every row: the field of row k along the path driven from pose k.

    ``xy`` (T, 2), ``heading`` (T,), ``speed`` (T,) are the ego's poses; ``objects[k]`` the dynamic
    objects (x, y, cost) of row k; ``static`` the static ones (x, y, cost), the same at every row.
    Each row's value equals ``planning.risk.path_risk(path, arc_k, speed_k, objects_k + static)``.
    """
    xy = np.asarray(xy, dtype=float)
    speed = np.asarray(speed, dtype=float)
    n_rows = len(xy)
    out = np.zeros(n_rows)
    if n_rows == 0:
        return out
    path, arc = executed_path(xy, float(heading[-1]), cfg)
    d_la = cfg.t_la * speed
    rows = np.flatnonzero(d_la >= 1e-3)
    if rows.size == 0:
        return out
    static = np.zeros((0, 3)) if static is None else np.asarray(static, dtype=float)
    static = static[np.argsort(static[:, 0], kind="stable")]
    smp = _samples(path, arc[rows], d_la[rows], cfg)
    # the objects of each row inside its box (the planner's filter), then rows of alike object counts
    # scored together in padded blocks of at most BLOCK_ELEMENTS row x object x sample entries
    chosen = _objects_in_boxes(smp.box, static, [objects[k] for k in rows])
    counts = np.array([len(c) for c in chosen])
    by_count = np.argsort(counts, kind="stable")
    sorted_counts = np.maximum(counts[by_count], 1) * smp.s.shape[1]
    raw = np.zeros(rows.size)
    start = 0
    while start < rows.size:  # ascending counts: a block's last row is its widest
        size = (np.arange(1, rows.size - start + 1) * sorted_counts[start:]) <= BLOCK_ELEMENTS
        stop = start + max(int(np.argmin(size)) if not size.all() else len(size), 1)
        block = by_count[start:stop]
        raw[block] = _score(smp, block, [chosen[i] for i in block], cfg)
        start = stop
    scale = cfg.risk_scale or riskmod.RISK_SCALE
    out[rows] = 1.0 - np.exp(-np.maximum(raw, 0.0) / scale)
    return out


def _objects_in_boxes(box: np.ndarray, static: np.ndarray, dynamic: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Each row's objects inside its box (x_lo, x_hi, y_lo, y_hi): the static ones (sorted by x) whose x
    lies in [x_lo, x_hi) by a sorted search, then the row's dynamic ones, each part in its order; all rows
    in a few calls rather than a few calls a row."""
    n_rows = len(box)
    lo, hi = np.searchsorted(static[:, 0], box[:, 0]), np.searchsorted(static[:, 0], box[:, 1])
    lengths = np.maximum(hi - lo, 0)
    row_of = np.repeat(np.arange(n_rows), lengths)
    first = np.cumsum(lengths) - lengths
    idx = np.arange(int(lengths.sum())) - np.repeat(first - lo, lengths)
    y = static[idx, 1]
    keep = (y >= box[row_of, 2]) & (y <= box[row_of, 3])  # x passes already: x_lo <= x < x_hi
    parts_xy, parts_row = [static[idx[keep]]], [row_of[keep]]
    n_dyn = np.array([len(d) for d in dynamic], dtype=np.intp)
    if n_dyn.sum():
        dyn = np.vstack([d for d in dynamic if len(d)])
        d_row = np.repeat(np.arange(n_rows), n_dyn)
        b = box[d_row]
        inside = (dyn[:, 0] >= b[:, 0]) & (dyn[:, 0] <= b[:, 1]) & (dyn[:, 1] >= b[:, 2]) & (dyn[:, 1] <= b[:, 3])
        parts_xy.append(dyn[inside])
        parts_row.append(d_row[inside])
    flat_row = np.concatenate(parts_row)
    order = np.argsort(flat_row, kind="stable")  # by row; in a row the static part first, each in its order
    flat = np.concatenate(parts_xy)[order]
    counts = np.bincount(flat_row, minlength=n_rows)
    return np.split(flat, np.cumsum(counts)[:-1])


@dataclass(frozen=True)
class _Samples:
    """The field's samples of each row, padded to the longest: arc from the row's pose, pose, steering."""

    d_la: np.ndarray  # (rows,)
    s: np.ndarray  # (rows, width) arc from the row's pose
    px: np.ndarray
    py: np.ndarray
    ph: np.ndarray
    delta: np.ndarray  # steering angle the path's curvature asks for (0 on padding)
    valid: np.ndarray  # bool, False on padding
    box: np.ndarray  # (rows, 4) x_lo, x_hi, y_lo, y_hi: the planner's object filter


def _samples(path: Polyline, s0: np.ndarray, d_la: np.ndarray, cfg: PlannerConfig) -> _Samples:
    """``planning.risk.raw_risk``'s path samples and filter box, for every row at once."""
    n_s = np.maximum(np.ceil(d_la / cfg.risk_sample_spacing).astype(int), 2)
    j = np.arange(int(n_s.max()))
    valid = j[None, :] < n_s[:, None]
    ds = d_la / n_s
    s = j[None, :] * ds[:, None]  # s_j = j d_la / n, j < n: a(d_la) = 0, the last adds nothing
    px, py, ph = (a.reshape(s.shape) for a in path.poses((s0[:, None] + s).ravel()))
    dh = np.diff(np.unwrap(ph, axis=1), axis=1)
    kappa = np.concatenate([dh, dh[:, -1:]], axis=1) / ds[:, None]
    rows = np.arange(len(s0))
    kappa[rows, n_s - 1] = kappa[rows, n_s - 2]  # the last sample takes the curvature before it
    delta = np.where(valid, np.arctan(config.WHEELBASE * kappa), 0.0)
    reach = 6.0 * (cfg.drf_c + (cfg.drf_m + cfg.drf_k_out * np.abs(delta).max(axis=1)) * d_la)
    big = np.where(valid, 0.0, np.inf)
    box = np.column_stack(
        [
            (px + big).min(axis=1) - reach,
            (px - big).max(axis=1) + reach,
            (py + big).min(axis=1) - reach,
            (py - big).max(axis=1) + reach,
        ]
    )
    return _Samples(d_la, s, px, py, ph, delta, valid, box)


def _score(smp: _Samples, block: np.ndarray, chosen: list[np.ndarray], cfg: PlannerConfig) -> np.ndarray:
    """Raw field risk of the rows ``block`` of ``smp`` against their objects (padded with cost 0)."""
    n_obj = max(len(c) for c in chosen)
    if n_obj == 0:
        return np.zeros(len(block))
    obj = np.zeros((len(block), n_obj, 3))
    for i, c in enumerate(chosen):
        obj[i, : len(c)] = c  # padding: cost 0, adds nothing
    px, py, ph, valid = smp.px[block], smp.py[block], smp.ph[block], smp.valid[block]
    ox, oy = obj[:, :, 0], obj[:, :, 1]
    fx = np.where(valid, px, _FAR)  # padded samples lie far away: never the nearest
    fy = np.where(valid, py, _FAR)
    near = nearest_samples(ox, oy, fx, fy, valid)  # (rows, objects): the nearest path sample of each object
    r_idx = np.arange(len(block))[:, None]
    dx, dy = ox - px[r_idx, near], oy - py[r_idx, near]
    l2 = dx * dx + dy * dy
    hj = ph[r_idx, near]
    cross = np.cos(hj) * dy - np.sin(hj) * dx
    dj = smp.delta[block][r_idx, near]
    outside = (cross * dj) < 0.0  # left of the path is positive; a left turn (delta > 0) has its outside right
    k = np.where(outside, cfg.drf_k_out, cfg.drf_k_in)
    sj = smp.s[block][r_idx, near]
    sigma = cfg.drf_c + (cfg.drf_m + k * np.abs(dj)) * sj
    a = cfg.drf_p * (sj - smp.d_la[block][:, None]) ** 2
    return np.sum(a * np.exp(-l2 / (2.0 * sigma * sigma)) * obj[:, :, 2], axis=1)


def _squared_distances(ox: np.ndarray, oy: np.ndarray, fx: np.ndarray, fy: np.ndarray) -> np.ndarray:
    """(ox - fx)^2 + (oy - fy)^2 for objects (m,) or (rows, objects) against samples (..., n), one per
    object or row: always these operations in this order, so every search below sees the same values."""
    d2 = ox[..., None] - fx
    d2 *= d2
    ty = oy[..., None] - fy
    ty *= ty
    d2 += ty
    return d2


def nearest_samples(ox: np.ndarray, oy: np.ndarray, fx: np.ndarray, fy: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Index of each object's nearest path sample (the first of equals): ``argmin`` of the squared
    distances to all samples, exactly, looking at a few samples where the row's path is straight enough.

    ``ox``/``oy`` (rows, objects); ``fx``/``fy`` (rows, n) the samples, a prefix of each row valid (the
    padding lies far away). In the frame of a row's chord (first to last sample: ``t`` along, ``w``
    across) a sample is at least ``sqrt((t_o - t_j)^2 + (|w_o| - e)^2)`` from the object, ``e`` the
    samples' largest ``|w|``. Where ``t`` grows along the row, the ``NEAREST_WINDOW`` samples either side
    of the object's ``t`` get their squared distances as before, and where that bound puts every other
    sample strictly further than their least (with ``NEAREST_MARGIN``), their argmin is the argmin; the
    other objects (bends, ties at the window's edge) are searched over every sample.
    """
    n_rows, n = fx.shape
    half = NEAREST_WINDOW
    if ox.shape[1] == 0 or n <= 2 * half + 3:
        return np.argmin(_squared_distances(ox, oy, fx[:, None, :], fy[:, None, :]), axis=2)
    rows = np.arange(n_rows)
    last = valid.sum(axis=1) - 1
    x0, y0 = fx[:, :1], fy[:, :1]
    ux, uy = fx[rows, last][:, None] - x0, fy[rows, last][:, None] - y0
    span = np.hypot(ux, uy)
    straight = (span[:, 0] > 0.0) & (last > 0)
    span = np.where(span > 0.0, span, 1.0)
    ux, uy = ux / span, uy / span
    t = np.where(valid, (fx - x0) * ux + (fy - y0) * uy, 0.0)
    e = np.where(valid, np.abs((fy - y0) * ux - (fx - x0) * uy), 0.0).max(axis=1)[:, None]
    straight &= ((np.diff(t, axis=1) > 0.0) | ~valid[:, 1:]).all(axis=1)
    to = (ox - x0) * ux + (oy - y0) * uy
    lat = np.maximum(np.abs((oy - y0) * ux - (ox - x0) * uy) - e, 0.0)
    spacing = t[rows, last][:, None] / np.maximum(last, 1)[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        guess = np.rint(to / np.where(spacing > 0.0, spacing, 1.0))
    centre = np.clip(guess, 0, last[:, None]).astype(np.intp)
    r3 = rows[:, None, None]
    idx = np.clip(centre[:, :, None] + np.arange(-half, half + 1), 0, last[:, None, None])
    d2 = _squared_distances(ox, oy, fx[r3, idx], fy[r3, idx])
    loc = np.argmin(d2, axis=2)[:, :, None]
    near = np.take_along_axis(idx, loc, axis=2)[:, :, 0]
    bound = np.take_along_axis(d2, loc, axis=2)[:, :, 0] * (1.0 + NEAREST_MARGIN) + NEAREST_MARGIN
    r2 = rows[:, None]
    left, right = centre - half - 1, centre + half + 1
    gap_left = to - t[r2, np.maximum(left, 0)]
    gap_right = t[r2, np.minimum(right, last[:, None])] - to
    clear = (left < 0) | ((gap_left > 0.0) & (gap_left * gap_left + lat * lat > bound))
    clear &= (right > last[:, None]) | ((gap_right > 0.0) & (gap_right * gap_right + lat * lat > bound))
    clear &= straight[:, None]
    rr, oo = np.nonzero(~clear)
    if rr.size:  # the plain search for the objects the window does not settle
        near[rr, oo] = np.argmin(_squared_distances(ox[rr, oo], oy[rr, oo], fx[rr], fy[rr]), axis=1)
    return near


def trace_risks(trace, cfg: PlannerConfig = FIELD) -> np.ndarray | None:
    """Normalised risk at every row of a :class:`~hylear_sumo.runner.episode.Trace`; None without the
    per-row actors or the static field objects (a trace made without its episode's context)."""
    if trace.static_risk is None or len(trace.actors) != len(trace.ego):
        return None
    ego = np.asarray(trace.ego, dtype=float)
    objects = [dynamic_objects(a, cfg) for a in trace.actors]
    return row_risks(ego[:, 0:2], ego[:, 2], ego[:, 3], objects, trace.static_risk, cfg)
