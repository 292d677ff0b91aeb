"""Live mode (issue 13): SUMO drives the world, the project takes the ego over and drives it."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.cli.main import main
from hylear_sumo.runner.live import run_live_episode
from hylear_sumo.sim.live import LiveScene, LiveSession, libsumo, town_config

TOWN_NET = config.data_root() / "networks" / "town" / "town.net.xml"
_TYPES = """    <vType id="ego" vClass="passenger" length="4.18" width="1.80" minGap="0.0" accel="2.5" decel="5.0" maxSpeed="13.89" sigma="0.0"/>
    <vType id="walker" vClass="pedestrian" length="0.25" width="0.5" maxSpeed="1.3" speedFactor="1"/>
    <route id="ego_town" edges="A1B1 B1C1 C1D1"/>
"""  # noqa: E501
#: The ego of the constructed demands: departs at EGO_DEPART from the west end of the town's y = 100 road.
EGO_DEPART = 2.0
#: A walker that SUMO sends from the south sidewalk of A1B1 across its zebra crossing at B1; departing
#: at this time it is on the crossing when a constant-speed ego that departed at EGO_DEPART gets there
#: (hits for departures 1.0 .. 2.0 s after the ego's).
WALKER_DEPART = EGO_DEPART + 3.5


def _demand(folder: Path, walker_depart: float | None = None) -> Path:
    """A sumocfg on the town's net with the ego and, optionally, the crossing walker."""
    items = [
        (
            EGO_DEPART,
            f'    <vehicle id="ego" type="ego" route="ego_town" depart="{EGO_DEPART}" departLane="1" '
            'departPos="0" departSpeed="0"/>\n',
        )
    ]
    if walker_depart is not None:
        walker = (
            f'    <person id="walker" type="walker" depart="{walker_depart}" departPos="80">\n'
            '        <walk from="A1B1" to="B1A1" arrivalPos="5"/>\n    </person>\n'
        )
        items.append((walker_depart, walker))
    items.sort(key=lambda i: i[0])
    (folder / "d.rou.xml").write_text("<routes>\n" + _TYPES + "".join(i[1] for i in items) + "</routes>\n")
    cfg = folder / "d.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{TOWN_NET}"/><route-files value="d.rou.xml"/>'
        "</input></configuration>\n"
    )
    return cfg


@pytest.fixture(scope="module")
def live():
    s = LiveSession()
    yield s
    s.close()


def test_takes_the_ego_over_at_departure_and_reaches_the_end_of_its_route_in_an_empty_town(live, tmp_path):
    scene = LiveScene(str(_demand(tmp_path)), "ego")
    first = live.reset(scene)
    assert abs(live.depart_time - EGO_DEPART) <= 2 * config.STEP_LENGTH  # taken over on its departure step
    assert live.route_edges == ("A1B1", "B1C1", "C1D1")
    assert len(first.actors) == 0 and first.step == 0
    # the ego's centre is where SUMO inserted it (front bumper at the lane start) and the goal is the route's end
    lane = np.array(libsumo.lane.getShape("A1B1_1"))
    assert first.ego.x == pytest.approx(lane[0, 0] - config.EGO_LENGTH / 2, abs=0.05)
    assert first.ego.y == pytest.approx(lane[0, 1], abs=0.05)
    assert live.goal_xy == pytest.approx(tuple(np.array(libsumo.lane.getShape("C1D1_1"))[-1]), abs=0.05)
    result = run_live_episode(scene, make_agent("constant"), live)
    m = result.metrics
    assert m.goal and not m.crash and not live.ego_lost
    # 0 -> 13.89 m/s at 2.5 m/s^2, then the limit, over the route's ~283 m less the 3 m goal tolerance
    assert m.ttg == pytest.approx(22.95, abs=0.3)
    assert live.scenario.id == "live:d" and live.scenario.ego.edges == ("A1B1", "B1C1", "C1D1")


