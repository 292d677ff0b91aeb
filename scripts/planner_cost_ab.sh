#!/bin/sh
# Issue 20: before/after side by side in one run, interleaved, process time (docs/benchmarks.md).
# BEFORE and AFTER are checkouts (PYTHONPATH roots); EXTRA is added to both (e.g. numba's folder).
#   sh scripts/planner_cost_ab.sh /work/bg /work/wt-despot > ab.jsonl
BEFORE=$1
AFTER=$2
PY=${PY:-python}
SCRIPTS=$(dirname "$0")
for method in is-despot-p is-despot hyleap; do
  for side in before after; do
    root=$BEFORE
    [ "$side" = after ] && root=$AFTER
    printf '{"side": "%s", "result": ' "$side"
    PYTHONPATH=$root${EXTRA:+:$EXTRA} $PY "$SCRIPTS/episode_cost.py" "$method" 2>/dev/null | tr -d '\n'
    echo '}'
  done
done
for side in before after; do
  root=$BEFORE
  [ "$side" = after ] && root=$AFTER
  printf '{"side": "%s", "collector": ' "$side"
  PYTHONPATH=$root${EXTRA:+:$EXTRA} $PY "$SCRIPTS/collector_cost.py" 2>/dev/null | tr -d '\n'
  echo '}'
done
