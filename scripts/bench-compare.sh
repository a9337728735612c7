#!/usr/bin/env bash
# Compares two builds of shadelab on the CPU renderer's reference frames
# (examples/bench-sphere.glib: Phong per fragment, and the same sphere with
# Gouraud per vertex), on 2 threads and on 1, in one run: OLD and NEW take
# turns frame by frame (each frame a `bench --frames 1` after its own
# warm-up), so the machine's noise falls on both alike; medians of ROUNDS
# frames each, and NEW's speed-up. lavapipe (`--renderer gpu`, NEW) runs in
# the same session for context.
#
# Usage: scripts/bench-compare.sh OLD_BIN NEW_BIN [ROUNDS, default 20]
# e.g. build main into a worktree first:
#   git worktree add /tmp/main-old main && (cd /tmp/main-old && cargo build --release -p shadelab)
#   scripts/bench-compare.sh /tmp/main-old/target/release/shadelab target/release/shadelab
set -euo pipefail
old=${1:?usage: scripts/bench-compare.sh OLD_BIN NEW_BIN [ROUNDS]}
new=${2:?usage: scripts/bench-compare.sh OLD_BIN NEW_BIN [ROUNDS]}
rounds=${3:-20}
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
phong=examples/bench-sphere.glib
gouraud="$tmp/bench-gouraud.glib"
sed 's/^Builtin phong/Builtin smooth/' "$phong" > "$gouraud"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}

# frame BIN FILE [OPTIONS]: one frame's time in ms, from `bench --json`.
frame() {
  local bin=$1 file=$2
  shift 2
  "$bin" bench "$file" --frames 1 --json "$@" 2>/dev/null | awk -F': ' '/"median_ms"/ { gsub(/,/, "", $2); print $2 }'
}

# median "t1 t2 …"
median() {
  echo "$1" | tr ' ' '\n' | grep . | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}

printf '%-22s %8s %12s %12s %9s\n' frame threads "old ms" "new ms" speed-up
for name in phong gouraud; do
  file=${!name}
  for threads in 2 1; do
    olds="" news=""
    for ((r = 0; r < rounds; r++)); do
      olds="$olds $(frame "$old" "$file" --renderer cpu --threads "$threads")"
      news="$news $(frame "$new" "$file" --renderer cpu --threads "$threads")"
    done
    o=$(median "$olds") n=$(median "$news")
    printf '%-22s %8s %12.2f %12.2f %8.2f×\n' "$name" "$threads" "$o" "$n" "$(awk "BEGIN { print $o / $n }")"
  done
done
for name in phong gouraud; do
  file=${!name}
  gpu=$("$new" bench "$file" --renderer gpu --frames "$rounds" --json 2>/dev/null |
    awk -F': ' '/"gpu_ms"|"wall_ms"/ { gsub(/[",]/, "", $1); gsub(/[ ,]/, "", $1); gsub(/,/, "", $2); printf "%s %.2f  ", $1, $2 }' || true)
  echo "lavapipe, $name: ${gpu:-no adapter}"
done
