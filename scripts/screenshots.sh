#!/usr/bin/env bash
# The README's screenshots of the main window: three lessons, a drag on S3, a drag of an RBF handle, the quaternion explorer and the dark theme, into data/screenshots/.
#   scripts/screenshots.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
cmake --build "$build" --target gui_screenshot >/dev/null
mkdir -p data/screenshots
for scene in default gimbal-lock curves; do
  xvfb-run -a -s "-screen 0 1920x1200x24" env QT_QPA_PLATFORM=xcb \
    "$build/tests/gui/gui_screenshot" "data/scenes/$scene.json" "data/screenshots/$scene.png" 1500x950 2>/dev/null
done
# In the middle of a drag of q1 on S3, slerp highlighted; and the quaternion explorer.
xvfb-run -a -s "-screen 0 1920x1200x24" env QT_QPA_PLATFORM=xcb \
  "$build/tests/gui/gui_screenshot" data/scenes/default.json data/screenshots/drag-on-s3.png 1500x950 --drag-key 1 -60 70 --highlight slerp 2>/dev/null
# In the middle of a drag of the nose handle on the RBF view: every kernel follows.
xvfb-run -a -s "-screen 0 1920x1200x24" env QT_QPA_PLATFORM=xcb \
  "$build/tests/gui/gui_screenshot" data/scenes/rbf-editing.json data/screenshots/rbf-drag.png 1500x950 --drag-handle 0 30 -35 2>/dev/null
xvfb-run -a -s "-screen 0 1920x1200x24" env QT_QPA_PLATFORM=xcb \
  "$build/tests/gui/gui_screenshot" data/scenes/quaternion.json data/screenshots/quaternion.png 1500x950 2>/dev/null
# The dark theme, end to end, switched to as a student does it (from the Methods panel).
xvfb-run -a -s "-screen 0 1920x1200x24" env QT_QPA_PLATFORM=xcb \
  "$build/tests/gui/gui_screenshot" "data/scenes/lerp-vs-slerp.json" "data/screenshots/lerp-vs-slerp-dark.png" 1500x950 --switch-theme dark 2>/dev/null
