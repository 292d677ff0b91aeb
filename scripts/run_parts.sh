#!/usr/bin/env bash
# Runs stratified parts of the test split for some rows of Table 1 and exports each finished part as
# results/test/part-KK-of-25/<method>.parquet (commit them as they come: a stopped machine loses at most
# the part in progress, and a rerun resumes from the store).
#
#   scripts/run_parts.sh "1 2 3 4 5" constant,ttc,ttc:path=hybrid            # 1 worker here
#   WORKERS=2 scripts/run_parts.sh "$(seq -s ' ' 6 24)" constant,ttc
#   BENCH_ARGS="--executor ray --address auto" WORKERS=64 scripts/run_parts.sh "$(seq -s ' ' 1 24)" is-despot-p
#
# STORE (default runs/test.sqlite) is the resumable SQLite store the parts run into; OUT (default
# results/test) where the Parquet files go. The file name of a method is its label with ':' and '='
# written as '-' (ttc:path=hybrid -> ttc-path-hybrid.parquet); a learned method is stored under its
# shipped weights' label (a2c-cadrl-p:weights=<hash>) and exported by its name.
set -euo pipefail
cd "$(dirname "$0")/.."
parts=${1:?parts, e.g. "1 2 3"}
methods=${2:?methods, comma-separated}
HS=${HYLEAR_SUMO:-.venv/bin/hylear-sumo}
STORE=${STORE:-runs/test.sqlite}
OUT=${OUT:-results/test}
mkdir -p "$(dirname "$STORE")"
IFS=, read -ra ms <<< "$methods"
for k in $parts; do
    kk=$(printf %02d "$k")
    echo "=== part $k/25 $(date -u +%FT%TZ)"
    # shellcheck disable=SC2086
    $HS bench --methods "$methods" --split test --part "$k/25" --workers "${WORKERS:-1}" --store "$STORE" \
        --no-progress ${BENCH_ARGS:-}
    mkdir -p "$OUT/part-$kk-of-25"
    for m in "${ms[@]}"; do
        f=$(echo "$m" | sed 's/:/-/g; s/=/-/g; s/;/-/g')
        $HS export --store "$STORE" --split test --part "$k/25" --methods "$m" --out "$OUT/part-$kk-of-25/$f.parquet"
    done
    echo "=== part $k/25 exported $(date -u +%FT%TZ)"
done
