#!/usr/bin/env bash
# Regenerates the speed/accuracy study in docs/: builds the release preset, runs
# whitted-tradeoff, adds FLIP (flip-evaluator from PyPI, in a virtual environment under build/),
# and copies the plots and the front table into docs/. Run from anywhere:
#   bench/tradeoff.sh [extra whitted-tradeoff flags, e.g. --repeats 7]
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
[ -f build/release/CMakeCache.txt ] || cmake --preset release >/dev/null
cmake --build --preset release --target whitted-tradeoff
venv=build/tradeoff-venv
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet flip-evaluator numpy
fi
out=build/tradeoff
rm -rf "$out"
build/release/bench/whitted-tradeoff "$out" "$@"
"$venv/bin/python" bench/tradeoff.py "$out"
mkdir -p docs/images
cp "$out"/tradeoff-*.png docs/images/
cp "$out/tradeoff-flip.csv" docs/tradeoff-results.csv
cp "$out/front.md" docs/tradeoff-front.md
echo "tradeoff: docs/images/tradeoff-*.png, docs/tradeoff-results.csv, docs/tradeoff-front.md"
