"""What a live run is given, read without starting SUMO: the ``.sumocfg``, its demand, the live scene.

Bad input here (a configuration that is missing or does not parse, an ego that its demand does not
define, ``--gui`` without sumo-gui or a display) raises :class:`LiveError`, which the command line
reports in one line with exit code 2. Nothing here imports libsumo.
"""

from __future__ import annotations

import os
import shutil
import sys
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.errors import UserError

LIVE_PREFIX = "live:"


class LiveError(UserError, ValueError):
    """Bad live input: a configuration that is missing or does not parse, an ego that is not there."""


class LiveRouteError(LiveError):
    """A route of the configuration's demand that SUMO cannot build (an unknown edge, two consecutive
    edges without a connection), found before SUMO is started."""


class LiveSumoError(LiveError):
    """SUMO stopped a live simulation with a fatal error (a vehicle without a valid route, say): the
    configuration's fault, reported in one line; the session is closed."""


def town_config() -> Path:
    """The shipped live scenario's configuration (routes/town.sumocfg)."""
    return config.data_root() / "routes" / config.LIVE_TOWN_CONFIG


# --- the configuration and its demand ---------------------------------------------------------------
@dataclass(frozen=True)
class LiveConfig:
    path: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]


def _files(root: ET.Element, names: tuple[str, ...], base: Path) -> tuple[Path, ...]:
    out: list[Path] = []
    for el in root.iter():
        if el.tag in names and el.get("value"):
            out += [(base / v.strip()).resolve() for v in el.get("value").split(",") if v.strip()]
    return tuple(out)