def test_a_person_sumo_walks_across_a_crossing_in_front_of_a_constant_speed_ego_is_a_crash(live, tmp_path):
    cfg = _demand(tmp_path, walker_depart=WALKER_DEPART)
    result = run_live_episode(LiveScene(str(cfg), "ego"), make_agent("constant"), live)
    m = result.metrics
    assert m.crash and m.crash_with == "walker"
    assert m.impact_speed == pytest.approx(config.SPEED_LIMIT, abs=0.01)
    assert m.min_ped_distance == 0.0
    # it was hit on the zebra crossing at B1 (between the junction's west edge and the lanes' end)
    x, y = result.trace.actors_xy[-1][0]
    assert 90.0 < x < 96.0 and 96.0 <= y <= 100.0 + config.PEDESTRIAN_RADIUS
    # a walker that leaves 4 s later crosses behind the ego: no crash
    later = _demand(tmp_path, walker_depart=WALKER_DEPART + 4.0)
    assert not run_live_episode(LiveScene(str(later), "ego"), make_agent("constant"), live).metrics.crash


@pytest.mark.slow
def test_persons_on_walking_areas_and_crossings_are_seen_by_the_checks(live):
    """In the shipped town, persons that SUMO walks over walking areas and crossings are in the world
    state, placed where SUMO has them, with their clearance computed like any pedestrian's."""
    state = live.reset(LiveScene(str(town_config()), "ego", seed=1))
    seen = {"_w": 0, "_c": 0}
    while not live.done:
        state = live.step(0 if state.ego.speed < 5.0 else 1)  # creep through town at 5 m/s
        peds = np.flatnonzero(state.actors.pedestrians)
        for k, i in enumerate(peds):
            pid = state.actors.ids[i]
            lane = libsumo.person.getLaneID(pid)
            kind = "_w" if ":" in lane and "_w" in lane else "_c" if ":" in lane and "_c" in lane else None
            if kind is None:
                continue
            seen[kind] += 1
            assert tuple(state.actors.xy[i]) == pytest.approx(libsumo.person.getPosition(pid))
            clearance = state.safety.ped_distance[k]
            e = state.ego
            assert 0.0 <= clearance <= math.hypot(state.actors.xy[i][0] - e.x, state.actors.xy[i][1] - e.y)
    assert seen["_w"] > 100 and seen["_c"] > 100, seen


def _occlusion_demand(folder: Path, blocker: bool) -> Path:
    """A walker standing on the far sidewalk 40 m ahead of the ego's start, and optionally a car that
    SUMO stops on the oncoming lane between them."""
    car = (
        (
            '    <vehicle id="blocker" type="car" depart="0" departLane="1" departPos="0"><route edges="B1A1"/>'
            '<stop lane="B1A1_1" endPos="72" duration="1000"/></vehicle>\n'
        )
        if blocker
        else ""
    )
    folder.mkdir()
    (folder / "d.rou.xml").write_text(
        "<routes>\n" + _TYPES + '    <vType id="car" vClass="passenger" length="4.18" width="1.80" sigma="0.0"/>\n'
        '    <person id="w" type="walker" depart="0" departPos="42"><walk edges="B1A1" arrivalPos="42.5"/>'
        '<stop lane="B1A1_0" endPos="42.5" duration="1000"/></person>\n'
        + car
        + '    <vehicle id="ego" type="ego" route="ego_town" depart="20" departLane="1" departPos="0"/>\n</routes>\n'
    )
    cfg = folder / "d.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{TOWN_NET}"/><route-files value="d.rou.xml"/>'
        "</input></configuration>\n"
    )
    return cfg


def test_a_car_sumo_stops_between_the_ego_and_a_walker_hides_the_walker(live, tmp_path):
    hidden = live.reset(LiveScene(str(_occlusion_demand(tmp_path / "car", True)), "ego"))
    assert set(hidden.actors.ids) == {"blocker", "w"}
    w = hidden.actors.ids.index("w")
    assert not hidden.actors.visible[w] and "w" not in hidden.observed().actors.ids
    assert "blocker" in hidden.observed().actors.ids  # vehicles are always observed
    seen = live.reset(LiveScene(str(_occlusion_demand(tmp_path / "free", False)), "ego"))
    assert seen.actors.ids == ("w",) and seen.actors.visible[0]


