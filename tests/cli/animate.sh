#!/bin/sh
# examples/animate.lisp: fifteen numbered frames and one animated PNG of them (acTL says 15
# frames, each fcTL a 400x400 frame), and frames drawn by a process given only some angles
# (as GNU parallel or make -j would run it) byte for byte the frames of the whole run.
# Usage: sh tests/cli/animate.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-cli-animate.$$
mkdir -p "$t/all" "$t/some"
trap 'rm -rf "$t"' EXIT INT TERM
cd "$(dirname "$0")/../.." || exit 1

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}
bytes() { od -An -tu1 -j "$2" -N "$3" "$1" | tr -s ' \n' '  ' | sed 's/^ //; s/ $//'; }

"$D" examples/animate.lisp "$t/all" > "$t/all.out" 2>&1
check "animate.lisp exits 0" 0 $?
check "fifteen numbered frames" 15 "$(ls "$t/all" | grep -c '^elbow-[0-9][0-9][0-9]\.png$')"
check "the animation is written" yes "$([ -s "$t/all/elbow.png" ] && echo yes)"
# after the signature (8) and IHDR (25): acTL's length, name, frame count and plays
check "the animation's acTL: 15 frames, played in a loop" "0 0 0 8 97 99 84 76 0 0 0 15 0 0 0 0" "$(bytes "$t/all/elbow.png" 33 16)"
# the first fcTL follows acTL (8 + 25 + 20): sequence 0, width 400, height 400
check "the first fcTL: sequence 0, 400 x 400" "0 0 0 26 102 99 84 76 0 0 0 0 0 0 1 144 0 0 1 144" "$(bytes "$t/all/elbow.png" 53 20)"
check "fcTL chunks, one per frame" 15 "$(od -An -c "$t/all/elbow.png" | tr -d ' \n' | grep -o 'fcTL' | wc -l | tr -d ' ')"
"$D" examples/animate.lisp "$t/some" 30 120 > "$t/some.out" 2>&1
check "a process given two angles draws those two frames, no animation" "elbow-030.png elbow-120.png" "$(ls "$t/some" | tr '\n' ' ' | sed 's/ $//')"
check "its frames are the whole run's, byte for byte" same "$(cmp -s "$t/some/elbow-030.png" "$t/all/elbow-030.png" && cmp -s "$t/some/elbow-120.png" "$t/all/elbow-120.png" && echo same)"
