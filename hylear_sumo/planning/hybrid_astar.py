"""Anytime weighted hybrid A* on a cost map (methods.md 1.2).

States are continuous (x, y) with headings on a lattice of ``heading_bins``; closed-set bins are
``xy_bin`` metres and one heading bin. Forward primitives follow the kinematic bicycle model: each
turns the heading by a whole number of bins over an arc whose length grows with the ego's speed
(a steering angle of atan(wheelbase * turn / length)), so they can be tabulated once per (length,
heading bin): sample offsets every ``sample_spacing`` along the centre path, and the centres of
the front and rear discs that cover the footprint with it.

Cost of a primitive = arc length x mean cell cost at its samples + ``steer_change_cost`` per bin
of change from the previous primitive's turn + ``steer_cost`` per bin turned. Heuristic =
Euclidean distance to the local goal (admissible: every cell costs at least 1 per metre). The key
is the proper f = g + eps * h; eps follows ``epsilons`` (3 -> 1), each round a weighted A* bounded
by the best path so far (restarting weighted A*, ARA*-style), within one budget of node expansions
(deterministic; an optional wall-clock cap). The best path found is returned when the budget ends.
"""

from __future__ import annotations

import functools
import heapq
import math
import time
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.lazy import lazy_import
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig

astar_kernel = lazy_import("hylear_sumo.planning.astar_kernel")  # numba loads when a search first runs

#: Centres of the three discs (radius hypot(L/6, W/2)) that cover the ego footprint, along its axis.
BODY_OFFSET = config.EGO_LENGTH / 3.0


@dataclass(frozen=True)
class Primitive:
    turn: int  # heading change in bins
    samples: tuple[tuple[float, float], ...]  # centre offsets after the start, the last is the end
    body: tuple[tuple[float, float], ...]  # front and rear disc centres at the middle and the end
    end: tuple[float, float]
    length: float


