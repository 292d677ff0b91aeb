"""Safety checks computed from footprints (benchmark.md sections 5 and 6), vectorised over actors.

Crash: the ego footprint overlaps a pedestrian's disc, another vehicle's footprint, or off-road
cells, at a sample or (``swept_crash``: pedestrians and vehicles) between two samples. Near-miss: a
pedestrian's centre inside the footprint grown to the front and the sides while the ego moves.
Clearance and constant-velocity time to collision per pedestrian. Line of sight from the driver's
eye to the pedestrians, blocked by vehicle footprints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import (
    Polyline,
    box_corners,
    boxes_overlap,
    disc_box_distance,
    ray_box_entry_time,
    segments_hit_boxes,
)
from hylear_sumo.lazy import lazy_import
from hylear_sumo.sim.network import OFFROAD, RoadMap
from hylear_sumo.sim.world import Actors

geometry_kernel = lazy_import("hylear_sumo.geometry_kernel")  # numba loads on the first check
_L, _W = config.EGO_LENGTH, config.EGO_WIDTH


def _outline(spacing: float) -> np.ndarray:
    nl = int(math.ceil(_L / spacing)) + 1
    nw = int(math.ceil(_W / spacing)) + 1
    fl = np.linspace(-_L / 2, _L / 2, nl)
    fw = np.linspace(-_W / 2, _W / 2, nw)
    return np.concatenate(
        [
            np.column_stack([fl, np.full(nl, _W / 2)]),
            np.column_stack([fl, np.full(nl, -_W / 2)]),
            np.column_stack([np.full(nw, _L / 2), fw]),
            np.column_stack([np.full(nw, -_L / 2), fw]),
        ]
    )


#: Points on the outline of the ego footprint, at most 0.25 m apart, in its own frame.
_OUTLINE = _outline(0.25)


def footprint_samples(x: float, y: float, heading: float) -> np.ndarray:
    """The ego footprint's outline points in the world, for raster checks."""
    c, s = math.cos(heading), math.sin(heading)
    rot = np.array([[c, s], [-s, c]])
    return _OUTLINE @ rot + (x, y)


def road_classes_under(road: RoadMap, x: float, y: float, heading: float) -> np.ndarray:
    """The road-raster classes under :func:`footprint_samples` (the offset added in the lookup)."""
    c, s = math.cos(heading), math.sin(heading)
    return road.lookup_points(_OUTLINE @ np.array([[c, s], [-s, c]]), offset=(x, y))


def vehicle_boxes(actors: Actors) -> np.ndarray:
    """(n, 5) [x, y, heading, length, width] of the vehicles among ``actors``."""
    m = actors.vehicles
    return np.column_stack([actors.xy[m], actors.heading[m], actors.length[m], actors.width[m]])


def crash_check(
    x: float,
    y: float,
    heading: float,
    actors: Actors,
    road_classes: np.ndarray,
    ped_hit: np.ndarray | None = None,
    vehicles: np.ndarray | None = None,
    offroad: bool | None = None,
) -> str:
    """The id of what the ego footprint hits ("offroad" for leaving road and sidewalk), or "".

    ``road_classes`` are the road-raster classes under the footprint outline; ``ped_hit`` the
    pedestrian overlaps when :func:`pedestrian_checks` already has them; ``vehicles`` a mask of the
    vehicles that can touch the footprint at all (default: every vehicle), the others left unchecked;
    ``offroad`` whether any of ``road_classes`` is off-road, when the caller already knows.
    """
    peds = actors.pedestrians
    if peds.any():
        if ped_hit is None:
            ped_hit = pedestrian_checks(x, y, heading, 0.0, actors.xy[peds], actors.velocity[peds]).hit
        hit = np.flatnonzero(ped_hit)
        if hit.size:
            return actors.ids[np.flatnonzero(peds)[hit[0]]]
    veh = actors.vehicles if vehicles is None else vehicles
    if veh.any():
        corners = box_corners(
            actors.xy[veh, 0], actors.xy[veh, 1], actors.heading[veh], actors.length[veh], actors.width[veh]
        )
        ego = box_corners(np.float64(x), np.float64(y), np.float64(heading), _L, _W)
        hit = np.flatnonzero(boxes_overlap(ego, corners))
        if hit.size:
            return actors.ids[np.flatnonzero(veh)[hit[0]]]
    if (road_classes == OFFROAD).any() if offroad is None else offroad:
        return "offroad"
    return ""


