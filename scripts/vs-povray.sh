#!/usr/bin/env bash
# Times Prism and POV-Ray 3.7 side by side on one scene: whole-process wall time of each (median
# of RUNS after one warm-up), and each one's own trace phase (Prism's `--stats` render time,
# POV-Ray's "Trace Time").
#   scripts/vs-povray.sh SCENE [WIDTH HEIGHT [RUNS [INCLUDE_DIR]]]
# Needs `povray` (apt-get install povray) and a release build (cargo build --release).
set -euo pipefail
scene=$1; w=${2:-640}; h=${3:-480}; runs=${4:-5}; inc=${5:-}
prism=${PRISM:-$(dirname "$0")/../target/release/prism}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc; }
prism_args=(render "$scene" -o "$out/prism.png" --width "$w" --height "$h")
# POV-Ray looks for includes from the current folder, not the scene's: give it the scene's.
pov_args=(+I"$scene" +L"$(dirname "$scene")" +O"$out/pov.png" +W"$w" +H"$h" -D -A +WT2 -V)
if [ -n "$inc" ]; then prism_args+=(--include-path "$inc"); pov_args+=(+L"$inc"); fi
wall "$prism" "${prism_args[@]}" -q >/dev/null
wall povray "${pov_args[@]}" >/dev/null
p=$(for _ in $(seq "$runs"); do wall "$prism" "${prism_args[@]}" -q; done | median)
v=$(for _ in $(seq "$runs"); do wall povray "${pov_args[@]}"; done | median)
pt=$(for _ in $(seq "$runs"); do "$prism" "${prism_args[@]}" --stats 2>&1 | sed -n 's/^  render *\([0-9.]*\) s/\1/p'; done | median)
pp=$(for _ in $(seq "$runs"); do "$prism" "${prism_args[@]}" --stats 2>&1 | sed -n 's/^  parse *\([0-9.]*\) s/\1/p'; done | median)
vt=$(for _ in $(seq "$runs"); do povray "${pov_args[@]}" 2>&1 | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p'; done | median)
vp=$(for _ in $(seq "$runs"); do povray "${pov_args[@]}" 2>&1 | sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p'; done | median)
printf '%s %sx%s: prism %.3f s (parse %.3f, trace %.3f) | povray %.3f s (parse %.3f, trace %.3f) | whole %.1fx, trace %.1fx\n' \
  "$(basename "$scene")" "$w" "$h" "$p" "$pp" "$pt" "$v" "$vp" "$vt" "$(echo "$v / $p" | bc -l)" "$(echo "$vt / $pt" | bc -l)"
