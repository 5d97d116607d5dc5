#!/usr/bin/env bash
# ./dev demo: runs the most complete thing the product has so far on the built-in default
# content: a route on the default campus map explained by the guide, the paper's three variants
# compared in numbers, and rendered side by side. Grows until it is the appliance itself on the
# sim board.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
BIN=build/bin
DATA=build/data
OUT=build/demo
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}

step() { printf '\n\033[1m--- %s\033[0m\n' "$*"; }

step "the default content (made by the build): map, motion graph"
"$BIN/blobtool" info "$DATA/map.blob" | head -n 3
"$BIN/blobtool" info "$DATA/motion.blob" | head -n 3

step "route on the default campus map: from 'you are here' to the library"
"$BIN/route" "$DATA/map.blob" here library

step "the paper's comparison in numbers (10 routes x 3 visitor positions)"
mkdir -p "$OUT"
"$BIN/evaluate" --motion "$DATA/motion.blob" --map "$DATA/map.blob" --routes 10 --visitors 3 --json "$OUT/evaluate.json"

step "the guide explaining the route, three variants side by side (IK only | no correction | full)"
"$BIN/preview" --motion "$DATA/motion.blob" --map "$DATA/map.blob" --from here --to library \
  --variant all --size 480x270 --every 2 --out "$OUT/preview"
echo "frames, contact sheet and MP4 (with ffmpeg) in $OUT/preview/"

echo
echo "demo: the appliance itself (firmware on the sim board, issue 8) does not exist yet;"
echo "      the above is the most complete thing there is."
