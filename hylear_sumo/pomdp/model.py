"""The POMDP of the speed planner (methods.md section 2), vectorised over scenarios.

A *state row* is one scenario's state: the ego's arc length ``s`` along the selected path and its
speed ``v``, the previous speed action, and for each tracked pedestrian its position, its intended
walking direction and speed (the hidden intention of the particle it was drawn from). Rows live in
:class:`Rows` (structure of arrays); :meth:`SpeedModel.step` advances any number of rows one model
step of ``dt`` (0.25 s: each action is held for 5 environment steps of 0.05 s) in one pass of numpy.

- Transition: the ego exactly, with probability ``action_failure`` that the action has no effect
  (speed held); each pedestrian walks its intended direction plus Gaussian heading noise (σ 0.19 rad);
  vehicles are known-velocity obstacles (constant velocity from the observation, the same in every
  scenario). Collisions are checked at the middle and the end of each step.
- Observation: the ego exactly (its speed), pedestrian positions discretised to ``obs_resolution``.
- Reward: the environment's (benchmark.md section 7), from the same constants
  (``observation.reward.REWARD``), per environment step times the 5 steps a model step holds: crash
  −(v/13.89 + 0.1), terminal; goal +1, terminal; −0.0012·(d_goal/L)^0.8 slowness; −0.001 for braking
  at standstill or accelerating at the limit; −0.00005 once per model step for switching away from
  accelerate or brake. Where it differs, it must: ``v`` of a crash is the speed at the half or full
  model step whose collision check fires (the env takes the speed before the 0.05 s step of the
  crash); the sidewalk term is left out (the path source chose the path, the speed planner cannot
  change it); standstill and the limit are judged to 1e-6 m/s (the model's speeds are exact).

The random numbers of every scenario (heading noise, action failure) are drawn once per decision, so
a scenario is a determinised future, as DESPOT requires.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE, MAINTAIN, N_ACTIONS  # noqa: F401 - N_ACTIONS kept here for old imports
from hylear_sumo.geometry import Polyline
from hylear_sumo.lazy import lazy_import
from hylear_sumo.observation.reward import REWARD
from hylear_sumo.pomdp.params import ModelParams  # noqa: F401 - defined numpy-free there, imported from here too
from hylear_sumo.sim.ego import braking_distance

kernels = lazy_import("hylear_sumo.pomdp.kernels")  # numba (and scipy) load when a search first runs

_ACC = np.array(config.ACTION_ACCELERATIONS, dtype=float)

#: m the fast path's vehicle check (``clear_ahead``) adds to the model's own vehicle margin.
CLEAR_AHEAD_SLACK = 1.0


def unique_pairs(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(np.stack([a, b], 1), axis=0, return_inverse=True)``, the same groups in the same
    (lexicographic) order, by one lexsort: several times faster than unique's row view on the search's
    hot path (docs/benchmarks.md, issue 12)."""
    order = np.lexsort((b, a))
    sa, sb = a[order], b[order]
    new = np.ones(len(a), dtype=bool)
    new[1:] = (sa[1:] != sa[:-1]) | (sb[1:] != sb[:-1])
    inverse = np.empty(len(a), dtype=np.intp)
    inverse[order] = np.cumsum(new) - 1
    return np.stack([sa[new], sb[new]], axis=1), inverse


def crash_reward(speed):
    """−(v/13.89 + 0.1): the environment's terminal crash reward."""
    return -(np.asarray(speed) / REWARD.crash_speed_scale + REWARD.crash_offset)


