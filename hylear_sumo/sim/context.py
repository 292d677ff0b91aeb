"""What an agent may know before an episode, made in one place from the session that was just reset."""

from __future__ import annotations

from dataclasses import dataclass

from hylear_sumo.geometry import Polyline
from hylear_sumo.scenarios.catalogue import Scenario
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.network import Network


@dataclass(frozen=True)
class EpisodeContext:
    """What an agent may know before the episode: the scene, its seed, the map and its route."""

    scene: Scene  # a LiveScene in live mode
    scenario: Scenario
    seed: int
    network: Network
    route: Polyline
    start_s: float
    goal_s: float

    @classmethod
    def of(cls, session, seed: int) -> EpisodeContext:
        """The context of the episode that ``session`` (a CTS :class:`~hylear_sumo.sim.session.Session` or
        a :class:`~hylear_sumo.sim.live.LiveSession`) has just been reset to, with the episode's ``seed``."""
        return cls(
            scene=session.scene,
            scenario=session.scenario,
            seed=seed,
            network=session.world.network,
            route=session.route,
            start_s=session.start_s,
            goal_s=session.goal_s,
        )
