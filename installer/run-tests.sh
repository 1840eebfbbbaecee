#!/usr/bin/env bash
# Command B: install what is missing, build everything (preset "ci") and run every test; then
# build the libFuzzer targets (preset "fuzz", clang + sanitizers, core instrumented for coverage) and
# run each for a bounded time from its stored corpus, with its coverage floor and regressions.
# GUI tests need an X display; without one, ctest runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash installer/bootstrap.sh
cmake --preset ci
cmake --build --preset ci
bash installer/oracles.sh build/ci   # outside readers for the oracle tests; under CI=true a missing one fails
if [ -n "${DISPLAY:-}" ]; then
  ctest --preset ci
else
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset ci
fi
cmake --preset fuzz
cmake --build --preset fuzz
ctest --preset fuzz
