#!/usr/bin/env bash
# quatviz set-up: installs the Debian packages that are missing, builds (Release), then
#   scripts/quickstart.sh          renders the embedded default scene's figure offscreen (under
#                                  Xvfb when there is no display) and prints its path
#   scripts/quickstart.sh --test   runs the whole test suite (Release, then ASan+UBSan, then a
#                                  short pass of the fuzz targets)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=run
case "${1:-}" in
  "") ;;
  --test) mode=test ;;
  *) echo "usage: scripts/quickstart.sh [--test]" >&2; exit 2 ;;
esac

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libglm-dev
  libvtk9-dev libvtk9-qt-dev qtbase5-dev libcairo2-dev libx11-dev fonts-dejavu-core
  xvfb xauth poppler-utils libxml2-utils
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs="$(nproc)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"

if [ "$mode" = run ]; then
  figure=build/figures/default-s3.png
  mkdir -p build/figures
  if [ -n "${DISPLAY:-}" ] && ./build/release/gui/quatviz render -o "$figure" 2>/dev/null; then
    exit 0
  fi
  # No display (or an unusable one): VTK here renders through X only, so give it a virtual one.
  exec xvfb-run -a ./build/release/gui/quatviz render -o "$figure"
fi

ctest --preset release -j "$jobs"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs" --label-exclude package
# A short, reproducible pass of every fuzz target (scripts/fuzz.sh 600 for a long one).
bash scripts/fuzz.sh --short
