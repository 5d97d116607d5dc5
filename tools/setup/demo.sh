#!/usr/bin/env bash
# ./dev demo: the appliance itself on the sim board with the built-in default content: a
# visitor walks up, is greeted, picks the Library with the buttons, watches and hears the guide
# explain the way, and leaves (tests/scenarios/library-by-buttons.toml). It leaves a video
# with the guide's voice, its frames, a contact sheet and the run's report. Then the paper's
# three variants compared in numbers.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
BIN=build/bin
DATA=build/data
OUT=build/demo
SCENARIO=tests/scenarios/library-by-buttons.toml
export LP_NUM_THREADS=${LP_NUM_THREADS:-$(nproc)}

step() { printf '\n\033[1m--- %s\033[0m\n' "$*"; }

step "the default content (made by the build): map, motion graph"
"$BIN/blobtool" info "$DATA/map.blob" | head -n 3
"$BIN/blobtool" info "$DATA/motion.blob" | head -n 3

step "the appliance on the sim board: one whole visit ($SCENARIO)"
rm -rf "$OUT/visit"
mkdir -p "$OUT/visit"
"$BIN/guide-appliance" --board board/sim/board.toml --content "$DATA" --scenario "$SCENARIO" --fast \
  --frames-out "$OUT/visit/frames" --frame-every 1 --json "$OUT/visit/report.json"
python3 - "$OUT/visit/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("states:", " -> ".join(f"{s['state']}@{s['tick']}" for s in r["states"]))
for v in r["visits"]:
    print(f"visit: {v['destination']}, legs explained {v['legs_explained']}/{v['legs_total']}, completed {v['completed']}")
print(f"first frame {r['first_frame_ms']:.0f} ms, ticks {r['ticks']}, overruns {r['overruns']}, "
      f"heap allocations in ticks {r['heap_allocations_in_ticks']}, sentences spoken {r['voice']['sentences_spoken']}")
print("stages p50/p99 us:", ", ".join(f"{k} {v['p50_us']:.0f}/{v['p99_us']:.0f}" for k, v in r["stages"].items()))
PY
if command -v ffmpeg > /dev/null; then
  ffmpeg -loglevel error -y -framerate 30 -i "$OUT/visit/frames/frame_%05d.png" -i "$OUT/visit/frames/voice.wav" \
    -c:v libx264 -pix_fmt yuv420p -c:a aac -af apad -shortest "$OUT/visit/visit.mp4"
  # A contact sheet: one frame every 2 s.
  ffmpeg -loglevel error -y -i "$OUT/visit/frames/frame_%05d.png" -vf "select=not(mod(n\,60)),scale=480:-1,tile=4x4" \
    -frames:v 1 "$OUT/visit/contact.png"
fi

step "the paper's comparison in numbers (10 routes x 3 visitor positions)"
"$BIN/evaluate" --motion "$DATA/motion.blob" --map "$DATA/map.blob" --routes 10 --visitors 3 --json "$OUT/evaluate.json"

echo
echo "demo: the visit is in $OUT/visit/: visit.mp4 (video with the guide's voice), contact.png,"
echo "      frames/ (PNG frames + voice.wav) and report.json"
