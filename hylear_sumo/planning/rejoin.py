"""The lane rejoin (methods.md 1, docs/planner.md): a hybrid A* path joined back to the lane centre line.

At the first search sample (every ``rejoin_stride``) from which a cubic curve back to the lane is free
on the cost map, within the curvature and overshoot limits and not much dearer than the rest of the
search, the path leaves the search for the curve and the lane; else a curve from the search's end.
The rejoin remembers where its last free curve ended, so that a re-plan from a pose on that curve
gives the same curve.
"""

from __future__ import annotations

import math

import numpy as np

from hylear_sumo.geometry import Polyline
from hylear_sumo.lazy import lazy_import
from hylear_sumo.planning.hybrid_astar import BODY_OFFSET, path_closed
from hylear_sumo.planning.settings import PlannerConfig

astar_kernel = lazy_import("hylear_sumo.planning.astar_kernel")  # numba loads when a search first runs
geometry_kernel = lazy_import("hylear_sumo.geometry_kernel")


class LaneRejoin:
    """Joins search paths to the lane centre line (``route``) on one planner's raster ``layer``."""

    def __init__(self, route: Polyline, layer, cfg: PlannerConfig, goal_s: float) -> None:
        self.route = route
        self.layer = layer
        self.cfg = cfg
        self.goal_s = goal_s
        self.end: float | None = None  # route arc where the last free lane rejoin ended

    def curve(self, s0: float, d0: float, slope: float, strict: bool = True) -> tuple | None:
        """A curve back to the lane centre from lateral ``d0`` (m, right positive) and slope ``slope``
        (dd/ds) at route arc ``s0``: a cubic d(s) that ends on the centre line with zero slope, of the
        first length in ``rejoin_lengths`` within the curvature and overshoot limits (the last one when
        not ``strict``; None when none fits). Returns (s, d) sampled every ``sample_spacing``.

        A cubic (lateral and slope continuous): the rest of a cubic from a point on it is the same cubic,
        so a re-plan from the pose the ego has reached on it, to the same end, gives the same curve
        (a quintic with zero curvature at its start would start flat again at every re-plan and the ego
        would creep along beside the lane).

        The lengths are tried by a kernel (``astar_kernel.rejoin_curve``; :meth:`curve_reference` is the
        same in numpy)."""
        cfg = self.cfg
        lengths = self._lengths(s0)
        nums = np.array([max(int(round(length / cfg.sample_spacing)), 2) + 1 for length in lengths], dtype=np.intp)
        n, t, d = astar_kernel.rejoin_curve(
            float(d0),
            float(slope),
            np.array(lengths, dtype=float),
            nums,
            np.array([length**2 for length in lengths], dtype=float),
            float(cfg.rejoin_curvature),
            float(cfg.rejoin_overshoot),
            bool(strict),
        )
        if n < 0:
            return None
        return s0 + t * lengths[n], d

    def _lengths(self, s0: float) -> tuple:
        lengths = self.cfg.rejoin_lengths
        if self.end is not None and self.end - s0 >= lengths[0]:
            lengths = (self.end - s0, *lengths)  # the last plan's curve first: it stays the same cubic
        return lengths

    def curve_reference(self, s0: float, d0: float, slope: float, strict: bool = True) -> tuple | None:
        """:meth:`curve` in numpy."""
        cfg = self.cfg
        lengths = self._lengths(s0)
        for n, length in enumerate(lengths):
            t = np.linspace(0.0, 1.0, max(int(round(length / cfg.sample_spacing)), 2) + 1)
            t2, t3 = t * t, t * t * t
            m0 = slope * length
            d = d0 * (1.0 - 3.0 * t2 + 2.0 * t3) + m0 * (t - 2.0 * t2 + t3)
            dd = (d0 * (-6.0 + 12.0 * t) + m0 * (-4.0 + 6.0 * t)) / length**2
            # overshoot: past the centre, or further out than the start (a bulge)
            over = max(
                float(np.max(np.abs(d))) - abs(d0),
                float(np.max(-d * math.copysign(1.0, d0))) if abs(d0) > 0.05 else 0.0,
            )
            last = n == len(lengths) - 1
            if (np.max(np.abs(dd)) <= cfg.rejoin_curvature and over <= cfg.rejoin_overshoot) or (last and not strict):
                return s0 + t * length, d
        return None

    def _curve_points(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        return self.route.offset_points(s, d)

    def _curve_points_reference(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        return self.route.offset_points_reference(s, d)

    def _from(self, pts: np.ndarray, i: int, strict: bool = True, reference: bool = False) -> tuple | None:
        """The rejoin curve from the search sample ``i`` (its heading from the next sample)."""
        s_i, d_i = self.route.project(*pts[i])
        j = min(i + 1, len(pts) - 1)
        a, b = (pts[i], pts[j]) if j > i else (pts[i - 1], pts[i])
        _, _, rh = self.route.pose(s_i)
        dh = (math.atan2(b[1] - a[1], b[0] - a[0]) - rh + math.pi) % (2.0 * math.pi) - math.pi
        if abs(dh) > math.radians(60.0):
            return None
        return (self.curve_reference if reference else self.curve)(s_i, d_i, -math.tan(dh), strict)

    def join(self, pts: np.ndarray, cost: np.ndarray, occupancy, speed: float, goal_s: float) -> Polyline:
        """The search's path joined to the lane centre: at the first free rejoin (``rejoin_*``), else by a
        rejoin curve from the search's end; then the route to ``path_extension`` beyond the local goal.

        The scan over the search samples runs in a kernel (``astar_kernel.rejoin_scan``: the heading,
        the curve, its points and their cells), which stops at each sample that passes those checks for
        the rest here (the goal line, the body discs, the cost slack, space-time); the checks are pure, so
        their order does not change the sample chosen. The same path and ``end`` to the bit as
        :meth:`join_reference` (tests/test_kernels.py)."""
        cfg = self.cfg
        sp = cfg.sample_spacing
        layer = self.layer
        s_end, _ = self.route.project(*pts[-1])
        idx = layer.flat_index(pts[:, 0], pts[:, 1])
        c = np.where(idx >= 0, cost[np.maximum(idx, 0)], np.inf)
        cum = np.concatenate([[0.0], np.cumsum(c[1:] * sp)])  # the search's cost to each sample
        stride = max(int(round(cfg.rejoin_stride / sp)), 1)
        at_route_goal = goal_s >= self.goal_s
        starts = np.arange(0, len(pts) - 1, stride, dtype=np.intp)
        s_i, d_i, extra, extra_num, extra_sq = self._starts(pts, starts)
        base = self._base_lengths()
        route = self.route
        rp, ru, _, _ = route.kernel_arrays()
        rsin, rcos = route.segment_sin_cos()
        chosen = None
        k = 0
        while k < len(starts):
            k, s_c, d_c, new, cc = astar_kernel.rejoin_scan(
                k,
                pts,
                starts,
                s_i,
                d_i,
                extra,
                extra_num,
                extra_sq,
                rp,
                ru,
                route.cumulative,
                rsin,
                rcos,
                *base,
                float(cfg.rejoin_curvature),
                float(cfg.rejoin_overshoot),
                math.radians(60.0),
                float(s_end),
                float(goal_s),
                float(sp),
                float(layer.origin[0]),
                float(layer.origin[1]),
                float(layer.resolution),
                int(layer.shape[1]),
                int(layer.shape[0]),
                cost,
            )
            if k < 0:
                break
            i = int(starts[k])
            k += 1
            if at_route_goal and s_c[-1] > goal_s and abs(np.interp(goal_s, s_c, d_c)) > cfg.goal_lateral_tolerance:
                continue  # it would pass the route's goal aside: the search's goal line holds there
            s_cmp = max(float(s_c[-1]), s_end, goal_s)
            hd = np.arctan2(*np.gradient(new, axis=0).T[::-1])
            off = BODY_OFFSET * np.column_stack([np.cos(hd), np.sin(hd)])
            body = layer.flat_index(*np.vstack([new + off, new - off]).T)
            if np.any(body < 0) or not np.all(np.isfinite(cost[body])):
                continue
            rem_s = np.arange(s_end + sp, s_cmp + 1e-9, sp)
            rem_lane = self._curve_points(rem_s, np.zeros_like(rem_s))
            rc = layer.flat_index(rem_lane[:, 0], rem_lane[:, 1])
            remainder = cum[-1] - cum[i] + float(np.sum(np.where(rc >= 0, cost[np.maximum(rc, 0)], np.inf)) * sp)
            if float(np.sum(cc[1:]) * sp) > cfg.rejoin_slack * remainder:
                continue
            cand = np.vstack([pts[: i + 1], new[1:]])
            if occupancy is not None and path_closed(
                cand, occupancy, layer.shape, layer.origin, layer.resolution, speed, cfg
            ):
                continue
            chosen = (cand, s_cmp)
            self.end = float(s_c[-1])
            break
        if chosen is None:
            self.end = None
        if chosen is None:  # from the search's end (past the goal line), as the appended route always was
            s_c, d_c = self._from(pts, len(pts) - 1, strict=False) or (np.array([s_end]), np.array([0.0]))
            cand = np.vstack([pts, self._curve_points(s_c, d_c)[1:]])
            chosen = (cand, float(s_c[-1]))
        cand, s_last = chosen
        tail = self.route.sub(s_last + sp, max(goal_s, s_last) + cfg.path_extension).points
        return Polyline(np.vstack([cand, tail]))

    def _starts(self, pts: np.ndarray, starts: np.ndarray) -> tuple:
        """Per rejoin sample: the route arc and lateral (``project``, by a kernel), and where the last
        plan's curve comes first (:meth:`_lengths`) its length, samples and square as :meth:`curve` makes
        them (Python's ``**``: the C library's ``pow``, which differs from ``x * x`` in the last bit now
        and then); NaN, 0 and NaN where not."""
        sp = self.cfg.sample_spacing
        p, u, seg_len, _ = self.route.kernel_arrays()
        s_i, d_i = geometry_kernel.project_rows(p, u, seg_len, self.route.cumulative, pts, starts)
        n = len(starts)
        extra, extra_num, extra_sq = np.full(n, np.nan), np.zeros(n, dtype=np.intp), np.full(n, np.nan)
        if self.end is not None:
            length = self.end - s_i
            use = length >= self.cfg.rejoin_lengths[0]
            extra[use] = length[use]
            extra_num[use] = np.maximum(np.round(length[use] / sp).astype(np.intp), 2) + 1  # round half to even
            extra_sq[use] = [v**2 for v in length[use].tolist()]
        return s_i, d_i, extra, extra_num, extra_sq

    def _base_lengths(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``rejoin_lengths`` as :meth:`curve` passes them to the kernel: lengths, samples, squares."""
        if not hasattr(self, "_base"):
            lengths = self.cfg.rejoin_lengths
            sp = self.cfg.sample_spacing
            self._base = (
                np.array(lengths, dtype=float),
                np.array([max(int(round(length / sp)), 2) + 1 for length in lengths], dtype=np.intp),
                np.array([length**2 for length in lengths], dtype=float),
            )
        return self._base

    def join_reference(self, pts: np.ndarray, cost: np.ndarray, occupancy, speed: float, goal_s: float) -> Polyline:
        """:meth:`join` in numpy, sample after sample (:meth:`_from` and :meth:`curve_reference`)."""
        cfg = self.cfg
        sp = cfg.sample_spacing
        layer = self.layer
        s_end, _ = self.route.project(*pts[-1])
        idx = layer.flat_index(pts[:, 0], pts[:, 1])
        c = np.where(idx >= 0, cost[np.maximum(idx, 0)], np.inf)
        cum = np.concatenate([[0.0], np.cumsum(c[1:] * sp)])  # the search's cost to each sample
        stride = max(int(round(cfg.rejoin_stride / sp)), 1)
        at_route_goal = goal_s >= self.goal_s
        chosen = None
        for i in range(0, len(pts) - 1, stride):
            curve = self._from(pts, i, reference=True)
            if curve is None:
                continue
            s_c, d_c = curve
            if at_route_goal and s_c[-1] > goal_s and abs(np.interp(goal_s, s_c, d_c)) > cfg.goal_lateral_tolerance:
                continue  # it would pass the route's goal aside: the search's goal line holds there
            s_cmp = max(float(s_c[-1]), s_end, goal_s)
            lane_s = np.arange(float(s_c[-1]) + sp, s_cmp + 1e-9, sp)
            new = np.vstack(
                [self._curve_points_reference(s_c, d_c), self._curve_points_reference(lane_s, np.zeros_like(lane_s))]
            )
            cell = layer.flat_index(new[:, 0], new[:, 1])
            if np.any(cell < 0):
                continue
            cc = cost[cell]
            if not np.all(np.isfinite(cc)):
                continue
            hd = np.arctan2(*np.gradient(new, axis=0).T[::-1])
            off = BODY_OFFSET * np.column_stack([np.cos(hd), np.sin(hd)])
            body = layer.flat_index(*np.vstack([new + off, new - off]).T)
            if np.any(body < 0) or not np.all(np.isfinite(cost[body])):
                continue
            rem_s = np.arange(s_end + sp, s_cmp + 1e-9, sp)
            rem_lane = self._curve_points_reference(rem_s, np.zeros_like(rem_s))
            rc = layer.flat_index(rem_lane[:, 0], rem_lane[:, 1])
            remainder = cum[-1] - cum[i] + float(np.sum(np.where(rc >= 0, cost[np.maximum(rc, 0)], np.inf)) * sp)
            if float(np.sum(cc[1:]) * sp) > cfg.rejoin_slack * remainder:
                continue
            cand = np.vstack([pts[: i + 1], new[1:]])
            if occupancy is not None and path_closed(
                cand, occupancy, layer.shape, layer.origin, layer.resolution, speed, cfg
            ):
                continue
            chosen = (cand, s_cmp)
            self.end = float(s_c[-1])
            break
        if chosen is None:
            self.end = None
        if chosen is None:  # from the search's end (past the goal line), as the appended route always was
            s_c, d_c = self._from(pts, len(pts) - 1, strict=False, reference=True) or (
                np.array([s_end]),
                np.array([0.0]),
            )
            cand = np.vstack([pts, self._curve_points_reference(s_c, d_c)[1:]])
            chosen = (cand, float(s_c[-1]))
        cand, s_last = chosen
        tail = self.route.sub(s_last + sp, max(goal_s, s_last) + cfg.path_extension).points
        return Polyline(np.vstack([cand, tail]))
