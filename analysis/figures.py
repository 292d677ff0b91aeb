"""The figures of docs/results.md from committed results files, as PNGs (the notebook shows the same ones).

python analysis/figures.py [--results results/test] [--out docs/figures] [--per-method]

Rows that ran on different scenes are drawn on the scenes they all ran (said on the last line).
``--per-method`` also writes one heat-map figure per method (``crash_heatmaps-<method>.png``), its
scenarios in rows of five: at thousands of scenes a row the cells' text is readable there.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from hylear_sumo.reporting.figures import car_speed_curves, crash_heatmaps, scenario_bars, short_names  # noqa: E402
from hylear_sumo.reporting.table import common_scenes, load_episodes, per_scenario  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results/test", help="results files, folders or globs, comma-separated")
    parser.add_argument("--out", type=Path, default=Path("docs/figures"))
    parser.add_argument("--split", default=None)
    parser.add_argument("--per-method", action="store_true", help="also one heat-map figure per method")
    parser.add_argument("--dpi", type=int, default=80)
    args = parser.parse_args()
    episodes, left_out = common_scenes(load_episodes(split=args.split, results=args.results.split(",")))
    methods = sorted(episodes["method_label"].unique())
    args.out.mkdir(parents=True, exist_ok=True)
    figures = {
        "scenario_bars": scenario_bars(per_scenario(episodes)),
        "crash_heatmaps": crash_heatmaps(episodes, methods),
        "car_speed": car_speed_curves(episodes, methods),
    }
    if args.per_method:
        for method, short in short_names(methods).items():
            safe = re.sub(r"[^A-Za-z0-9._-]+", "-", short).strip("-")
            figures[f"crash_heatmaps-{safe}"] = crash_heatmaps(episodes, [method])
    for name, fig in figures.items():
        if fig is not None:
            fig.savefig(args.out / f"{name}.png", dpi=args.dpi, bbox_inches="tight")
            print(args.out / f"{name}.png")
    if left_out:
        print(f"{left_out} episodes on scenes not every method ran left out")


if __name__ == "__main__":
    main()
