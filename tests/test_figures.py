"""The figures: short names in titles and legends, the weights in the caption, heat maps that fill the grid."""

from __future__ import annotations

import matplotlib
import numpy as np
import pandas as pd
import pytest
from matplotlib.container import BarContainer

from hylear_sumo import config
from hylear_sumo.reporting.figures import (
    binned_crashes,
    crash_heatmaps,
    grid_edges,
    scenario_bars,
    scenario_grid,
    short_names,
    weights_caption,
)
from hylear_sumo.reporting.table import per_scenario
from hylear_sumo.scenarios.coverage import part_scenes
from hylear_sumo.scenarios.scenes import split_scenes

matplotlib.use("Agg")

LABELS = ["hylear:weights=ff3f95a78ad0c5f9", "ttc", "ttc:path=hybrid", "navsac-p:path=lane;weights=d6e778f5a5d372c3"]


def test_short_names_and_caption():
    assert short_names(LABELS) == {
        LABELS[0]: "hylear",
        "ttc": "ttc",
        "ttc:path=hybrid": "ttc:path=hybrid",
        LABELS[3]: "navsac-p:path=lane",
    }
    # two weights of one method: each keeps its full label
    two = ["hylear:weights=aaaa", "hylear:weights=bbbb"]
    assert short_names(two) == {t: t for t in two}
    assert weights_caption(LABELS) == "weights: hylear ff3f95a78ad0c5f9, navsac-p:path=lane d6e778f5a5d372c3"
    assert weights_caption(["ttc", "constant"]) is None


def test_grid_edges_split_the_values_into_equal_groups():
    values = np.repeat(np.arange(27) * 0.1 + 0.25, 3)  # a 27-value axis, each value thrice
    edges = grid_edges(values, 9)
    counts = np.histogram(values, edges)[0]
    assert len(edges) == 10 and (counts == 9).all()  # 3 values of 3 scenes each per bin
    uneven = np.histogram(np.arange(46.0), grid_edges(np.arange(46.0), 9))[0]
    assert set(uneven) == {5, 6} and uneven.sum() == 46


def episodes_of(parts: int, label: str = "m") -> pd.DataFrame:
    """Every scene of pedestrian scenario 01 in the first ``parts`` stratified parts of 25, 1 crash in 4."""
    scenes = [s for p in range(parts) for s in part_scenes(split_scenes("test", ["01"]), p, 25)]
    return pd.DataFrame(
        {
            "method_label": label,
            "scenario": "01",
            "status": "ok",
            "ped_speed": [s.ped_speed for s in scenes],
            "trigger": [s.trigger for s in scenes],
            "crash": [i % 4 == 0 for i in range(len(scenes))],
        }
    )


@pytest.mark.parametrize("parts", [1, 6, 25])
def test_heat_map_cells_fill_the_grid(parts):
    df = episodes_of(parts)
    sx, ty = scenario_grid(df)
    _, scenes = binned_crashes(df, sx, ty)
    assert scenes.all() and scenes.sum() == len(df)  # no empty cell, every scene in one
    assert config.HEATMAP_MIN_BINS <= len(sx) - 1 <= config.HEATMAP_MAX_BINS
    # about HEATMAP_SCENES_PER_CELL a cell, fewer cells only where the bounds on bins per axis bind
    cells = scenes.size
    if parts > 1:
        assert cells >= len(df) / (2 * config.HEATMAP_SCENES_PER_CELL)


def test_more_scenes_more_cells():
    cells = [binned_crashes(d, *scenario_grid(d))[1].size for d in (episodes_of(1), episodes_of(6), episodes_of(25))]
    assert cells[0] < cells[1] < cells[2]


def test_titles_name_the_short_name_and_the_caption_the_weights():
    a, b = episodes_of(1, LABELS[0]), episodes_of(1, "ttc")
    fig = crash_heatmaps(pd.concat([a, b], ignore_index=True))
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert titles and all("weights=" not in t for t in titles) and any(t.startswith("01 · hylear:") for t in titles)
    assert any("ff3f95a78ad0c5f9" in t.get_text() for t in fig.texts)
    one = crash_heatmaps(a, [LABELS[0]])
    assert [ax.get_title() for ax in one.axes if ax.get_title()] == [f"01 · hylear: {a['crash'].sum()}/{len(a)}"]


def test_bars_legend_short_names():
    rows = []
    for label, crash_every in ((LABELS[0], 10), ("ttc", 3)):
        for i in range(30):
            rows.append(
                {
                    "method": label.split(":")[0],
                    "method_label": label,
                    "scenario": "01",
                    "scene_key": f"01/{i}",
                    "seed": 0,
                    "status": "ok",
                    "crash": i % crash_every == 0,
                    "near_miss": False,
                    "goal": True,
                    "ttg": 1.0,
                    "duration": 1.0,
                    "steps": 1,
                    "exec_ms": 1.0,
                    "exec_ms_p95": 1.0,
                    "jerk": 0.0,
                    "comfort": 1.0,
                    "min_ped_distance": 1.0,
                    "impact_speed": 0.0,
                }
            )
    fig = scenario_bars(per_scenario(pd.DataFrame(rows)))
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert legend == ["hylear", "ttc"]
    assert any("ff3f95a78ad0c5f9" in t.get_text() for t in fig.texts)
    # the intervals are drawn: one error bar per bar, Wilson's
    bars = [c for c in fig.axes[0].containers if isinstance(c, BarContainer)]
    assert len(bars) == 2 and all(c.errorbar is not None for c in bars)
