#!/bin/bash
# make_test_set.sh --listen LISTEN --map MAP.blob -o|--out OUT_DIR [--reduced]
# make_test_set.sh LISTEN MAP.blob OUT_DIR [--reduced]            (the older form, still taken)
#
# Writes the synthetic speech test set for the map's destinations: WAV files (16 kHz mono,
# espeak-ng + sox) and OUT_DIR/manifest.tsv (format: tools/speech/test_set.hpp). Every
# destination phrase the grammar knows (listen --phrases) is said in carrier phrases by several
# voices at several speeds, with a noise floor mixed in (digital silence breaks the decoder's
# noise estimate), plus out-of-grammar phrases.
#
#   split "tune": voices en-us, en-us+f3; 140/175 wpm; 3 carriers; white/pink noise floor.
#   split "held": voices en, en-us+m7, en-us+f4 (none of them tuned on); 130/160/190 wpm;
#                 6 other carriers; other noise levels; other out-of-grammar phrases.
#   split "opener": held's voices, carriers and noise, 160 wpm, each request opened politely
#                 ("excuse me, where is ..."), one a destination a voice.
#   split "contraction": the same voices and noise, contracted carriers ("I'd like to go to").
# --reduced: only part of "held", "opener" and "contraction" (2 voices, 1 speed, 2 carriers a destination), for
#            the test.
# Generated at test time into the build folder; never committed.
set -euo pipefail

# The command line follows the programs' convention (runtime/cli/README.md): --help on stdout and
# exit 0, --version, an unknown option named and exit 2, a failure "make_test_set.sh: what", exit 1.
ME=make_test_set.sh
usage() {
  cat <<'USAGE'
usage: make_test_set.sh --listen LISTEN --map MAP.blob -o OUT_DIR [--reduced]
writes the synthetic speech test set (WAVs + OUT_DIR/manifest.tsv) for the map's destinations

options:
  --listen LISTEN   the listen program (build/bin/listen) that gives the grammar's phrases
  --map MAP.blob    the map (required)
  -o, --out DIR     where the test set goes (required)
  --reduced         only part of held/opener/contraction (for the test)
  -h, --help        print this help and exit
  --version         print the version and exit
The older form `make_test_set.sh LISTEN MAP.blob OUT_DIR [--reduced]` is still taken.
USAGE
}
bad() { printf '%s: %s\nTry '"'"'%s --help'"'"'.\n' "$ME" "$1" "$ME" >&2; exit 2; }
LISTEN=listen MAP="" OUT="" REDUCED="" POSITIONAL=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --version)
      version=$(sed -n 's/^project([a-z_]* VERSION \([0-9.]*\).*/\1/p' "$(dirname "$0")/../../CMakeLists.txt" 2>/dev/null)
      echo "$ME ${version:-unknown}"; exit 0 ;;
    --listen|--map|-o|--out)
      [ $# -ge 2 ] || bad "$1 needs a value"
      case "$1" in --listen) LISTEN=$2 ;; --map) MAP=$2 ;; *) OUT=$2 ;; esac
      shift 2 ;;
    --listen=*) LISTEN=${1#*=}; shift ;;
    --map=*) MAP=${1#*=}; shift ;;
    --out=*) OUT=${1#*=}; shift ;;
    --reduced) REDUCED=--reduced; shift ;;
    -?*) bad "unknown option '$1'" ;;
    *) POSITIONAL+=("$1"); shift ;;
  esac
