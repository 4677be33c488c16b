#!/bin/sh
# The conformance programs run one after another in ONE process (tests/cli/replay.lisp), in
# four orders: sorted, reversed, and shuffled by two fixed seeds. Each program's output must
# still equal its .out file: what earlier programs left behind (conditions, format controls,
# the pretty printer's buffers, collected objects) must not change what a later one prints,
# and the process must neither crash nor stop before the last program. Run under make
# sanitize and make stress, this is the whole suite replayed in one process under
# AddressSanitizer and (in the sorted order only) under a collection at every allocation.
# Left out: intern-status.lisp, which asks whether INTERN finds a symbol new; dessin has
# one package and no UNINTERN, so a symbol an earlier program read stays interned.
# Usage: sh tests/cli/replay.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
here=$(cd "$(dirname "$0")" && pwd)
conf=$here/../conformance
tmp=${TMPDIR:-/tmp}/dessin-replay.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

(cd "$conf" && ls *.lisp) | grep -v '^intern-status\.lisp$' > "$tmp/sorted"
n=$(wc -l < "$tmp/sorted")
sort -r "$tmp/sorted" > "$tmp/reversed"
seeded() { yes "$1" | head -c 65536; }
seeded dessin-replay-1 > "$tmp/seed1"
seeded dessin-replay-2 > "$tmp/seed2"
shuf --random-source="$tmp/seed1" "$tmp/sorted" > "$tmp/shuffled-1"
shuf --random-source="$tmp/seed2" "$tmp/sorted" > "$tmp/shuffled-2"

orders="sorted reversed shuffled-1 shuffled-2"
# a collection at every allocation makes one order take as long as the conformance programs
# each in a process of its own: make stress replays the sorted order only
case $D in *-stress) orders=sorted ;; esac
for order in $orders; do
    # shellcheck disable=SC2046
    (cd "$conf" && ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0} \
        "$D" "$here/replay.lisp" $(cat "$tmp/$order")) > "$tmp/out" 2> "$tmp/err" < /dev/null
    rc=$?
    last=$(tail -n 1 "$tmp/out")
    if [ $rc -eq 0 ] && [ "$last" = "$n passed, 0 failed" ]; then
        echo "PASS replay $order: $n programs in one process each print their .out"
    else
        echo "FAIL replay $order (exit $rc): $last"
        grep '^FAIL' "$tmp/out" | sed 's/^FAIL/  differs:/' | head -n 20
        grep -v '^WARNING' "$tmp/err" | head -n 20
    fi
done
