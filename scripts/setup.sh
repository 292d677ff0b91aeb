#!/usr/bin/env bash
# Installs hylear-sumo and its test tools into .venv (created if missing).
# torch: pins the release whose CPU wheel lies on this project's machines (pip takes it from disk);
# elsewhere the same pin installs from the package index. For a CPU-only build on another machine,
# point HYLEAR_TORCH_INDEX at a CPU wheel index.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    "$PYTHON" -m venv .venv
fi
PIP=(.venv/bin/python -m pip install --quiet --disable-pip-version-check)
"${PIP[@]}" "torch==${HYLEAR_TORCH_VERSION:-2.13.0}" ${HYLEAR_TORCH_INDEX:+--index-url "$HYLEAR_TORCH_INDEX"}
"${PIP[@]}" -e ".[dev]"
