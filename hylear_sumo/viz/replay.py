"""Draw an episode from above: lanes, sidewalks, crossings, the ego, the other actors, visible and
hidden pedestrians, the planned path and the hybrid planner's candidate paths (dashed, as of its
latest replanning), and a speed/acceleration panel.

The episode comes from its stored trace (``bench --traces``) or, when none was kept, is re-simulated
from its stored scene, method, options and seed (the benchmark is deterministic) and checked against
the stored outcome. ``.gif``: an animation at real time (``fps`` frames per second of simulated time);
``.png``: a strip of ``frames`` snapshots spread over the episode above the speed panel.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from hylear_sumo import config  # noqa: E402
from hylear_sumo.errors import UserError
from hylear_sumo.outputs import atomic_output

#: The view follows the ego: this many metres wide and high, centred this far ahead of it.
VIEW_WIDTH = 64.0
VIEW_HEIGHT = 34.0
VIEW_AHEAD = 14.0
COLOURS = {
    "offroad": "#e9e4d8",
    "road": "#6e6e6e",
    "sidewalk": "#c9c9c9",
    "crossing": "#f4f4f4",
    "ego": "#d62728",
    "vehicle": "#1f77b4",
    "ped_visible": "#2ca02c",
    "ped_hidden": "#ff7f0e",
    "path": "#9467bd",
    "candidate": "#bcbd22",
    "lane_route": "#ffffff",
}


class ReplayError(UserError, ValueError):
    """The episode cannot be drawn (unknown id, an error episode, a bad output name)."""


# --- getting the trace ---------------------------------------------------------------------------------
def resimulate(row: dict) -> tuple[pd.DataFrame, str | None]:
    """Re-run a stored episode in this process; returns its trace and a mismatch note (or None)."""
    from hylear_sumo.metrics.trace import PathRecorder, trace_frame
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.runner.methods import MethodSpec, load_plugins
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.sim.session import Session

    load_plugins()
    spec = MethodSpec(row["method"], json.loads(row["options"]))
    scene = Scene(
        row["scenario"], ped_speed=row["ped_speed"], trigger=row["trigger"], car_speed_kmh=row["car_speed_kmh"]
    )
    recorder = PathRecorder(spec.make())
    with Session(seed=int(row["seed"])) as session:
        result = run_episode(scene, recorder, session, seed=int(row["seed"]))
    m = result.metrics
    mismatch = None
    if row["status"] == "ok":
        diffs = [
            f"{k}: stored {row[k]!r}, now {v!r}"
            for k, v in (("crash", int(m.crash)), ("goal", int(m.goal)), ("steps", m.steps))
            if row[k] is not None and int(row[k]) != int(v)
        ]
        mismatch = "; ".join(diffs) or None
    return trace_frame(result, recorder), mismatch


def episode_trace(store_path, episode_id: int, resimulate_always: bool = False) -> tuple[dict, pd.DataFrame, dict]:
    from hylear_sumo.runner.store import Store

    with Store(store_path, readonly=True) as store:
        row = store.episode(episode_id)
        trace = None if resimulate_always else store.read_trace(episode_id)
    info = {"source": "stored trace"}
    if trace is None:
        trace, mismatch = resimulate(row)
        info = {"source": "re-simulated", "mismatch": mismatch}
    return row, trace, info


# --- drawing ---------------------------------------------------------------------------------------------
def _segment_quads(shape: np.ndarray, width: float) -> list[np.ndarray]:
    quads = []
    for a, b in zip(shape[:-1], shape[1:], strict=True):
        d = b - a
        n = float(np.hypot(*d))
        if n < 1e-9:
            continue
        normal = np.array([-d[1], d[0]]) / n * (width / 2.0)
        u = d / n * 0.05
        quads.append(np.array([a - u + normal, b + u + normal, b + u - normal, a - u - normal]))
    return quads


def _network_layers(layout: str) -> dict[str, list[np.ndarray]]:
    from hylear_sumo.sim.network import Network

    net = Network(layout)
    layers: dict[str, list[np.ndarray]] = {"sidewalk": [], "road": [], "crossing": []}
    for lane in net.lanes():
        if lane.function == "walkingarea" and len(lane.shape) >= 3:
            layers["sidewalk"].append(lane.shape)
        elif lane.function == "crossing":
            layers["crossing"] += _segment_quads(lane.shape, lane.width)
        elif lane.sidewalk:
            layers["sidewalk"] += _segment_quads(lane.shape, lane.width)
        else:
            layers["road"] += _segment_quads(lane.shape, lane.width)
    layers["road"] += [s for s in net.junction_shapes()]
    return layers


def _route_line(scenario_id: str) -> np.ndarray | None:
    try:
        from hylear_sumo.scenarios.catalogue import get_scenario
        from hylear_sumo.sim.network import Network

        spec = get_scenario(scenario_id)
        return np.asarray(Network(spec.layout).centre_line(spec.ego.edges, spec.ego.lane_index).points)
    except Exception:  # noqa: BLE001 - the route line is decoration
        return None


def _box(x: float, y: float, heading: float, length: float, width: float) -> np.ndarray:
    c, s = math.cos(heading), math.sin(heading)
    hl, hw = length / 2.0, width / 2.0
    local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
    return local @ np.array([[c, s], [-s, c]]) + [x, y]


def _actors(trace: pd.DataFrame) -> list[str]:
    return [c[:-2] for c in trace.columns if c.endswith("_x") and c != "path_x" and f"{c[:-2]}_visible" in trace]


def _candidate_rows(trace: pd.DataFrame) -> list[list[dict]]:
    """Per row, the planner's candidate paths of its latest replanning step (empty before the first)."""
    rows, current = [], []
    column = trace["candidates"] if "candidates" in trace else [None] * len(trace)
    for text in column:
        if isinstance(text, str) and text:
            current = json.loads(text)
        rows.append(current)
    return rows


