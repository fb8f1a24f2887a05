#!/usr/bin/env bash
# Regenerates the regression images in data/baselines/ from the current build, deliberately:
# look at every changed image (git diff --stat data/baselines, then open them) before committing.
#   scripts/update-baselines.sh [BUILD_DIR]     (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
cmake --build "$build" --target render_check
mkdir -p data/baselines
QUATVIZ_UPDATE_BASELINES=1 ctest --test-dir "$build" -L render -E 'sensitivity|no_display' -j2 --output-on-failure
echo "baselines written to data/baselines/ ($(ls data/baselines | wc -l) images)"
