#!/usr/bin/env bash
# Command B: install what is missing, build everything (preset "ci") and run every test.
# GUI tests need an X display; without one, ctest runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash installer/bootstrap.sh
cmake --preset ci
cmake --build --preset ci
if [ -n "${DISPLAY:-}" ]; then
  ctest --preset ci
else
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset ci
fi
