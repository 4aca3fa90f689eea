#!/usr/bin/env bash
# Regenerates the committed seed corpora in fuzz/corpus/ (a few files per target): valid link
# frames from make_link_seeds, user config files and --set lines typed by hand below. The first
# byte of every config seed picks the scenario file it is written over (sorted: contact,
# contact-hold, free-space, reach).
#   scripts/fuzz_seeds.sh        (needs build-fuzz from scripts/fuzz_smoke.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
out=fuzz/corpus
# Inputs that once found a bug (regression-*) are kept; everything else is rewritten.
mkdir -p "$out"/link_codec "$out"/config_load "$out"/config_set
find "$out" -type f ! -name 'regression-*' -delete
cmake --build "$BUILD_DIR" --target make_link_seeds >/dev/null
"$BUILD_DIR"/fuzz/make_link_seeds "$out"/link_codec

seed() {  # seed <dir> <name> <scenario index> <text>
  { printf "\\x$(printf %02x "$3")"; printf '%s' "$4"; } >"$out/$1/$2"
}
seed config_load link 0 $'link:\n  delay_s: 0.2\n  jitter_s: 0.01\n'
seed config_load gains 1 $'interaction:\n  switch_ramp_s: 0.5\n'
seed config_load operator 2 $'teleop:\n  duration: 3.0\n'
seed config_load reach 3 $'reach:\n  duration: 4.0\n  push: {start: 1.0, force: [0.0, 10.0, 0.0]}\n'
seed config_load empty 0 ''
seed config_set delay 0 $'link.delay_s=0.3\nlink.jitter_s=0.02'
seed config_set gains 1 $'interaction.switch_ramp_s=0.2\nplant.friction=false'
seed config_set list 2 $'plant.initial_q=[0, 0, 0, -1.5, 0, 1.5, 0.7]'
seed config_set reach 3 $'reach.duration=5\nreach.push.force=[1, 2, 3]'
echo "fuzz_seeds: $(find "$out" -type f | wc -l) files in $out ($(find "$out" -name 'regression-*' | wc -l) regression inputs kept)"