class _TopView:
    """Artists of one top view, updated per frame."""

    def __init__(self, ax, trace: pd.DataFrame, layers: dict, route: np.ndarray | None) -> None:
        self.ax, self.trace = ax, trace
        ax.set_facecolor(COLOURS["offroad"])
        for name, z in (("sidewalk", 1), ("road", 2), ("crossing", 3)):
            if layers[name]:
                ax.add_collection(PolyCollection(layers[name], facecolors=COLOURS[name], edgecolors="none", zorder=z))
        if route is not None:
            ax.plot(route[:, 0], route[:, 1], ls=(0, (4, 4)), lw=0.8, color=COLOURS["lane_route"], zorder=4)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        (self.past,) = ax.plot([], [], color=COLOURS["ego"], lw=1.0, alpha=0.6, zorder=5)
        (self.path,) = ax.plot([], [], color=COLOURS["path"], lw=1.6, zorder=6)
        self.candidates = _candidate_rows(trace)
        n_lines = max((len(c) for c in self.candidates), default=0)
        self.candidate_lines = [
            ax.plot([], [], color=COLOURS["candidate"], lw=0.9, ls=(0, (3, 2)), zorder=5.5)[0] for _ in range(n_lines)
        ]
        self.ego = Polygon(np.zeros((4, 2)), closed=True, fc=COLOURS["ego"], ec="black", lw=0.6, zorder=8)
        ax.add_patch(self.ego)
        self.actor_ids = _actors(trace)
        self.patches = {}
        for aid in self.actor_ids:
            if aid.startswith("ped"):
                patch = Circle((0, 0), max(config.PEDESTRIAN_RADIUS, 0.45), zorder=9, lw=1.0)
            else:
                patch = Polygon(np.zeros((4, 2)), closed=True, fc=COLOURS["vehicle"], ec="black", lw=0.6, zorder=7)
            ax.add_patch(patch)
            self.patches[aid] = patch
        self.label = ax.text(
            0.01,
            0.98,
            "",
            transform=ax.transAxes,
            va="top",
            ha="left",
            fontsize=8,
            zorder=10,
            bbox={"fc": "white", "alpha": 0.7, "lw": 0},
        )

    def draw(self, i: int) -> None:
        r = self.trace.iloc[i]
        x, y, h = float(r["x"]), float(r["y"]), float(r["heading"])
        self.ego.set_xy(_box(x, y, h, config.EGO_LENGTH, config.EGO_WIDTH))
        self.past.set_data(self.trace["x"].iloc[: i + 1], self.trace["y"].iloc[: i + 1])
        px = r.get("path_x") if "path_x" in self.trace else None
        if px is not None and not (isinstance(px, float) and math.isnan(px)) and len(px):
            self.path.set_data(px, r["path_y"])
        else:
            self.path.set_data([], [])
        cands = self.candidates[i]
        for k, line in enumerate(self.candidate_lines):
            pts = cands[k]["points"] if k < len(cands) and cands[k].get("points") else []
            line.set_data([p[0] for p in pts], [p[1] for p in pts])
        for aid, patch in self.patches.items():
            ax_, ay = float(r[f"{aid}_x"]), float(r[f"{aid}_y"])
            if aid.startswith("ped"):
                visible = bool(r[f"{aid}_visible"])
                patch.center = (ax_, ay)
                patch.set_facecolor(COLOURS["ped_visible"] if visible else "none")
                patch.set_edgecolor(COLOURS["ped_visible"] if visible else COLOURS["ped_hidden"])
                patch.set_linestyle("-" if visible else "--")
            else:
                patch.set_xy(_box(ax_, ay, float(r[f"{aid}_heading"]), config.CAR_LENGTH, config.CAR_WIDTH))
        cx, cy = x + VIEW_AHEAD * math.cos(h), y + VIEW_AHEAD * math.sin(h)
        self.ax.set_xlim(cx - VIEW_WIDTH / 2, cx + VIEW_WIDTH / 2)
        self.ax.set_ylim(cy - VIEW_HEIGHT / 2, cy + VIEW_HEIGHT / 2)
        flags = [name for name in ("crash", "near_miss", "goal") if bool(r[name])]
        self.label.set_text(f"t {r['time']:.2f} s  v {r['speed']:.2f} m/s" + (f"  {' '.join(flags)}" if flags else ""))


