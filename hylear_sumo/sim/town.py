"""The plain SUMO sources of the live town (networks/town/town.{nod,edg,con}.xml), and bigger towns.

A grid of COLS x ROWS junctions BLOCK metres apart; every road two-way, each direction a 4 m sidewalk
(lane 0) and a 4 m driving lane (lane 1); east-west roads have priority over north-south ones; a
zebra crossing (pedestrians have right of way) over every road at every junction. netconvert adds
the walking areas. ``hylear-sumo networks build`` turns the sources into the committed net.

    python -m hylear_sumo.sim.town [--cols 4 --rows 4 --block 100 --out networks/town --name town]

``hylear-sumo perf live`` builds a bigger one the same way (:func:`build_town`).
"""

from __future__ import annotations

import argparse
from pathlib import Path


def node_id(i: int, j: int) -> str:
    return f"{chr(ord('A') + i)}{j}"


def write_sources(out: Path, name: str = "town", cols: int = 4, rows: int = 4, block: float = 100.0) -> None:
    out.mkdir(parents=True, exist_ok=True)
    nodes, edges, crossings = [], [], []
    roads = []
    for i in range(cols):
        for j in range(rows):
            nodes.append(f'    <node id="{node_id(i, j)}" x="{i * block:.1f}" y="{j * block:.1f}" type="priority"/>')
            if i + 1 < cols:
                roads.append((node_id(i, j), node_id(i + 1, j), 2))
            if j + 1 < rows:
                roads.append((node_id(i, j), node_id(i, j + 1), 1))
    for a, b, prio in roads:
        for u, v in ((a, b), (b, a)):
            edges.append(
                f'    <edge id="{u}{v}" from="{u}" to="{v}" priority="{prio}" numLanes="2" speed="13.89">\n'
                '        <lane index="0" allow="pedestrian" width="4.0"/>\n'
                '        <lane index="1" disallow="pedestrian" width="4.0"/>\n'
                "    </edge>"
            )
        for node, other in ((a, b), (b, a)):
            edges_ = f"{node}{other} {other}{node}"
            crossings.append(f'    <crossing node="{node}" edges="{edges_}" priority="true" width="4.0"/>')
    head = '<?xml version="1.0" encoding="UTF-8"?>\n'
    note = f"<!-- The live town: {cols} x {rows} junctions {block:g} m apart, written by hylear_sumo/sim/town.py. -->\n"
    (out / f"{name}.nod.xml").write_text(head + note + "<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
    (out / f"{name}.edg.xml").write_text(
        head
        + note.replace(" -->", " Each direction: lane 0 a 4 m sidewalk, lane 1 a 4 m driving lane. -->")
        + "<edges>\n"
        + "\n".join(edges)
        + "\n</edges>\n"
    )
    (out / f"{name}.con.xml").write_text(
        head
        + note.replace(" -->", " Zebra crossings over every road at every junction. -->")
        + "<connections>\n"
        + "\n".join(sorted(crossings))
        + "\n</connections>\n"
    )


def build_town(out: Path, name: str, cols: int, rows: int, block: float) -> Path:
    """Sources and net of a town in ``out`` (netconvert with the project's options); returns the net."""
    import subprocess

    from hylear_sumo.sim.network import NETCONVERT_OPTIONS, NetworkError, netconvert_binary

    write_sources(out, name, cols, rows, block)
    net = out / f"{name}.net.xml"
    cmd = [
        netconvert_binary(),
        "-n",
        f"{name}.nod.xml",
        "-e",
        f"{name}.edg.xml",
        "-x",
        f"{name}.con.xml",
        "-o",
        net.name,
        *NETCONVERT_OPTIONS,
    ]
    result = subprocess.run(cmd, cwd=out, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise NetworkError(f"netconvert failed for {name}: {result.stderr.strip().splitlines()[-1:]}")
    return net


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cols", type=int, default=4)
    p.add_argument("--rows", type=int, default=4)
    p.add_argument("--block", type=float, default=100.0)
    p.add_argument("--out", type=Path, default=None, help="default: networks/town of the data root")
    p.add_argument("--name", default="town")
    a = p.parse_args()
    if a.out is None:
        from hylear_sumo import config

        a.out = config.data_root() / "networks" / "town"
    write_sources(a.out, a.name, a.cols, a.rows, a.block)


if __name__ == "__main__":
    main()
