"""Which part of a split a set of episodes covers, so a table never passes a part off as the whole.

A stratified part ``i/n`` of a split is every n-th scene of each scenario's grid, starting with the
i-th (the grids in ``split_scenes`` order: pedestrian speed, then trigger distance); the n parts are
disjoint, each has the same share of every scenario, and together they are the split. ``bench
--part i/n`` runs one, and :func:`coverage` recognises a union of parts in a table's episodes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from hylear_sumo.errors import UserError

#: The largest n that :func:`coverage` tries when it looks for parts i/n.
MAX_PARTS = 200
_PART = re.compile(r"^\s*(\d+)\s*/\s*(\d+)\s*$")


class PartError(UserError, ValueError):
    """A part that is not ``i/n`` with 0 <= i < n."""


def parse_part(text: str) -> tuple[int, int]:
    m = _PART.match(text or "")
    if not m:
        raise PartError(f"a part is i/n (e.g. 0/10), got {text!r}")
    i, n = int(m.group(1)), int(m.group(2))
    if n < 1 or not 0 <= i < n:
        raise PartError(f"a part i/n needs 0 <= i < n, got {text!r}")
    return i, n


def part_scenes(scenes: list, i: int, n: int) -> list:
    """Part ``i/n`` of ``scenes``: within each scenario (in order), the scenes at positions j = i mod n."""
    pos: dict[str, int] = {}
    out = []
    for scene in scenes:
        j = pos.get(scene.scenario, 0)
        pos[scene.scenario] = j + 1
        if j % n == i:
            out.append(scene)
    return out


def _positions(split: str) -> dict[str, tuple[str, int]]:
    from hylear_sumo.scenarios.scenes import split_scenes

    pos: dict[str, int] = {}
    out = {}
    for scene in split_scenes(split):
        j = pos.get(scene.scenario, 0)
        pos[scene.scenario] = j + 1
        out[scene.key] = (scene.scenario, j)
    return out


@dataclass(frozen=True)
class Coverage:
    split: str | None
    scenes: int  # distinct scenes present
    split_scenes: int  # scenes of the split
    parts: tuple[tuple[int, ...], int] | None  # (i's, n) when the scenes are exactly parts i/n
    per_scenario: dict[str, tuple[int, int]]  # scenario -> (present, in the split)

    @property
    def full(self) -> bool:
        return self.split is not None and self.scenes == self.split_scenes

    def text(self) -> str:
        """One line for the head of a table."""
        if self.split is None:
            return f"{self.scenes:,} scenes, not all of one split"
        if self.full:
            return f"{self.split} split: all {self.split_scenes:,} scenes"
        share = f"{self.scenes:,} of {self.split_scenes:,} scenes"
        if self.parts is not None:
            idx, n = self.parts
            which = ",".join(map(str, idx))
            return (
                f"{self.split} split, stratified part{'s' if len(idx) > 1 else ''} {which} of {n} (every {n}th "
                f"scene of each scenario's grid): {share}, not the full split"
            )
        counts = [p for p, _ in self.per_scenario.values()]
        return f"{self.split} split, a subset: {share} ({min(counts)}-{max(counts)} per scenario), not the full split"


def coverage(scene_keys, split: str | None = None) -> Coverage:
    """What ``scene_keys`` cover of ``split`` (without one: the smallest of the quick, test, train and
    validation splits that holds them all)."""
    keys = set(map(str, scene_keys))
    for name in [split] if split else ["quick", "test", "train", "validation"]:
        pos = _positions(name)
        if keys <= set(pos):
            return _coverage(name, keys, pos)
    return Coverage(None, len(keys), 0, None, {})


def _coverage(split: str, keys: set[str], pos: dict[str, tuple[str, int]]) -> Coverage:
    totals: dict[str, int] = {}
    for scenario, _ in pos.values():
        totals[scenario] = totals.get(scenario, 0) + 1
    present: dict[str, int] = {}
    for k in keys:
        if k in pos:
            present[pos[k][0]] = present.get(pos[k][0], 0) + 1
    per = {s: (present.get(s, 0), t) for s, t in sorted(totals.items())}
    parts = None
    if 0 < len(keys) < len(pos):
        import numpy as np  # here: a command line that only parses --part needs none (tests/test_cli_imports.py)

        have = np.array([pos[k][1] for k in keys if k in pos])
        every = np.array([j for _, j in pos.values()])
        for n in range(2, MAX_PARTS + 1):
            idx = np.unique(have % n)
            if idx.size < n and int(np.isin(every % n, idx).sum()) == len(have):
                parts = (tuple(int(i) for i in idx), n)
                break
    return Coverage(split, len(keys), len(pos), parts, per)