def read_sumocfg(path: str | Path) -> LiveConfig:
    """The files a SUMO configuration names; :class:`LiveError` if it is missing or does not parse."""
    p = Path(path)
    if not p.is_file():
        raise LiveError(f"--sumocfg {path}: no such file")
    try:
        root = ET.parse(p).getroot()
    except ET.ParseError as exc:
        raise LiveError(f"--sumocfg {path} does not parse as XML: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise LiveError(f"--sumocfg {path}: cannot be read ({getattr(exc, 'strerror', None) or exc})") from None
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise LiveError(f"--sumocfg {path} is not a SUMO configuration (root element <{root.tag}>)")
    nets = _files(root, ("net-file", "n"), p.parent)
    if len(nets) != 1:
        raise LiveError(f"--sumocfg {path} names {len(nets)} net files; a live run needs exactly one")
    if not nets[0].is_file():
        raise LiveError(f"--sumocfg {path}: its net file {nets[0]} does not exist")
    routes = _files(root, ("route-files", "r"), p.parent)
    adds = _files(root, ("additional-files", "a"), p.parent)
    for f in routes + adds:
        if not f.is_file():
            raise LiveError(f"--sumocfg {path}: its file {f} does not exist")
    return LiveConfig(p.resolve(), nets[0], routes, adds)


@dataclass(frozen=True)
class Demand:
    """The vehicles, flows and vehicle types the configuration's files define (None where unreadable)."""

    vehicles: frozenset[str]
    flows: frozenset[str]
    types: frozenset[str]
    #: The edges of each distinct explicit route a vehicle or flow drives (embedded or named), with the
    #: first vehicle that drives it and its file: what :func:`hylear_sumo.sim.live.check_routes` checks.
    routes: tuple[tuple[tuple[str, ...], str, str], ...] = ()

    def has_vehicle(self, vid: str) -> bool:
        return vid in self.vehicles or any(vid.startswith(f + ".") for f in self.flows)


_DEMANDS: dict[tuple, Demand | None] = {}


def read_demand(cfg: LiveConfig) -> Demand | None:
    """The demand of ``cfg``'s route and additional files, read once per set of file versions."""
    files = cfg.route_files + cfg.additional_files
    key = tuple((str(f), f.stat().st_mtime_ns, f.stat().st_size) for f in files)
    if key not in _DEMANDS:
        if len(_DEMANDS) > 16:
            _DEMANDS.clear()
        _DEMANDS[key] = _read_demand(files)
    return _DEMANDS[key]


def _read_demand(files: tuple[Path, ...]) -> Demand | None:
    vehicles, flows, types = set(), set(), {"DEFAULT_VEHTYPE"}
    named: dict[str, tuple[str, ...]] = {}
    driven: dict[tuple[str, ...], tuple[str, str]] = {}
    references: list[tuple[str, str, str]] = []  # (route id, vehicle, file)
    try:
        for f in files:
            owner = embedded = None
            for event, el in ET.iterparse(f, events=("start", "end")):
                tag = el.tag
                if event == "start":
                    if tag in ("vehicle", "trip", "flow", "person", "personFlow", "container"):
                        owner, embedded = tag, None
                    continue
                if tag == "route" and el.get("edges") is not None:
                    edges = tuple(el.get("edges").split())
                    if owner is None and el.get("id"):
                        named[el.get("id")] = edges
                    elif owner in ("vehicle", "flow"):
                        embedded = edges
                elif tag in ("vehicle", "trip", "flow") and el.get("id"):
                    vid = el.get("id")
                    (flows if tag == "flow" else vehicles).add(vid)
                    if embedded is not None:
                        driven.setdefault(embedded, (vid, f.name))
                    elif el.get("route"):
                        references.append((el.get("route"), vid, f.name))
                elif tag == "vType" and el.get("id"):
                    types.add(el.get("id"))
                if tag in ("vehicle", "trip", "flow", "person", "personFlow", "container"):
                    owner = None
                    el.clear()  # a city's demand file need not stay in memory
    except (ET.ParseError, OSError):  # compressed or unusual files: SUMO will judge them
        return None
    for route_id, vid, fname in references:  # a route id SUMO does not know is its to report
        if route_id in named:
            driven.setdefault(named[route_id], (vid, fname))
    routes = tuple((edges, vid, fname) for edges, (vid, fname) in driven.items())
    return Demand(frozenset(vehicles), frozenset(flows), frozenset(types), routes)


@dataclass(frozen=True)
class LiveScene:
    """A live episode: a SUMO configuration, the vehicle to take over (by id or by type), a seed."""

    sumocfg: str
    ego: str | None = None
    ego_type: str | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        if (self.ego is None) == (self.ego_type is None):
            raise LiveError("name the vehicle to take over with exactly one of --ego ID and --ego-type TYPE")

    @property
    def scenario(self) -> str:
        return LIVE_PREFIX + Path(self.sumocfg).stem

    @property
    def key(self) -> str:
        who = self.ego if self.ego is not None else f"type={self.ego_type}"
        return f"{self.scenario}/{who}/seed{self.seed}"

    def to_dict(self) -> dict:
        return {"scenario": self.scenario, **asdict(self)}


def check_scene(scene: LiveScene) -> tuple[LiveConfig, Demand | None]:
    """``scene``'s configuration and demand; :class:`LiveError` (one line) for a configuration that is
    missing or broken, or an ego (``--ego``, ``--ego-type``) its demand does not define: what the files
    tell without sumolib or SUMO, so that the command line refuses it at once. The routes against the
    net are :func:`hylear_sumo.sim.live.check_routes`'s (``LiveSession`` checks both)."""
    cfg = read_sumocfg(scene.sumocfg)
    demand = read_demand(cfg)
    if demand is not None:
        if scene.ego is not None and not demand.has_vehicle(scene.ego):
            raise LiveError(f"--ego {scene.ego}: no vehicle, trip or flow of {cfg.path.name} has that id")
        if scene.ego_type is not None and scene.ego_type not in demand.types:
            raise LiveError(f"--ego-type {scene.ego_type}: no vType of that id in {cfg.path.name}'s files")
    return cfg, demand


def live_scope(scene_keys) -> str | None:
    """The head line of a table whose rows are all live episodes (their scene keys start with ``live:``),
    or None when some are not: a live store is the live split, whatever ``--split`` says."""
    keys = set(map(str, scene_keys))
    if not keys or not all(k.startswith(LIVE_PREFIX) for k in keys):
        return None
    scenarios = sorted({k.split("/", 1)[0] for k in keys})
    n, m = len(keys), len(scenarios)
    return f"live split: {n:,} episode{'s' * (n > 1)} of {m} live scenario{'s' * (m > 1)} ({', '.join(scenarios)})"


# --- the GUI ---------------------------------------------------------------------------------------------
def gui_binary() -> str:
    """sumo-gui's path; :class:`LiveError` (one line) where it is not installed or there is no display."""
    found = None
    try:
        import sumo  # the eclipse-sumo wheel

        candidate = Path(sumo.SUMO_HOME) / "bin" / "sumo-gui"
        found = str(candidate) if candidate.is_file() else None
    except ImportError:
        pass
    found = found or shutil.which("sumo-gui")
    if not found:
        raise LiveError("--gui needs sumo-gui, which is not installed (install eclipse-sumo with its GUI)")
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise LiveError("--gui needs a display: sumo-gui is installed but neither DISPLAY nor WAYLAND_DISPLAY is set")
    return found
