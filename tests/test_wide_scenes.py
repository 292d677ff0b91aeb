"""The generated wide training scenes (``train hylear --scenes wide``, beyond the paper): they cover the
validation and test splits' pedestrian speeds and triggers and hold none of their scenes."""

from __future__ import annotations

import pytest

from hylear_sumo.scenarios.scenes import ScenarioError, split_scenes, training_scenes


def test_the_wide_scenes_hold_no_validation_or_test_scene():
    wide = {s.key for s in training_scenes("wide")}
    held_out = {s.key for split in ("validation", "test") for s in split_scenes(split)}
    assert wide and not wide & held_out


def test_the_wide_scenes_cover_the_test_splits_ranges_of_the_trained_scenarios():
    wide = training_scenes("wide")
    test = [s for s in split_scenes("test") if s.scenario in {w.scenario for w in wide}]
    assert min(w.ped_speed for w in wide) <= min(t.ped_speed for t in test)
    assert max(w.ped_speed for w in wide) >= max(t.ped_speed for t in test)
    assert max(w.trigger for w in wide) >= max(t.trigger for t in test)


def test_the_train_scenes_are_the_train_split_and_others_are_refused():
    assert training_scenes("train") == split_scenes("train")
    with pytest.raises(ScenarioError, match="wide"):
        training_scenes("test")
