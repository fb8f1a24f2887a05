#!/usr/bin/env bash
# Renders every lesson's figures and puts each lesson's on one contact sheet, to look at them all
# at once as a lecturer would.
#   scripts/contact-sheet.sh [OUT_DIR] [WIDTHxHEIGHT]   (default: build/contact-sheets 1600x1200)
# Needs a build (scripts/quickstart.sh), ImageMagick's montage and Xvfb; PDFs are written too.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/build/contact-sheets}"
size="${2:-1600x1200}"
quatviz="$root/build/release/gui/quatviz"
[[ -x "$quatviz" ]] || { echo "contact-sheet: build first (scripts/quickstart.sh)" >&2; exit 2; }
command -v montage >/dev/null || { echo "contact-sheet: needs ImageMagick (apt-get install imagemagick)" >&2; exit 2; }
mkdir -p "$out/figures"
for scene in "$root"/data/scenes/*.json; do
  stem="$(basename "$scene" .json)"
  views="$(python3 -c 'import json,sys; print(" ".join(json.load(open(sys.argv[1])).get("views", ["s3", "body", "plots"])))' "$scene")"
  files=()
  for view in $views; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$quatviz" render "$scene" --view "$view" --size "$size" -o "$out/figures/$stem-$view.png" >/dev/null
    "$quatviz" render "$scene" --view "$view" --size "$size" -o "$out/figures/$stem-$view.pdf" >/dev/null
    files+=("$out/figures/$stem-$view.png")
  done
  montage "${files[@]}" -tile "$(( ${#files[@]} < 3 ? ${#files[@]} : 3 ))x" -geometry 800x600+8+8 -background '#dddddd' "$out/$stem.png"
  echo "$out/$stem.png"
done