#: Half the ego footprint's diagonal: no point of the footprint is further from its centre.
EGO_HALF_DIAGONAL = math.hypot(_L / 2, _W / 2)


def _wrap(angle):
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def wrap_angle(angle: float) -> float:
    """:func:`_wrap` of one float (the angle in [-pi, pi)): Python's ``%`` on floats is numpy's (fmod,
    then the divisor's sign)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


def box_clearance(x: float, y: float, heading: float, boxes: np.ndarray) -> np.ndarray:
    """Distance from the ego footprint to each box (n, 5) [x, y, heading, length, width]; 0 when they
    touch. Between convex polygons that do not overlap the nearest points include a corner of one."""
    if boxes.shape[0] == 0:
        return np.zeros(0)
    bx, by, bh, bl, bw = boxes.T
    ego = box_corners(np.float64(x), np.float64(y), np.float64(heading), _L, _W)  # (4, 2)
    theirs = box_corners(bx, by, bh, bl, bw)  # (n, 4, 2)
    d_ego = disc_box_distance(
        ego[None, :, 0], ego[None, :, 1], bx[:, None], by[:, None], bh[:, None], bl[:, None], bw[:, None]
    ).min(axis=1)
    d_theirs = disc_box_distance(theirs[..., 0], theirs[..., 1], x, y, heading, _L, _W).min(axis=1)
    return np.minimum(d_ego, d_theirs)


def _pairs_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis test of box pairs: corners a (n, 4, 2) against b (n, 4, 2); True where they overlap."""
    axes = np.concatenate([np.diff(a[:, :3], axis=1), np.diff(b[:, :3], axis=1)], axis=1)  # (n, 4, 2)
    pa = np.einsum("nad,nkd->nak", axes, a)
    pb = np.einsum("nad,nkd->nak", axes, b)
    separated = (pa.max(axis=2) < pb.min(axis=2)) | (pb.max(axis=2) < pa.min(axis=2))
    return ~separated.any(axis=1)


def swept_crash(
    prev_pose: tuple[float, float, float],
    pose: tuple[float, float, float],
    actors: Actors,
    prev_xy: np.ndarray,
    prev_heading: np.ndarray,
    ped_clearance: np.ndarray | None = None,
) -> str:
    """The id of the actor that the ego touched between the previous sample and this one, or "".

    Both samples are clear (``crash_check`` looks at them); in between the ego and every actor move
    on straight lines with linearly turning headings. Only actors whose clearance now is within what
    the two can move in the step are looked at (no point of a footprint moves further than its
    centre's displacement plus its heading change times its half-diagonal); for those the step is
    sub-sampled so that no point moves more than ``config.SWEEP_RESOLUTION`` between sub-samples.
    ``ped_clearance``: the pedestrians' clearances now, when :func:`pedestrian_checks` has them.
    """
    if len(actors) == 0:
        return ""
    x0, y0, h0 = prev_pose
    x1, y1, h1 = pose
    dh = wrap_angle(float(h1 - h0))
    ego_move = math.hypot(x1 - x0, y1 - y0) + abs(dh) * EGO_HALF_DIAGONAL
    turn = _wrap(actors.heading - prev_heading)
    reach = np.hypot(actors.length / 2, actors.width / 2)
    move = np.hypot(*(actors.xy - prev_xy).T) + np.abs(turn) * reach
    total = ego_move + move
    # centres further apart than both half-diagonals and the step's moves cannot have touched
    gap = np.hypot(actors.xy[:, 0] - x1, actors.xy[:, 1] - y1) - EGO_HALF_DIAGONAL - reach
    near = gap <= total + config.SWEEP_RESOLUTION
    if not near.any():
        return ""
    clearance = np.full(len(actors), np.inf)
    peds, veh = actors.pedestrians & near, actors.vehicles & near
    if peds.any():
        if ped_clearance is None:
            ped_clearance = pedestrian_checks(x1, y1, h1, 0.0, actors.xy[peds], actors.velocity[peds]).clearance
        else:
            ped_clearance = ped_clearance[near[actors.pedestrians]]
        clearance[peds] = ped_clearance
    if veh.any():
        clearance[veh] = box_clearance(x1, y1, h1, vehicle_boxes(actors.subset(veh)))
    candidates = np.flatnonzero(clearance <= total + config.SWEEP_RESOLUTION)
    first, who = math.inf, ""
    for i in candidates:
        n = max(int(math.ceil(total[i] / config.SWEEP_RESOLUTION)), 2)
        f = np.arange(1, n) / n
        ex, ey, eh = x0 + f * (x1 - x0), y0 + f * (y1 - y0), h0 + f * dh
        ax = prev_xy[i, 0] + f * (actors.xy[i, 0] - prev_xy[i, 0])
        ay = prev_xy[i, 1] + f * (actors.xy[i, 1] - prev_xy[i, 1])
        if actors.kind[i] == 0:  # a pedestrian's disc
            hit = disc_box_distance(ax, ay, ex, ey, eh, _L, _W) <= config.PEDESTRIAN_RADIUS
        else:
            ah = prev_heading[i] + f * turn[i]
            hit = _pairs_overlap(
                box_corners(ex, ey, eh, _L, _W), box_corners(ax, ay, ah, actors.length[i], actors.width[i])
            )
        rows = np.flatnonzero(hit)
        if rows.size and f[rows[0]] < first:
            first, who = float(f[rows[0]]), actors.ids[i]
    return who


