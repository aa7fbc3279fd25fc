#!/bin/sh
# Records what POV-Ray 3.7 prints with #debug for each scene here: NN_name.pov -> NN_name.out.
# tests/lang_suite.rs compares Prism's #debug output with these files byte for byte.
#
#   tests/lang/record.sh              every scene
#   tests/lang/record.sh 03_operators one scene (the name with or without .pov)
#
# POV-Ray runs in this folder: its default I/O restriction (/etc/povray/3.7/povray.conf,
# "read+write = .") lets scenes read and write files only below the current folder.
# Options: +GD<file> writes the debug stream, and nothing else, to <file> in this folder (a
# path is refused: "Stream output files must reside in same directory as image output file");
# -GR -GS -GW keep the render, statistics and warning streams off the console; -F writes no
# image; +W1 +H1 makes the render after the parse instant; -D no display, -V not verbose,
# -P no pause. TZ=UTC, although datetime() prints UTC anyway.
#
# What POV-Ray does to the debug stream, which the scenes must allow for:
# - A line longer than 80 columns is wrapped onto a new line, and one #debug string longer
#   than about 160 characters is cut short with "...". Keep every case's line under 80
#   columns (this script and the suite refuse a recording with a line of 80 or more).
# - A last line with no newline is not written at all: end the output with "\n".
# - "\r" comes out as a newline.
# A scene that POV-Ray does not finish (a parse error) is an error here, and its .out is left
# as it was.
set -eu
cd "$(dirname "$0")"
command -v povray >/dev/null || { echo "record.sh: povray is not on PATH" >&2; exit 1; }
export TZ=UTC

if [ $# -gt 0 ]; then
    scenes=""
    for s in "$@"; do scenes="$scenes ${s%.pov}.pov"; done
else
    scenes=$(ls [0-9]*.pov)
fi

status=0
for scene in $scenes; do
    name=${scene%.pov}
    # Not "$name.out" directly: POV-Ray reads a +GD value that starts with "1" as the switch
    # "on" and writes debug.out instead.
    tmp="recording-$name.txt"
    rm -f "$tmp"
    if povray +I"$scene" -D -F +W1 +H1 -V -P -GR -GS -GW +GD"$tmp" >/dev/null 2>"$name.log" \
        && [ -f "$tmp" ]; then
        mv "$tmp" "$name.out"
        rm -f "$name.log"
        long=$(awk 'length($0) >= 80 { print FILENAME ":" NR }' "$name.out")
        if [ -n "$long" ]; then
            echo "record.sh: $name.out has lines of 80 columns or more (wrapped?): $long" >&2
            status=1
        fi
        echo "$name.out: $(wc -l <"$name.out") lines"
    else
        echo "record.sh: POV-Ray failed on $scene:" >&2
        sed -n '/Parsing/,$p' "$name.log" | grep -v '^====' | tail -n 12 >&2 || true
        rm -f "$tmp" "$name.log"
        status=1
    fi
    # Files the scenes write beside themselves.
    rm -f ./*.tmp
done
exit $status
