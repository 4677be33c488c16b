#!/bin/sh
# Runs every benchmark of dessin: each compiled build/bench/bench_* binary in turn.
# Usage: sh tests/bench/run.sh DESSIN BENCH_BIN_DIR
DESSIN=${1:-./dessin}
BENCHDIR=${2:-build/bench}
export DESSIN
status=0
for b in "$BENCHDIR"/bench_*; do
    [ -x "$b" ] || continue
    echo "== ${b##*/}"
    "$b" || status=1
    echo
done
exit $status
