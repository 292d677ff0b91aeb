"""The figures of docs/results.md and analysis/table1.ipynb: per-scenario bars, binned crash heat maps.

Heat maps bin the scene grid (pedestrian speed m/s across, trigger distance m up) into equal-width
cells, as many per axis as the scenes allow (about ``SCENES_PER_CELL`` scenes a cell, between
``MIN_BINS`` and ``MAX_BINS``), so that a sparse split (50 scenes a scenario) shows regions rather than
scattered single cells; the colour is the crash rate of a cell, the text in it crashes/scenes.
Scenarios 11 and 12 (car speed) get a crash-rate curve over binned car speeds.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

#: Heat-map binning: scenes aimed at per cell, and the bounds on bins per axis.
SCENES_PER_CELL = 3
MIN_BINS = 3
MAX_BINS = 9
#: At most this many cells get their crashes/scenes written in; beyond, only cells with crashes.
ANNOTATE_CELLS = 36
#: Car-speed bins of 11 and 12 (km/h).
CAR_SPEED_BIN = 2.0


def bins_for(scenes_per_scenario: int) -> int:
    """Bins per axis for a scenario with this many scenes (about SCENES_PER_CELL a cell)."""
    n = round(math.sqrt(max(scenes_per_scenario, 1) / SCENES_PER_CELL))
    return int(min(max(n, MIN_BINS), MAX_BINS))


def binned_crashes(d: pd.DataFrame, speed_edges: np.ndarray, trigger_edges: np.ndarray):
    """(crashes, scenes) per cell (trigger bin, speed bin) of one method's episodes of one scenario."""
    ok = d[d["status"] == "ok"]
    sx = np.clip(np.digitize(ok["ped_speed"].to_numpy(float), speed_edges) - 1, 0, len(speed_edges) - 2)
    ty = np.clip(np.digitize(ok["trigger"].to_numpy(float), trigger_edges) - 1, 0, len(trigger_edges) - 2)
    shape = (len(trigger_edges) - 1, len(speed_edges) - 1)
    scenes = np.zeros(shape, dtype=int)
    crashes = np.zeros(shape, dtype=int)
    np.add.at(scenes, (ty, sx), 1)
    np.add.at(crashes, (ty, sx), ok["crash"].fillna(False).to_numpy(bool).astype(int))
    return crashes, scenes


def _edges(values: pd.Series, n: int) -> np.ndarray:
    lo, hi = float(values.min()), float(values.max())
    if hi <= lo:
        hi = lo + 1.0
    pad = (hi - lo) / (2 * max(n * 4, 1))
    return np.linspace(lo - pad, hi + pad, n + 1)


