#!/bin/sh
# Records POV-Ray 3.7's noise at the points probe.pov lists, into probe.out, which
# tests/noise.rs compares Prism's noise with. Options as in tests/lang/record.sh: +GD writes
# the #debug stream alone (lines under 80 columns, so POV-Ray does not wrap them).
set -eu
cd "$(dirname "$0")"
command -v povray >/dev/null || { echo "record.sh: povray is not on PATH" >&2; exit 1; }
rm -f recording.txt
povray +Iprobe.pov -D -F +W1 +H1 -V -P -GR -GS -GW +GDrecording.txt >/dev/null 2>probe.log
mv recording.txt probe.out
rm -f probe.log
echo "probe.out: $(wc -l <probe.out) lines"
