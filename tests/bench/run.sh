#!/bin/sh
# Interpreter yardsticks: each tests/bench/NAME.lisp must print NAME.out; reports the median
# wall time of 3 runs. Then every C benchmark binary in BENCH_DIR runs and prints its own.
# Usage: sh tests/bench/run.sh DESSIN BENCH_DIR
DESSIN=${1:-./dessin}
BENCHDIR=${2:-build/bench}
RUNS=${RUNS:-3}
dir=$(dirname "$0")
tmp=${TMPDIR:-/tmp}/dessin-bench.$$
trap 'rm -f "$tmp"' EXIT INT TERM
status=0

now() { date +%s.%N; }

for f in "$dir"/*.lisp; do
    name=$(basename "$f" .lisp)
    times=""
    ok=1
    i=0
    while [ $i -lt "$RUNS" ]; do
        t0=$(now)
        "$DESSIN" "$f" > "$tmp" 2>&1
        t1=$(now)
        if ! cmp -s "$tmp" "$dir/$name.out"; then ok=0; break; fi
        times="$times $(awk "BEGIN { print $t1 - $t0 }")"
        i=$((i + 1))
    done
    if [ $ok -eq 0 ]; then
        echo "$name: FAIL output differs from $name.out:"; head -n 3 "$tmp"
        status=1
        continue
    fi
    median=$(printf '%s\n' $times | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
    printf '%-14s %6.3f s  (median of %d)\n' "$name" "$median" "$RUNS"
done

for b in "$BENCHDIR"/bench_*; do
    [ -x "$b" ] || continue
    echo "== ${b##*/}"
    "$b" || status=1
done
# the live viewer in headless Chromium (skipped, and said so, without python3 or chromium)
if command -v python3 >/dev/null 2>&1; then
    echo "== view (headless Chromium)"
    python3 "$dir/view_bench.py" "$DESSIN" || status=1
else
    echo "view: SKIP (python3 is not installed)"
fi
exit $status