@functools.lru_cache(maxsize=32)
def primitive_table(length: float, heading_bins: int, turns: tuple[int, ...], spacing: float) -> tuple:
    """``table[hb]`` = the primitives from heading bin ``hb``."""
    bin_w = 2.0 * math.pi / heading_bins
    n = max(int(math.ceil(length / spacing)), 1)
    table = []
    for hb in range(heading_bins):
        h0 = hb * bin_w
        prims = []
        for k in turns:
            dth = k * bin_w
            pts, heads = [], []
            for i in range(1, n + 1):
                t = length * i / n
                phi = dth * t / length
                if k == 0:
                    dx, dy = t * math.cos(h0), t * math.sin(h0)
                else:
                    r = length / dth
                    dx = r * (math.sin(h0 + phi) - math.sin(h0))
                    dy = r * (-math.cos(h0 + phi) + math.cos(h0))
                pts.append((dx, dy))
                heads.append(h0 + phi)
            body = []
            for j in (len(pts) // 2, len(pts) - 1):
                (dx, dy), h = pts[j], heads[j]
                body.append((dx + BODY_OFFSET * math.cos(h), dy + BODY_OFFSET * math.sin(h)))
                body.append((dx - BODY_OFFSET * math.cos(h), dy - BODY_OFFSET * math.sin(h)))
            prims.append(Primitive(k, tuple(pts), tuple(body), pts[-1], length))
        table.append(tuple(prims))
    return tuple(table)


@functools.lru_cache(maxsize=32)
def primitive_arrays(length: float, heading_bins: int, turns: tuple[int, ...], spacing: float) -> tuple:
    """:func:`primitive_table` as arrays for the compiled loop: samples (bins, prims, n, 2), body
    (bins, prims, 4, 2), ends (bins, prims, 2) and the turns (prims,)."""
    table = primitive_table(length, heading_bins, turns, spacing)
    samples = np.array([[p.samples for p in row] for row in table], dtype=np.float64)
    body = np.array([[p.body for p in row] for row in table], dtype=np.float64)
    ends = np.array([[p.end for p in row] for row in table], dtype=np.float64)
    return samples, body, ends, np.array([p.turn for p in table[0]], dtype=np.int64)


@dataclass(frozen=True)
class Goal:
    x: float
    y: float
    heading: float
    lateral_tolerance: float
    heading_tolerance: float
    #: The route's own goal: the path must cross the goal line within the tolerance. Otherwise (a local
    #: goal on the way) any end beyond the line within the tolerance of the lane's centre line counts:
    #: the path may pass the line aside (around an obstacle there) and rejoin the lane later.
    crossing: bool = False


@dataclass
class SearchResult:
    found: bool
    points: np.ndarray  # (n, 2) centre path from the start to the goal, sample_spacing apart
    cost: float
    expansions: int
    epsilon: float  # the weight of the round that found the returned path (inf when none)
    rounds: int


def search(
    cost: np.ndarray,
    shape: tuple[int, int],
    origin: tuple[float, float],
    resolution: float,
    start: tuple[float, float, float],
    goal: Goal,
    speed: float,
    cfg: PlannerConfig = DEFAULT,
    occupancy: tuple[np.ndarray, np.ndarray] | None = None,
    python_loop: bool = False,
) -> SearchResult:
    """Anytime weighted hybrid A* from ``start`` (x, y, heading) to the goal line on ``cost``.

    ``cost`` is the flat cost grid (inf impassable) of shape ``shape`` (ny, nx); ``occupancy`` the
    moving vehicles' (t_enter, t_exit) per cell (``CostMaps.add_moving``). Never raises for an
    unreachable goal: returns ``found=False``. The loop runs compiled (``astar_kernel``) unless a
    wall-clock cap is set or ``python_loop`` asks for the Python loop (the same search, step for step).
    """
    nbins = cfg.heading_bins
    bin_w = 2.0 * math.pi / nbins
    length = round(cfg.primitive_length(speed) * 2.0) / 2.0
    table = primitive_table(length, nbins, cfg.primitive_turns, cfg.sample_spacing)
    grid = memoryview(np.ascontiguousarray(cost, dtype=np.float64))
    ny, nx = shape
    ox, oy = origin
    inv = 1.0 / resolution
    inf = math.inf
    step_len = length / len(table[0][0].samples)
    w_change, w_steer = cfg.steer_change_cost, cfg.steer_cost
    gx, gy = goal.x, goal.y
    gux, guy = math.cos(goal.heading), math.sin(goal.heading)
    lat_tol, head_tol = goal.lateral_tolerance, goal.heading_tolerance
    xyb = 1.0 / cfg.xy_bin
    deadline = None if cfg.time_budget is None else time.perf_counter() + cfg.time_budget
    occ = occupancy is not None
    if occ:
        t_enter = memoryview(np.ascontiguousarray(occupancy[0]))
        t_exit = memoryview(np.ascontiguousarray(occupancy[1]))
        v_ref = max(speed, cfg.moving_v_min)
        inv_fast = 1.0 / (v_ref * cfg.moving_fast)
        inv_slow = 1.0 / (v_ref * cfg.moving_slow)
        tau = cfg.moving_time_margin
        ego_len = config.EGO_LENGTH
    sx, sy, sh = start
    past = not goal.crossing or (sx - gx) * gux + (sy - gy) * guy >= 0.0  # no crossing needed
    hb0 = int(round(sh / bin_w)) % nbins
    if deadline is None and not python_loop:
        samples, body, ends, turns = primitive_arrays(length, nbins, cfg.primitive_turns, cfg.sample_spacing)
        no_occ = np.zeros(1)
        best_node, best_cost, best_eps, expansions, rounds, *nodes = astar_kernel.search_loop(
            np.ascontiguousarray(cost, dtype=np.float64).reshape(-1),
            nx,
            ny,
            float(ox),
            float(oy),
            inv,
            samples,
            body,
            ends,
            turns,
            nbins,
            bin_w,
            float(length),
            step_len,
            float(w_change),
            float(w_steer),
            float(gx),
            float(gy),
            gux,
            guy,
            float(goal.heading),
            float(lat_tol),
            float(head_tol),
            bool(past),
            xyb,
            occ,
            np.ascontiguousarray(occupancy[0], dtype=np.float64).reshape(-1) if occ else no_occ,
            np.ascontiguousarray(occupancy[1], dtype=np.float64).reshape(-1) if occ else no_occ,
            inv_fast if occ else 0.0,
            inv_slow if occ else 0.0,
            float(tau) if occ else 0.0,
            float(ego_len) if occ else 0.0,
            float(sx),
            float(sy),
            hb0,
            np.asarray(cfg.epsilons, dtype=np.float64),
            int(cfg.max_expansions),
        )
        if best_node < 0:
            return SearchResult(False, np.array([[sx, sy]]), inf, expansions, inf, rounds)
        nxs, nys, nhb, npar, nturn = (a.tolist() for a in nodes)
        return SearchResult(
            True,
            _reconstruct(best_node, nxs, nys, nhb, npar, nturn, table, nbins),
            best_cost,
            expansions,
            best_eps,
            rounds,
        )

    # node arrays (shared by all rounds)
    nxs, nys, nhb, ngs, npar, nturn, ngoal, ndist = [sx], [sy], [hb0], [0.0], [-1], [0], [False], [0.0]
    best_cost, best_node, best_eps = inf, -1, inf
    expansions = 0
    rounds = 0
    for eps in cfg.epsilons:
        if expansions >= cfg.max_expansions:
            break
        rounds += 1
        h0 = math.hypot(gx - sx, gy - sy)
        open_list = [(eps * h0, 0.0, 0)]
        best_g: dict[tuple[int, int, int], float] = {(int(sx * xyb), int(sy * xyb), hb0): 0.0}
        closed: set[tuple[int, int, int]] = set()
        found_this_round = False
        while open_list:
            if expansions >= cfg.max_expansions:
                break
            if deadline is not None and (expansions & 31) == 0 and time.perf_counter() > deadline:
                expansions = cfg.max_expansions
                break
            _, g, idx = heapq.heappop(open_list)
            if ngoal[idx]:
                if g < best_cost:
                    best_cost, best_node, best_eps = g, idx, eps
                found_this_round = True
                break
            x, y, hb = nxs[idx], nys[idx], nhb[idx]
            key = (int(x * xyb), int(y * xyb), hb)
            if key in closed:
                continue
            closed.add(key)
            expansions += 1
            prev_turn = nturn[idx]
            dist0 = ndist[idx]
            for prim in table[hb]:
                c = 0.0
                ok = True
                d = dist0
                for dx, dy in prim.samples:
                    col = int((x + dx - ox) * inv)
                    row = int((y + dy - oy) * inv)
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
                for dx, dy in prim.body:
                    col = int((x + dx - ox) * inv)
                    row = int((y + dy - oy) * inv)
                    if col < 0 or row < 0 or col >= nx or row >= ny or grid[row * nx + col] == inf:
                        ok = False
                        break
                if not ok:
                    continue
                turn = prim.turn
                g2 = g + c * step_len + w_change * abs(turn - prev_turn) + w_steer * abs(turn)
                ex, ey = x + prim.end[0], y + prim.end[1]
                hb2 = (hb + turn) % nbins
                h2 = math.hypot(gx - ex, gy - ey)
                if g2 + h2 >= best_cost:
                    continue
                # the route's goal: this primitive crosses the goal line within the tolerance (a path that
                # passes the line off the lane and turns back to it later went past the goal aside)
                rx, ry = ex - gx, ey - gy
                a1 = rx * gux + ry * guy
                at_goal = False
                if a1 >= 0.0:
                    a0 = (x - gx) * gux + (y - gy) * guy
                    if past:  # a local goal, or the search starts beyond the line: any end near it
                        at_goal = abs(rx * guy - ry * gux) <= lat_tol
                    elif a0 < 0.0:
                        f = -a0 / (a1 - a0)
                        cx, cy = x - gx + f * (rx - x + gx), y - gy + f * (ry - y + gy)
                        at_goal = abs(cx * guy - cy * gux) <= lat_tol and abs(rx * guy - ry * gux) <= lat_tol
                if at_goal:
                    dh = (hb2 * bin_w - goal.heading + math.pi) % (2.0 * math.pi) - math.pi
                    at_goal = abs(dh) <= head_tol
                key2 = (int(ex * xyb), int(ey * xyb), hb2)
                if not at_goal:
                    if key2 in closed or best_g.get(key2, inf) <= g2:
                        continue
                    best_g[key2] = g2
                nxs.append(ex)
                nys.append(ey)
                nhb.append(hb2)
                ngs.append(g2)
                npar.append(idx)
                nturn.append(turn)
                ngoal.append(at_goal)
                ndist.append(dist0 + length)
                heapq.heappush(open_list, (g2 + (0.0 if at_goal else eps * h2), g2, len(nxs) - 1))
        if not found_this_round and best_node < 0 and not open_list:
            break  # the goal is unreachable: lower weights will not find it either
    if best_node < 0:
        return SearchResult(False, np.array([[sx, sy]]), inf, expansions, inf, rounds)
    return SearchResult(
        True, _reconstruct(best_node, nxs, nys, nhb, npar, nturn, table, nbins), best_cost, expansions, best_eps, rounds
    )


def _reconstruct(node, nxs, nys, nhb, npar, nturn, table, nbins) -> np.ndarray:
    chain = []
    while npar[node] >= 0:
        chain.append(node)
        node = npar[node]
    pts = [(nxs[node], nys[node])]
    for idx in reversed(chain):
        parent = npar[idx]
        px, py, hb = nxs[parent], nys[parent], nhb[parent]
        prim = next(p for p in table[hb] if p.turn == nturn[idx])
        pts.extend((px + dx, py + dy) for dx, dy in prim.samples)
    return np.array(pts)


def path_closed(
    points: np.ndarray,
    occupancy: tuple[np.ndarray, np.ndarray],
    shape: tuple[int, int],
    origin: tuple[float, float],
    resolution: float,
    speed: float,
    cfg: PlannerConfig = DEFAULT,
) -> bool:
    """True when a moving vehicle closes some sample of ``points`` (a centre path from the ego) by the
    search's space-time rule (the same arrival window at each sample's path distance)."""
    d = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    col = np.floor((points[:, 0] - origin[0]) / resolution).astype(np.int64)
    row = np.floor((points[:, 1] - origin[1]) / resolution).astype(np.int64)
    ny, nx = shape
    ok = (col >= 0) & (col < nx) & (row >= 0) & (row < ny)
    cell = np.where(ok, row * nx + col, 0)
    v_ref = max(speed, cfg.moving_v_min)
    te, tx = occupancy[0][cell], occupancy[1][cell]
    tau = cfg.moving_time_margin
    late = (d + config.EGO_LENGTH) / (v_ref * cfg.moving_slow) + tau
    early = d / (v_ref * cfg.moving_fast) - tau
    hit = (te <= late) & (tx >= early)
    return bool(np.any(ok & np.isfinite(te) & hit))
