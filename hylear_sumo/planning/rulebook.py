"""The rulebook (methods.md 1.5, after Censi et al. 2019): priority-ordered rules, as data.

Each rule measures its violation on each candidate path's :class:`PathInfo`. Selection: among the
paths whose risk is acceptable (not blocked, risk <= 0.1), compare by the other rules in priority
order (default R1, R3, R4), keeping at each rule the paths within the rule's tolerance of the best;
only when no path has acceptable risk does the risk rule (R2) decide, the remaining rules breaking
its ties. Every selection carries its explanation: the violations per path and the deciding rule.

Users add a rule by inserting a :class:`Rule` into a :class:`Rulebook`'s list (``Rulebook.with_rule``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from hylear_sumo import config
from hylear_sumo.planning.settings import DEFAULT


@dataclass(frozen=True)
class PathInfo:
    """What the rules measure on one candidate path."""

    name: str  # the cost-map variant that produced it
    blocked: bool  # no path was found
    risk: float  # normalised perceived risk, [0, 1]
    sidewalk_m: float  # metres driven with the footprint on a sidewalk
    outside_lane_m: float  # metres with the footprint outside the ego's lane
    length: float  # metres to the local goal
    extra: dict = field(default_factory=dict)  # anything a user rule wants


@dataclass(frozen=True)
class Rule:
    name: str
    violation: Callable[[PathInfo], float]
    tolerance: float = 0.0  # violations within this of the best count as equal
    description: str = ""
    #: A veto rule is absolute: before anything else, every path whose violation exceeds its
    #: tolerance is removed; when it removes every free path the selection is -1 with this rule.
    veto: bool = False


def _risk_violation(p: PathInfo, acceptable: float = config.RISK_ACCEPTABLE) -> float:
    return math.inf if p.blocked else max(p.risk - acceptable, 0.0)


RISK_RULE = "R2 minimise risk"
PEDESTRIAN_RULE = "R0 do not cross pedestrians' paths"
#: PathInfo.extra key of R0's measurement (set by the planner, ``HybridPlanner.pedestrian_crossing``).
PED_CROSS_KEY = "ped_cross_m"
DEFAULT_RULES: tuple[Rule, ...] = (
    Rule(
        PEDESTRIAN_RULE,
        lambda p: p.extra.get(PED_CROSS_KEY, 0.0),
        DEFAULT.ped_cross_tolerance,
        "metres of a visible pedestrian's predicted walk inside the path's corridor but not the lane's "
        "(the path crosses the pedestrian's path where the lane would not)",
        veto=True,
    ),
    Rule("R1 avoid sidewalks", lambda p: p.sidewalk_m, 0.5, "metres on the sidewalk"),
    Rule(RISK_RULE, _risk_violation, 1e-3, "normalised risk above 0.1; a blocked path is infinite"),
    Rule("R3 keep the lane", lambda p: p.outside_lane_m, 0.5, "metres outside the ego's lane"),
    Rule("R4 shortest path", lambda p: p.length, 0.5, "metres to the local goal"),
)


@dataclass(frozen=True)
class Selection:
    index: int  # the chosen path, -1 when every path is blocked
    rule: str  # the deciding rule ("only path", "tie", "blocked" in the corner cases)
    violations: list[dict[str, float]]  # per path: rule name -> violation
    acceptable: list[bool]
    explanation: str


@dataclass(frozen=True)
class Rulebook:
    rules: tuple[Rule, ...] = DEFAULT_RULES
    risk_rule: str = RISK_RULE
    acceptable_risk: float = config.RISK_ACCEPTABLE

    def with_rule(self, rule: Rule, priority: int | None = None) -> Rulebook:
        """A rulebook with ``rule`` inserted at position ``priority`` (default: last)."""
        rules = list(self.rules)
        rules.insert(len(rules) if priority is None else priority, rule)
        return Rulebook(tuple(rules), self.risk_rule, self.acceptable_risk)

    def select(self, paths: list[PathInfo]) -> Selection:
        viol = [{r.name: float(r.violation(p)) for r in self.rules} for p in paths]
        acceptable = [not p.blocked and p.risk <= self.acceptable_risk for p in paths]
        free = [i for i, p in enumerate(paths) if not p.blocked]
        if not free:
            return Selection(-1, "blocked", viol, acceptable, "every candidate path is blocked")
        n_free = len(free)
        vetoed = ""
        for r in self.rules:
            if not r.veto:
                continue
            keep = [i for i in free if viol[i][r.name] <= r.tolerance]
            if len(keep) < len(free):
                vetoed += (
                    f"{r.name} vetoes "
                    + ", ".join(f"{paths[i].name} ({viol[i][r.name]:.2f})" for i in free if i not in keep)
                    + "; "
                )
            free = keep
            if not free:
                return Selection(-1, r.name, viol, acceptable, f"{vetoed.rstrip('; ')}: no path left")
        if vetoed:
            acceptable = [a and i in free for i, a in enumerate(acceptable)]
        pool = [i for i in free if acceptable[i]]
        if pool:
            order = [r for r in self.rules if r.name != self.risk_rule and not r.veto]
            head = vetoed + "acceptable risk: " + ", ".join(paths[i].name for i in pool)
            n_vetoed = n_free - len(free)
            decided = self.risk_rule if len(pool) < len(paths) - n_vetoed else None
            if decided is None and n_vetoed:
                decided = next(r.name for r in self.rules if r.veto)
        else:
            risk = [r for r in self.rules if r.name == self.risk_rule]
            order = risk + [r for r in self.rules if r.name != self.risk_rule and not r.veto]
            head = vetoed + "no path has acceptable risk"
            pool = free
            decided = next(r.name for r in self.rules if r.veto) if vetoed else None
        if len(pool) == 1:
            rule = decided or "only path"
        else:
            rule = None
            for r in order:
                best = min(viol[i][r.name] for i in pool)
                keep = [i for i in pool if viol[i][r.name] <= best + r.tolerance]
                if len(keep) < len(pool):
                    pool = keep
                    rule = r.name
                    if len(pool) == 1:
                        break
            rule = rule or (decided or "tie")
        chosen = pool[0]
        rows = "; ".join(
            f"{paths[i].name}: "
            + ("blocked" if paths[i].blocked else ", ".join(f"{k.split()[0]}={v:.2f}" for k, v in viol[i].items()))
            for i in range(len(paths))
        )
        text = f"{paths[chosen].name} chosen by {rule} ({head}) | {rows}"
        return Selection(chosen, rule, viol, acceptable, text)