def _speed_panel(ax, trace: pd.DataFrame):
    t = trace["time"].to_numpy()
    ax.plot(t, trace["speed"], color="black", lw=1.2, label="speed m/s")
    ax.set_xlabel("time s")
    ax.set_ylabel("speed m/s")
    ax.set_xlim(t[0], max(t[-1], 1e-3))
    ax.set_ylim(-0.5, config.SPEED_LIMIT + 1.0)
    ax2 = ax.twinx()
    ax2.step(t, trace["accel"], where="post", color=COLOURS["ego"], lw=1.0, label="accel m/s²")
    ax2.set_ylabel("accel m/s²", color=COLOURS["ego"])
    ax2.set_ylim(config.BRAKE_ACCEL - 0.5, config.ACCELERATE_ACCEL + 0.5)
    return ax.axvline(t[0], color="grey", lw=1.0)


def _title(row: dict, info: dict) -> str:
    outcome = "crash" if row.get("crash") else ("goal" if row.get("goal") else "step limit")
    return (
        f"episode {row['id']}: {row['method_label']} on {row['scene_key']} seed {row['seed']} - {outcome}"
        f" ({info['source']})"
    )


def replay_episode(
    store_path, episode_id: int, out: Path, frames: int = 6, fps: int = 10, resimulate: bool = False
) -> dict:
    """Draw episode ``episode_id`` of the store into ``out`` (.gif or .png).

    Returns where the trace came from, the frames drawn and the trace's rows.
    """
    out = Path(out)
    row, trace, info = episode_trace(store_path, episode_id, resimulate)
    if row["status"] != "ok" and info["source"] != "re-simulated":
        raise ReplayError(f"episode {episode_id} ended in an error: {row['error']}")
    from hylear_sumo.scenarios.catalogue import get_scenario

    layers = _network_layers(get_scenario(row["scenario"]).layout)
    route = _route_line(row["scenario"])
    n = len(trace)
    if out.suffix.lower() == ".png":
        picks = np.unique(np.linspace(0, n - 1, max(1, frames)).round().astype(int))
        fig = plt.figure(figsize=(3.2 * len(picks), 4.6))
        grid = fig.add_gridspec(2, len(picks), height_ratios=[2.2, 1.0], hspace=0.25, wspace=0.04)
        for j, i in enumerate(picks):
            _TopView(fig.add_subplot(grid[0, j]), trace, layers, route).draw(int(i))
        panel = fig.add_subplot(grid[1, :])
        _speed_panel(panel, trace)
        for i in picks:
            panel.axvline(trace["time"].iloc[int(i)], color="grey", lw=0.8, ls=":")
        fig.suptitle(_title(row, info), fontsize=9)
        try:
            with atomic_output(out) as tmp:  # whole or not at all (a full device: one line, no partial file)
                fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
        finally:
            plt.close(fig)
    elif out.suffix.lower() == ".gif":
        from matplotlib.animation import FuncAnimation, PillowWriter

        stride = max(1, round(1.0 / (fps * config.STEP_LENGTH)))
        picks = list(range(0, n, stride))
        if picks[-1] != n - 1:
            picks.append(n - 1)
        fig = plt.figure(figsize=(7.0, 5.4))
        grid = fig.add_gridspec(2, 1, height_ratios=[2.2, 1.0], hspace=0.3)
        view = _TopView(fig.add_subplot(grid[0]), trace, layers, route)
        cursor = _speed_panel(fig.add_subplot(grid[1]), trace)
        fig.suptitle(_title(row, info), fontsize=8)

        def frame(k: int):
            view.draw(picks[k])
            t = float(trace["time"].iloc[picks[k]])
            cursor.set_xdata([t, t])
            return ()

        try:
            with atomic_output(out) as tmp:
                FuncAnimation(fig, frame, frames=len(picks), blit=False).save(tmp, writer=PillowWriter(fps=fps), dpi=80)
        finally:
            plt.close(fig)
    else:
        raise ReplayError(f"output must end in .gif or .png, got {out}")
    info["frames"] = len(picks)  # drawn
    info["rows"] = n  # of the trace
    return info
