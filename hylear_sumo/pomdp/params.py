"""The POMDP's and the search's parameters (:class:`ModelParams`, :class:`DespotParams`), numpy-free.

They are the defaults of IS-DESPOT's options (``agents/options.py``), which the command line checks
when it parses a method; kept apart from the model and the search (``model.py``, ``despot.py``, which
import numpy and re-export them) so that a refused method answers at once (tests/test_cli_imports.py).
"""

from __future__ import annotations

from dataclasses import dataclass

from hylear_sumo import config


@dataclass(frozen=True)
class ModelParams:
    dt: float = 0.25  # s, one model step = 5 environment steps
    depth: int = 20  # model steps in the horizon (5 s); the search's depth too (DespotParams, the D option)
    discount: float = 0.98  # per model step (the discount option)
    action_failure: float = 0.05  # probability that an action has no effect (the speed is held)
    heading_noise: float = 0.19  # rad, σ of the pedestrians' walking direction per step
    obs_resolution: float = 1.0  # m, pedestrian positions in the observation
    ped_margin: float = 0.5  # m added to the ego's footprint's sides (and back) and the pedestrian's disc
    ped_margin_front: float = 1.0  # m added to the ego's front (the near-miss box grows 1.5 m there)
    veh_margin: float = 0.2  # m added between the ego's footprint and a vehicle's
    max_peds: int = 3  # nearest visible pedestrians in the model
    lat_acc: float = 3.0  # m/s², the lateral acceleration a careful driver allows in a turn
    curve_decel: float = 2.5  # m/s², the deceleration planned toward a turn's speed
    curve_tolerance: float = 0.3  # m/s above the curve speed at which the governor brakes

    @property
    def env_steps(self) -> int:
        return max(1, round(self.dt / config.STEP_LENGTH))


@dataclass(frozen=True)
class DespotParams:
    scenarios: int = 100  # K
    depth: int = ModelParams.depth  # D (model steps), at most the model's own
    lam: float = 0.001  # λ, the regularisation per action node
    xi: float = 0.95  # ξ, target gap fraction for the excess uncertainty
    budget_ms: float = 15.0  # anytime budget per decision
    max_trials: int | None = None  # trial cap (deterministic decisions in tests)
    importance: bool = True
    alpha: float = 0.5  # proposal mass on the critical hypotheses