@dataclass(frozen=True)
class PedestrianChecks:
    clearance: np.ndarray  # m between the footprint and each disc
    hit: np.ndarray  # bool, the disc overlaps the footprint
    near_miss: bool
    ttc: np.ndarray  # s, constant-velocity time to collision (inf if none)


def pedestrian_checks(
    x: float, y: float, heading: float, speed: float, xy: np.ndarray, vel: np.ndarray
) -> PedestrianChecks:
    """Crash, near-miss, clearance and TTC for every pedestrian at once, from one change of frame.

    Hit: the 0.25 m disc overlaps the footprint. Near-miss: the centre inside the footprint grown
    1.5 m ahead and 0.5 m behind and aside, while the ego moves. Clearance: footprint to disc. TTC:
    constant-velocity time until the centre enters the footprint grown by the radius (square corners,
    so it errs early). tests/test_world.py checks them against plainly written definitions.
    """
    if len(xy) <= config.SCALAR_PATH_MAX:
        return _pedestrian_checks_few(x, y, heading, speed, _ALL_PEDESTRIANS[: len(xy)], xy, vel)
    r = config.PEDESTRIAN_RADIUS
    c, s = math.cos(heading), math.sin(heading)
    dx, dy = xy[:, 0] - x, xy[:, 1] - y
    fx, fy = dx * c + dy * s, -dx * s + dy * c
    dist = np.hypot(np.maximum(np.abs(fx) - _L / 2, 0.0), np.maximum(np.abs(fy) - _W / 2, 0.0))
    near = speed > config.NEAR_MISS_MIN_SPEED and bool(
        np.any(
            (fx <= _L / 2 + config.NEAR_MISS_FRONT)
            & (fx >= -_L / 2 - config.NEAR_MISS_SIDE)
            & (np.abs(fy) <= _W / 2 + config.NEAR_MISS_SIDE)
        )
    )
    rvx, rvy = vel[:, 0] - speed * c, vel[:, 1] - speed * s
    ttc = ray_box_entry_time(fx, fy, rvx * c + rvy * s, -rvx * s + rvy * c, _L / 2 + r, _W / 2 + r)
    return PedestrianChecks(np.maximum(dist - r, 0.0), dist <= r, near, ttc)


def actors_pedestrian_checks(x: float, y: float, heading: float, speed: float, actors: Actors) -> PedestrianChecks:
    """:func:`pedestrian_checks` of the pedestrians among ``actors`` (where they are few, without selecting
    their rows first)."""
    if int(np.count_nonzero(actors.pedestrians)) <= config.SCALAR_PATH_MAX:
        return _pedestrian_checks_few(x, y, heading, speed, actors.kind, actors.xy, actors.velocity)
    peds = actors.pedestrians
    return pedestrian_checks(x, y, heading, speed, actors.xy[peds], actors.velocity[peds])


