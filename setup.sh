#!/usr/bin/env bash
# Installs what the grader needs from Debian's (or Ubuntu's) packages, then builds it in build/.
# Run it as root, or as a user who may sudo. Running it again only rebuilds what changed. Its
# arguments go to CMake (-DGRADER_BUILD_TESTS=OFF -DGRADER_BUILD_BENCHMARKS=OFF: the grader alone).
set -euo pipefail
cd "$(dirname "$0")"

packages=(g++ cmake ninja-build ccache pkg-config libglm-dev nlohmann-json3-dev libcli11-dev libfmt-dev libgtest-dev gnuplot-nox
  libegl1-mesa-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev libgl-dev  # headless OpenGL: EGL, llvmpipe, OSMesa
  libpng-dev libkainjow-mustache-dev                                     # PNG files, the HTML pages
  libglfw3-dev xvfb xauth                                                # grader view, and its test
  bubblewrap libseccomp-dev libarchive-dev libxxhash-dev                 # grade --sandbox, grader batch
  similarity-tester                                                      # grader similarity (sim_c++, sim_c)
  git)                                                                   # the tests read the checkout's history
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build
