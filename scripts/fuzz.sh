#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) and runs each for SECONDS (default 60):
#   scripts/fuzz.sh [SECONDS]
#   scripts/fuzz.sh --short    a fixed, reproducible pass (seed 1, 20000 inputs each) for CI
# New inputs go to build/fuzz/corpus/, crashes to build/fuzz/artifacts/ (and the script fails).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--short" ]; then
  limits=(-seed=1 -runs=20000)
else
  limits=(-max_total_time="${1:-60}")
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
mkdir -p build/fuzz/artifacts
for name in scene rotation sample_csv; do
  work="build/fuzz/corpus/$name"
  mkdir -p "$work"
  log="build/fuzz/$name.log"
  if ./build/fuzz/tests/fuzz/fuzz_"$name" "${limits[@]}" -max_len=16384 -timeout=10 -rss_limit_mb=4096 \
       -artifact_prefix=build/fuzz/artifacts/"$name"- "$work" "tests/fuzz/corpus/$name" >"$log" 2>&1; then
    runs="$(grep -Eo 'Done [0-9]+ runs in [0-9]+' "$log" | tail -1 | sed -E 's/Done ([0-9]+) runs in ([0-9]+)/\1 inputs in \2 s/')"
    echo "fuzz_$name: $runs, no crash"
  else
    tail -40 "$log"
    echo "fuzz_$name found a problem; the input is in build/fuzz/artifacts/" >&2
    exit 1
  fi
done
