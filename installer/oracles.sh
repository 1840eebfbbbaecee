#!/usr/bin/env bash
# Installs the outside readers our oracle tests compare against (npm packages) into
# BUILD/oracles/<name>. On a developer's machine this is best effort: a reader that cannot be
# installed makes its test skip. Under CI (CI=true) the tests fail on a missing reader, so this
# script fails first and says which one. Usage: installer/oracles.sh BUILD_DIR
set -u
build=${1:?usage: oracles.sh BUILD_DIR}
case "${CI:-}" in true|1|yes) required=1 ;; *) required=0 ;; esac
failed=()
missing() { # what
  failed+=("$1")
  if [ "$required" = 1 ]; then echo "oracles: ERROR: $1 (CI=true: the oracle tests will fail)" >&2
  else echo "oracles: $1; its tests will skip"; fi
}
command -v node >/dev/null || missing "node not found (installer/bootstrap.sh installs nodejs)"
command -v npm >/dev/null || missing "npm not found (installer/bootstrap.sh installs npm)"
/usr/bin/python3 -c 'import open3d' 2>/dev/null || missing "python3-open3d not importable (installer/bootstrap.sh installs it)"
install() { # name package...
  local dir="$build/oracles/$1"; shift
  if [ -d "$dir/node_modules/${1%@*}" ]; then return 0; fi
  command -v npm >/dev/null || { missing "$* not installed (no npm)"; return 0; }
  mkdir -p "$dir"
  if npm install --silent --no-audit --no-fund --prefix "$dir" "$@" >"$dir/npm.log" 2>&1; then
    echo "oracles: $* installed"
  else
    missing "$* could not be installed (see $dir/npm.log)"
  fi
}
install e57 web-e57@1.2.0
install las @loaders.gl/las@4.5.1
install node-epc node-epc@0.1.1
if [ "$required" = 1 ] && [ ${#failed[@]} -gt 0 ]; then
  echo "oracles: ${#failed[@]} outside reader(s) missing under CI=true" >&2
  exit 1
fi
exit 0
