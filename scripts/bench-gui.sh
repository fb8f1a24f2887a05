#!/usr/bin/env bash
# Window benchmarks (not tests): responsiveness after a key edit or a time-slider move with 8
# methods x 256 samples, each visible view alone, and start-up to the first rendered frame
# (process start to exit right after that frame, median of RUNS). Under Xvfb when there is no
# display.
#   scripts/bench-gui.sh [RUNS]     (default 7)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${DISPLAY:-}" ]; then exec xvfb-run -a -s "-screen 0 1920x1200x24" "$0" "$@"; fi
runs=${1:-7}
build=build/release
cmake --build "$build" --target gui_bench >/dev/null
export QT_QPA_PLATFORM=xcb
"$build/tests/bench/gui_bench" 2>/dev/null
times=()
for ((i = 0; i < runs; i++)); do
  start=$(date +%s%N)
  "$build/tests/bench/gui_bench" --startup >/dev/null 2>&1
  end=$(date +%s%N)
  times+=($(((end - start) / 1000000)))
done
printf '%s\n' "${times[@]}" | sort -n | awk -v n="$runs" '{ v[NR] = $1 } END { printf "start-up to the first frame (whole process): median %d ms over %d runs\n", v[int((NR + 1) / 2)], n }'