def test_a_person_sumo_walks_on_the_carriageway_of_a_foreign_network_is_seen_by_the_checks(live, tmp_path):
    """A user's own scenario: a netgenerate grid without sidewalks (one 3.2 m lane a direction that
    allows everyone), so SUMO walks the person on the road, at the lane's edge; the constant ego passes
    it within a few tenths of a metre: a near miss, on road cells, and the goal."""
    import subprocess

    from hylear_sumo.sim.network import ROAD, netconvert_binary

    netgenerate = Path(netconvert_binary()).with_name("netgenerate")
    if not netgenerate.is_file():
        pytest.skip("netgenerate is not installed")
    subprocess.run(
        [
            str(netgenerate),
            "--grid",
            "--grid.number",
            "3",
            "--grid.length",
            "100",
            "--no-turnarounds",
            "true",
            "-o",
            str(tmp_path / "grid.net.xml"),
        ],
        check=True,
        capture_output=True,
    )
    (tmp_path / "d.rou.xml").write_text(
        '<routes>\n    <vType id="walker" vClass="pedestrian" maxSpeed="1.0" speedFactor="1"/>\n'
        '    <vehicle id="av" depart="0" departPos="0"><route edges="A0B0 B0C0"/></vehicle>\n'
        '    <person id="roadwalker" type="walker" depart="0" departPos="60"><walk edges="A0B0 B0C0" '
        'arrivalPos="80"/></person>\n</routes>\n'
    )
    cfg = tmp_path / "d.sumocfg"
    cfg.write_text(
        '<configuration><input><net-file value="grid.net.xml"/><route-files value="d.rou.xml"/>'
        "</input></configuration>\n"
    )
    state = live.reset(LiveScene(str(cfg), "av"))
    assert live.route_edges == ("A0B0", "B0C0") and live.lane_index == 0
    on_road = near = 0
    while not live.done:
        state = live.step(0)
        if "roadwalker" in state.actors.ids:
            i = state.actors.ids.index("roadwalker")
            xy = state.actors.xy[i]
            cell = live.network.road_map.lookup(np.array([xy[0]]), np.array([xy[1]]))[0]
            # on the ego's own driving lane (SUMO's) and on a road cell (the project's raster)
            on_road += int(libsumo.person.getLaneID("roadwalker") in ("A0B0_0", "B0C0_0") and cell == ROAD)
            near += int(state.safety.near_miss)
    assert on_road > 0 and near > 0
    assert state.goal and not state.safety.crash


def test_a_person_removed_or_teleported_through_sumo_mid_episode_does_not_break_the_episode(live):
    scene = LiveScene(str(town_config()), "ego", seed=0)
    state = live.reset(scene)
    removed = jumped = None
    while not live.done and state.step < 200:
        peds = [state.actors.ids[i] for i in np.flatnonzero(state.actors.pedestrians)]
        if removed is None and peds:
            removed = peds[0]
            libsumo.person.remove(removed)
        elif removed is not None and jumped is None and peds:
            jumped = peds[0]
            libsumo.person.moveToXY(jumped, "", 292.0, 292.0, keepRoute=2)  # a jump across town, as a teleport
        state = live.step(2 if removed is None else 1)  # stand, then creep on at the speed reached
        if removed is not None:
            assert removed not in state.actors.ids
        if jumped is not None:
            assert jumped not in state.actors.ids  # out of the subscription radius now
            assert jumped in libsumo.person.getIDList()
    assert removed is not None and jumped is not None


def test_takes_over_the_first_vehicle_of_a_type(live):
    state = live.reset(LiveScene(str(town_config()), ego_type="ego", seed=2))
    assert live.ego_id == "ego" and state.step == 0
    assert live.scene.key == "live:town/type=ego/seed2"


