#!/usr/bin/env bash
# Wall time of the command line's quick answers (--help, scenarios, a refusal of bad input of every kind),
# the median of 5 runs (issue 20 item 4's figures in docs/benchmarks.md).
#
# Usage: scripts/cli_latency.sh [CHECKOUT ...]   (default: this checkout)
#
# Each command runs as `PYTHONPATH=CHECKOUT hylear-sumo ...` for every CHECKOUT in turn, round after round
# (the checkouts alternate, so that they share the machine's load); one column of medians per checkout.
# HYLEAR_SUMO_BIN names the hylear-sumo entry point (default: the repository's .venv, else PATH).
# IMPORTTIME=1 also prints, per command, the five slowest imports (`python -X importtime`, cumulative µs)
# of the first checkout: where a slow answer's time goes.
set -u
cd "$(dirname "$0")/.." || exit 1
HERE=$(pwd)
HS=${HYLEAR_SUMO_BIN:-}
if [ -z "$HS" ]; then
    for c in "$HERE/.venv/bin/hylear-sumo" "$(git rev-parse --git-common-dir 2>/dev/null)/../.venv/bin/hylear-sumo"; do
        [ -x "$c" ] && HS=$c && break
    done
fi
HS=${HS:-$(command -v hylear-sumo)}
PY=$(head -1 "$HS" | sed 's/^#!//')
CHECKOUTS=("$@")
[ ${#CHECKOUTS[@]} -eq 0 ] && CHECKOUTS=("$HERE")
ROUNDS=${ROUNDS:-5}

# the files the refusals are given: each of the wrong kind
F=$(mktemp -d /tmp/cli-latency.XXXXXX)
trap 'rm -rf "$F"' EXIT
echo "not a database" >"$F/text.sqlite"
echo "not parquet" >"$F/text.parquet"
echo "weights without metadata" >"$F/bad.pt"
echo "<configuration><input>" >"$F/broken.sumocfg"
echo x >"$F/a-file"
PYTHONPATH=${CHECKOUTS[0]} "$PY" -c "from hylear_sumo.runner.store import Store; Store('$F/store.sqlite').close()"
TOWN=$HERE/routes/town.sumocfg
RUN="run --scenario 01 --ped-speed 1 --trigger 20"

CMDS=(
    "--help"
    "scenarios"
    "run --scenario 99"
    "$RUN --agent bogus"
    "$RUN --agent ttc:horizon=-1"
    "$RUN --agent hyleap:period=0"
    "$RUN --path bogus"
    "$RUN --agent navsac-p:checkpoint=$F/bad.pt"
    "$RUN --agent hyleap:period=3"
    "run --sumocfg $F/broken.sumocfg --ego a"
    "run --sumocfg $TOWN --ego nobody"
    "bench --methods nosuch"
    "bench --methods is-despot:bogus=1"
    "bench --methods ttc --store $F/text.sqlite"
    "bench --methods ttc --suite live --sumocfg $F/missing.sumocfg"
    "demo --methods nosuch"
    "table --results $F/missing.parquet"
    "table --results $F/text.parquet"
    "table --store $F/text.sqlite"
    "claims --store $F/text.sqlite"
    "export --store $F/text.sqlite --out $F/x.parquet"
    "export --store $F/store.sqlite --out $F/x.parquet --part 1/5"
    "replay --store $F/store.sqlite --episode 5 --out $F/x.png"
    "train navsac-p --set bogus=1"
    "train a2c-cadrl-p --set gamma=7"
    "train hylear --hours -1"
    "train navsac-p --out $F/a-file"
    "train predictor"
    "perf env --steps 5"
    "perf despot --option K=-5"
    "perf decision --methods nosuch"
    "perf hyleap --checkpoint $F/bad.pt"
    "perf live --sumo-options bad"
)

median() { sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }

echo "# $(date -u '+%F %T') UTC; $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
printf '%s\n' "# columns: median of $ROUNDS runs (s) for ${CHECKOUTS[*]}"
for cmd in "${CMDS[@]}"; do
    declare -A times=()
    for _ in $(seq $ROUNDS); do
        for co in "${CHECKOUTS[@]}"; do
            s=$(date +%s.%N)
            # shellcheck disable=SC2086 # the command's words
            XDG_STATE_HOME=$F/state PYTHONPATH=$co "$HS" $cmd >/dev/null 2>&1
            e=$(date +%s.%N)
            times[$co]+="$(echo "$e - $s" | bc) "
        done
    done
    line=""
    for co in "${CHECKOUTS[@]}"; do
        line+=$(printf '%6.2f s  ' "$(tr ' ' '\n' <<<"${times[$co]}" | grep . | median)")
    done
    printf '%s hylear-sumo %s\n' "$line" "${cmd//$F/F}"
    if [ "${IMPORTTIME:-0}" = 1 ]; then
        # shellcheck disable=SC2086
        XDG_STATE_HOME=$F/state PYTHONPATH=${CHECKOUTS[0]} "$PY" -X importtime "$HS" $cmd 2>&1 >/dev/null |
            grep '^import time:' | sort -t'|' -k2 -n | tail -5 | awk -F'|' '{printf "        %9s us  %s\n", $2, $3}'
    fi
    unset times
done
echo "# load $(cut -d' ' -f1-3 /proc/loadavg) at the end"
