"""``hylear-sumo perf decision``: per-step decision time of several methods, side by side in one run.

Every method drives the same scenes, one after the other per scene (interleaved, so that a change of
the machine's load hits them alike), in one process on one core; each step's wall-clock decision time
(``agent.act``: path planning, the speed planner or the network, the observation encoding) comes from
the episode trace, as ``exec`` in Table 1. Methods are written as for ``bench`` (options included).
"""

from __future__ import annotations

import platform

import numpy as np
import torch

from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.sim.session import Session

DECISION_SCENES = (
    Scene("01", ped_speed=1.5, trigger=30.0),
    Scene("03", ped_speed=1.0, trigger=25.0),
    Scene("04", ped_speed=1.2, trigger=30.0),
    Scene("07", ped_speed=1.5, trigger=25.0),
    Scene("09", ped_speed=1.2, trigger=20.0),
    Scene("12", car_speed_kmh=15.0),
)


def measure_decisions(methods: str, rounds: int = 1) -> dict:
    from hylear_sumo.runner.methods import parse_methods

    specs = parse_methods(methods)
    torch.set_num_threads(1)
    agents = [(spec.label, spec.make()) for spec in specs]
    ms: dict[str, list[float]] = {label: [] for label, _ in agents}
    with Session() as session:
        for _ in range(rounds):
            for scene in DECISION_SCENES:
                for label, agent in agents:
                    result = run_episode(scene, agent, session)
                    ms[label].extend(result.trace.exec_ms[1:])
    out = {
        "machine": platform.processor() or platform.machine(),
        "scenes": [s.key for s in DECISION_SCENES],
        "rounds": rounds,
        "methods": {},
    }
    for label, values in ms.items():
        a = np.asarray(values)
        out["methods"][label] = {
            "steps": int(a.size),
            "mean_ms": round(float(a.mean()), 3),
            "p50_ms": round(float(np.percentile(a, 50)), 3),
            "p95_ms": round(float(np.percentile(a, 95)), 3),
            "max_ms": round(float(a.max()), 3),
        }
    return out


def format_decisions(r: dict) -> str:
    lines = [
        f"decision time per step, one core, {len(r['scenes'])} scenes x {r['rounds']} round(s): "
        + ", ".join(r["scenes"]),
        f"{'method':<40} {'steps':>6} {'mean ms':>9} {'p50 ms':>9} {'p95 ms':>9} {'max ms':>9}",
    ]
    for label, m in r["methods"].items():
        lines.append(
            f"{label:<40} {m['steps']:>6} {m['mean_ms']:>9.3f} {m['p50_ms']:>9.3f} {m['p95_ms']:>9.3f} "
            f"{m['max_ms']:>9.3f}"
        )
    return "\n".join(lines)
