"""The figures of docs/results.md and analysis/table1.ipynb: per-scenario bars, binned crash heat maps.

Methods are named by their short name in titles and legends (the label less its ``weights=<hash>``
option: ``hylear``, ``ttc:path=hybrid``); the weights' hashes go into the figure's caption, so a figure
still says which weights each row is.

Heat maps bin the scene grid (pedestrian speed m/s across, trigger distance m up) along the grid's own
values: each axis's distinct values are split into consecutive groups of (nearly) equal count, the cell
edges half-way between groups, so every cell holds the same share of the grid and a stratified part
fills it (equal-width bins over a lattice leave some cells a value more than others, or none). The
number of cells is about a scenario's scenes / ``config.HEATMAP_SCENES_PER_CELL``, shared between the
axes in proportion to their distinct values, within ``config.HEATMAP_MIN_BINS`` to
``config.HEATMAP_MAX_BINS`` per axis, and fewer where a cell would stay empty; the colour is the crash
rate of a cell, the text in it crashes/scenes. Scenarios 11 and 12 (car speed) get a crash-rate curve
over binned car speeds with Wilson intervals.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from hylear_sumo import config

_WEIGHTS = re.compile(r"(?:^|;)weights=([0-9a-f]+)(?=;|$)")


def short_names(labels) -> dict[str, str]:
    """Each label's name for titles and legends: without its ``weights=<hash>`` option; a label whose
    short name another label shares keeps the full label."""
    labels = list(dict.fromkeys(labels))
    short = {}
    for label in labels:
        name, _, options = label.partition(":")
        rest = ";".join(o for o in options.split(";") if o and not o.startswith("weights="))
        short[label] = f"{name}:{rest}" if rest else name
    counts = pd.Series(list(short.values())).value_counts()
    return {label: (s if counts[s] == 1 else label) for label, s in short.items()}


def weights_caption(labels) -> str | None:
    """``weights: hylear ff3f95a78ad0c5f9, ...`` for the labels that name weights (None without any)."""
    names = short_names(labels)
    found = []
    for label in dict.fromkeys(labels):
        _, _, options = label.partition(":")
        m = _WEIGHTS.search(options)
        if m:
            found.append(f"{names[label]} {m.group(1)}")
    return "weights: " + ", ".join(found) if found else None


def _caption(fig, labels, extra: str | None = None) -> None:
    text = "; ".join(t for t in (weights_caption(labels), extra) if t)
    if text:
        fig.text(0.01, 0.0, text, ha="left", va="top", fontsize=8, wrap=True)


def bins_for(scenes_per_scenario: int) -> int:
    """Cells a scenario with this many scenes is binned into (about HEATMAP_SCENES_PER_CELL a cell)."""
    return max(1, round(max(scenes_per_scenario, 1) / config.HEATMAP_SCENES_PER_CELL))


def axis_bins(cells: int, values_x: int, values_y: int) -> tuple[int, int]:
    """Bins per axis for about ``cells`` cells, shared in proportion to the axes' distinct values."""
    lo, hi = config.HEATMAP_MIN_BINS, config.HEATMAP_MAX_BINS
    nx = round(math.sqrt(cells * values_x / max(values_y, 1)))
    ny = round(cells / max(nx, 1))
    return (
        int(min(max(nx, lo), hi, max(values_x, 1))),
        int(min(max(ny, lo), hi, max(values_y, 1))),
    )


def grid_edges(values, n: int) -> np.ndarray:
    """``n`` + 1 edges that split the distinct ``values`` into ``n`` consecutive groups of nearly equal
    count, half-way between groups (the outer edges half a step beyond the extreme values)."""
    u = np.unique(np.asarray(values, dtype=float))
    if u.size == 1:
        return np.array([u[0] - 0.5, u[0] + 0.5])
    step = float(np.min(np.diff(u)))
    groups = np.array_split(u, min(n, u.size))
    inner = [(a[-1] + b[0]) / 2 for a, b in zip(groups[:-1], groups[1:], strict=True)]
    return np.array([u[0] - step / 2, *inner, u[-1] + step / 2])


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


