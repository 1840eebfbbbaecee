#!/usr/bin/env bash
# Command A: install what is missing, build Release (preset "release"), generate the sample room
# with the simulator, and open ScanTag Studio on it. Extra arguments go to the app.
set -euo pipefail
cd "$(dirname "$0")/.."
bash installer/bootstrap.sh
cmake --preset release
cmake --build --preset release
exec build/release/bin/scantag build/release/sample/model.json "$@"
