#!/bin/sh
# kinect2-probe synth + replay: a recording of the synthetic sensor (a visitor walking up to the
# board) decodes and tracks offline; a damaged copy is refused naming the file and section.
set -eu
probe="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$probe" synth "$dir/walk.k2r" --seconds 1.5 > /dev/null
"$probe" replay "$dir/walk.k2r" > "$dir/replay.txt"
grep -q "45 frames, 0 dropped incomplete" "$dir/replay.txt" || { cat "$dir/replay.txt"; exit 1; }
grep -q "present" "$dir/replay.txt" || { echo "no visitor present in the replay"; exit 1; }
"$probe" replay "$dir/walk.k2r" --json > "$dir/replay.json"
grep -q '"frames": 45' "$dir/replay.json" || { head -20 "$dir/replay.json"; exit 1; }
# Flip one byte deep in the packets: the hash says so.
size=$(stat -c %s "$dir/walk.k2r")
printf '\377' | dd of="$dir/walk.k2r" bs=1 seek=$((size - 1000)) conv=notrunc 2> /dev/null
if "$probe" replay "$dir/walk.k2r" 2> "$dir/err.txt"; then echo "damaged file accepted"; exit 1; fi
grep -q "section PKTS: hash mismatch" "$dir/err.txt" || { cat "$dir/err.txt"; exit 1; }
echo ok
