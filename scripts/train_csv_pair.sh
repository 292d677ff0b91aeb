#!/usr/bin/env bash
# Issue 20 item 2 as train.csv reads it: one `train hylear` run (one collector, the 48 x 48 RGB picture of the
# shipped HyLEAR) from each of two checkouts, DUR seconds each (SIGINT then: the run checkpoints and stops),
# one after the other; prints each run's last train.csv row (collector steps per wall and per CPU second).
#
#   scripts/train_csv_pair.sh BEFORE_TREE AFTER_TREE OUT_DIR        # DUR=390 by default
#
# BEFORE_TREE may be a checkout from before the layered observation (it draws the RGB picture by default,
# so it gets no --set flags) with scripts/collector_cpu_b49a89a.diff applied for the CPU column.
# ORDER="after before" runs the after side first (a second pair in the other order evens out a drift in load).
set -u
before=${1:?before checkout}; after=${2:?after checkout}; out=${3:?output folder}; dur=${DUR:-390}
here=$(cd "$(dirname "$0")/.." && pwd)
py=${PYTHON:-$here/.venv/bin/python}
rgb="--set observation=rgb --set image_height=48 --set image_width=48 --set image_resolution=0.8 --set image_ego_row=42 --set image_ped_radius=0.8"
mkdir -p "$out"
for side in ${ORDER:-before after}; do
    if [ "$side" = before ]; then tree=$before; flags=""; else tree=$after; flags=$rgb; fi
    run=$out/$side; rm -rf "$run"
    echo "$side $tree start $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)"
    # shellcheck disable=SC2086
    (cd "$tree" && PYTHONPATH=$tree timeout -s INT "$dur" "$py" -m hylear_sumo.cli.main train hylear --hours 2 --seed 7 \
        --eval-every 600 --out "$run" --no-progress $flags > "$run.log" 2>&1)
    echo "$side end $(date -u +%T) load $(cut -d' ' -f1 /proc/loadavg)"
    "$py" - "$run/train.csv" <<'PY'
import sys

import pandas as pd

row = pd.read_csv(sys.argv[1]).iloc[-1]
keys = ["training_time_s", "env_steps", "updates", "episodes", "collector_steps_per_s", "collector_steps_per_cpu_s",
        "share_update"]
print({k: row[k] for k in keys if k in row})
PY
done
