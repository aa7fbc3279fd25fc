#!/usr/bin/env bash
# Times Prism and POV-Ray 3.7 side by side on one scene: whole-process wall time of each (median
# of N runs after one warm-up) and POV-Ray's own trace time.
#   scripts/vs-povray.sh SCENE [WIDTH HEIGHT [RUNS]] [-- PRISM_ARGS...]
# Needs `povray` (apt-get install povray) and a release build (cargo build --release).
set -euo pipefail
scene=$1; w=${2:-640}; h=${3:-480}; runs=${4:-5}
shift $(( $# < 4 ? $# : 4 ))
[ "${1:-}" = "--" ] && shift
extra=("$@")
prism=${PRISM:-$(dirname "$0")/../target/release/prism}
out=$(mktemp -d)
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
wall() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); echo "$e - $s" | bc; }
pov_args=(+I"$scene" +O"$out/pov.png" +W"$w" +H"$h" -D -A +WT2 -V)
for inc in "${extra[@]}"; do case $inc in --include-path=*) pov_args+=(+L"${inc#--include-path=}");; esac; done
wall "$prism" render "$scene" -o "$out/prism.png" --width "$w" --height "$h" -q "${extra[@]}" >/dev/null
wall povray "${pov_args[@]}" >/dev/null
p=$(for _ in $(seq "$runs"); do wall "$prism" render "$scene" -o "$out/prism.png" --width "$w" --height "$h" -q "${extra[@]}"; done | median)
v=$(for _ in $(seq "$runs"); do wall povray "${pov_args[@]}"; done | median)
t=$(for _ in $(seq "$runs"); do povray "${pov_args[@]}" 2>&1 | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p'; done | median)
printf '%s %sx%s: prism %.3f s, povray %.3f s (trace %.3f s), povray/prism %.1fx\n' \
  "$(basename "$scene")" "$w" "$h" "$p" "$v" "$t" "$(echo "$v / $p" | bc -l)"
rm -rf "$out"
