#!/usr/bin/env bash
# Renders every scene in examples/ into docs/figures/NAME.png (long side 480
# pixels, 4 samples per pixel), the gallery the README shows. Usage:
#   scripts/gallery.sh [extra `shadelab render` options, e.g. --renderer cpu]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p shadelab
mkdir -p docs/figures
for scene in examples/*.glib; do
  name=$(basename "$scene" .glib)
  # Keep each scene's aspect ratio: scale its WindowSize to a long side of 480.
  read -r w h < <(awk 'tolower($1)=="windowsize"{print $2, $3; exit}' "$scene")
  w=${w:-512} h=${h:-512}
  if [ "$w" -ge "$h" ]; then size="480x$((480 * h / w))"; else size="$((480 * w / h))x480"; fi
  target/release/shadelab render "$scene" -o "docs/figures/$name.png" --size "$size" --samples 4 "$@"
done
# The course-style scenes run the user's GLSL: the GPU renders them (into
# docs/figures/course/, long side 320).
mkdir -p docs/figures/course
for scene in examples/course/*.glib; do
  name=$(basename "$scene" .glib)
  target/release/shadelab render "$scene" -o "docs/figures/course/$name.png" --size 320x320 --samples 4 --renderer gpu
done
# The exercises answered with GLSL: the GPU renders them too (into
# docs/figures/exercises/, long side 480).
mkdir -p docs/figures/exercises
for scene in examples/exercises/*.glib; do
  name=$(basename "$scene" .glib)
  read -r w h < <(awk 'tolower($1)=="windowsize"{print $2, $3; exit}' "$scene")
  w=${w:-600} h=${h:-600}
  if [ "$w" -ge "$h" ]; then size="480x$((480 * h / w))"; else size="$((480 * w / h))x480"; fi
  target/release/shadelab render "$scene" -o "docs/figures/exercises/$name.png" --size "$size" --samples 4 --renderer gpu
done
