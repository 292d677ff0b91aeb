"""Human-perceived risk: the driver risk field of Kolekar et al. (2020) along a candidate path (1.4).

Along the path from the ego (arc s from 0 to the look-ahead d_la = t_la * v) the field has height
a(s) = p (s - d_la)^2 and width sigma(s) = c + (m + k |delta(s)|) s, with delta the steering angle
that the path's curvature asks for (k_out on the outside of the curve, k_in inside). An object at
lateral offset l from its nearest path sample at arc s adds a(s) exp(-l^2 / 2 sigma^2) times its
cost; raw risk is the sum over objects (static: other road and sidewalk cells 1 m apart; dynamic:
vehicle footprints sampled 0.5 m apart, visible pedestrians, predicted pedestrian positions).

Normalisation (the one calibration constant): risk = 1 - exp(-raw / RISK_SCALE), in [0, 1] and
increasing in raw risk. RISK_SCALE is set so that the reference situation of :func:`calibrate` - a
straight path at 50 km/h with one pedestrian standing 20 m ahead, 2.0 m beside the path's centre
line (on the lane's edge, 1.1 m from the ego's side) - has risk exactly 0.1, the acceptable level.
"""

from __future__ import annotations

import math

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.lazy import lazy_import
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.sim.world import Actors

risk_kernel = lazy_import("hylear_sumo.planning.risk_kernel")  # numba loads on the first risk

#: Reference situation of the calibration: ego speed (m/s), pedestrian ahead and beside (m).
CALIBRATION_SPEED = 50.0 / 3.6
CALIBRATION_AHEAD = 20.0
CALIBRATION_LATERAL = 2.0
#: The calibrated constant (``calibrate()`` recomputes it; a test checks they agree).
RISK_SCALE = 0.87112


def _footprint_grid() -> tuple[np.ndarray, np.ndarray]:
    fl = np.arange(-config.CAR_LENGTH / 2 + 0.25, config.CAR_LENGTH / 2, 0.5)
    fw = np.arange(-config.CAR_WIDTH / 2 + 0.25, config.CAR_WIDTH / 2, 0.5)
    gl, gw = (a.ravel() for a in np.meshgrid(fl, fw))
    return gl, gw


#: a car's footprint samples (0.5 m apart, along and across), scaled to each vehicle's size
_GRID_L, _GRID_W = _footprint_grid()


def _vehicle_points(actors: Actors, cost: float) -> np.ndarray:
    """The footprint samples of every vehicle, vehicle after vehicle (the arithmetic of
    :func:`_vehicle_points_reference`, broadcast over the vehicles)."""
    m = np.flatnonzero(actors.vehicles)
    if m.size == 0:
        return np.zeros((0, 3))
    h = actors.heading[m].tolist()
    c = np.array([math.cos(v) for v in h])[:, None]  # the C library's, as the reference
    s = np.array([math.sin(v) for v in h])[:, None]
    gl = _GRID_L[None, :] * (actors.length[m] / config.CAR_LENGTH)[:, None]
    gw = _GRID_W[None, :] * (actors.width[m] / config.CAR_WIDTH)[:, None]
    out = np.empty((m.size * _GRID_L.size, 3))
    out[:, 0] = (actors.xy[m, 0][:, None] + gl * c - gw * s).ravel()
    out[:, 1] = (actors.xy[m, 1][:, None] + gl * s + gw * c).ravel()
    out[:, 2] = cost
    return out


def _vehicle_points_reference(actors: Actors, cost: float) -> np.ndarray:
    """:func:`_vehicle_points` vehicle by vehicle."""
    m = np.flatnonzero(actors.vehicles)
    if m.size == 0:
        return np.zeros((0, 3))
    gl, gw = _footprint_grid()
    out = []
    for i in m:
        c, s = math.cos(actors.heading[i]), math.sin(actors.heading[i])
        scale_l = actors.length[i] / config.CAR_LENGTH
        scale_w = actors.width[i] / config.CAR_WIDTH
        x = actors.xy[i, 0] + gl * scale_l * c - gw * scale_w * s
        y = actors.xy[i, 1] + gl * scale_l * s + gw * scale_w * c
        out.append(np.column_stack([x, y, np.full(x.size, cost)]))
    return np.vstack(out)


def dynamic_objects(actors: Actors, predictions: dict | None, cfg: PlannerConfig = DEFAULT) -> np.ndarray:
    """(n, 3) x, y, cost of the observed vehicles, visible pedestrians and predicted positions."""
    return _dynamic_objects(actors, predictions, cfg, _vehicle_points)


def dynamic_objects_reference(actors: Actors, predictions: dict | None, cfg: PlannerConfig = DEFAULT) -> np.ndarray:
    """:func:`dynamic_objects` with the vehicles' samples vehicle by vehicle."""
    return _dynamic_objects(actors, predictions, cfg, _vehicle_points_reference)


def _dynamic_objects(actors: Actors, predictions: dict | None, cfg: PlannerConfig, vehicle_points) -> np.ndarray:
    parts = [vehicle_points(actors, cfg.risk_cost_vehicle)]
    peds = np.flatnonzero(actors.pedestrians & actors.visible)
    if peds.size:
        parts.append(np.column_stack([actors.xy[peds], np.full(peds.size, cfg.risk_cost_pedestrian)]))
    if predictions:
        for track in predictions.values():
            t = np.asarray(track, dtype=float)
            parts.append(np.column_stack([t, np.full(len(t), cfg.risk_cost_predicted / max(len(t), 1) * 10.0)]))
    return np.vstack(parts)


