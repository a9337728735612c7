#!/usr/bin/env bash
# Measures how the CPU renderer's frame time grows with pixels, triangles and
# lights on the reference frame (examples/bench-sphere.glib), and with 1 and
# 2 threads, and prints the exponents k of time ∝ n^k (least squares in
# log-log). Usage: scripts/scaling.sh [frames per point, default 15]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-15}
cargo build --release -q -p shadelab
bin=target/release/shadelab
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# scene NAME SLICES STACKS LIGHTS PROGRAM: the reference frame with another
# tessellation, number of lights (spread around the first) or program.
scene() {
  local file="$tmp/$1.glib"
  {
    echo "##OpenGL GLIB"
    echo "WindowSize 1024 1024"
    echo "Perspective 40 1 10"
    echo "LookAt 0 0 4   0 0 0   0 1 0"
    for ((i = 0; i < $4; i++)); do
      echo "Light $i  position [$((3 - i)) 3 4 1]  ambient {.1 .1 .1}  diffuse {1 1 1}  specular {1 1 1}"
    done
    echo "Material  ambient {.3 .08 .08}  diffuse {.8 .2 .2}  specular {.9 .9 .9}  shininess 32"
    echo "Builtin $5  specular halfangle  ambient opengl"
    echo "Sphere 1 $2 $3"
  } > "$file"
  echo "$file"
}

# ms FILE [OPTIONS]: the median frame time.
ms() {
  "$bin" bench "$@" --frames "$frames" | awk '/^median/ { print $2 }'
}

# fit "n1 t1 n2 t2 …": the least-squares slope of log t against log n.
fit() {
  echo "$1" | awk '{ n = 0; for (i = 1; i < NF; i += 2) { x = log($i); y = log($(i + 1)); sx += x; sy += y; sxx += x * x; sxy += x * y; n++ }
    printf "%.2f", (n * sxy - sx * sy) / (n * sxx - sx * sx) }'
}

echo "reference frame (1024², 65,024 triangles, 1 light), median of $frames frames, ms:"
for program in phong smooth; do
  file=$(scene "ref-$program" 256 128 1 "$program")
  one=$(ms "$file" --threads 1)
  two=$(ms "$file" --threads 2)
  echo "  $program: 1 thread $one, 2 threads $two (speed-up $(awk "BEGIN { printf \"%.2f\", $one / $two }"))"
done

points=""
echo "pixels (phong, 2 threads):"
file=$(scene pixels 256 128 1 phong)
for side in 512 1024 2048; do
  t=$(ms "$file" --size "${side}x${side}")
  echo "  ${side}²: $t ms"
  points="$points $((side * side)) $t"
done
echo "  exponent: $(fit "$points")"

points=""
echo "triangles (smooth at 256², where triangles dominate, 2 threads):"
for s in 64 128 256 512; do
  file=$(scene "tri-$s" "$s" $((s / 2)) 1 smooth)
  t=$(ms "$file" --size 256x256)
  tris=$((s * (s / 2 - 2) * 2 + 2 * s))
  echo "  $tris triangles: $t ms"
  points="$points $tris $t"
done
echo "  exponent: $(fit "$points")"

points=""
echo "lights (phong, 1024², 2 threads; the frame's fixed cost included):"
for n in 1 2 4 8; do
  file=$(scene "lights-$n" 256 128 "$n" phong)
  t=$(ms "$file")
  echo "  $n light(s): $t ms"
  points="$points $n $t"
done
echo "  exponent: $(fit "$points")"
