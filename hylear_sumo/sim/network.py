"""The SUMO networks: building them with netconvert, reading them with sumolib, and the road raster.

The road raster classifies every cell as off-road, road (driving lanes, junctions, crossings) or
sidewalk (sidewalk lanes and walking areas). The road-departure check and, later, the planner's cost
maps read it; it is built once per layout from the lane shapes and widths of the ``.net.xml``.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.errors import UserError
from hylear_sumo.geometry import Polyline
from hylear_sumo.lazy import lazy_import

geometry_kernel = lazy_import("hylear_sumo.geometry_kernel")  # numba loads on the first footprint lookup

OFFROAD, ROAD, SIDEWALK = 0, 1, 2
#: netconvert options shared by every layout; the build is reproducible from the sources with these.
NETCONVERT_OPTIONS = ("--no-turnarounds", "true", "--offset.disable-normalization", "true")


class NetworkError(UserError, RuntimeError):
    """A network file is missing or cannot be built."""


def network_dir(layout: str) -> Path:
    return config.data_root() / "networks" / layout


def net_file(layout: str) -> Path:
    path = network_dir(layout) / f"{layout}.net.xml"
    if not path.is_file():
        raise NetworkError(f"network file missing: {path} (run 'hylear-sumo networks build')")
    return path


def netconvert_binary() -> str:
    """netconvert from the eclipse-sumo wheel, else from PATH."""
    try:
        import sumo  # the eclipse-sumo wheel

        candidate = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
        if candidate.is_file():
            return str(candidate)
    except ImportError:
        pass
    found = shutil.which("netconvert")
    if not found:
        raise NetworkError("netconvert not found: install eclipse-sumo")
    return found


def build_network(layout: str, out_file: Path | None = None) -> Path:
    """Run netconvert on the plain sources of ``layout``; writes the committed net unless told otherwise."""
    src = network_dir(layout)
    out = out_file or src / f"{layout}.net.xml"
    # the committed net records a path relative to its folder in its header, so a rebuild differs only
    # in the header's time stamp
    target = f"{layout}.net.xml" if out_file is None else str(out.resolve())
    cmd = [
        netconvert_binary(),
        "-n",
        f"{layout}.nod.xml",
        "-e",
        f"{layout}.edg.xml",
        "-x",
        f"{layout}.con.xml",
        "-o",
        target,
        *NETCONVERT_OPTIONS,
    ]
    result = subprocess.run(cmd, cwd=src, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise NetworkError(f"netconvert failed for {layout}: {result.stderr.strip().splitlines()[-1:]}")
    return out


_HEADER = re.compile(r"<!--.*?-->", re.DOTALL)


def net_content(path: Path) -> str:
    """A net file without its generated header comment (date, paths), for comparing builds."""
    text = path.read_text()
    text = _HEADER.sub("", text, count=1)
    return "\n".join(line.rstrip() for line in text.splitlines() if line.strip())


def committed_matches_fresh_build(layout: str) -> bool:
    with tempfile.TemporaryDirectory() as tmp:
        fresh = build_network(layout, Path(tmp) / f"{layout}.net.xml")
        return net_content(fresh) == net_content(net_file(layout))


@dataclass(frozen=True)
class LaneInfo:
    id: str
    shape: np.ndarray
    width: float
    sidewalk: bool
    function: str  # "" for normal lanes, else SUMO's "internal", "crossing" or "walkingarea"


@dataclass(frozen=True)
class RoadMap:
    """Cell classes of a layout on a regular grid (row = y, column = x)."""

    classes: np.ndarray  # uint8 (ny, nx)
    origin: tuple[float, float]
    resolution: float

    def lookup(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Class of the cells holding the points; points outside the grid are off-road."""
        col = np.floor((np.asarray(x) - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((np.asarray(y) - self.origin[1]) / self.resolution).astype(np.int64)
        ny, nx = self.classes.shape
        inside = (col >= 0) & (col < nx) & (row >= 0) & (row < ny)
        out = np.zeros(np.shape(col), dtype=np.uint8)
        out[inside] = self.classes[row[inside], col[inside]]
        return out

    def lookup_points(self, points: np.ndarray, offset: tuple[float, float] | None = None) -> np.ndarray:
        """:meth:`lookup` of an (n, 2) array of points (the per-step footprint), moved by ``offset``
        (``points + offset``, computed here) where given: compiled (``geometry_kernel.lookup_cells``, one
        call instead of a dozen array operations) for float64 points and a uint8 grid, the same cells;
        :meth:`lookup_points_reference` otherwise."""
        if points.dtype == np.float64 and points.ndim == 2 and self.classes.dtype == np.uint8:
            dx, dy = (0.0, 0.0) if offset is None else offset
            ox, oy = self.origin
            return geometry_kernel.lookup_cells(
                self.classes, points, float(dx), float(dy), float(ox), float(oy), float(self.resolution)
            )
        return self.lookup_points_reference(points if offset is None else points + offset)

    def lookup_points_reference(self, points: np.ndarray) -> np.ndarray:
        """:meth:`lookup_points` in array operations: one gather when all points lie on the grid (the usual
        case), else a mask of those that do."""
        cells = np.floor((points - self.origin) / self.resolution).astype(np.int64)  # (n, 2): column, row
        ny, nx = self.classes.shape
        if cells.size and cells.min() >= 0 and cells[:, 0].max() < nx and cells[:, 1].max() < ny:
            return self.classes[cells[:, 1], cells[:, 0]]
        inside = ((cells >= 0) & (cells < (nx, ny))).all(axis=1)
        out = np.zeros(len(points), dtype=np.uint8)
        out[inside] = self.classes[cells[inside, 1], cells[inside, 0]]
        return out


class Network:
    """A layout's lanes (through sumolib) and the helpers built on them."""

    def __init__(self, layout: str) -> None:
        import sumolib

        if layout not in config.LAYOUTS:
            raise NetworkError(f"unknown layout {layout!r}")
        self.layout = layout
        self.path = net_file(layout)
        self.net = sumolib.net.readNet(str(self.path), withInternal=True, withPedestrianConnections=True)

    def lane(self, lane_id: str) -> LaneInfo:
        lane = self.net.getLane(lane_id)
        return LaneInfo(
            id=lane_id,
            shape=np.array(lane.getShape(), dtype=float),
            width=float(lane.getWidth()),
            sidewalk=lane.allows("pedestrian") and not lane.allows("passenger"),
            function=lane.getEdge().getFunction(),
        )

    def lanes(self) -> list[LaneInfo]:
        return [self.lane(lane.getID()) for edge in self.net.getEdges(withInternal=True) for lane in edge.getLanes()]

    def node_xy(self, node_id: str) -> tuple[float, float]:
        x, y = self.net.getNode(node_id).getCoord()
        return float(x), float(y)

    def route_lanes(self, edges: tuple[str, ...], lane_index: int) -> list[str]:
        """Lane ids along ``edges`` on ``lane_index``, with the internal (junction) lanes between them."""
        ids: list[str] = []
        for a, b in zip(edges, edges[1:]):
            from_lane = self.net.getEdge(a).getLane(lane_index)
            conns = [c for c in from_lane.getOutgoing() if c.getTo().getID() == b]
            if not conns:
                raise NetworkError(f"no connection from {a} to {b} on lane {lane_index}")
            ids.append(from_lane.getID())
            via = conns[0].getViaLaneID()
            if via:
                ids.append(via)
        ids.append(self.net.getEdge(edges[-1]).getLane(lane_index).getID())
        return ids

    def centre_line(self, edges: tuple[str, ...], lane_index: int) -> Polyline:
        pts = [self.lane(lane_id).shape for lane_id in self.route_lanes(edges, lane_index)]
        return Polyline(np.vstack(pts))

    @functools.cached_property
    def road_map(self) -> RoadMap:
        return build_road_map(self)

    def junction_shapes(self) -> list[np.ndarray]:
        return [np.array(n.getShape(), dtype=float) for n in self.net.getNodes() if len(n.getShape()) >= 3]


def fill_polygon(
    grid: np.ndarray, origin, res: float, polygon: np.ndarray, value: int, only_offroad: bool = False
) -> None:
    """Set ``grid`` cells whose centres lie inside ``polygon`` to ``value``.

    Road overrides sidewalk (a crossing lies over a lane) unless ``only_offroad``; sidewalk fills only
    off-road cells.
    """
    lo = np.floor((polygon.min(axis=0) - origin) / res).astype(int)
    hi = np.ceil((polygon.max(axis=0) - origin) / res).astype(int)
    lo = np.maximum(lo, 0)
    hi = np.minimum(hi, [grid.shape[1], grid.shape[0]])
    if np.any(hi <= lo):
        return
    cols = np.arange(lo[0], hi[0])
    rows = np.arange(lo[1], hi[1])
    cx = origin[0] + (cols + 0.5) * res
    cy = origin[1] + (rows + 0.5) * res
    gx, gy = np.meshgrid(cx, cy)
    from matplotlib.path import Path as MplPath  # here, not at the top: the agent registry imports this module

    inside = MplPath(polygon).contains_points(np.column_stack([gx.ravel(), gy.ravel()]), radius=1e-9)
    inside = inside.reshape(gx.shape)
    block = grid[lo[1] : hi[1], lo[0] : hi[0]]
    if value == ROAD and not only_offroad:
        block[inside] = ROAD
    else:
        block[inside & (block == OFFROAD)] = value


def lane_polygons(shape: np.ndarray, width: float) -> list[np.ndarray]:
    """Rectangles covering a lane polyline buffered by half its width, one per segment."""
    polys = []
    for a, b in zip(shape[:-1], shape[1:]):
        d = b - a
        n = np.linalg.norm(d)
        if n < 1e-9:
            continue
        normal = np.array([-d[1], d[0]]) / n * (width / 2.0)
        u = d / n * 0.02  # a hair of overlap so consecutive segments leave no cracks
        polys.append(np.array([a - u + normal, b + u + normal, b + u - normal, a - u - normal]))
    return polys


def build_road_map(network: Network, resolution: float = config.ROADMAP_RESOLUTION) -> RoadMap:
    lanes = network.lanes()
    pts = np.vstack([lane.shape for lane in lanes])
    margin = config.ROADMAP_MARGIN + max(lane.width for lane in lanes)
    origin = pts.min(axis=0) - margin
    nx, ny = np.ceil((pts.max(axis=0) + margin - origin) / resolution).astype(int)
    grid = np.zeros((ny, nx), dtype=np.uint8)
    # sidewalks first, then road over them; a walking area's lane shape is its polygon, and
    # crossings lie on the road, which the driving lanes and junction shapes fill
    for lane in lanes:
        if lane.function == "walkingarea" and len(lane.shape) >= 3:
            fill_polygon(grid, origin, resolution, lane.shape, SIDEWALK)
        elif lane.sidewalk and lane.function != "crossing":
            for poly in lane_polygons(lane.shape, lane.width):
                fill_polygon(grid, origin, resolution, poly, SIDEWALK)
    for lane in lanes:
        if not lane.sidewalk:
            for poly in lane_polygons(lane.shape, lane.width):
                fill_polygon(grid, origin, resolution, poly, ROAD)
    # junction shapes of crossing nodes span the sidewalks too: they only fill what is still off-road
    for shape in network.junction_shapes():
        fill_polygon(grid, origin, resolution, shape, ROAD, only_offroad=True)
    return RoadMap(classes=grid, origin=(float(origin[0]), float(origin[1])), resolution=resolution)