@dataclass
class Rows:
    """State rows (structure of arrays): the ego's part of each scenario's state.

    The pedestrians' part does not depend on the ego's actions, so it lives in the model's tables,
    indexed by the row's scenario ``idx`` and the node's depth.
    """

    idx: np.ndarray  # (n,) int scenario index
    s: np.ndarray  # (n,) ego arc length along the path
    v: np.ndarray  # (n,) ego speed
    prev: np.ndarray  # (n,) int previous action

    def __len__(self) -> int:
        return len(self.s)

    def take(self, sel) -> Rows:
        return Rows(self.idx[sel], self.s[sel], self.v[sel], self.prev[sel])

    def tile(self, reps: int) -> Rows:
        """The rows repeated ``reps`` times, block after block."""
        return Rows(np.tile(self.idx, reps), np.tile(self.s, reps), np.tile(self.v, reps), np.tile(self.prev, reps))


@dataclass(frozen=True)
class StepResult:
    rows: Rows
    reward: np.ndarray  # (n,)
    terminal: np.ndarray  # (n,) bool: crashed or at the goal
    crash: np.ndarray  # (n,) bool


class SpeedModel:
    """The POMDP for one decision: the path, the vehicles' predictions, the scenarios' random numbers
    and, once :meth:`set_pedestrians` has run, every scenario's pedestrian trajectories.

    ``d_goal`` is the remaining distance to the route's goal at ``s0``; the ego reaches the goal when
    it has driven ``d_goal - GOAL_TOLERANCE`` along the path. Times are indexed in half model steps:
    ``j = 2·depth`` is the start of the step taken at ``depth``.
    """

    def __init__(
        self,
        params: ModelParams,
        path: Polyline,
        s0: float,
        d_goal: float,
        route_length: float,
        vehicles: np.ndarray | None = None,  # (m, 7) x, y, heading, vx, vy, length, width
        n_scenarios: int = 1,
        rng: np.random.Generator | None = None,
        speed_band: tuple[float, float] | None = None,
        curve_speed=None,
    ) -> None:
        """``speed_band`` (lo, hi): the scenario's forced band; ``curve_speed``: a function from path
        arc length to the governor's turn speed (None: no turn governor)."""
        self.p = params
        self.path = path
        self.s0 = float(s0)
        self.d_goal = float(d_goal)
        self.route_length = max(float(route_length), 1.0)
        self.gamma = params.discount
        self.n_scenarios = n_scenarios
        self.rng = rng if rng is not None else np.random.default_rng(0)
        d = params.depth
        self.n_half = 2 * d + 3
        self.fail_u = self.rng.random((d + 1, n_scenarios))
        # the path sampled finely: the ego's pose is a table look-up
        self._res = 0.2
        reach = config.SPEED_LIMIT * params.dt * (d + 2) + 10.0
        self._s_lo = self.s0 - 5.0
        grid = np.arange(self._s_lo, self.s0 + reach, self._res)
        gx, gy, gh = path.poses(grid)
        self._gx, self._gy = gx, gy
        self._gc, self._gs = np.cos(gh), np.sin(gh)
        self._gmax = len(grid) - 1
        lo, hi = speed_band if speed_band is not None else (0.0, config.SPEED_LIMIT)
        self.v_lo, self.v_hi = float(lo), float(min(hi, config.SPEED_LIMIT))
        self._gcap = None
        if curve_speed is not None or self.v_hi < config.SPEED_LIMIT:
            cap = np.full(len(grid), self.v_hi)
            if curve_speed is not None:
                cap = np.minimum(cap, np.asarray(curve_speed(grid), dtype=float))
            self._gcap = np.maximum(cap, self.v_lo)
        # vehicles at every half step: (n_half, m)
        veh = np.zeros((0, 7)) if vehicles is None else np.asarray(vehicles, dtype=float).reshape(-1, 7)
        t = np.arange(self.n_half) * (params.dt / 2.0)
        self.n_veh = len(veh)
        self._vx = veh[None, :, 0] + veh[None, :, 3] * t[:, None]
        self._vy = veh[None, :, 1] + veh[None, :, 4] * t[:, None]
        self._vc, self._vs = np.cos(veh[:, 2]), np.sin(veh[:, 2])
        self._vhl, self._vhw = veh[:, 5] / 2.0, veh[:, 6] / 2.0
        self._vvx, self._vvy = veh[:, 3], veh[:, 4]
        self._half_l = config.EGO_LENGTH / 2.0
        self._half_w = config.EGO_WIDTH / 2.0
        self._ped_rx = self._half_l + config.PEDESTRIAN_RADIUS + params.ped_margin_front
        self._ped_ry = self._half_w + config.PEDESTRIAN_RADIUS + params.ped_margin
        self.set_pedestrians(
            np.zeros((n_scenarios, 0)),
            np.zeros((n_scenarios, 0)),
            np.zeros((n_scenarios, 0)),
            np.zeros((n_scenarios, 0)),
        )

    def set_pedestrians(self, x0, y0, direction, speed) -> None:
        """Every scenario's pedestrians (K, P): start, intended direction and speed. Their trajectories
        (with the scenario's heading noise) are tabulated at every half step: (n_half, K, P)."""
        x0, y0 = np.asarray(x0, dtype=float), np.asarray(y0, dtype=float)
        k, n_p = x0.shape
        self.n_peds = n_p
        self.pdir, self.pspeed = np.asarray(direction, dtype=float), np.asarray(speed, dtype=float)
        d, dt = self.p.depth, self.p.dt
        eps = self.rng.standard_normal((d + 1, k, n_p))
        ang = self.pdir[None] + self.p.heading_noise * eps
        ux = np.cos(ang) * self.pspeed[None] * (dt / 2.0)  # per half step, the same over a model step
        uy = np.sin(ang) * self.pspeed[None] * (dt / 2.0)
        step_x = np.repeat(ux, 2, axis=0)[: self.n_half - 1]
        step_y = np.repeat(uy, 2, axis=0)[: self.n_half - 1]
        self.PX = np.concatenate([x0[None], x0[None] + np.cumsum(step_x, axis=0)], axis=0)
        self.PY = np.concatenate([y0[None], y0[None] + np.cumsum(step_y, axis=0)], axis=0)
        self.PVX = np.cos(self.pdir) * self.pspeed  # intended velocity (K, P)
        self.PVY = np.sin(self.pdir) * self.pspeed
        self._kernel_model = None

    @property
    def kernel_model(self) -> kernels.KernelModel:
        """This model's tables for the compiled step and profiles (built once per set of pedestrians)."""
        if self._kernel_model is None:
            p = self.p
            has_cap = self._gcap is not None
            self._kernel_model = kernels.KernelModel(
                fail_u=self.fail_u,
                action_failure=float(p.action_failure),
                acc_table=_ACC,
                gx=self._gx,
                gy=self._gy,
                gc=self._gc,
                gs=self._gs,
                gcap=self._gcap if has_cap else np.zeros(1),
                s_lo=float(self._s_lo),
                inv_res=1.0 / self._res,
                gmax=int(self._gmax),
                has_cap=has_cap,
                v_lo=self.v_lo,
                v_hi=self.v_hi,
                curve_tolerance=float(p.curve_tolerance),
                brake_accel=float(config.BRAKE_ACCEL),
                accelerate_accel=float(config.ACCELERATE_ACCEL),
                speed_limit=float(config.SPEED_LIMIT),
                dt=float(p.dt),
                px=np.ascontiguousarray(self.PX),
                py=np.ascontiguousarray(self.PY),
                ped_rx=float(self._ped_rx),
                ped_ry=float(self._ped_ry),
                vx=np.ascontiguousarray(self._vx),
                vy=np.ascontiguousarray(self._vy),
                vc=self._vc,
                vs=self._vs,
                vhl=self._vhl,
                vhw=self._vhw,
                veh_grow_x=float(self._half_l + p.veh_margin + 0.0),
                veh_grow_y=float(self._half_w + p.veh_margin + 0.0),
                d_goal=self.d_goal,
                s0=self.s0,
                inv_route_length=1.0 / self.route_length,
                goal_tolerance=float(config.GOAL_TOLERANCE),
                progress_coef=float(-REWARD.progress_scale * p.env_steps),
                progress_exponent=float(REWARD.progress_exponent),
                pointless_coef=float(REWARD.pointless_action * p.env_steps),
                switch_cost=float(REWARD.switch),
                crash_scale=float(REWARD.crash_speed_scale),
                crash_offset=float(REWARD.crash_offset),
                goal_reward=float(REWARD.goal),
                gamma=float(self.gamma),
                brake=int(BRAKE),
                accelerate=int(ACCELERATE),
                maintain=int(MAINTAIN),
            )
        return self._kernel_model

    # --- geometry ------------------------------------------------------------------------------------
    def ego_pose(self, s: np.ndarray):
        """(x, y, cos h, sin h) of the ego footprint centre at arc lengths ``s`` (table look-up)."""
        i = ((s - self._s_lo) * (1.0 / self._res) + 0.5).astype(np.intp)
        np.clip(i, 0, self._gmax, out=i)
        return self._gx[i], self._gy[i], self._gc[i], self._gs[i]

    def collides(self, s: np.ndarray, idx: np.ndarray, j) -> np.ndarray:
        """Whether the ego at arc ``s`` meets a pedestrian or a vehicle at half step ``j``.

        ``s``, ``idx`` and ``j`` broadcast together (any shape); ``j`` may be a scalar or an array."""
        ex, ey, c, sn = self.ego_pose(s)
        hit = np.zeros(np.shape(ex), dtype=bool)
        if self.n_peds:
            hit |= self._ped_hits(ex, ey, c, sn, idx, j)
        if self.n_veh:
            hit |= self._veh_hits(ex, ey, c, sn, j)
        return hit

    def _ped_hits(self, ex, ey, c, sn, idx, j) -> np.ndarray:
        """The pedestrian collision box: whether a scenario's pedestrian disc (rows ``idx``, half step
        ``j``) meets the ego's footprint at (``ex``, ``ey``) heading (``c``, ``sn``), grown by the margins."""
        dx = self.PX[j, idx] - ex[..., None]
        dy = self.PY[j, idx] - ey[..., None]
        c1, s1 = c[..., None], sn[..., None]
        fx = dx * c1 + dy * s1
        fy = dy * c1 - dx * s1
        return ((np.abs(fx) <= self._ped_rx) & (np.abs(fy) <= self._ped_ry)).any(axis=-1)

    def _veh_hits(self, ex, ey, c, sn, j, slack: float = 0.0) -> np.ndarray:
        """The vehicle collision box: whether a vehicle's box at half step ``j`` meets the ego's footprint
        (both oriented; the ego's grown by ``veh_margin`` plus ``slack``), by the projected extents."""
        dx = self._vx[j] - ex[..., None]
        dy = self._vy[j] - ey[..., None]
        c1, s1 = c[..., None], sn[..., None]
        fx = dx * c1 + dy * s1
        fy = dy * c1 - dx * s1
        cd = np.abs(self._vc * c1 + self._vs * s1)  # |cos Δh|
        sd = np.abs(self._vs * c1 - self._vc * s1)  # |sin Δh|
        ext_x = cd * self._vhl + sd * self._vhw + (self._half_l + self.p.veh_margin + slack)
        ext_y = sd * self._vhl + cd * self._vhw + (self._half_w + self.p.veh_margin + slack)
        return ((np.abs(fx) <= ext_x) & (np.abs(fy) <= ext_y)).any(axis=-1)

    # --- dynamics ------------------------------------------------------------------------------------
    @staticmethod
    def advance(v, acc, t, vmin=0.0, vmax=config.SPEED_LIMIT):
        """Distance and speed after ``t`` s at ``acc`` from ``v``: accelerating stops at ``vmax``,
        braking at ``vmin`` (a speed already beyond the bound the action moves toward is held)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            tc = np.where(acc > 0, (vmax - v) / acc, np.where(acc < 0, (v - vmin) / -acc, np.inf))
        t1 = np.maximum(np.minimum(t, tc), 0.0)
        v_end = v + acc * t1
        return v * t1 + 0.5 * acc * t1 * t1 + v_end * (t - t1), v_end

    def speed_cap(self, s):
        """The governor's speed at arc ``s`` (the turn speed, the scenario's upper band, the limit)."""
        if self._gcap is None:
            return np.full(np.shape(s), self.v_hi)
        i = ((s - self._s_lo) * (1.0 / self._res) + 0.5).astype(np.intp)
        np.clip(i, 0, self._gmax, out=i)
        return self._gcap[i]

    def executed(self, v, s, acc):
        """The accelerations the ego executes for ``acc`` at speed ``v`` and arc ``s``, and the speed
        bounds (vmin, vmax) of the step: below the scenario's band it accelerates, above the
        governor's cap it brakes (benchmark.md section 3's speed band; the agent's turn governor)."""
        cap = self.speed_cap(s)
        acc = np.where(v > cap + self.p.curve_tolerance, config.BRAKE_ACCEL, acc)
        acc = np.where(v < self.v_lo - 1e-9, config.ACCELERATE_ACCEL, acc)
        vmin = np.minimum(v, self.v_lo)
        vmax = np.maximum(np.minimum(cap, config.SPEED_LIMIT), np.where(acc > 0, 0.0, v))
        return acc, vmin, vmax

    def step_costs(self, s_end, v, actions, prev):
        """The small per-step costs of the environment's reward, for one model step."""
        n_env = self.p.env_steps
        remaining = self.d_goal - (s_end - self.s0)
        frac = np.maximum(remaining, 0.0) * (1.0 / self.route_length)
        r = -REWARD.progress_scale * n_env * frac**REWARD.progress_exponent
        useless = ((actions == BRAKE) & (v <= 1e-6)) | ((actions == ACCELERATE) & (v >= config.SPEED_LIMIT - 1e-6))
        r -= REWARD.pointless_action * n_env * useless
        r -= REWARD.switch * ((actions != prev) & (prev != MAINTAIN))
        return r, remaining

    def step(self, rows: Rows, actions: np.ndarray, depth: int) -> StepResult:
        """Advance ``rows`` one model step with ``actions`` from tree depth ``depth`` (the compiled
        kernel; :meth:`step_reference` is the same in numpy)."""
        actions = np.asarray(actions, dtype=np.intp)
        s, v, r, terminal, crash = kernels.model_step(
            self.kernel_model, rows.idx, rows.s, rows.v, rows.prev, actions, int(depth)
        )
        return StepResult(Rows(rows.idx, s, v, actions), r, terminal, crash)

    def step_reference(self, rows: Rows, actions: np.ndarray, depth: int) -> StepResult:
        """:meth:`step` in numpy: the readable definition that the kernel must match bit for bit."""
        p = self.p
        actions = np.asarray(actions, dtype=np.intp)
        acc = _ACC[actions]
        acc = np.where(self.fail_u[depth, rows.idx] < p.action_failure, 0.0, acc)
        acc, vmin, vmax = self.executed(rows.v, rows.s, acc)
        tt = np.array([p.dt / 2.0, p.dt])
        dist, vel = self.advance(rows.v[:, None], acc[:, None], tt[None, :], vmin[:, None], vmax[:, None])
        s2 = rows.s[:, None] + dist
        hit = self.collides(s2, rows.idx[:, None], np.array([2 * depth + 1, 2 * depth + 2]))
        hit_half = hit[:, 0]
        hit_full = hit[:, 1] & ~hit_half
        crash = hit_half | hit_full
        s_full, v_full = s2[:, 1], vel[:, 1]
        r, remaining = self.step_costs(s_full, rows.v, actions, rows.prev)
        goal = ~crash & (remaining <= config.GOAL_TOLERANCE)
        r += np.where(hit_half, crash_reward(vel[:, 0]), 0.0) + np.where(hit_full, crash_reward(v_full), 0.0)
        r += REWARD.goal * goal
        return StepResult(Rows(rows.idx, s_full, v_full, actions), r, crash | goal, crash)

    def clear_ahead(self, v0: float) -> bool:
        """Whether full acceleration (to the limit) over the horizon meets no vehicle (pedestrians
        aside), with the action never failing: then the upper-bound policy is optimal."""
        if not self.n_veh:
            return True
        j = np.arange(1, self.n_half)
        t = j * (self.p.dt / 2.0)
        dist, _ = self.advance(np.full(len(t), float(v0)), np.full(len(t), config.ACCELERATE_ACCEL), t)
        ex, ey, c, sn = self.ego_pose(self.s0 + dist)
        return not bool(self._veh_hits(ex, ey, c, sn, j, slack=CLEAR_AHEAD_SLACK).any())

    # --- observation -----------------------------------------------------------------------------------
    def observation_keys(self, rows: Rows, depth: int) -> np.ndarray:
        """One integer per row after the step taken at ``depth``: its ego speed (exact to 1 cm/s) and
        its pedestrians' positions discretised to ``obs_resolution``."""
        key = np.rint(rows.v * 100.0).astype(np.uint64)
        if self.n_peds:
            res = self.p.obs_resolution
            j = 2 * depth + 2
            ix = np.floor(self.PX[j, rows.idx] / res).astype(np.int64).astype(np.uint64)
            iy = np.floor(self.PY[j, rows.idx] / res).astype(np.int64).astype(np.uint64)
            with np.errstate(over="ignore"):
                for q in range(self.n_peds):  # over pedestrians (at most 3), not scenarios
                    key = key * np.uint64(1_000_003) + ix[:, q]
                    key = key * np.uint64(998_244_353) + iy[:, q]
        return key

    # --- optimistic value --------------------------------------------------------------------------------
    def time_to_goal(self, s, v) -> np.ndarray:
        """Seconds to the goal accelerating at full power to the limit, ignoring every obstacle."""
        vmax, a = config.SPEED_LIMIT, config.ACCELERATE_ACCEL
        d = np.maximum(self.d_goal - (s - self.s0) - config.GOAL_TOLERANCE, 0.0)
        ta = (vmax - v) / a
        da = v * ta + 0.5 * a * ta * ta
        t_acc = (np.sqrt(v * v + 2.0 * a * d) - v) / a
        return np.where(d <= da, t_acc, ta + (d - da) / vmax)

    def optimistic_values(self, s: np.ndarray, v: np.ndarray) -> np.ndarray:
        """:meth:`optimistic_value` of rows (1-d ``s`` and ``v``), by the compiled kernel."""
        return kernels.optimistic_values(self.kernel_model, s, v)

    def optimistic_value(self, s, v) -> np.ndarray:
        """γ^(n−1): the discounted goal reward if nothing were in the way (n steps to the goal)."""
        n = np.ceil(self.time_to_goal(s, v) / self.p.dt - 1e-9)
        return REWARD.goal * self.gamma ** np.maximum(n - 1.0, 0.0)

    # --- simple closed-form conflict rule (the closed-loop default policy's eyes) ----------------------
    def conflict(self, rows: Rows, depth: int, horizon: float = config.TTC_HORIZON, slack: float = 1.0) -> np.ndarray:
        """Rows in which a pedestrian (on its intended velocity) or a vehicle (on its known velocity)
        will be in the ego's corridor when the ego gets there at its current speed, within
        ``horizon`` s, or in which the ego cannot stop before an obstacle already in its corridor."""
        ex, ey, c, sn = self.ego_pose(rows.s)
        v = np.maximum(rows.v, 0.1)
        stop = braking_distance(rows.v, self.p.dt) + 2.0
        out = np.zeros(len(rows), dtype=bool)
        j = min(2 * depth, self.n_half - 1)
        c1, s1 = c[:, None], sn[:, None]
        if self.n_peds:
            dx, dy = self.PX[j, rows.idx] - ex[:, None], self.PY[j, rows.idx] - ey[:, None]
            fx = dx * c1 + dy * s1
            fy = dy * c1 - dx * s1
            vx, vy = self.PVX[rows.idx], self.PVY[rows.idx]
            lat_v = np.abs(vy * c1 - vx * s1)
            toward = fy * (vy * c1 - vx * s1) < 0
            hw = self._ped_ry + 0.3
            gap = fx - self._ped_rx
            t_ego = np.maximum(gap, 0.0) / v[:, None]
            inside = np.abs(fy) <= hw
            with np.errstate(divide="ignore", invalid="ignore"):
                t_in = np.where(inside, 0.0, np.where(toward, (np.abs(fy) - hw) / lat_v, np.inf))
                t_out = np.where(lat_v > 1e-3, (np.abs(fy) + hw) / lat_v, np.inf)
            ahead = fx > -self._half_l
            meets = ahead & (t_in <= t_ego + slack) & (t_out >= t_ego - slack) & (t_ego <= horizon)
            blocked = ahead & inside & (gap <= stop[:, None])
            out |= (meets | blocked).any(axis=1)
        if self.n_veh:
            dx = self._vx[j] - ex[:, None]
            dy = self._vy[j] - ey[:, None]
            fx = dx * c1 + dy * s1
            fy = dy * c1 - dx * s1
            ext = np.maximum(self._vhl, self._vhw)
            rel = rows.v[:, None] - (self._vvx * c1 + self._vvy * s1)  # closing speed
            gap = fx - ext - self._half_l
            inlane = np.abs(fy) <= ext + self._half_w + self.p.veh_margin
            t_stop = rows.v / -config.BRAKE_ACCEL
            reach = np.maximum(rel, 0.0) * t_stop[:, None] + 2.0 + rows.v[:, None] * self.p.dt
            out |= ((fx > 0) & inlane & (gap <= reach)).any(axis=1)
        return out

    # --- open-loop speed profiles, evaluated over the whole horizon at once ---------------------------
    def profile_values(self, rows: Rows, depth: int, brake_steps: tuple[int, ...]) -> np.ndarray:
        """The open-loop profiles' values (n, len(brake_steps) + 1), by the compiled kernel
        (:meth:`profile_values_reference` says what they are, in numpy)."""
        m = self.p.depth - depth
        if m <= 0:
            return np.repeat(self.optimistic_value(rows.s, rows.v)[:, None], len(brake_steps) + 1, axis=1)
        us, uv, inv = kernels.unique_sv(rows.s, rows.v)  # unique_pairs' groups (the values are per pair)
        return kernels.profile_values(
            self.kernel_model,
            us,
            uv,
            inv,
            rows.idx,
            int(depth),
            np.asarray(brake_steps, dtype=np.intp),
            int(m),
        )

    def profile_values_reference(self, rows: Rows, depth: int, brake_steps: tuple[int, ...]) -> np.ndarray:
        """Value (n, len(brake_steps) + 1) of open-loop speed profiles from ``rows`` at ``depth`` to the
        horizon, plus the optimistic value after it: profile i brakes for ``brake_steps[i]`` model steps
        and then accelerates to the limit; the last profile holds the current speed. Collisions are
        checked at the end of each model step; the action never fails in these profiles and switching
        costs (0.00005 each) are left out. The ego's part is computed once per distinct (s, v)."""
        p = self.p
        m = p.depth - depth
        n_prof = len(brake_steps) + 1
        if m <= 0:
            return np.repeat(self.optimistic_value(rows.s, rows.v)[:, None], n_prof, axis=1)
        dt = p.dt
        sv, inv = unique_pairs(rows.s, rows.v)
        us, uv = sv[:, 0], sv[:, 1]
        t = np.arange(1, m + 1) * dt  # ends of the model steps (m,)
        b = np.array(brake_steps, dtype=float)[:, None] * dt  # (B, 1) braking time
        v0 = uv[:, None, None]
        vmin = np.minimum(v0, self.v_lo)  # braking ends at the scenario's lower band
        d_b, v_b = self.advance(v0, config.BRAKE_ACCEL, np.minimum(t[None, :], b)[None], vmin)  # (u, B, m)
        d_a, v_a = self.advance(v_b, config.ACCELERATE_ACCEL, np.maximum(t[None, :] - b, 0.0)[None])
        u = len(us)
        dist = np.concatenate([d_b + d_a, np.broadcast_to(v0 * t, (u, 1, m))], axis=1)  # (u, P, m)
        vel = np.concatenate([v_a, np.broadcast_to(v0, (u, 1, m))], axis=1)
        if self._gcap is not None:
            # the governor: speeds above the cap where the profile gets to are cut to it (one
            # fixed-point pass), and the distances integrated again from the cut speeds
            vel = np.minimum(vel, self.speed_cap(us[:, None, None] + dist))
            v_prev = np.concatenate([np.broadcast_to(v0, (u, n_prof, 1)), vel[:, :, :-1]], axis=2)
            dist = np.cumsum(0.5 * (v_prev + vel) * dt, axis=2)
        s = us[:, None, None] + dist
        j = 2 * depth + 2 + 2 * np.arange(m)  # half-step index of each step's end
        ex, ey, c, sn = self.ego_pose(s)
        hit_u = self._veh_hits(ex, ey, c, sn, j) if self.n_veh else np.zeros(s.shape, dtype=bool)
        remaining = self.d_goal - (s - self.s0)
        goal_u = remaining <= config.GOAL_TOLERANCE
        # per-step costs (u, P, m)
        steps = np.arange(m)
        v_start = np.concatenate([np.broadcast_to(v0, (u, n_prof, 1)), vel[:, :, :-1]], axis=2)
        acts = np.where(steps[None, :] < np.array([*brake_steps, 0])[:, None], BRAKE, ACCELERATE)
        acts[-1] = MAINTAIN
        frac = np.maximum(remaining, 0.0) * (1.0 / self.route_length)
        cost = -REWARD.progress_scale * p.env_steps * frac**REWARD.progress_exponent
        at_limit = v_start >= config.SPEED_LIMIT - 1e-6
        useless = ((acts == BRAKE) & (v_start <= 1e-6)) | ((acts == ACCELERATE) & at_limit)
        cost = (cost - REWARD.pointless_action * p.env_steps * useless) * (self.gamma**steps)
        cum_cost = np.cumsum(cost, axis=2)  # cost of running through step q, discounted
        leaf_u = self.optimistic_value(s[:, :, -1], vel[:, :, -1]) * self.gamma**m
        # per row: pedestrians
        hit = hit_u[inv]
        if self.n_peds:
            hit = hit | self._ped_hits(ex[inv], ey[inv], c[inv], sn[inv], rows.idx[:, None, None], j)
        end = hit | goal_u[inv]
        ended = end.any(axis=2)
        q = np.where(ended, end.argmax(axis=2), m - 1)  # (n, P) the step in which it ends (or the last)
        total = np.take_along_axis(cum_cost[inv], q[:, :, None], axis=2)[:, :, 0]
        hit_at = np.take_along_axis(hit, q[:, :, None], axis=2)[:, :, 0] & ended
        v_at = np.take_along_axis(vel[inv], q[:, :, None], axis=2)[:, :, 0]
        disc = self.gamma**q
        total += np.where(hit_at, crash_reward(v_at) * disc, np.where(ended, REWARD.goal * disc, leaf_u[inv]))
        return total


def rows_for(n: int, s0: float, v0: float, prev: int) -> Rows:
    """``n`` rows (one per scenario) with the ego's state."""
    return Rows(
        idx=np.arange(n),
        s=np.full(n, float(s0)),
        v=np.full(n, float(v0)),
        prev=np.full(n, int(prev), dtype=np.intp),
    )