done
if [ ${#POSITIONAL[@]} -eq 3 ] && [ -z "$MAP" ] && [ -z "$OUT" ]; then
  LISTEN=${POSITIONAL[0]} MAP=${POSITIONAL[1]} OUT=${POSITIONAL[2]}
elif [ ${#POSITIONAL[@]} -ne 0 ]; then
  bad "unexpected argument '${POSITIONAL[0]}'"
fi
[ -n "$MAP" ] || bad "--map MAP.blob is required"
[ -n "$OUT" ] || bad "--out OUT_DIR is required"
for tool in espeak-ng sox soxi; do
  command -v $tool >/dev/null || { echo "$ME: $tool is missing (apt-get install espeak-ng sox)" >&2; exit 1; }
done
mkdir -p "$OUT/wav"
JOBS=$OUT/jobs.tsv
: > "$JOBS"

TUNE_VOICES=(en-us en-us+f3) TUNE_SPEEDS=(140 175) TUNE_NOISE=("whitenoise 0.003" "pinknoise 0.01")
TUNE_CARRIERS=("take me to the %s" "where is the %s" "%s")
HELD_VOICES=(en en-us+m7 en-us+f4) HELD_SPEEDS=(130 160 190) HELD_NOISE=("whitenoise 0.005" "pinknoise 0.02")
HELD_CARRIERS=("how do I get to the %s" "the %s, please" "I am looking for the %s" "can you show me the %s"
               "%s please" "I want to go to %s")
TUNE_OOG=("what time is it" "the weather is nice today" "hello how are you" "can I buy a ticket here"
  "my phone is out of battery" "do you have free wifi" "I lost my wallet" "where did I leave my bike"
  "is it going to rain tomorrow" "what is your name" "I am just looking around" "good morning"
  "thank you very much" "can you speak japanese" "how much does it cost" "I want a coffee"
  "tell me a joke" "what day is it today" "nice to meet you" "who made this machine" "I don't know"
  "are you a robot" "see you later" "this is amazing")
HELD_OOG=("where is my phone" "take me home" "what time does the shop close" "I like your voice"
  "how old are you" "can I pay by card" "how do I get a taxi" "show me the menu" "I am looking for my friend"
  "I need a doctor" "what is the password for the wifi" "can you help me please" "my name is john"
  "it is very cold outside" "where can I find a taxi" "I want to buy a drink" "how long does it take"
  "do you speak english" "excuse me" "what a beautiful day" "I have a question" "where is the exit"
  "goodbye" "where is the bus stop")
if [ "$REDUCED" = "--reduced" ]; then HELD_VOICES=(en en-us+m7) HELD_SPEEDS=(160); fi
# split "opener": a request opened the way people address a stranger, in held's voices, carriers
# and noise at 160 wpm; the openers are the grammar's (runtime/speech/grammar_words.cpp), as the
# carriers are.
OPENERS=("excuse me" "hello" "hi" "sorry" "good morning" "pardon me" "hey")
# split "contraction": the same, the request said in contracted carriers; "where's" is not one
# of the grammar's (its "where is" has to cover it).
CONTRACTIONS=("where's the %s" "I'm looking for the %s" "I'd like to go to the %s" "what's the way to the %s")

n=0
job() {  # split expected voice speed noise text
  n=$((n + 1))
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(printf 'wav/%s_%04d.wav' "$1" $n)" "$2" "$1" "$3" "$4" "$5" "$6" >> "$JOBS"
}

# destination phrases by id, in the grammar's order
declare -A PHRASES
while IFS=$'\t' read -r id words; do PHRASES[$id]+="${words}|"; done < <("$LISTEN" --map "$MAP" --phrases)
IDS=$("$LISTEN" --map "$MAP" --phrases | cut -f1 | sort -u)

destinations() {  # split per_voice_speed carriers...
  local split=$1 count=$2; shift 2
  local -n voices=${split^^}_VOICES speeds=${split^^}_SPEEDS noise=${split^^}_NOISE carriers=${split^^}_CARRIERS
  for id in $IDS; do
    IFS='|' read -r -a names <<< "${PHRASES[$id]}"
    local k=0
    for v in "${voices[@]}"; do for s in "${speeds[@]}"; do for ((c = 0; c < count; c++)); do
      local carrier=${carriers[$(( (k + ${#id}) % ${#carriers[@]} ))]} name=${names[$((k % ${#names[@]}))]}
      # shellcheck disable=SC2059
      job "$split" "$id" "$v" "$s" "${noise[$((k % 2))]}" "$(printf "$carrier" "$name")"
      k=$((k + 1))
    done; done; done
  done
}

# One recording a destination a voice, at 160 wpm in held's noise: "opener" puts an opener
# before one of held's carriers, "contraction" says a contracted carrier.
everyday() {  # split
  local split=$1 k=0 shift=0
  [ "$split" = contraction ] && shift=1  # the other noise first
  for id in $IDS; do
    IFS='|' read -r -a names <<< "${PHRASES[$id]}"
    for v in "${HELD_VOICES[@]}"; do
      local text
      # shellcheck disable=SC2059
      if [ "$split" = opener ]; then
        text="${OPENERS[$((k % ${#OPENERS[@]}))]}, $(printf "${HELD_CARRIERS[$(( (k + 1) % ${#HELD_CARRIERS[@]} ))]}" "${names[$(( (k / 2) % ${#names[@]} ))]}")"
      else
        text=$(printf "${CONTRACTIONS[$((k % ${#CONTRACTIONS[@]}))]}" "${names[$(( (k / 2 + 1) % ${#names[@]} ))]}")
      fi
      job "$split" "$id" "$v" 160 "${HELD_NOISE[$(( (k + shift) % 2 ))]}" "$text"
      k=$((k + 1))
    done
  done
}

out_of_grammar() {  # split repeats
  local split=$1 repeats=$2
  local -n voices=${split^^}_VOICES speeds=${split^^}_SPEEDS noise=${split^^}_NOISE phrases=${split^^}_OOG
  local k=0
  for p in "${phrases[@]}"; do for ((r = 0; r < repeats; r++)); do
    job "$split" - "${voices[$((k % ${#voices[@]}))]}" "${speeds[$((k % ${#speeds[@]}))]}" "${noise[$((k % 2))]}" "$p"
    k=$((k + 1))
  done; done
}

if [ "$REDUCED" = "--reduced" ]; then
  destinations held 2; out_of_grammar held 1; everyday opener; everyday contraction
else
  destinations tune 3; out_of_grammar tune 2
  destinations held 2; out_of_grammar held 2
  everyday opener; everyday contraction
fi

# One recording: synthesise, resample, trim the synthesiser's silence, pad 0.5 s / 1.0 s, mix in
# the noise floor over the whole file; the line gets speech_end_s = duration - 1.0. Every sox
# runs repeatable (-R: its noise and dither generators start from a fixed seed), so a set made
# twice is the same to the sample and a test's floor is checked against fixed recordings; each
# recording's noise is a different stretch of that sequence (an offset from its file name).
make_one() {
  IFS=$'\t' read -r file expected split voice speed noise text <<< "$1"
  local out=$OUT/$file tmp=$OUT/$file.tmp
  espeak-ng -v "$voice" -s "$speed" -w "$tmp.raw.wav" "$text"
  sox -R "$tmp.raw.wav" -r 16000 -c 1 -b 16 -e signed-integer "$tmp.clean.wav" \
    silence 1 0.01 0.3% reverse silence 1 0.01 0.3% reverse pad 0.5 1.0
  read -r kind vol <<< "$noise"
  local offset length
  offset=$(( $(printf '%s' "$file" | cksum | cut -d' ' -f1) % 500 ))
  length=$(awk -v d="$(soxi -D "$tmp.clean.wav")" -v o="$offset" 'BEGIN { printf "%.4f", d + o / 100 + 0.01 }')
  sox -R -n -r 16000 -c 1 -b 16 -e signed-integer "$tmp.noise.wav" synth "$length" "$kind" vol "$vol" \
    trim "$(awk -v o="$offset" 'BEGIN { printf "%.2f", o / 100 }')" "$(soxi -D "$tmp.clean.wav")"
  sox -R -m -v 1 "$tmp.clean.wav" -v 1 "$tmp.noise.wav" "$out"
  local end
  end=$(awk -v d="$(soxi -D "$out")" 'BEGIN { printf "%.3f", d - 1.0 }')
  rm -f "$tmp".*
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$file" "$expected" "$split" "$voice" "$speed" "$noise" "$end" "$text" \
    > "$out.line"
}
# Progress on stderr only when it is a terminal (as the programs' runtime/cli/progress.hpp):
# the recordings done so far, counted by their finished manifest lines.
progress() {
  [ "$PROGRESS" = 1 ] || return 0
  printf '\r%s: %d/%d recordings\033[K' "$ME" "$(find "$OUT/wav" -name '*.line' | wc -l)" "$TOTAL" >&2
}
PROGRESS=0
[ -t 2 ] && PROGRESS=1
TOTAL=$(wc -l < "$JOBS")
export -f make_one progress
export OUT ME PROGRESS TOTAL
tr '\n' '\0' < "$JOBS" | xargs -0 -P 2 -I{} bash -c 'make_one "$1" && progress' _ {}
[ "$PROGRESS" = 1 ] && echo >&2
{ echo "# file	expected	split	voice	speed_wpm	noise	speech_end_s	text"
  cut -f1 "$JOBS" | while read -r f; do cat "$OUT/$f.line"; rm -f "$OUT/$f.line"; done; } > "$OUT/manifest.tsv"
echo "make_test_set.sh: $(( $(wc -l < "$OUT/manifest.tsv") - 1 )) recordings in $OUT"
