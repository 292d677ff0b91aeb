"""analysis/table1.ipynb runs headless (nbclient) on a small constructed set of results files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hylear_sumo.runner.results import write_results
from hylear_sumo.scenarios.coverage import part_scenes
from hylear_sumo.scenarios.scenes import split_scenes

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")

NOTEBOOK = Path(__file__).resolve().parents[1] / "analysis" / "table1.ipynb"


def constructed_results(folder: Path) -> None:
    """Part 0/50 of the test split for three methods, seeded random outcomes, one file per method
    (hylear runs one scene fewer: the notebook compares on the shared scenes)."""
    rng = np.random.default_rng(0)
    scenes = part_scenes(split_scenes("test"), 0, 50)
    for method, p_crash, exec_ms in (("constant", 0.4, 0.01), ("is-despot-p", 0.08, 9.0), ("hylear", 0.05, 1.0)):
        rows = []
        for scene in scenes[: -1 if method == "hylear" else None]:
            crash = bool(rng.random() < p_crash)
            rows.append(
                {
                    "method": method,
                    "options": "{}",
                    "method_label": method,
                    "method_version": "t",
                    "scenario": scene.scenario,
                    "scene_key": scene.key,
                    "ped_speed": scene.ped_speed,
                    "trigger": scene.trigger,
                    "car_speed_kmh": scene.car_speed_kmh,
                    "split": "test",
                    "seed": 0,
                    "status": "ok",
                    "crash": crash,
                    "near_miss": not crash and rng.random() < 0.1,
                    "goal": not crash,
                    "ttg": None if crash else 12.0,
                    "duration": 12.0,
                    "steps": 240,
                    "jerk": 1.0,
                    "jerk_norm": 0.25,
                    "perceived_risk": 0.1,
                    "comfort": 1 / 0.35 + rng.random(),
                    "exec_ms": exec_ms,
                    "exec_ms_p95": exec_ms,
                    "wall_s": 1.0,
                    "training_time_s": 3600.0 if method == "hylear" else None,
                }
            )
        write_results(pd.DataFrame(rows), folder / "test" / "part-00-of-50" / f"{method}.parquet", {"split": "test"})


@pytest.mark.slow
def test_notebook_executes(tmp_path, monkeypatch):
    constructed_results(tmp_path)
    monkeypatch.setenv("HYLEAR_RESULTS", str(tmp_path / "test"))
    monkeypatch.delenv("HYLEAR_STORE", raising=False)
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(
        nb, timeout=180, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}}
    ).execute()
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    text = "".join(str(o.get("data", {}).get("text/markdown", "")) + str(o.get("text", "")) for o in outputs)
    assert "test split, a subset: 255 of 12,622 scenes" in text and "not the full split" in text  # part 0/50 less one
    assert "| method" in text and "constant" in text and "is-despot-p" in text
    assert "ours / paper" in text and "21.01" in text  # the paper's crash % of IS-DESPOT-p beside ours
    assert "hylear vs is-despot-p" in text and "episodes on scenes not every method ran left out" in text
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 3  # bars, heat maps, car-speed curves
