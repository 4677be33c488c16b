#!/bin/sh
# Random bytes as a script: dessin must end with status 0 or 1 (a value or a Lisp error),
# never a crash, a hang or another status. Usage: sh reader_fuzz.sh DESSIN
DESSIN=${1:-./dessin}
tmp=${TMPDIR:-/tmp}/dessin-fuzz.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT INT TERM
bad=0
i=0
while [ $i -lt 60 ]; do
    # bytes biased toward the reader's syntax, then raw bytes
    awk -v seed=$i 'BEGIN {
        srand(seed); s = "()()\047`,@#|\\\";.:0123456789+-/eE abc\n"
        for (k = 0; k < 400; k++) {
            if (rand() < 0.8) printf "%s", substr(s, int(rand() * length(s)) + 1, 1)
            else printf "%c", int(rand() * 255) + 1
        }
    }' > "$tmp/in.lisp"
    timeout 10 "$DESSIN" "$tmp/in.lisp" > /dev/null 2> "$tmp/err" < /dev/null
    rc=$?
    if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then
        bad=$((bad + 1))
        echo "seed $i: exit status $rc"
        head -n 3 "$tmp/err"
    fi
    i=$((i + 1))
done
if [ $bad -eq 0 ]; then echo "PASS reader survives 60 random scripts"; else echo "FAIL reader: $bad of 60 random scripts crashed or hung"; fi
