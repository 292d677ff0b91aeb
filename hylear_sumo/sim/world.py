"""The typed world state the session hands back each step, and what an agent may observe of it."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hylear_sumo.geometry import Polyline

PEDESTRIAN, VEHICLE = 0, 1


def _read_only(mask: np.ndarray) -> np.ndarray:
    mask.flags.writeable = False
    return mask


@dataclass(frozen=True)
class EgoState:
    x: float  # footprint centre
    y: float
    heading: float  # rad, counter-clockwise from +x
    speed: float  # m/s
    accel: float  # m/s^2, executed over the last step
    steer: float  # rad, front-wheel angle of the last step
    s: float  # arc length along the route centre line
    lat: float  # offset right of the route centre line


@dataclass(frozen=True)
class Actors:
    """Every other road user as arrays, one entry per actor, in a fixed order for the episode."""

    ids: tuple[str, ...]
    roles: tuple[str, ...]  # "pedestrian", "parked", "oncoming", "yielding", "wrong_way"
    kind: np.ndarray  # PEDESTRIAN or VEHICLE
    xy: np.ndarray  # (n, 2) centres
    heading: np.ndarray
    velocity: np.ndarray  # (n, 2) m/s
    length: np.ndarray
    width: np.ndarray
    visible: np.ndarray  # bool; vehicles are always observed, pedestrians by line of sight

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def pedestrians(self) -> np.ndarray:
        """Mask of the pedestrians, computed once (read-only: every check of a step asks for it)."""
        mask = self.__dict__.get("_pedestrians")
        if mask is None:  # a cache beside the frozen fields (functools.cached_property locks on 3.11)
            mask = self.__dict__["_pedestrians"] = _read_only(self.kind == PEDESTRIAN)
        return mask

    @property
    def vehicles(self) -> np.ndarray:
        mask = self.__dict__.get("_vehicles")
        if mask is None:
            mask = self.__dict__["_vehicles"] = _read_only(self.kind == VEHICLE)
        return mask

    def subset(self, mask: np.ndarray) -> Actors:
        """The actors of ``mask``; these very actors when it keeps them all (frozen: nothing to copy for)."""
        if mask.all() and len(mask) == len(self.ids):
            return self
        idx = np.flatnonzero(mask)
        return Actors(
            ids=tuple(self.ids[i] for i in idx),
            roles=tuple(self.roles[i] for i in idx),
            kind=self.kind[idx],
            xy=self.xy[idx],
            heading=self.heading[idx],
            velocity=self.velocity[idx],
            length=self.length[idx],
            width=self.width[idx],
            visible=self.visible[idx],
        )


@dataclass(frozen=True)
class Safety:
    """The project's own checks of one step (benchmark.md section 6)."""

    crash: bool
    crash_with: str  # "" or the actor id, or "offroad"
    near_miss: bool
    ped_distance: np.ndarray  # clearance from the ego footprint to each pedestrian's disc (m)
    ped_ttc: np.ndarray  # constant-velocity time to collision with each pedestrian (s, inf if none)
    on_sidewalk: bool
    in_oncoming: bool
    sumo_collision: bool  # SUMO's own collision report for the ego, kept as a cross-check


@dataclass(frozen=True)
class WorldState:
    step: int
    time: float
    ego: EgoState
    actors: Actors
    route: Polyline  # the ego's lane centre line
    goal_s: float
    start_s: float
    triggered: bool
    safety: Safety
    goal: bool

    def observed(self) -> WorldState:
        """What the agent may see: every vehicle, and the pedestrians in line of sight (the state itself
        where nothing is hidden)."""
        if self.actors.visible.all():  # the usual case: one array call
            return self
        seen = self.actors.vehicles | self.actors.visible
        return self if seen.all() else replace(self, actors=self.actors.subset(seen))
