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


#: (method, crash probability, exec ms, parts of 50 it ran): is-despot-p ran one part more than the others
PLAN = (("constant", 0.4, 0.01, (0, 1)), ("is-despot-p", 0.08, 9.0, (0, 1, 2)), ("hylear", 0.05, 1.0, (0, 1)))


def constructed_results(folder: Path) -> None:
    """Parts 0 and 1 of 50 of the test split for three methods in the committed layout
    (``test/part-II-of-50/<method>.parquet``), seeded random outcomes; is-despot-p also ran part 2 (the
    notebook compares on the shared scenes). hylear's weights are named by a hash, as shipped rows are."""
    rng = np.random.default_rng(0)
    for method, p_crash, exec_ms, parts in PLAN:
        for part in parts:
            write_part(folder, method, part, p_crash, exec_ms, rng)


def write_part(folder: Path, method: str, part: int, p_crash: float, exec_ms: float, rng) -> None:
    label = f"{method}:weights=0123456789abcdef" if method == "hylear" else method
    rows = []
    for scene in part_scenes(split_scenes("test"), part, 50):
        crash = bool(rng.random() < p_crash)
        rows.append(
            {
                "method": method,
                "options": '{"weights": "0123456789abcdef"}' if method == "hylear" else "{}",
                "method_label": label,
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
    out = folder / "test" / f"part-{part:02d}-of-50" / f"{method}.parquet"
    write_results(pd.DataFrame(rows), out, {"split": "test", "part": f"{part}/50"})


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
    assert "test split, stratified parts 0,1 of 50" in text and "510 of 12,622 scenes, not the full split" in text
    # is-despot-p's part 2 of 50 (254 scenes) is left out, and said so
    assert "common scenes only: the 510 scenes all 3 rows ran; 254 episodes on other scenes left out" in text
    assert "| method" in text and "constant" in text and "is-despot-p" in text
    # the SI with its interval and the per-scenario verdicts (constant crashes 40 %: every scenario fails)
    assert "SI 95% CI" in text and "clear / noise / fail" in text
    assert "- **constant**: SI 0/12 [0, 0]; 0 scenarios pass clearly" in text
    verdicts = next(line for line in text.splitlines() if line.startswith("| constant ") and "fail" in line)
    assert verdicts.count("fail") >= 9
    assert "ours / paper" in text and "21.01" in text  # the paper's crash % of IS-DESPOT-p beside ours
    assert "hylear vs is-despot-p" in text
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 3  # bars, heat maps, car-speed curves
