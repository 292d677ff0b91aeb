"""Quality check of IS-DESPOT-p beside the reference agents, without the batch runner (issue 5).

Runs every scene of the ``quick`` split (or of ``--trigger0``: non-crossing scenes of 01-09) for the
named agents in one process with ``run_episode`` and one ``Session``, writes one JSON line per episode,
and prints the per-method summary (means over scenarios, as Table 1; SI over the scenarios run).

    python scripts/despot_quality.py --agents constant,ttc,is-despot-p --out results/q.jsonl [--part 0/2]
    python scripts/despot_quality.py --summary results/q.jsonl
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

from hylear_sumo import config


def scenes_for(args):
    from hylear_sumo.scenarios.scenes import Scene, split_scenes

    if args.trigger0:
        return [Scene(f"{i:02d}", ped_speed=v, trigger=0.0) for i in range(1, 10) for v in (0.5, 1.0, 1.5, 2.0)]
    return split_scenes("quick")


def run(args) -> None:
    from hylear_sumo.agents import make_agent
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.sim.logs import native_stderr_to
    from hylear_sumo.sim.session import Session

    part, parts = (int(x) for x in args.part.split("/"))
    scenes = scenes_for(args)[part::parts]
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    # resumable: a scene that was started but never finished (SUMO died under it) is not retried
    attempts = Path(args.out + ".attempts")
    tried = set(attempts.read_text().split("\n")) if attempts.exists() else set()
    with (
        native_stderr_to(Path(args.out + ".sumo.log")),
        Session() as session,
        out.open("a") as f,
        attempts.open("a") as log,
    ):
        for spec in args.agents.split(","):
            name, _, opt_text = spec.partition(":")
            options = dict(kv.split("=", 1) for kv in opt_text.split(";") if kv)
            for scene in scenes:
                if f"{spec} {scene.key}" in tried:
                    continue
                log.write(f"{spec} {scene.key}\n")
                log.flush()
                agent = make_agent(name, **options)
                t0 = time.perf_counter()
                m = run_episode(scene, agent, session, seed=args.seed).metrics
                row = {
                    "method": spec,
                    "scene": scene.key,
                    "scenario": scene.scenario,
                    "crash": m.crash,
                    "near_miss": m.near_miss,
                    "goal": m.goal,
                    "ttg": m.ttg,
                    "duration": m.duration,
                    "jerk": m.jerk,
                    "exec_ms": m.exec_ms,
                    "exec_ms_p50": m.exec_ms_p50,
                    "exec_ms_p95": m.exec_ms_p95,
                    "wall_s": time.perf_counter() - t0,
                }
                f.write(json.dumps(row) + "\n")
                f.flush()


def summary(paths: list[str]) -> str:
    import pandas as pd

    df = pd.concat([pd.read_json(p, lines=True) for p in paths]).drop_duplicates(["method", "scene"])
    # only the scenes that every method ran, so that the rows compare like with like
    common = set.intersection(*(set(g["scene"]) for _, g in df.groupby("method")))
    df = df[df["scene"].isin(common)]
    per = df.groupby(["method", "scenario"]).agg(
        n=("crash", "size"),
        crash=("crash", "mean"),
        near_miss=("near_miss", "mean"),
        goal=("goal", "mean"),
        ttg=("ttg", "mean"),
        jerk=("jerk", "mean"),
        exec_ms=("exec_ms", "mean"),
        exec_p95=("exec_ms_p95", "mean"),
    )
    per["crash"] *= 100
    per["near_miss"] *= 100
    per["goal"] *= 100
    per["safe"] = (per["crash"] < config.SI_CRASH_LIMIT) & (per["near_miss"] < config.SI_NEAR_MISS_LIMIT)
    rows = []
    for method, g in per.groupby(level=0):
        rows.append(
            {
                "method": method,
                "SI": int(g["safe"].sum()),
                "scenarios": len(g),
                "scenes": int(g["n"].sum()),
                "crash %": g["crash"].mean(),
                "near-miss %": g["near_miss"].mean(),
                "goal %": g["goal"].mean(),
                "TTG s": g["ttg"].mean(),
                "jerk": g["jerk"].mean(),
                "exec ms": g["exec_ms"].mean(),
                "exec p95 ms": g["exec_p95"].mean(),
            }
        )
    table = pd.DataFrame(rows).set_index("method")
    fmt = lambda x: "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2f}"  # noqa: E731
    lines = ["| method | " + " | ".join(table.columns) + " |", "|---" * (len(table.columns) + 1) + "|"]
    for method, r in table.iterrows():
        cells = [str(int(v)) if k in ("SI", "scenarios", "scenes") else fmt(v) for k, v in r.items()]
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    pcs = per.reset_index()[["method", "scenario", "n", "crash", "near_miss", "goal", "ttg", "exec_ms"]]
    return "\n".join(lines) + "\n\nper scenario:\n" + pcs.round(2).to_string(index=False)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--agents", default="constant,ttc,is-despot-p")
    p.add_argument("--out", default="results/despot_quality.jsonl")
    p.add_argument("--part", default="0/1", help="i/n: every n-th scene from the i-th")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--trigger0", action="store_true", help="non-crossing scenes of 01-09 instead of quick")
    p.add_argument("--summary", nargs="+", help="print the summary of these result files")
    args = p.parse_args()
    if args.summary:
        print(summary(args.summary))
    else:
        run(args)


if __name__ == "__main__":
    main()
