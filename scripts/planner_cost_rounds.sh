#!/bin/sh
# Issue 20: the three planners' CPU per episode before and after, side by side, alternating (docs/benchmarks.md).
# BEFORE and AFTER are checkouts (PYTHONPATH roots); ROUNDS rounds of is-despot-p, is-despot, hyleap, each
# method's before and after one after the other, separate processes, process time (scripts/episode_cost.py).
#   PY=.venv/bin/python sh scripts/planner_cost_rounds.sh /path/to/before /path/to/after 2 > ab.jsonl
BEFORE=$1
AFTER=$2
ROUNDS=${3:-1}
PY=${PY:-python}
SCRIPTS=$(cd "$(dirname "$0")" && pwd)
round=1
while [ "$round" -le "$ROUNDS" ]; do
  for method in is-despot-p is-despot hyleap; do
    for side in before after; do
      root=$BEFORE
      [ "$side" = after ] && root=$AFTER
      printf '{"round": %s, "side": "%s", "result": ' "$round" "$side"
      PYTHONPATH=$root $PY "$SCRIPTS/episode_cost.py" "$method" 2>/dev/null | tr -d '\n'
      echo '}'
    done
  done
  round=$((round + 1))
done
