"""Pools a scripts/collector_rounds.sh log: per arguments and checkout, the labelled transitions per CPU hour
over all rounds (total transitions / total CPU seconds), each round's figure, and each checkout's ratio to
the first one named in the log.

    python scripts/pool_rounds.py rounds.log
"""

import json
import re
import sys
from collections import defaultdict

rows = defaultdict(list)  # (arguments, checkout) -> [(cpu_s, transitions)]
order = []
for line in open(sys.argv[1]):
    m = re.match(r"(\d+) (\S+) \[([^]]*)\] (\{.*\})$", line.strip())
    if not m:
        continue
    _, tree, args, js = m.groups()
    d = json.loads(js)
    rows[(args, tree)].append((d["cpu_s"], d["transitions"]))
    if tree not in order:
        order.append(tree)
for args in dict.fromkeys(a for a, _ in rows):
    pooled = {}
    for tree in order:
        runs = rows.get((args, tree), [])
        if runs:
            pooled[tree] = 3600.0 * sum(t for _, t in runs) / sum(c for c, _ in runs)
            each = ", ".join(f"{3600.0 * t / c:,.0f}" for c, t in runs)
            print(f"[{args}] {tree}: pooled {pooled[tree]:,.0f} transitions / CPU h ({len(runs)} rounds: {each})")
    base = pooled.get(order[0])
    for tree in order[1:]:
        if base and tree in pooled:
            print(f"[{args}] {tree} / {order[0]}: {pooled[tree] / base:.2f}x")
