#!/usr/bin/env bash
# Set-up on Debian 12: install, with apt-get, only the Debian packages that are missing,
# then configure and build the project in build/ (Release). Run as root (or with sudo).
#   scripts/setup.sh            install what is missing and build
#   BUILD_DIR=... CMAKE_ARGS=... scripts/setup.sh   build elsewhere / with other options
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libbox2d-dev libeigen3-dev libyaml-cpp-dev catch2 libcli11-dev nlohmann-json3-dev libbenchmark-dev libompl-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev ffmpeg
  libavcodec-dev libavformat-dev libavutil-dev
  python3 python3-yaml python3-matplotlib python3-jsonschema
  clang-14 libclang-rt-14-dev llvm-14
  ros-core libroscpp-dev libgeometry-msgs-dev libnav-msgs-dev python3-rosmaster
  cyclonedds-dev cyclonedds-tools
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build_dir="${BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} > /dev/null
cmake --build "$build_dir" -j "$(nproc)"
