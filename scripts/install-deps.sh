#!/usr/bin/env bash
# Installs the Debian packages manava builds against; skips what is already present.
# Idempotent: a machine that has everything runs no apt command at all.
set -euo pipefail
pkgs=(
  build-essential cmake ninja-build ccache pkg-config clang-format
  libeigen3-dev libfcl-dev libccd-dev liburdfdom-dev liburdfdom-headers-dev liborocos-kdl-dev
  libqhull-dev libassimp-dev libembree-dev libtbb-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libspdlog-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  libompl-dev libnlopt-cxx-dev libcpp-httplib-dev
  clang libclang-rt-14-dev
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
