"""Every constant of the hybrid planner (methods.md section 1), in one documented dataclass.

The defaults are this project's decisions where methods.md leaves them open; ``docs/planner.md``
explains each choice. Pass a modified copy (``dataclasses.replace``) to a planner to change one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hylear_sumo import config


@dataclass(frozen=True)
class PlannerConfig:
    # --- cost maps (1.1) --------------------------------------------------------------------------------
    resolution: float = 0.5  #: m per cost-map cell
    cost_ego_lane: float = 1.0  #: per metre with the whole footprint in the ego's lane
    cost_other_road: float = 3.0  #: per metre with the footprint touching another lane (keep-lane)
    cost_sidewalk: float = 50.0  #: per metre with the footprint touching a sidewalk (normal map)
    cost_sidewalk_relaxed: float = 1.5  #: the same on the relaxed-sidewalk map (free cells only)
    #: Clearance beyond the ego's half width kept from vehicles, pedestrians and off-road (m).
    margin_vehicle: float = 0.25
    margin_pedestrian: float = 0.5
    margin_offroad: float = 0.2
    #: Moving vehicles block their footprint swept this far ahead along their velocity (s). 0: the
    #: path planner is spatial and the speed planner times the manoeuvre (see docs/planner.md).
    vehicle_sweep_time: float = 0.0
    #: Moving vehicles also block cells in space-time: a cell is closed to a search node when the
    #: vehicle covers it (within ``moving_horizon`` s, sampled every ``moving_time_step`` s) while the
    #: ego could be there. The ego's arrival: path distance over [slow, fast] speeds around
    #: v_ref = max(speed, moving_v_min), widened by ``moving_time_margin`` s on both sides.
    moving_horizon: float = 12.0
    moving_time_step: float = 0.25
    moving_v_min: float = 3.0
    moving_slow: float = 0.7
    moving_fast: float = 1.3
    moving_time_margin: float = 0.5
    #: When every path is blocked the ego holds this far (m) before the first static block on its lane,
    #: from where it can still pull out around it (``info["stop_s"]`` on the returned path).
    hold_gap: float = 10.0
    #: A visible pedestrian in the ego's lane (within half the ego's width + its radius +
    #: ``margin_pedestrian`` of the lane centre) also ends a blocked plan's lane: the hold point keeps
    #: the ego's front this far (m) before the pedestrian's disc (issue 15: the stop point used to count
    #: vehicles only, so a plan blocked by a pedestrian held at the goal).
    hold_gap_pedestrian: float = 2.0
    #: Hold and yield instead of choosing another path when the normal map is blocked only by moving
    #: traffic, where the ego can wait: still in its lane (|lateral| <= ``yield_max_lateral`` m), able
    #: to stop at the hold point (braking distance minus ``yield_braking_slack`` m), and no moving
    #: vehicle will cover its lane up to the hold point (see docs/planner.md, scenarios 11 and 12).
    yield_to_moving: bool = True
    yield_max_lateral: float = 1.0
    yield_braking_slack: float = 0.5
    #: Predicted pedestrian positions (variant 3) block discs over this horizon (s).
    prediction_horizon: float = 2.0
    #: The pedestrian-crossing veto (rule R0, issue 15): each visible pedestrian walking faster than
    #: ``ped_cross_min_speed`` m/s is extrapolated on the predictor's track (its last velocity beyond
    #: the track's end) over ``ped_cross_horizon`` s (the speed planner's horizon), sampled every
    #: ``prediction_dt``; a candidate's violation is the metres of that walk inside the candidate's
    #: corridor (the pedestrian's centre within half the ego's width + its radius + ``margin_pedestrian``
    #: of the path, ahead of the ego, up to the local goal) but outside the lane's corridor: the path
    #: crosses the pedestrian's path where the lane would not. Over ``ped_cross_tolerance`` m the
    #: candidate is vetoed; with every candidate vetoed the lane is the path.
    ped_cross_horizon: float = 5.0
    ped_cross_min_speed: float = 0.2
    ped_cross_tolerance: float = 0.5

    # --- hybrid A* (1.2) ---------------------------------------------------------------------------------
    heading_bins: int = 72  #: 5 degree heading bins; primitives turn by whole bins
    xy_bin: float = 1.0  #: m, position bin of the closed set
    primitive_turns: tuple[int, ...] = (-2, -1, 0, 1, 2)  #: heading change of each primitive, in bins
    #: Arc length of a primitive: grows with speed, clipped to [min, max] (m).
    primitive_length_min: float = 2.0
    primitive_length_max: float = 4.0
    primitive_length_gain: float = 0.25  #: s: length = min + gain * speed
    sample_spacing: float = 0.5  #: m between checked points on a primitive
    steer_change_cost: float = 0.3  #: per bin of heading-change difference between primitives
    steer_cost: float = 0.05  #: per bin of heading change (prefers straight driving)
    #: Anytime schedule of the heuristic weight (restarting weighted A*, ARA*-style).
    epsilons: tuple[float, ...] = (3.0, 2.0, 1.5, 1.2, 1.0)
    #: Node expansions per search, shared by the whole schedule: a deterministic time budget.
    max_expansions: int = 400
    #: Optional wall-clock cap per search (s); None keeps the planner bit-for-bit deterministic.
    time_budget: float | None = None
    local_goal_ahead: float = 50.0  #: m along the route (moved within [min, max] to a free cell)
    local_goal_min: float = 40.0
    local_goal_max: float = 60.0
    goal_lateral_tolerance: float = 1.0  #: m either side of the route at the goal line
    goal_heading_tolerance: float = math.radians(20.0)
    path_extension: float = 30.0  #: m of route appended beyond the local goal (tracker look-ahead)
    #: The lane rejoin (docs/planner.md): the path leaves the search for a smooth curve back to the lane
    #: centre (a quintic in the route's frame: lateral, slope and curvature continuous, zero at the lane)
    #: at the first search point, every ``rejoin_stride`` m, from where the curve and the lane after it
    #: are free (cost map, body discs, space-time) and cost at most ``rejoin_slack`` x the search's own
    #: remainder; otherwise the curve starts at the search's end (beyond the goal line, unchecked as
    #: the appended route always was). Curve lengths tried in order; the first whose curvature stays
    #: within ``rejoin_curvature`` (1/m) and that overshoots the centre by at most ``rejoin_overshoot``.
    rejoin_lengths: tuple[float, ...] = (6.0, 8.0, 10.0, 12.0, 15.0, 18.0, 22.0, 26.0, 30.0, 35.0, 40.0)
    rejoin_curvature: float = 0.06
    rejoin_overshoot: float = 0.6
    rejoin_stride: float = 2.0
    rejoin_slack: float = 1.25
    #: The lane shortcut: when the lane centre ahead is free and the ego sits on it, the lane is the
    #: path (the search's optimum there); tolerances of "sits on it".
    shortcut_lateral: float = 0.3
    shortcut_heading: float = math.radians(5.0)

    # --- replanning ---------------------------------------------------------------------------------------
    replan_period: float = 0.25  #: s between plans; at once when blocked or a new obstacle appears
    blocked_check_ahead: float = 40.0  #: m of the current path checked each step

    # --- driver risk field (1.4, Kolekar et al. 2020) -----------------------------------------------------
    t_la: float = 5.0  #: s look-ahead time
    drf_p: float = 0.0064
    drf_m: float = 0.001
    drf_c: float = 0.5  #: m
    drf_k_in: float = 0.0
    drf_k_out: float = 0.36375
    risk_sample_spacing: float = 1.0  #: m between path samples of the field
    #: Object costs of the field, per point (static cells are 1 m apart, footprint samples 0.5 m).
    risk_cost_other_road: float = 0.005
    risk_cost_sidewalk: float = 0.1
    risk_cost_vehicle: float = 2.0
    risk_cost_pedestrian: float = 10.0
    risk_cost_predicted: float = 3.0
    #: risk = 1 - exp(-raw / risk_scale); see ``risk.calibrate`` for the reference situation.
    risk_scale: float = 0.0  # 0 = use risk.RISK_SCALE (the calibrated value)
    risk_acceptable: float = config.RISK_ACCEPTABLE

    # --- prediction (1.3) -----------------------------------------------------------------------------------
    predictor: str = "kalman"  #: "kalman" or "m2p3"
    prediction_dt: float = 0.1  #: s between predicted points

    def primitive_length(self, speed: float) -> float:
        return min(
            max(self.primitive_length_min + self.primitive_length_gain * speed, self.primitive_length_min),
            self.primitive_length_max,
        )


DEFAULT = PlannerConfig()
