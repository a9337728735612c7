#!/usr/bin/env bash
# Seeds each fuzz target's corpus from the project's own files and runs it.
# Usage: fuzz/run.sh [TARGET...] (default: all), with SECONDS_EACH (default
# 1800) and RUNS (default 1000000): each target runs until either is reached.
# Needs a nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`).
set -euo pipefail
cd "$(dirname "$0")"
root=..
seed() {
  local target=$1; shift
  mkdir -p "corpus/$target"
  for f in "$@"; do
    if [ -f "$f" ]; then cp "$f" "corpus/$target/$(echo "$f" | tr '/.' '__')"; fi
  done
}
seed glib $root/examples/*.glib $root/examples/*/*.glib $root/crates/*/tests/data/*.glib
seed glsl $root/shaders/*.vert $root/examples/*/*.vert $root/crates/glsl/tests/corpus/*.vert
seed obj $root/examples/*/data/*.obj $root/crates/*/tests/data/*.obj
seed texture $root/examples/*/data/*.bmp
seed set
printf 'uKa=.5\nlight0.spotcutoff=45\nuColor=1,0,0\nuCheck=false\nteapot1.granularity=6\n' > corpus/set/seed
# A texture input's first byte picks the reader: 0 decodes an image.
for f in corpus/texture/*bmp; do
  if [ -f "$f" ] && [ "${f%.in}" = "$f" ]; then { printf '\0'; cat "$f"; } > "$f.in"; rm "$f"; fi
done
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(glib glsl obj texture set)
for t in "${targets[@]}"; do
  cargo +nightly fuzz run -s none "$t" "corpus/$t" -- \
    -runs="${RUNS:-1000000}" -max_total_time="${SECONDS_EACH:-1800}" -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 \
    2>&1 | tee "fuzz-$t.log" | grep -E "^(Done|stat::|==|SUMMARY|artifact_prefix|Test unit written)" || true
done
