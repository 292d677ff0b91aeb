"""Issue 20: the planners made cheaper decide exactly as before. The recorded traces (tests/data/traces,
written before the change by ``python tests/trace_scenes.py``) must come out byte-identical but for the
timing column, and ``perf despot``'s recorded states must get the same actions."""

from __future__ import annotations

import gzip
import json

import pytest
from trace_scenes import CASES, REPLAY_FILE, as_csv, replay_actions, run_trace, trace_file

from hylear_sumo.perf.despot import PERF_SCENES, record_states

#: the default run: one scene per method (the others, and the whole replay, with ``-m slow``)
QUICK = {("is-despot-p", "01"), ("is-despot", "07"), ("hyleap", "07")}


def _case_id(case) -> str:
    return f"{case[0]}-{case[1].key}"


def _check_trace(session, method, scene) -> None:
    recorded = gzip.decompress(trace_file(method, scene).read_bytes()).decode()
    now = as_csv(run_trace(method, scene, session))
    if now != recorded:
        a, b = recorded.splitlines(), now.splitlines()
        first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        pytest.fail(f"{method} {scene.key}: trace differs from line {first} ({len(a)} recorded, {len(b)} now lines)")


@pytest.mark.parametrize("case", [c for c in CASES if (c[0], c[1].scenario) in QUICK], ids=_case_id)
def test_trace_identical(session, case):
    _check_trace(session, *case)


@pytest.mark.slow
@pytest.mark.parametrize("case", [c for c in CASES if (c[0], c[1].scenario) not in QUICK], ids=_case_id)
def test_trace_identical_more(session, case):
    _check_trace(session, *case)


def _check_replay(states) -> None:
    recorded = json.loads(REPLAY_FILE.read_text())
    actions = replay_actions(states)
    for method, acts in actions.items():
        want = recorded["actions"][method][: len(acts)]
        changed = [i for i, (x, y) in enumerate(zip(acts, want)) if x != y]
        assert not changed, (
            f"{method}: {len(changed)} of {len(acts)} recorded states changed action (first {changed[0]})"
        )


def test_replay_same_actions_first_scene(session):
    _check_replay(record_states(PERF_SCENES[:1], session=session))


@pytest.mark.slow
def test_replay_same_actions(session):
    states = record_states(session=session)
    assert len(states) == json.loads(REPLAY_FILE.read_text())["states"]
    _check_replay(states)
