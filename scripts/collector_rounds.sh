#!/usr/bin/env bash
# Issue 20 item 2: scripts/collector_cost.py from several checkouts, alternating, for several rounds, one
# JSON line each (prefixed with the round, the checkout and the arguments); pool the CPU time per side
# afterwards (docs/benchmarks.md). The checkouts are frozen worktrees (git worktree add --detach DIR REV).
#
#   scripts/collector_rounds.sh 4 "/work/bg /work/t15c" "rgb train|rgb train steps=70000" > rounds.log
set -u
rounds=${1:?rounds}; trees=${2:?checkouts, space-separated}
IFS='|' read -ra variants <<< "${3:-rgb train}"
here=$(cd "$(dirname "$0")/.." && pwd)
py=${PYTHON:-$here/.venv/bin/python}
for r in $(seq 1 "$rounds"); do
    for v in "${variants[@]}"; do
        for t in $trees; do
            # shellcheck disable=SC2086
            out=$(cd "$here" && OMP_NUM_THREADS=1 PYTHONPATH=$t "$py" scripts/collector_cost.py $v 2>/dev/null | tail -1)
            echo "$r $t [$v] $out"
        done
    done
done