@pytest.mark.slow
def test_the_same_seed_gives_the_same_live_episode(live):
    a = run_live_episode(LiveScene(str(town_config()), "ego", seed=3), make_agent("ttc"), live)
    b = run_live_episode(LiveScene(str(town_config()), "ego", seed=3), make_agent("ttc"), live)
    c = run_live_episode(LiveScene(str(town_config()), "ego", seed=4), make_agent("ttc"), live)
    assert a.trace.ego == b.trace.ego and a.trace.action_agent == b.trace.action_agent
    assert [len(x) for x in a.trace.actors_xy] == [len(x) for x in b.trace.actors_xy]
    assert all(np.array_equal(x, y) for x, y in zip(a.trace.actors_xy, b.trace.actors_xy))
    # another seed is another town: SUMO's flows depart at other times
    assert [len(x) for x in a.trace.actors_xy] != [len(x) for x in c.trace.actors_xy]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--sumocfg", "no/such.sumocfg", "--ego", "ego"), "no such file"),
        (("--sumocfg", "BROKEN", "--ego", "ego"), "does not parse"),
        (("--sumocfg", "TOWN", "--ego", "nobody"), "--ego nobody"),
        (("--sumocfg", "TOWN"), "exactly one of --ego"),
        (("--sumocfg", "TOWN", "--ego", "ego", "--scenario", "01"), "belong to the CTS scenarios"),
    ],
)
def test_bad_live_input_gives_one_line_and_code_2(args, message, tmp_path, capsys):
    broken = tmp_path / "broken.sumocfg"
    broken.write_text("<configuration><input><net-file value='x.net.xml'/>")
    args = [str(broken) if a == "BROKEN" else str(town_config()) if a == "TOWN" else a for a in args]
    assert main(["run", *args]) == 2
    out = capsys.readouterr()
    lines = out.err.strip().splitlines()
    assert out.out == "" and len(lines) == 1 and lines[0].startswith("hylear-sumo: error:"), out.err
    assert message in lines[0]


