#!/bin/sh
# Records what POV-Ray 3.7 prints with #debug for tests/text/extents.pov into extents.out, as
# tests/lang/record.sh does for the language suite (see the options explained there).
# tests/text.rs compares Prism's #debug output with it byte for byte. Needs POV-Ray's fonts
# (povray-includes), which POV-Ray finds through its own include path.
set -eu
cd "$(dirname "$0")"
command -v povray >/dev/null || { echo "record.sh: povray is not on PATH" >&2; exit 1; }
tmp=recording-extents.txt
rm -f "$tmp"
if povray +Iextents.pov -D -F +W1 +H1 -V -P -GR -GS -GW +GD"$tmp" >/dev/null 2>extents.log \
    && [ -f "$tmp" ]; then
    mv "$tmp" extents.out
    rm -f extents.log
    if awk 'length($0) >= 80 { bad = 1 } END { exit !bad }' extents.out; then
        echo "record.sh: extents.out has lines of 80 columns or more (wrapped?)" >&2
        exit 1
    fi
    echo "extents.out: $(wc -l <extents.out) lines"
else
    echo "record.sh: POV-Ray failed on extents.pov:" >&2
    tail -n 12 extents.log >&2
    rm -f "$tmp" extents.log
    exit 1
fi
