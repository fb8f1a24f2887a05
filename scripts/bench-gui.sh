#!/usr/bin/env bash
# Window benchmarks (not tests), the default window (1500x950: the S3 view in the centre, the body
# view docked) with 8 methods x 256 samples, under Mesa llvmpipe (Xvfb when there is no display).
#
# Frame cost: gui_bench's time step (the slider moved), key edit (a key's rotation set) and key
# drag (a pointer move on the S3 view's key), each timed until both views have drawn, against the
# floor: bare_qt_window, two native views of the same sizes (same widget class, surface format and no
# multisampling) with one sphere each, a frame timed the same way (both views rendered, until
# both have drawn). The two programs run alternately RUNS times each; the times of every run are
# pooled: median and 95th percentile of each, and each as a ratio to the bare frame's median.
# Playback of the 4 s motion at 1x: the median of the same runs.
#
# Start-up: to the first frame of every visible view, against a bare VTK program that opens one
# window and draws one sphere, alternately STARTUP_RUNS times (medians and their ratio), measured
# from just before the process is started to the frames the program reports, so neither
# program's exit is counted.
#   scripts/bench-gui.sh [RUNS [STARTUP_RUNS]]     (defaults 3 and 9; STARTUP_RUNS 0: none)
# QUATVIZ_BENCH_NO_BUILD=1 runs the programs as they are built.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${DISPLAY:-}" ]; then exec xvfb-run -a -s "-screen 0 1920x1200x24" "$0" "$@"; fi
runs=${1:-3}
startup_runs=${2:-9}
build=build/release
bench=$build/tests/bench
if [ "${QUATVIZ_BENCH_NO_BUILD:-0}" != 1 ]; then
  cmake --build "$build" --target gui_bench bare_window bare_qt_window >/dev/null
fi
export QT_QPA_PLATFORM=xcb
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The value below which a fraction Q of the numbers on stdin lie (as gui_bench computes it).
percentile() { sort -g | awk -v q="$1" '{ v[NR] = $1 } END { i = int(q * NR) + 1; if (i > NR) i = NR; print v[i] }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
ms() { awk -v a="$1" 'BEGIN { printf "%.1f", a }'; }

# The floor's two views are as large as the window's.
sizes=$("$bench/gui_bench" --view-sizes 2>/dev/null)
echo "the window's two views: ${sizes/,/ and } (the bare window's the same)"
for ((i = 0; i < runs; i++)); do
  "$bench/bare_qt_window" --samples --sizes "$sizes" 300 2>/dev/null >"$tmp/bare.$i"
  "$bench/gui_bench" --samples 2>/dev/null | awk -v out="$tmp" -v run="$i" '
    /^[a-z]+$/ { name = $1; next }
    { print > (out "/" name "." run) }'
done
cat "$tmp"/bare.* >"$tmp/bare"
bare=$(percentile 0.5 <"$tmp/bare")
echo "frame cost, $runs alternate runs of each program, times pooled (ms: median, 95th percentile; x the bare frame's median):"
printf '  %-44s %7s %7s   %s\n' "" median p95 "per-run medians (ratio to that run's bare frame)"
for m in bare step edit drag; do
  case $m in
    bare) what="bare Qt + VTK frame (2 views, 1 sphere each)" ;;
    step) what="time step -> both views drawn" ;;
    edit) what="key edit -> both views drawn" ;;
    drag) what="key drag on S3, a pointer move -> drawn" ;;
  esac
  [ "$m" = bare ] || cat "$tmp/$m".* >"$tmp/$m"
  med=$(percentile 0.5 <"$tmp/$m")
  p95=$(percentile 0.95 <"$tmp/$m")
  per=""
  for ((i = 0; i < runs; i++)); do
    file=$tmp/$m.$i
    r=$(percentile 0.5 <"$file")
    per+=" $(ms "$r") ($(ratio "$r" "$(percentile 0.5 <"$tmp/bare.$i")")x)"
  done
  printf '  %-44s %7s %7s   %s\n' "$what" "$(ms "$med")" "$(ms "$p95")" "${per# }"
  [ "$m" = bare ] || printf '  %-44s %6sx %6sx\n' "" "$(ratio "$med" "$bare")" "$(ratio "$p95" "$bare")"
done
cat "$tmp"/playback.* >"$tmp/playback"
echo "playback of the 4 s motion at 1x: $(percentile 0.5 <"$tmp/playback") s (median of $runs)"

[ "$startup_runs" -gt 0 ] || exit 0
# Milliseconds from now to each frame time (ns since the epoch) the command prints, one a line.
to_frames() {
  local start
  start=$(date +%s%N)
  "$@" 2>/dev/null | while read -r frame; do echo $(((frame - start) / 1000000)); done | paste -sd' '
}
first=()
every=()
bare=()
for ((i = 0; i < startup_runs; i++)); do
  bare+=("$(to_frames "$bench/bare_window")")
  read -r f e <<<"$(to_frames "$bench/gui_bench" --startup)"
  first+=("$f")
  every+=("$e")
done
median() { printf '%s\n' "$@" | percentile 0.5; }
b=$(median "${bare[@]}")
f=$(median "${first[@]}")
e=$(median "${every[@]}")
echo "start-up (medians of $startup_runs alternate runs): bare VTK window $b ms; quatviz first frame $f ms ($(ratio "$f" "$b")x), every visible view drawn $e ms ($(ratio "$e" "$b")x)"