#: ``kind`` rows of pedestrians only, for :func:`pedestrian_checks`' few rows.
_ALL_PEDESTRIANS = np.zeros(max(config.SCALAR_PATH_MAX, 0) + 1, dtype=np.int8)


def _pedestrian_checks_few(
    x: float, y: float, heading: float, speed: float, kind: np.ndarray, xy: np.ndarray, vel: np.ndarray
) -> PedestrianChecks:
    """:func:`pedestrian_checks` of the rows of ``kind`` 0 (pedestrians) for a few of them: compiled
    (``geometry_kernel.pedestrian_checks``) with the operations of the numpy code on Python floats, in its
    order (``np.maximum(a, 0.0)`` is ``a if a > 0.0 else 0.0``), the distances by libm's ``hypot`` as
    ``np.hypot``'s; tests/test_exact_fastpaths.py compares the bits."""
    r = config.PEDESTRIAN_RADIUS
    c, s = math.cos(heading), math.sin(heading)
    front, back, side = _L / 2 + config.NEAR_MISS_FRONT, -_L / 2 - config.NEAR_MISS_SIDE, _W / 2 + config.NEAR_MISS_SIDE
    clearance, hit, inside_zone, ttc = geometry_kernel.pedestrian_checks(
        float(x), float(y), c, s, float(speed), kind, xy, vel, _L / 2, _W / 2, r, front, back, side
    )
    return PedestrianChecks(clearance, hit, bool(speed > config.NEAR_MISS_MIN_SPEED and inside_zone), ttc)


def path_conflict_time(
    path: Polyline,
    s0: float,
    speed: float,
    centres: np.ndarray,
    velocities: np.ndarray,
    radii: np.ndarray,
    horizon: float,
    dt: float = 0.1,
) -> float:
    """First time within ``horizon`` at which the ego, driving along ``path`` from arc ``s0`` at constant
    ``speed``, meets one of the discs moving at constant velocity; inf if none.

    The footprint is grown by each disc's radius (square corners: the estimate errs early).
    """
    if len(centres) == 0:
        return math.inf
    t = np.arange(0.0, horizon + 1e-9, dt)
    ex, ey, eh = path.poses(s0 + speed * t)
    cx = centres[None, :, 0] + velocities[None, :, 0] * t[:, None]
    cy = centres[None, :, 1] + velocities[None, :, 1] * t[:, None]
    c, s = np.cos(eh)[:, None], np.sin(eh)[:, None]
    dx, dy = cx - ex[:, None], cy - ey[:, None]
    fx = dx * c + dy * s
    fy = -dx * s + dy * c
    hit = (np.abs(fx) <= _L / 2 + radii) & (np.abs(fy) <= _W / 2 + radii)
    rows = np.flatnonzero(hit.any(axis=1))
    return float(t[rows[0]]) if rows.size else math.inf


