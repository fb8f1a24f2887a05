#!/usr/bin/env bash
# Render benchmark: `quatviz render` of a lesson scene to a 1200x900 PNG against a bare VTK
# program that renders one sphere to a PNG of the same size, both timed from process start to
# file written, alternating, on one X server, in the same run. Prints the medians and the ratio.
#   scripts/bench-render.sh [RUNS] [SCENE]     (default 15 runs, data/scenes/lerp-vs-slerp.json)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${DISPLAY:-}" ]; then exec xvfb-run -a "$0" "$@"; fi
runs=${1:-15}
scene=${2:-data/scenes/lerp-vs-slerp.json}
build=build/release
cmake --build "$build" --target quatviz bare_sphere >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

elapsed_ms() {  # COMMAND... -> milliseconds from start to exit
  local start end
  start=$(date +%s%N)
  "$@" >/dev/null
  end=$(date +%s%N)
  echo $(((end - start) / 1000000))
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# One warm-up each (file cache, shader cache), then alternate so drift hits both alike.
"$build/tests/bench/bare_sphere" "$out/b.png" 1200 900
"$build/gui/quatviz" render "$scene" -o "$out/q.png" --size 1200x900 >/dev/null
bare=() quat=()
for ((i = 0; i < runs; i++)); do
  bare+=("$(elapsed_ms "$build/tests/bench/bare_sphere" "$out/b.png" 1200 900)")
  quat+=("$(elapsed_ms "$build/gui/quatviz" render "$scene" -o "$out/q.png" --size 1200x900)")
done
b=$(printf '%s\n' "${bare[@]}" | median)
q=$(printf '%s\n' "${quat[@]}" | median)
echo "runs: $runs, 1200x900 PNG, $(nproc) cores, $(glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p' || true)"
echo "bare VTK sphere:     median ${b} ms"
echo "quatviz render:      median ${q} ms  ($(basename "$scene"))"
awk -v q="$q" -v b="$b" 'BEGIN { printf "ratio quatviz/bare:  %.2f\n", q / b }'
