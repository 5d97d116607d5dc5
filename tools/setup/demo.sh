#!/usr/bin/env bash
# ./dev demo: runs the most complete thing the product has so far on the built-in default
# content. Grows with the product until it is the appliance itself on the sim board.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
BIN=build/bin
DATA=build/data

step() { printf '\n\033[1m--- %s\033[0m\n' "$*"; }

if [ -x "$BIN/bvhinfo" ]; then
  step "capture import: a real CMU capture (Debian's assimp-testmodels)"
  "$BIN/bvhinfo" /usr/share/assimp/models/BVH/01_01.bvh --scale 0.056444 | head -n 12
fi
for blob in "$DATA"/*.blob; do
  [ -f "$blob" ] || continue
  step "blob: $blob"
  "$BIN/blobtool" info "$blob"
done
if [ -x "$BIN/route" ] && [ -f "$DATA/map.blob" ]; then
  step "route on the default campus map: from 'you are here' to the library"
  "$BIN/route" "$DATA/map.blob" here library || true
fi
echo
echo "demo: the appliance (firmware on the sim board) does not exist yet; the above is what there is."
