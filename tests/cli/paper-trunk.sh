#!/bin/sh
# examples/paper-trunk.lisp: the paper's trunk has exactly 147 faces, is closed (Euler
# characteristic 2, and it subdivides), prints its counts and volume, and writes its three
# pictures whole, with the sizes it says, into the folder given.
# Usage: sh tests/cli/paper-trunk.sh DESSIN   (run from the repository root)
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-cli-paper-trunk.$$
mkdir -p "$t/out"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

"$D" examples/paper-trunk.lisp "$t/out" > "$t/stdout" 2> "$t/stderr" < /dev/null
check "paper-trunk.lisp exit status" 0 $?
check "paper-trunk.lisp writes nothing to stderr" "" "$(cat "$t/stderr")"

cat > "$t/expected" <<EOF
paper trunk: 147 faces, 152 vertices, 297 edges, Euler characteristic 2
faces by degree: ((3 . 4) (4 . 138) (6 . 5))
connection faces: (right-shoulder left-shoulder head left-side right-side
                   left-leg right-leg)
parts: (chest neck abdomen waist); joints: (right-shoulder left-shoulder)
after one subdivision: 596 faces, 594 vertices
chest at z = 127 after one subdivision: 36.3 cm wide, 24.5 cm deep
volume: control 39.33 L, surface 37.80 L
wrote $t/out/paper-trunk-front.png (800 x 800)
wrote $t/out/paper-trunk-three-quarter.png (800 x 800)
wrote $t/out/paper-trunk.png (360 x 360)
EOF
if cmp -s "$t/expected" "$t/stdout"; then
    echo "PASS paper-trunk.lisp prints 147 faces, its counts and volume"
else
    echo "FAIL paper-trunk.lisp output differs:"; diff "$t/expected" "$t/stdout" | head -n 20
fi

# a PNG's first 24 bytes: the signature, the IHDR chunk's length and type, width, height
png_head() { od -A n -t u1 -N 24 "$1" | tr -s ' \n' ' ' | sed 's/^ //; s/ $//'; }
be32() { printf '%d %d %d %d' $(($1 >> 24 & 255)) $(($1 >> 16 & 255)) $(($1 >> 8 & 255)) $(($1 & 255)); }
for p in "paper-trunk-front.png 800" "paper-trunk-three-quarter.png 800" "paper-trunk.png 360"; do
    set -- $p
    want="137 80 78 71 13 10 26 10 0 0 0 13 73 72 68 82 $(be32 $2) $(be32 $2)"
    if [ -f "$t/out/$1" ]; then
        check "$1 is a $2 x $2 PNG" "$want" "$(png_head "$t/out/$1")"
        # the file ends with the IEND chunk: written whole
        check "$1 ends with IEND" "73 69 78 68 174 66 96 130" \
            "$(tail -c 8 "$t/out/$1" | od -A n -t u1 | tr -s ' \n' ' ' | sed 's/^ //; s/ $//')"
    else
        echo "FAIL $1 was not written"
    fi
done
check "paper-trunk.lisp leaves only its three pictures" \
    "paper-trunk-front.png paper-trunk-three-quarter.png paper-trunk.png" "$(ls "$t/out" | tr '\n' ' ' | sed 's/ $//')"

# the committed picture is the small view: 360 x 360 and under 60 KB
if [ -f examples/paper-trunk.png ]; then
    check "examples/paper-trunk.png is 360 x 360" \
        "137 80 78 71 13 10 26 10 0 0 0 13 73 72 68 82 0 0 1 104 0 0 1 104" \
        "$(png_head examples/paper-trunk.png)"
    size=$(wc -c < examples/paper-trunk.png)
    if [ "$size" -lt 61440 ]; then echo "PASS examples/paper-trunk.png is under 60 KB ($size bytes)"
    else echo "FAIL examples/paper-trunk.png is $size bytes, over 60 KB"; fi
else
    echo "FAIL examples/paper-trunk.png is missing"
fi

# an output folder that does not exist: a clear error naming the path, no crash
"$D" examples/paper-trunk.lisp "$t/missing/deeper" > /dev/null 2> "$t/err" < /dev/null
rc=$?
check "missing output folder exit status" 1 $rc
case $(cat "$t/err") in
    *"$t/missing/deeper/paper-trunk-front.png"*) echo "PASS missing output folder: the error names the path" ;;
    *) echo "FAIL missing output folder: error was [$(head -c 300 "$t/err")]" ;;
esac