def raw_risk(path: Polyline, s0: float, speed: float, objects: np.ndarray, cfg: PlannerConfig = DEFAULT) -> float:
    """Unnormalised field risk of driving ``path`` from arc ``s0`` at ``speed`` among ``objects`` (x, y, cost).

    Compiled (``risk_kernel``: the samples and their curvature, the objects' nearest samples); numpy's
    ``arctan``, ``cos``, ``sin``, ``exp`` and the sum stay numpy calls. The same value to the bit as
    :func:`raw_risk_reference` (tests/test_kernels.py)."""
    d_la = cfg.t_la * speed
    if d_la < 1e-3 or len(objects) == 0:
        return 0.0
    n = max(int(math.ceil(d_la / cfg.risk_sample_spacing)), 2)
    p, u, _, heading = path.kernel_arrays()
    s, px, py, ph, wk = risk_kernel.samples(p, u, path.cumulative, heading, float(s0), float(d_la), n, config.WHEELBASE)
    delta = np.arctan(wk)
    a, arg, cost = risk_kernel.field_terms(
        s,
        px,
        py,
        np.cos(ph),
        np.sin(ph),
        delta,
        np.ascontiguousarray(objects, dtype=float),
        float(d_la),
        cfg.drf_c,
        cfg.drf_m,
        cfg.drf_k_out,
        cfg.drf_k_in,
        cfg.drf_p,
    )
    if len(a) == 0:
        return 0.0
    return float(np.sum(a * np.exp(arg) * cost))


def raw_risk_reference(
    path: Polyline, s0: float, speed: float, objects: np.ndarray, cfg: PlannerConfig = DEFAULT
) -> float:
    """:func:`raw_risk` in numpy."""
    d_la = cfg.t_la * speed
    if d_la < 1e-3 or len(objects) == 0:
        return 0.0
    n = max(int(math.ceil(d_la / cfg.risk_sample_spacing)), 2)
    s = np.linspace(0.0, d_la, n + 1)[:-1]  # a(d_la) = 0: the last sample adds nothing
    px, py, ph = path.poses_reference(s0 + s)
    # steering angle from the path's curvature (heading change per metre)
    dh = np.diff(np.unwrap(ph))
    ds = np.maximum(np.diff(s), 1e-9)
    kappa = np.concatenate([dh / ds, [dh[-1] / ds[-1] if dh.size else 0.0]])
    delta = np.arctan(config.WHEELBASE * kappa)
    # objects near the sampled path only
    r = 6.0 * (cfg.drf_c + (cfg.drf_m + cfg.drf_k_out * np.abs(delta).max()) * d_la)
    ox, oy, oc = objects[:, 0], objects[:, 1], objects[:, 2]
    keep = (ox >= px.min() - r) & (ox <= px.max() + r) & (oy >= py.min() - r) & (oy <= py.max() + r)
    if not keep.any():
        return 0.0
    ox, oy, oc = ox[keep], oy[keep], oc[keep]
    dx = ox[:, None] - px[None, :]
    dy = oy[:, None] - py[None, :]
    d2 = dx * dx + dy * dy
    j = np.argmin(d2, axis=1)
    rows = np.arange(len(ox))
    l2 = d2[rows, j]
    # side: left of the path is positive cross product; a left turn (delta > 0) has its outside right
    cross = np.cos(ph[j]) * dy[rows, j] - np.sin(ph[j]) * dx[rows, j]
    dj = delta[j]
    outside = (cross * dj) < 0.0
    k = np.where(outside, cfg.drf_k_out, cfg.drf_k_in)
    sj = s[j]
    sigma = cfg.drf_c + (cfg.drf_m + k * np.abs(dj)) * sj
    a = cfg.drf_p * (sj - d_la) ** 2
    return float(np.sum(a * np.exp(-l2 / (2.0 * sigma * sigma)) * oc))


def normalise(raw: float, cfg: PlannerConfig = DEFAULT) -> float:
    scale = cfg.risk_scale or RISK_SCALE
    return float(1.0 - math.exp(-max(raw, 0.0) / scale))


def path_risk(path: Polyline, s0: float, speed: float, objects: np.ndarray, cfg: PlannerConfig = DEFAULT) -> float:
    """Normalised risk in [0, 1]; ``cfg.risk_acceptable`` (0.1) is acceptable."""
    return normalise(raw_risk(path, s0, speed, objects, cfg), cfg)


def calibrate(cfg: PlannerConfig = DEFAULT) -> float:
    """The RISK_SCALE that gives the reference situation (module docstring) risk exactly 0.1."""
    path = Polyline(np.array([[0.0, 0.0], [200.0, 0.0]]))
    ped = np.array([[CALIBRATION_AHEAD, -CALIBRATION_LATERAL, cfg.risk_cost_pedestrian]])
    raw = raw_risk(path, 0.0, CALIBRATION_SPEED, ped, cfg)
    return raw / -math.log(1.0 - cfg.risk_acceptable)