def scenario_grid(sc: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Speed and trigger edges for one scenario's episodes (every method's): the most cells, up to
    :func:`bins_for` of its scenes per method, that leave no cell without a scene."""
    per_method = int(sc.groupby("method_label").size().max())
    speeds, triggers = sc["ped_speed"].to_numpy(float), sc["trigger"].to_numpy(float)
    nx, ny = axis_bins(bins_for(per_method), np.unique(speeds).size, np.unique(triggers).size)
    while True:
        sx, ty = grid_edges(speeds, nx), grid_edges(triggers, ny)
        _, scenes = binned_crashes(sc.assign(status="ok", crash=False), sx, ty)
        if scenes.all() or (nx <= config.HEATMAP_MIN_BINS and ny <= config.HEATMAP_MIN_BINS):
            return sx, ty
        if nx * len(ty) >= ny * len(sx):  # drop a bin from the axis with more per distinct value
            nx = max(nx - 1, 1)
        else:
            ny = max(ny - 1, 1)


def crash_heatmaps(episodes: pd.DataFrame, methods: list[str] | None = None, columns: int = 5):
    """One panel per (pedestrian scenario, method): scenarios down and methods across; for one method,
    its scenarios in rows of ``columns``. Returns the figure (None without such scenarios)."""
    import matplotlib.pyplot as plt

    ok = episodes[(episodes["status"] == "ok") & episodes["ped_speed"].notna()]
    if ok.empty:
        return None
    methods = methods or sorted(ok["method_label"].unique())
    names = short_names(methods)
    scenarios = sorted(ok["scenario"].unique())
    panels = [(s, m) for s in scenarios for m in methods]
    rows, cols = (len(scenarios), len(methods)) if len(methods) > 1 else (math.ceil(len(scenarios) / columns), columns)
    cols = min(cols, len(panels))
    fig, axes = plt.subplots(rows, cols, figsize=(2.9 * cols + 1.2, 2.5 * rows), squeeze=False, constrained_layout=True)
    for ax in axes.flat[len(panels) :]:
        ax.set_visible(False)
    mesh = None
    grids = {s: scenario_grid(ok[ok["scenario"] == s]) for s in scenarios}
    for k, (scenario, method) in enumerate(panels):
        ax = axes.flat[k]
        speed_edges, trigger_edges = grids[scenario]
        sc = ok[(ok["scenario"] == scenario) & (ok["method_label"] == method)]
        crashes, scenes = binned_crashes(sc, speed_edges, trigger_edges)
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
        every = scenes.size <= config.HEATMAP_ANNOTATE_CELLS
        size = 7 if scenes.size <= 24 else 5.5
        for r, c in zip(*np.nonzero(scenes), strict=True):
            if every or crashes[r, c]:
                dark = rate[r, c] > 0.6
                ax.text(
                    cx[c],
                    cy[r],
                    f"{crashes[r, c]}/{scenes[r, c]}",
                    ha="center",
                    va="center",
                    fontsize=size,
                    color="white" if dark else "black",
                )
        ax.set_xticks(np.round(np.linspace(speed_edges[0], speed_edges[-1], 4), 1))
        ax.set_yticks(np.round(np.linspace(trigger_edges[0], trigger_edges[-1], 4), 0))
        ax.tick_params(labelsize=7)
        ax.set_title(f"{scenario} · {names[method]}: {int(crashes.sum())}/{int(scenes.sum())}", fontsize=9)
        if k % cols == 0:
            ax.set_ylabel("trigger distance (m)", fontsize=8)
        if k + cols >= len(panels):
            ax.set_xlabel("pedestrian speed (m/s)", fontsize=8)
    fig.colorbar(mesh, ax=axes, shrink=0.5 if rows > 2 else 0.9, label="crash rate (text: crashes/scenes)")
    _caption(fig, methods, "title: scenario · method: crashes/scenes")
    return fig


def car_speed_curves(episodes: pd.DataFrame, methods: list[str] | None = None):
    """Crash rate over binned car speed for 11 and 12, with 95 % Wilson intervals (None without them)."""
    import matplotlib.pyplot as plt

    from hylear_sumo.reporting.table import wilson_counts

    ok = episodes[(episodes["status"] == "ok") & episodes["car_speed_kmh"].notna()]
    if ok.empty:
        return None
    methods = methods or sorted(ok["method_label"].unique())
    names = short_names(methods)
    scenarios = sorted(ok["scenario"].unique())
    fig, axes = plt.subplots(
        1, len(scenarios), figsize=(6 * len(scenarios) + 2, 3.6), squeeze=False, constrained_layout=True
    )
    width = config.HEATMAP_CAR_SPEED_BIN
    offsets = (np.arange(len(methods)) - (len(methods) - 1) / 2) * width * 0.6 / max(len(methods), 1)
    for ax, scenario in zip(axes[0], scenarios, strict=True):
        d = ok[ok["scenario"] == scenario]
        bins = np.floor(d["car_speed_kmh"].to_numpy(float) / width) * width + width / 2
        d = d.assign(bin=bins, crash=d["crash"].fillna(False).astype(int))
        for method, dx in zip(methods, offsets, strict=True):
            g = d[d["method_label"] == method].groupby("bin")["crash"].agg(["sum", "size"])
            if g.empty:
                continue
            lo, hi = np.array([wilson_counts(int(k), int(n)) for k, n in zip(g["sum"], g["size"], strict=True)]).T
            rate = g["sum"] / g["size"]
            ax.errorbar(
                g.index + dx,
                rate,
                yerr=np.clip(np.vstack([rate - lo, hi - rate]), 0, None),  # rounding at 0 and 1
                marker="o",
                ms=3,
                capsize=2,
                lw=1,
                label=names[method],
            )
        n = int(d.groupby("method_label").size().max())
        ax.set_title(f"{scenario}: crash rate over the car speed ({width:g} km/h bins, {n} scenes)", fontsize=9)
        ax.set_xlabel("car speed (km/h)")
        ax.set_ylim(-0.05, 1.05)
    axes[0][-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    _caption(fig, methods, "bars: 95 % Wilson intervals")
    return fig


def scenario_bars(scen: pd.DataFrame):
    """Crash % and near-miss % per scenario and method with 95 % Wilson intervals (``per_scenario``),
    one panel above the other; the SI's lines dotted; scenarios labelled with their scenes."""
    import matplotlib.pyplot as plt

    methods = list(scen["method"].unique())
    names = short_names(methods)
    scenarios = sorted(scen["scenario"].unique())
    fig, axes = plt.subplots(
        2, 1, figsize=(max(12, 1.4 * len(scenarios) + 3), 7.5), sharex=True, constrained_layout=True
    )
    width = 0.84 / max(len(methods), 1)
    x = np.arange(len(scenarios))
    colours = plt.get_cmap("tab10" if len(methods) <= 10 else "tab20")
    panels = (
        (axes[0], "crash", "crash %", config.SI_CRASH_LIMIT),
        (axes[1], "near_miss", "near-miss %", config.SI_NEAR_MISS_LIMIT),
    )
    for ax, name, title, limit in panels:
        for j, method in enumerate(methods):
            s = scen[scen["method"] == method].set_index("scenario").reindex(scenarios)
            pct = s[f"{name}_pct"].to_numpy(dtype=float)
            err = np.vstack([pct - s[f"{name}_lo"].to_numpy(dtype=float), s[f"{name}_hi"].to_numpy(dtype=float) - pct])
            ax.bar(
                x + (j - (len(methods) - 1) / 2) * width,
                pct,
                width,
                yerr=np.clip(np.nan_to_num(err), 0, None),
                error_kw={"elinewidth": 0.7, "capsize": 1.5, "ecolor": "0.25"},
                color=colours(j),
                label=names[method],
            )
        ax.axhline(limit, color="black", ls=":", lw=1)
        ax.set_ylabel(title)
        ax.set_title(f"{title} per scenario (95 % Wilson intervals; dotted: the SI's {limit:g} % line)", fontsize=9)
        ax.grid(axis="y", lw=0.3, alpha=0.5)
    episodes = scen.groupby("scenario")["episodes"].max().reindex(scenarios)
    axes[1].set_xticks(x, [f"{s}\n{int(n)} scenes" for s, n in episodes.items()], fontsize=8)
    axes[1].set_xlabel("scenario")
    axes[0].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    _caption(fig, methods)
    return fig