def test_gui_without_a_display_gives_one_line_and_code_2(monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    for args in (
        ["--sumocfg", str(town_config()), "--ego", "ego"],
        ["--scenario", "01", "--ped-speed", "1", "--trigger", "20"],
    ):
        assert main(["run", *args, "--gui"]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1 and "--gui needs" in lines[0]


def test_run_live_from_the_command_line(capsys):
    assert main(["run", "--sumocfg", str(town_config()), "--ego", "ego", "--agent", "constant", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("live:town/ego/seed1  agent constant  seed 1: goal")
    assert "took over ego at t = 60.05 s" in out


@pytest.mark.slow
def test_bench_live_suite_into_the_store_and_table(tmp_path, capsys):
    store = tmp_path / "live.sqlite"
    args = [
        "bench",
        "--suite",
        "live",
        "--methods",
        "constant",
        "--episodes",
        "2",
        "--workers",
        "1",
        "--store",
        str(store),
        "--no-progress",
    ]
    assert main(args) == 0
    assert "live:town" in capsys.readouterr().out
    assert main(["table", "--store", str(store)]) == 0  # a live store knows it is live, without --split
    assert capsys.readouterr().out.startswith("Scenes: live split: 2 episodes of 1 live scenario (live:town)")
    assert main(["table", "--store", str(store), "--format", "json"]) == 0
    import json

    (row,) = json.loads(capsys.readouterr().out)
    assert row["method"] == "constant" and row["scenes"] == 2 and row["episodes"] == 2
    assert main(args) == 0  # resumes: nothing left to run
    assert "2 already stored, 0 run" in capsys.readouterr().out


@pytest.mark.slow
def test_sumo_live_env_has_the_cts_spaces_and_is_reproducible():
    import hylear_sumo.envs  # noqa: F401 - registers

    env = gym.make("hylear_sumo/SumoLive-v0")
    cts = gym.make("hylear_sumo/CTS-v0", scenario="01")
    assert env.observation_space == cts.observation_space and env.action_space == cts.action_space
    cts.close()

    def episode(seed):
        obs, info = env.reset(seed=seed)
        assert env.observation_space.contains(obs)
        rewards = []
        for _ in range(60):
            obs, r, term, trunc, info = env.step(0)
            rewards.append(r)
            if term or trunc:
                break
        return rewards, obs["image"].copy(), info["in_radius"]

    a, b = episode(5), episode(5)
    assert a[0] == b[0] and np.array_equal(a[1], b[1]) and a[2] == b[2]
    from gymnasium.utils.env_checker import check_env

    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_perf_live_measures_steps_and_actors_within_the_radius():
    from hylear_sumo.perf.live import format_live, measure_live

    result = measure_live((12,), steps=100, grid=4, repeats=2)
    (row,) = result["rows"]
    assert row["steps"] == 100 and row["env_steps_per_s"] == max(row["env_steps_per_s_rounds"]) > 0
    assert 0 < row["actors_in_network_start"] <= 13  # the 12 actors that have departed by 40 s, and the ego
    assert 0 <= row["in_radius_mean"] <= row["in_radius_max"] <= 12
    assert "| 12 |" in format_live(result)


def test_cts_pedestrians_are_sumo_persons_in_sumo_and_its_fcd_output(tmp_path):
    """Issue 13, item 5: the scripted pedestrian of a CTS scene is a SUMO person, where the project puts it."""
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.sim.session import Session

    assert config.CTS_PEDESTRIANS_AS_PERSONS
    fcd = tmp_path / "fcd.xml"
    with Session(fcd_file=fcd) as session:
        state = session.reset(Scene("01", ped_speed=2.0, trigger=100.0))  # crosses at once, over the crossing
        (pid,) = libsumo.person.getIDList()
        assert pid.startswith(state.actors.ids[0])
        assert [libsumo.vehicle.getTypeID(v) for v in libsumo.vehicle.getIDList()] == ["ego"]
        lanes = set()
        while not session.done:
            state = session.step(2)  # the ego stays where it starts
            assert libsumo.person.getPosition(pid) == pytest.approx(tuple(state.actors.xy[0]), abs=1e-6)
            lanes.add(libsumo.person.getLaneID(pid)[:4])
    assert {":X_c", ":X_w"} <= lanes  # it was placed on the crossing and the walking areas at X
    text = fcd.read_text()
    assert "<person " in text and 'type="pedestrian"' not in text


@pytest.mark.slow
def test_table_split_live_keeps_the_live_episodes(tmp_path, capsys):
    store = tmp_path / "mixed.sqlite"
    assert (
        main(
            [
                "bench",
                "--suite",
                "live",
                "--methods",
                "constant",
                "--episodes",
                "1",
                "--workers",
                "1",
                "--store",
                str(store),
                "--no-progress",
            ]
        )
        == 0
    )
    assert (
        main(
            [
                "bench",
                "--methods",
                "constant",
                "--scenarios",
                "01",
                "--max-scenes",
                "1",
                "--workers",
                "1",
                "--store",
                str(store),
                "--no-progress",
            ]
        )
        == 0
    )
    capsys.readouterr()
    assert main(["table", "--store", str(store), "--split", "live", "--per-scenario", "--format", "csv"]) == 0
    out = capsys.readouterr().out
    assert "live:town" in out and ",01," not in out
    assert main(["table", "--store", str(store), "--split", "live"]) == 0
    assert capsys.readouterr().out.startswith("Scenes: live split: 1 episode of 1 live scenario (live:town)")


def _headless_sumo() -> str:
    from hylear_sumo.sim.network import netconvert_binary

    return str(Path(netconvert_binary()).with_name("sumo"))


@pytest.mark.slow
def test_the_gui_path_runs_through_traci_in_live_mode(tmp_path):
    """--gui drives SUMO through TraCI instead of libsumo; the same episode through TraCI (with the
    headless sumo in sumo-gui's place) gives the same trajectory as through libsumo."""
    cfg = _demand(tmp_path, walker_depart=WALKER_DEPART)
    via_libsumo = run_live_episode(LiveScene(str(cfg), "ego"), make_agent("ttc"), s := LiveSession())
    s.close()
    with LiveSession(traci_binary=_headless_sumo()) as session:
        assert session._sumo is not libsumo
        via_traci = run_live_episode(LiveScene(str(cfg), "ego"), make_agent("ttc"), session)
        via_traci_again = run_live_episode(LiveScene(str(cfg), "ego"), make_agent("ttc"), session)  # a reload
    assert via_traci.trace.ego == via_libsumo.trace.ego == via_traci_again.trace.ego
    assert via_traci.metrics.crash == via_libsumo.metrics.crash


@pytest.mark.slow
def test_the_gui_path_runs_through_traci_for_cts():
    from hylear_sumo.cli.live import cts_gui
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene
    from hylear_sumo.sim import session as session_module
    from hylear_sumo.sim.session import Session

    scene = Scene("03", ped_speed=1.5, trigger=20.0)
    with Session() as s:
        reference = run_episode(scene, make_agent("ttc"), s)
    with cts_gui(True, binary=_headless_sumo()):
        assert session_module.libsumo is not libsumo
        with Session() as s:
            via_traci = run_episode(scene, make_agent("ttc"), s)
    assert session_module.libsumo is libsumo
    assert via_traci.trace.ego == reference.trace.ego and via_traci.metrics.crash == reference.metrics.crash


def test_an_ego_that_never_departs_gives_one_line_and_code_2(tmp_path, monkeypatch, capsys):
    late = _demand(tmp_path)
    (tmp_path / "d.rou.xml").write_text(
        (tmp_path / "d.rou.xml").read_text().replace(f'depart="{EGO_DEPART}"', 'depart="30"')
    )
    monkeypatch.setattr(config, "LIVE_MAX_WAIT_S", 5.0)
    assert main(["run", "--sumocfg", str(late), "--ego", "ego"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "ego did not depart within 5 s" in lines[0]


# --- issue 22: the takeover where the vehicle fits, live bad inputs, a live store's table ----------------
def _line_net(folder: Path, lane_width: float | None = None) -> Path:
    """A tiny net built by netconvert: two 200 m one-lane edges ab, bc in a row (nothing behind a's end)."""
    import subprocess

    from hylear_sumo.sim.network import netconvert_binary

    (folder / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="200" y="0"/><node id="c" x="400" y="0"/></nodes>\n'
    )
    width = f' width="{lane_width}"' if lane_width is not None else ""
    (folder / "e.edg.xml").write_text(
        f'<edges><edge id="ab" from="a" to="b" numLanes="1" speed="13.89"{width}/>'
        f'<edge id="bc" from="b" to="c" numLanes="1" speed="13.89"{width}/></edges>\n'
    )
    net = folder / "line.net.xml"
    subprocess.run(
        [netconvert_binary(), "-n", str(folder / "n.nod.xml"), "-e", str(folder / "e.edg.xml"), "-o", str(net)],
        check=True,
        capture_output=True,
    )
    return net


def _line_cfg(folder: Path, vehicles: str, lane_width: float | None = None) -> Path:
    net = _line_net(folder, lane_width)
    (folder / "d.rou.xml").write_text(f"<routes>\n{vehicles}</routes>\n")
    cfg = folder / "d.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{net.name}"/><route-files value="d.rou.xml"/>'
        "</input></configuration>\n"
    )
    return cfg


def test_a_vehicle_inserted_at_depart_pos_0_is_taken_over_once_wholly_on_the_road(live, tmp_path):
    """SUMO inserts a vehicle by its front, so at departPos="0" its back hangs 4 m before the start of its
    first lane, where this net has no road at all (issue 22: an off-road crash 0.05 s in, every episode).
    SUMO drives it on until its footprint is on road cells; the episode starts there and reaches the goal."""
    from hylear_sumo.sim import safety
    from hylear_sumo.sim.network import OFFROAD

    cfg = _line_cfg(tmp_path, '    <vehicle id="av" depart="0" departPos="0"><route edges="ab bc"/></vehicle>\n')
    result = run_live_episode(LiveScene(str(cfg), "av"), make_agent("constant"), live)
    assert not result.metrics.crash and result.metrics.crash_with == "" and result.metrics.goal
    assert result.metrics.steps > 100 and not any(result.trace.crash)
    assert live.depart_time > config.STEP_LENGTH  # SUMO drove it a few steps before the takeover
    state = live.reset(LiveScene(str(cfg), "av"))
    e = state.ego
    classes = safety.road_classes_under(live.network.road_map, e.x, e.y, e.heading)
    assert not (classes == OFFROAD).any() and e.x - config.EGO_LENGTH / 2 >= 0.0
    assert live.start_s == pytest.approx(e.x) and not live.step(1).safety.crash


_ROUTE_ERRORS = [
    # (vehicles of d.rou.xml, lane width, the ego, the words of the one line)
    ('<vehicle id="av" depart="0"><route edges="ab zz"/></vehicle>', None, "av", "names edge zz"),
    (
        '<vehicle id="other" depart="0"><route edges="bc ab"/></vehicle>\n'
        '<vehicle id="av" depart="1"><route edges="ab bc"/></vehicle>',
        None,
        "av",
        "the route of other (d.rou.xml) cannot be built: no connection from edge bc to edge ab",
    ),
    (
        '<route id="back" edges="bc ab"/><vehicle id="other" depart="0" route="back"/>\n'
        '<vehicle id="av" depart="1"><route edges="ab bc"/></vehicle>',
        None,
        "av",
        "no connection from edge bc to edge ab",
    ),
    (  # a trip SUMO routes itself: it stops at the insertion, which is reported in one line
        '<trip id="other" depart="0" from="bc" to="ab"/>\n<vehicle id="av" depart="1"><route edges="ab bc"/></vehicle>',
        None,
        "av",
        "SUMO stopped the simulation of d.sumocfg",
    ),
    (  # lanes narrower than the ego: it is never wholly on road cells
        '<vehicle id="av" depart="0" departPos="0"><route edges="ab bc"/></vehicle>',
        1.2,
        "av",
        "av did not get wholly onto the road within",
    ),
]


@pytest.mark.parametrize(("vehicles", "lane_width", "ego", "words"), _ROUTE_ERRORS)
def test_live_routes_sumo_cannot_build_give_one_line_and_code_2(vehicles, lane_width, ego, words, tmp_path, capsys):
    cfg = _line_cfg(tmp_path, vehicles + "\n", lane_width)
    assert main(["run", "--sumocfg", str(cfg), "--ego", ego]) == 2
    out = capsys.readouterr()
    lines = out.err.strip().splitlines()
    assert out.out == "" and len(lines) == 1 and lines[0].startswith("hylear-sumo: error:"), out.err
    assert words in lines[0]
    # the session is usable afterwards (a fatal SUMO error closed it; the next run starts afresh)
    (tmp_path / "ok").mkdir()
    ok = _line_cfg(tmp_path / "ok", _OK_VEHICLE)
    assert main(["run", "--sumocfg", str(ok), "--ego", "av", "--agent", "constant"]) == 0
    assert ": goal" in capsys.readouterr().out


_OK_VEHICLE = '<vehicle id="av" depart="0" departPos="50"><route edges="ab bc"/></vehicle>\n'


@pytest.mark.parametrize(
    ("kwargs", "error", "words"),
    [
        ({"sumocfg": "no/such.sumocfg"}, "LiveError", "--sumocfg no/such.sumocfg: no such file"),
        ({"sumocfg": "no/such.sumocfg", "ego": "x", "ego_type": "y"}, "LiveError", "no such file"),
        ({"sumocfg": "TOWN", "ego": "nobody"}, "LiveError", "--ego nobody"),
        ({"sumocfg": "TOWN"}, "LiveError", "exactly one of"),
        ({"sumocfg": "BACKWARDS", "ego": "av"}, "LiveRouteError", "no connection from edge bc to edge ab"),
    ],
)
def test_sumo_live_env_bad_inputs_name_what_is_wrong(kwargs, error, words, tmp_path):
    from hylear_sumo.envs.live_env import SumoLiveEnv
    from hylear_sumo.sim import live_config

    backwards = _line_cfg(tmp_path, '<vehicle id="av" depart="0"><route edges="bc ab"/></vehicle>\n')
    named = {"TOWN": str(town_config()), "BACKWARDS": str(backwards)}
    kwargs = {k: named.get(v, v) for k, v in kwargs.items()}
    with pytest.raises(live_config.LiveError) as info:
        SumoLiveEnv(**kwargs)
    assert type(info.value).__name__ == error and words in str(info.value) and "\n" not in str(info.value)


def test_run_with_a_missing_sumocfg_and_no_ego_names_the_file(capsys):
    assert main(["run", "--sumocfg", "no/such.sumocfg"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "--sumocfg no/such.sumocfg: no such file" in lines[0]
    assert main(["bench", "--suite", "live", "--sumocfg", "no/such.sumocfg", "--methods", "constant"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "--sumocfg no/such.sumocfg: no such file" in lines[0]


def test_a_store_of_live_episodes_is_the_live_split_in_the_table_head():
    from hylear_sumo.sim.live_config import live_scope

    keys = ["live:town/ego/seed0", "live:town/ego/seed1", "live:city/type=av/seed0"]
    assert live_scope(keys) == "live split: 3 episodes of 2 live scenarios (live:city, live:town)"
    assert live_scope(keys + ["01/v1.25/t10.75"]) is None and live_scope([]) is None


def test_the_cts_and_live_sessions_are_both_the_runners_sim_session(live):
    """The runner types against SimSession (issue 22, item 5); both sessions conform and share one base."""
    from hylear_sumo.scenarios.scenes import split_scenes
    from hylear_sumo.sim.base import SessionBase, SimSession
    from hylear_sumo.sim.session import Session

    live.reset(LiveScene(str(town_config()), "ego", seed=0))
    assert isinstance(live, SimSession) and isinstance(live, SessionBase) and not live.fixed_actors
    with Session() as cts:
        cts.reset(split_scenes("quick")[0])
        assert isinstance(cts, SimSession) and isinstance(cts, SessionBase) and cts.fixed_actors
    from hylear_sumo.sim.base import ACTIVE

    assert live not in ACTIVE and not live._started  # one simulation a process: the CTS session took it


def test_the_checks_pre_filters_give_the_plain_checks_answers():
    """Issue 20 item 5: pedestrian_visibility tests only the sight lines a box can come near, and
    ray_box_entry_time clips both slabs at once; on random scenes both answer exactly as the plain
    definitions (every pedestrian's rim against every box; one slab after the other)."""
    from hylear_sumo.geometry import ray_box_entry_time, segments_hit_boxes
    from hylear_sumo.sim import safety
    from hylear_sumo.sim.world import Actors

    def plain_visibility(x, y, heading, actors):
        peds = np.flatnonzero(actors.pedestrians)
        ex, ey = safety.driver_eye(x, y, heading)
        centres = actors.xy[peds]
        in_range = np.hypot(centres[:, 0] - ex, centres[:, 1] - ey) <= config.VISIBILITY_RANGE
        boxes = safety.vehicle_boxes(actors)
        if boxes.shape[0] == 0:
            return in_range
        targets = (centres[:, None, :] + config.PEDESTRIAN_RADIUS * safety._RIM[None, :, :]).reshape(-1, 2)
        blocked = segments_hit_boxes(np.broadcast_to([ex, ey], targets.shape), targets, boxes)
        return in_range & ~blocked.reshape(len(peds), -1).all(axis=1)

    def plain_entry(rel_x, rel_y, vel_x, vel_y, hl, hw):
        t0, t1 = np.zeros_like(rel_x), np.full_like(rel_x, np.inf)
        for a, d, half in ((rel_x, vel_x, hl), (rel_y, vel_y, hw)):
            with np.errstate(divide="ignore", invalid="ignore"):
                ta, tb = (-half - a) / d, (half - a) / d
            inside = np.abs(a) <= half
            t0 = np.maximum(t0, np.where(d == 0.0, np.where(inside, 0.0, np.inf), np.minimum(ta, tb)))
            t1 = np.minimum(t1, np.where(d == 0.0, np.where(inside, np.inf, -np.inf), np.maximum(ta, tb)))
        return np.where(t0 <= t1, t0, np.inf)

    rng = np.random.default_rng(20)
    blocked_seen = 0
    for _ in range(400):
        n_ped, n_veh = int(rng.integers(1, 8)), int(rng.integers(0, 8))
        n = n_ped + n_veh
        kind = np.array([0] * n_ped + [1] * n_veh, dtype=np.int8)
        length = np.where(kind == 0, 0.5, rng.uniform(3.0, 12.0, n))
        width = np.where(kind == 0, 0.5, rng.uniform(1.5, 2.6, n))
        xy = rng.uniform(-40.0, 40.0, (n, 2))
        actors = Actors(
            tuple(f"a{i}" for i in range(n)),
            ("x",) * n,
            kind,
            xy,
            rng.uniform(-np.pi, np.pi, n),
            rng.normal(0.0, 2.0, (n, 2)),
            length,
            width,
            np.ones(n, dtype=bool),
        )
        pose = (*rng.uniform(-5.0, 5.0, 2), rng.uniform(-np.pi, np.pi))
        fast, plain = safety.pedestrian_visibility(*pose, actors), plain_visibility(*pose, actors)
        assert np.array_equal(fast, plain)
        ex, ey = safety.driver_eye(*pose)
        in_range = np.hypot(*(xy[:n_ped] - (ex, ey)).T) <= config.VISIBILITY_RANGE
        blocked_seen += int((in_range & ~plain).sum())
        args = [rng.normal(0.0, 5.0, n) for _ in range(4)]
        for a in args:
            a[rng.random(n) < 0.2] = 0.0  # standing still along an axis, on a slab's centre
        args[0][rng.random(n) < 0.2] = 2.34  # on a slab's edge
        assert np.array_equal(ray_box_entry_time(*args, 2.34, 1.15), plain_entry(*args, 2.34, 1.15))
    assert blocked_seen > 20  # the scenes do hide pedestrians behind boxes
