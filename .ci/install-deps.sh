#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever the build, the viewer and the tests need and is not yet installed.
# Runs apt-get only when something is missing; uses sudo when not run as root. Extra package names given as arguments
# are installed too (the benchmark asks for libcgal-dev and python3-venv this way).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libopenmesh-dev libcli11-dev nlohmann-json3-dev libgtest-dev libsuitesparse-dev libopenblas0-pthread
  libglfw3-dev libglm-dev libembree-dev libimgui-dev libepoxy-dev libstb-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-venv
  xvfb xauth xdotool imagemagick tesseract-ocr libgl1-mesa-dri libglx-mesa0
  tetgen
  "$@"
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  sudo="sudo"
fi
echo "Installing: ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >&2