def cover_discs(actors: Actors) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Discs covering every actor: one per pedestrian, CAR_COVER_DISCS along each vehicle.

    Returns centres (m, 2), velocities (m, 2), radii (m,), and the actor index of each disc.
    """
    n = config.CAR_COVER_DISCS
    centres, vels, radii, owner = [], [], [], []
    for i in range(len(actors)):
        if actors.kind[i] == 0:
            centres.append(actors.xy[i : i + 1])
            radii.append(np.array([config.PEDESTRIAN_RADIUS]))
            vels.append(actors.velocity[i : i + 1])
            owner.append(np.array([i]))
            continue
        length, width = actors.length[i], actors.width[i]
        step = length / n
        offsets = (np.arange(n) + 0.5) * step - length / 2
        h = actors.heading[i]
        pts = actors.xy[i] + offsets[:, None] * np.array([math.cos(h), math.sin(h)])
        centres.append(pts)
        radii.append(np.full(n, math.hypot(step / 2, width / 2)))
        vels.append(np.repeat(actors.velocity[i : i + 1], n, axis=0))
        owner.append(np.full(n, i))
    if not centres:
        return np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0), np.zeros(0, dtype=int)
    return np.vstack(centres), np.vstack(vels), np.concatenate(radii), np.concatenate(owner)


def driver_eye(x: float, y: float, heading: float) -> tuple[float, float]:
    c, s = math.cos(heading), math.sin(heading)
    f, left = config.DRIVER_FORWARD, config.DRIVER_LEFT
    return x + f * c - left * s, y + f * s + left * c


_RIM_ANGLES = 2 * np.pi * np.arange(config.VISIBILITY_RIM_POINTS) / config.VISIBILITY_RIM_POINTS
#: The disc's centre and points on its rim, as unit offsets.
_RIM = np.vstack([[0.0, 0.0], np.column_stack([np.cos(_RIM_ANGLES), np.sin(_RIM_ANGLES)])])


def pedestrian_visibility(x: float, y: float, heading: float, actors: Actors) -> np.ndarray:
    """For each pedestrian: within range, and some point of its disc in line of sight of the driver."""
    n_peds = int(np.count_nonzero(actors.pedestrians))
    if n_peds == 0:
        return np.zeros(0, dtype=bool)
    ex, ey = driver_eye(x, y, heading)
    if n_peds <= config.SCALAR_PATH_MAX and len(actors) - n_peds <= config.SCALAR_PATH_MAX:
        # a few: the range test and the pre-filter compiled (geometry_kernel.sight_lines), the same answers
        reach = config.PEDESTRIAN_RADIUS + config.CHECK_PREFILTER_MARGIN
        in_range, near, found = geometry_kernel.sight_lines(
            ex, ey, actors.kind, actors.xy, actors.length, actors.width,
            config.VISIBILITY_RANGE, config.SQUARED_DISTANCE_BAND, reach,
        )  # fmt: skip
        if not found:
            return in_range
        return _rim_visibility(ex, ey, actors.xy[actors.pedestrians], in_range, near, actors)
    centres = actors.xy[actors.pedestrians]
    veh = actors.vehicles
    in_range = np.hypot(centres[:, 0] - ex, centres[:, 1] - ey) <= config.VISIBILITY_RANGE
    if not (veh.any() and in_range.any()):
        return in_range
    # only a box that comes within a disc's radius of the sight line to its centre can block a line to
    # its rim: the exact test runs for the pedestrians in range with such a box, against those boxes
    near = _boxes_near_sight_lines(ex, ey, centres, actors.xy[veh], actors.length[veh], actors.width[veh])
    near &= in_range[:, None]
    return _rim_visibility(ex, ey, centres, in_range, near, actors)


def _rim_visibility(
    ex: float, ey: float, centres: np.ndarray, in_range: np.ndarray, near: np.ndarray, actors: Actors
) -> np.ndarray:
    """:func:`pedestrian_visibility`'s exact test: the pedestrians in range (``in_range``) with a box near
    their sight line (``near``, pedestrians by vehicles) are hidden where every line from the eye to their
    disc's centre and rim points crosses one of those boxes."""
    looked = np.flatnonzero(near.any(axis=1))
    if looked.size == 0:
        return in_range
    boxes = vehicle_boxes(actors)[near[looked].any(axis=0)]
    targets = (centres[looked, None, :] + config.PEDESTRIAN_RADIUS * _RIM[None, :, :]).reshape(-1, 2)
    eye = np.broadcast_to(np.array([ex, ey]), targets.shape)
    blocked = segments_hit_boxes(eye, targets, boxes).reshape(looked.size, len(_RIM))
    visible = in_range.copy()
    visible[looked] &= ~blocked.all(axis=1)
    return visible


def _boxes_near_sight_lines(
    ex: float, ey: float, centres: np.ndarray, box_xy: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """(pedestrians, boxes): whether the box's circumscribed disc comes within a pedestrian's radius (and
    the pre-filter margin) of the segment from the eye to the pedestrian's centre."""
    dx, dy = centres[:, 0:1] - ex, centres[:, 1:2] - ey  # (p, 1)
    bx, by = box_xy[None, :, 0] - ex, box_xy[None, :, 1] - ey  # (1, b)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.clip((bx * dx + by * dy) / (dx * dx + dy * dy), 0.0, 1.0)
    t = np.where(np.isfinite(t), t, 0.0)
    gap = np.hypot(bx - t * dx, by - t * dy) - 0.5 * np.hypot(length, width)[None, :]
    return gap <= config.PEDESTRIAN_RADIUS + config.CHECK_PREFILTER_MARGIN