def crash_heatmaps(episodes: pd.DataFrame, methods: list[str] | None = None):
    """One panel per (pedestrian scenario, method); returns the figure (None without such scenarios)."""
    import matplotlib.pyplot as plt

    ok = episodes[(episodes["status"] == "ok") & episodes["ped_speed"].notna()]
    if ok.empty:
        return None
    methods = methods or sorted(ok["method_label"].unique())
    scenarios = sorted(ok["scenario"].unique())
    fig, axes = plt.subplots(
        len(scenarios),
        len(methods),
        figsize=(2.9 * len(methods) + 1.2, 2.4 * len(scenarios)),
        squeeze=False,
        constrained_layout=True,
    )
    mesh = None
    for i, scenario in enumerate(scenarios):
        sc = ok[ok["scenario"] == scenario]
        n = bins_for(int(sc.groupby("method_label").size().max()))
        speed_edges, trigger_edges = _edges(sc["ped_speed"], n), _edges(sc["trigger"], n)
        for j, method in enumerate(methods):
            ax = axes[i][j]
            crashes, scenes = binned_crashes(sc[sc["method_label"] == method], speed_edges, trigger_edges)
            with np.errstate(invalid="ignore", divide="ignore"):
                rate = np.where(scenes > 0, crashes / scenes, np.nan)
            mesh = ax.pcolormesh(
                speed_edges,
                trigger_edges,
                np.ma.masked_invalid(rate),
                cmap="Reds",
                vmin=0,
                vmax=1,
                edgecolors="white",
                linewidth=0.5,
            )
            cx = (speed_edges[:-1] + speed_edges[1:]) / 2
            cy = (trigger_edges[:-1] + trigger_edges[1:]) / 2
            every = scenes.size <= ANNOTATE_CELLS
            for r in range(scenes.shape[0]):
                for c in range(scenes.shape[1]):
                    if scenes[r, c] and (every or crashes[r, c]):
                        dark = rate[r, c] > 0.6
                        ax.text(
                            cx[c],
                            cy[r],
                            f"{crashes[r, c]}/{scenes[r, c]}",
                            ha="center",
                            va="center",
                            fontsize=6,
                            color="white" if dark else "black",
                        )
            ax.set_xticks(np.round(speed_edges[:: max(1, n // 4)], 1))
            ax.set_yticks(np.round(trigger_edges[:: max(1, n // 4)], 0))
            ax.tick_params(labelsize=7)
            ax.set_title(f"{scenario} · {method}", fontsize=9)
            if j == 0:
                ax.set_ylabel("trigger distance (m)", fontsize=8)
            if i == len(scenarios) - 1:
                ax.set_xlabel("pedestrian speed (m/s)", fontsize=8)
    fig.colorbar(mesh, ax=axes, shrink=0.5, label="crash rate (text: crashes/scenes)")
    return fig


def car_speed_curves(episodes: pd.DataFrame, methods: list[str] | None = None):
    """Crash rate over binned car speed for 11 and 12 (None without them)."""
    import matplotlib.pyplot as plt

    ok = episodes[(episodes["status"] == "ok") & episodes["car_speed_kmh"].notna()]
    if ok.empty:
        return None
    methods = methods or sorted(ok["method_label"].unique())
    scenarios = sorted(ok["scenario"].unique())
    fig, axes = plt.subplots(1, len(scenarios), figsize=(5 * len(scenarios), 3), squeeze=False, constrained_layout=True)
    for ax, scenario in zip(axes[0], scenarios, strict=True):
        d = ok[ok["scenario"] == scenario]
        bins = np.floor(d["car_speed_kmh"].to_numpy(float) / CAR_SPEED_BIN) * CAR_SPEED_BIN + CAR_SPEED_BIN / 2
        d = d.assign(bin=bins, crash=d["crash"].fillna(False).astype(float))
        for method in methods:
            g = d[d["method_label"] == method].groupby("bin")["crash"].agg(["mean", "size"])
            ax.plot(g.index, g["mean"], marker="o", label=f"{method}")
        ax.set_title(f"{scenario}: crash rate over the car speed ({CAR_SPEED_BIN:g} km/h bins)", fontsize=9)
        ax.set_xlabel("car speed (km/h)")
        ax.set_ylim(-0.05, 1.05)
        ax.legend(fontsize=7)
    return fig


def scenario_bars(scen: pd.DataFrame):
    """Crash % and near-miss % per scenario and method with 95 % Wilson intervals (``per_scenario``)."""
    import matplotlib.pyplot as plt

    methods = list(scen["method"].unique())
    scenarios = sorted(scen["scenario"].unique())
    fig, axes = plt.subplots(1, 2, figsize=(13, 3.8), sharex=True, constrained_layout=True)
    width = 0.8 / max(len(methods), 1)
    x = np.arange(len(scenarios))
    for ax, name, title, limit in ((axes[0], "crash", "crash %", 5), (axes[1], "near_miss", "near-miss %", 10)):
        for j, method in enumerate(methods):
            s = scen[scen["method"] == method].set_index("scenario").reindex(scenarios)
            pct = s[f"{name}_pct"].to_numpy(dtype=float)
            err = np.vstack([pct - s[f"{name}_lo"].to_numpy(dtype=float), s[f"{name}_hi"].to_numpy(dtype=float) - pct])
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                pct,
                width,
                yerr=np.clip(np.nan_to_num(err), 0, None),
                capsize=2,
                label=method,
            )
        ax.axhline(limit, color="grey", ls=":", lw=1)
        ax.set_xticks(x, scenarios)
        ax.set_title(f"{title} (95 % Wilson intervals; dotted: the SI limit)", fontsize=9)
        ax.set_xlabel("scenario")
    axes[0].legend(fontsize=8)
    return fig
