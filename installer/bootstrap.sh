#!/usr/bin/env bash
# Installs the Debian 12 packages ScanTag Studio builds and tests with, skipping those already
# present, so a second run costs a dpkg query and nothing else. Needs root (or sudo) and apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev
  libvtk9-dev libpcl-dev libopencv-dev libglm-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev nlohmann-json3-dev libtbb-dev
  libcli11-dev libspdlog-dev libfmt-dev libzstd-dev liblz4-dev libnanoflann-dev
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev
  libceres-dev
  python3-open3d # outside reader for the PCD/PTS/XYZ oracle test
)
# node and npm run the npm oracles (installer/oracles.sh). A node from elsewhere counts: NodeSource's
# nodejs bundles npm and conflicts with Debian's npm package, so ask for the commands, not packages.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

echo "bootstrap: installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "bootstrap: need root or sudo to install packages" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
