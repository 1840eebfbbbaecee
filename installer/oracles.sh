#!/usr/bin/env bash
# Best effort: installs the outside readers our oracle tests compare against (npm packages) into
# BUILD/oracles/<name>. Tests whose oracle is missing skip themselves, so a failure here costs
# coverage, not the build. Usage: installer/oracles.sh BUILD_DIR
set -u
build=${1:?usage: oracles.sh BUILD_DIR}
command -v npm >/dev/null || { echo "oracles: npm not found; oracle tests will skip"; exit 0; }
install() { # name package...
  local dir="$build/oracles/$1"; shift
  if [ -d "$dir/node_modules/${1%@*}" ]; then return 0; fi
  mkdir -p "$dir"
  if npm install --silent --no-audit --no-fund --prefix "$dir" "$@" >"$dir/npm.log" 2>&1; then
    echo "oracles: $* installed"
  else
    echo "oracles: $* could not be installed (see $dir/npm.log); its tests will skip"
  fi
}
install e57 web-e57@1.2.0
install las @loaders.gl/las@4.5.1
install node-epc node-epc@0.1.1
exit 0
