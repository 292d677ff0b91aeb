#!/usr/bin/env bash
# Wall time of the command line's quick answers (--help, scenarios, refusals of bad input), best of 3;
# issue 20 item 4's figures in docs/benchmarks.md.  Usage: scripts/cli_latency.sh [HYLEAR_SUMO_BINARY]
cd "$(dirname "$0")/.." || exit 1
HS=${1:-.venv/bin/hylear-sumo}
while IFS= read -r cmd; do
    best=99
    for _ in 1 2 3; do
        s=$(date +%s.%N); $HS $cmd >/dev/null 2>&1; e=$(date +%s.%N)
        best=$(echo "$e - $s" | bc | awk -v b="$best" '{print ($1 < b) ? $1 : b}')
    done
    printf '%6.2f s  hylear-sumo %s\n' "$best" "$cmd"
done <<'CMDS'
--help
scenarios
run --scenario 99
run --scenario 01 --ped-speed -1 --trigger 20
run --scenario 01 --ped-speed 1 --trigger 20 --agent bogus
run --scenario 01 --ped-speed 1 --trigger 20 --agent ttc:horizon=-1
bench --methods bogus
bench --methods is-despot-p:K=-5
table --results /nonexistent.parquet
claims --results /nonexistent
train navsac-p --set bogus=1
train a2c-cadrl-p --set gamma=7
train hylear --hours -1
perf env --steps 5
CMDS
