#!/bin/sh
# Interpreter yardsticks: each tests/bench/NAME.lisp must print NAME.out; reports the median
# wall time of 3 runs. Then every C benchmark binary in BENCH_DIR runs and prints its own;
# bench_speed gets CGAL's Doo-Sabin as its reference when $DESSIN_CGAL_BENCH names a program
# built outside the project (the project itself depends on libc and libm only). Last, a picture from an
# OBJ file by a whole dessin process against f3d (under xvfb-run) when f3d is installed.
# Usage: sh tests/bench/run.sh DESSIN BENCH_DIR
DESSIN=${1:-./dessin}
BENCHDIR=${2:-build/bench}
RUNS=${RUNS:-3}
dir=$(dirname "$0")
tmp=${TMPDIR:-/tmp}/dessin-bench.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT INT TERM
status=0

now() { date +%s.%N; }

for f in "$dir"/*.lisp; do
    name=$(basename "$f" .lisp)
    times=""
    ok=1
    i=0
    while [ $i -lt "$RUNS" ]; do
        t0=$(now)
        "$DESSIN" "$f" > "$tmp/out" 2>&1
        t1=$(now)
        if ! cmp -s "$tmp/out" "$dir/$name.out"; then ok=0; break; fi
        times="$times $(awk "BEGIN { print $t1 - $t0 }")"
        i=$((i + 1))
    done
    if [ $ok -eq 0 ]; then
        echo "$name: FAIL output differs from $name.out:"; head -n 3 "$tmp/out"
        status=1
        continue
    fi
    median=$(printf '%s\n' $times | sort -n | sed -n "$(( (RUNS + 1) / 2 ))p")
    printf '%-14s %6.3f s  (median of %d)\n' "$name" "$median" "$RUNS"
done

# CGAL's Doo-Sabin, the subdivision's reference: a program of the user's own, outside the
# project, given as $DESSIN_CGAL_BENCH (it reads an OFF file, runs LEVELS steps of
# CGAL::Subdivision_method_3::DooSabin_subdivision on a Surface_mesh, prints milliseconds)
cgal=""
if [ -n "${DESSIN_CGAL_BENCH:-}" ] && [ -x "$DESSIN_CGAL_BENCH" ]; then
    cgal=$DESSIN_CGAL_BENCH
else
    echo "(CGAL: no reference program -- set DESSIN_CGAL_BENCH to one -- so no CGAL column)"
fi

echo "== volume-table"; "$DESSIN" "$dir/volume-table.lsp" || status=1  # posing methods' volume

for b in "$BENCHDIR"/bench_*; do
    [ -x "$b" ] || continue
    echo "== ${b##*/}"
    case ${b##*/} in
        bench_speed) "$b" $cgal || status=1 ;;
        *) "$b" || status=1 ;;
    esac
done

# A whole process, OBJ in and PNG out (1024x1024): dessin against f3d
echo "== OBJ to PNG, 1024x1024, a whole process each (median of 3)"
"$DESSIN" -e '(require "body")' -e "(write-obj (subdivide (make-body) 3) \"$tmp/body.obj\")" > /dev/null 2>&1
if [ ! -f "$tmp/body.obj" ]; then
    echo "FAIL could not write the body's OBJ file"; status=1
else
    median3() { sort -n | sed -n 2p; }
    i=0; times=""
    while [ $i -lt 3 ]; do
        t0=$(now)
        "$DESSIN" -e "(render (read-obj \"$tmp/body.obj\") \"$tmp/dessin.png\" :width 1024 :height 1024 :view :front)" > /dev/null 2>&1
        t1=$(now)
        times="$times $(awk "BEGIN { print $t1 - $t0 }")"
        i=$((i + 1))
    done
    d=$(printf '%s\n' $times | median3)
    printf '  dessin  %6.3f s  (the level-3 body, %s bytes of OBJ)\n' "$d" "$(wc -c < "$tmp/body.obj")"
    if command -v f3d > /dev/null 2>&1 && command -v xvfb-run > /dev/null 2>&1; then
        i=0; times=""
        while [ $i -lt 3 ]; do
            t0=$(now)
            xvfb-run -a f3d "$tmp/body.obj" --up=+Z --output "$tmp/f3d.png" --resolution 1024,1024 > /dev/null 2>&1
            t1=$(now)
            times="$times $(awk "BEGIN { print $t1 - $t0 }")"
            i=$((i + 1))
        done
        f=$(printf '%s\n' $times | median3)
        if [ -f "$tmp/f3d.png" ]; then
            printf '  f3d     %6.3f s  (under xvfb-run; dessin %.1fx faster)\n' "$f" "$(awk "BEGIN { print $f / $d }")"
        else
            echo "  f3d: installed but wrote no picture"
        fi
    else
        echo "  f3d: not installed -- apt-get install -y f3d xvfb -- so no f3d figure"
    fi
fi

# the live viewer in headless Chromium (skipped, and said so, without python3 or chromium)
if command -v python3 >/dev/null 2>&1; then
    echo "== view (headless Chromium)"
    python3 "$dir/view_bench.py" "$DESSIN" || status=1
else
    echo "view: SKIP (python3 is not installed)"
fi
exit $status
