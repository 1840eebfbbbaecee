#!/usr/bin/env bash
# Command B: install what is missing, build everything (preset "ci") and run every test; then
# build the libFuzzer targets (preset "fuzz", clang + sanitizers) and run each for a bounded time.
# GUI tests need an X display; without one, ctest runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash installer/bootstrap.sh
cmake --preset ci
cmake --build --preset ci
bash installer/oracles.sh build/ci   # outside readers for the oracle tests; best effort
if [ -n "${DISPLAY:-}" ]; then
  ctest --preset ci
else
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset ci
fi
cmake --preset fuzz
cmake --build --preset fuzz
ctest --preset fuzz
