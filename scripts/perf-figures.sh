#!/usr/bin/env bash
# Every figure of docs/performance.md, in one run on one machine, so ratios are side by side.
#   scripts/perf-figures.sh [RAYS_DIR]
# Needs a release build (cargo build --release --bins --examples), povray (apt-get install
# povray), numpy for the ray sets (made in RAYS_DIR, default /tmp/rays, if missing) and, for
# the Embree figures, libembree-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
rays=${1:-/tmp/rays}
assets=assets
prism=target/release/prism
meshes="teapot bunny bunny_x4 bunny_x16 bunny_x64"

echo "== machine"
nproc; grep -m1 'model name' /proc/cpuinfo || true; povray --version 2>&1 | head -1 || true

mkdir -p "$rays"
for m in $meshes; do
  cam=bunny; [ "$m" = teapot ] && cam=teapot
  [ -f "$rays/${m}_primary.bin" ] || python3 ../shared/tools/make_rays.py "$assets/$m.obj" "$cam" "$rays/$m"
done

echo "== ray throughput, one thread (bench-rays)"
for accel in bvh bvh2 octree; do
  for m in $meshes; do
    echo "-- $m, $accel"
    "$prism" bench-rays "$assets/$m.obj" --threads 1 --accel "$accel" \
      --rays "$rays/${m}_primary.bin" --rays "$rays/${m}_incoherent.bin"
  done
done
echo "== against Embree 3.13, side by side (scripts/embree-rays.c; needs apt-get install libembree-dev)"
if [ -f /usr/include/embree3/rtcore.h ]; then
  cc -O2 -o /tmp/embree-rays scripts/embree-rays.c -lembree3
  for m in $meshes; do
    for round in 1 2 3; do
      echo "-- $m, round $round"
      "$prism" bench-rays "$assets/$m.obj" --threads 1 --reps 3 \
        --rays "$rays/${m}_primary.bin" --rays "$rays/${m}_incoherent.bin" 2>/dev/null
      /tmp/embree-rays "$assets/$m.obj" 3 "$rays/${m}_primary.bin" "$rays/${m}_incoherent.bin"
    done
  done
else
  echo "(libembree-dev is not installed: skipped)"
fi
echo "== two threads, BVH"
for m in bunny bunny_x64; do
  "$prism" bench-rays "$assets/$m.obj" --threads 2 \
    --rays "$rays/${m}_primary.bin" --rays "$rays/${m}_incoherent.bin"
done

echo "== whole renders, 640x480, Prism vs POV-Ray 3.7 (+WT2 -A), median of 5"
for s in teapot bunny_flat bunny_smooth; do scripts/vs-povray.sh "tests/bench/$s.pov" 640 480 5; done
[ -f /tmp/povinc/bunny_x64_smooth.inc ] || (cd ../shared/bench && ./make_incs.sh)
scripts/vs-povray.sh tests/bench/bunny_x64.pov 640 480 5 /tmp/povinc
echo "-- the bunny as OBJ (tests/bench/bunny_obj.scn) against POV-Ray's bunny_flat.pov"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc; }
o=$(for _ in 1 2 3 4 5; do wall "$prism" render tests/bench/bunny_obj.scn --include-path assets -o /tmp/bunny_obj.png --width 640 --height 480 -q; done | median)
printf "bunny_obj.scn 640x480: prism %.3f s\n" "$o"

echo "== loading bunny_x64 (235,136 triangles)"
"$prism" render tests/bench/bunny_x64.pov --include-path /tmp/povinc -o /tmp/x64.png --width 64 --height 48 --stats 2>&1 | grep -E 'parse|prepare'
printf 'mesh { obj "bunny_x64.obj" smooth }\ncamera { location <0,9,-24> look_at <0,4.6,0> }\n' > /tmp/x64_obj.scn
"$prism" render /tmp/x64_obj.scn --include-path assets -o /tmp/x64_obj.png --width 64 --height 48 --stats 2>&1 | grep -E 'parse|prepare'
povray +Itests/bench/bunny_x64.pov +L/tmp/povinc +O/tmp/x64_pov.png +W64 +H48 -D -A +WT2 -V 2>&1 | grep 'Parse Time' || true

echo "== time against triangle count (docs/figures/mesh_scaling.svg)"
cargo run --release --example mesh_scaling -- "$assets" --rays "$rays" --svg docs/figures/mesh_scaling.svg

echo "== BVH against obvhs (examples/obvhs_compare.rs)"
for m in bunny bunny_x64; do
  for k in primary incoherent; do
    cargo run --release --example obvhs_compare -- "$assets/$m.obj" "$rays/${m}_$k.bin"
  done
done

echo "== the plan (examples/plan_cost.rs)"
cargo run --release --example plan_cost
