#!/bin/sh
# Runs every test of dessin and ends with one line "N passed, M failed".
#   tests/unit/test_*.c      C unit tests: each prints "PASS name" or "FAIL name: why" lines
#   tests/conformance/*.lisp Lisp programs; stdout must equal the .out beside it (SBCL's output)
#   tests/suites/*.lisp      Lisp test suites run by `dessin --test`
#   tests/cli/*.sh           command-line tests, printing PASS/FAIL lines like the unit tests
# Usage: sh tests/run.sh DESSIN UNIT_BIN_DIR
DESSIN=${1:-./dessin}
UNITDIR=${2:-build/tests}
export DESSIN
# The time limits catch a test that hangs. The instrumented builds (make sanitize's
# AddressSanitizer, make stress's collection at every allocation) run many times slower, so
# their limits are longer: three times for the sanitizer, six for the collection at every
# allocation (the body suites build many figures, and building one is mostly allocation).
scale=1
case $DESSIN in *-san) scale=3 ;; *-stress) scale=6 ;; esac
pass=0
fail=0
tmp=${TMPDIR:-/tmp}/dessin-test.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
# a signal ends the run (the EXIT trap then removes the folder): a trap that only cleaned up
# would let the loop go on without its folder
trap 'exit 130' INT
trap 'exit 143' TERM

# count PASS/FAIL lines of a test's output; a non-zero exit with no FAIL line counts as one failure
count() {
    name=$1 out=$2 rc=$3
    p=0 f=0
    while IFS= read -r line; do
        case $line in
            PASS*) p=$((p + 1)) ;;
            FAIL*) f=$((f + 1)); echo "$name: $line" ;;
        esac
    done < "$out"
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        f=1
        echo "$name: FAIL exit status $rc"
        tail -n 5 "$out"
    fi
    pass=$((pass + p)) fail=$((fail + f))
}

for t in "$UNITDIR"/test_*; do
    [ -x "$t" ] || continue
    "$t" > "$tmp/out" 2>&1
    count "${t##*/}" "$tmp/out" $?
done

for t in tests/conformance/*.lisp; do
    [ -f "$t" ] || continue
    exp=${t%.lisp}.out
    if [ ! -f "$exp" ]; then
        echo "$t: FAIL no expected output ${exp##*/}"; fail=$((fail + 1)); continue
    fi
    (cd "${t%/*}" && timeout $((60 * scale)) "$OLDPWD/$DESSIN" "${t##*/}") > "$tmp/out" 2> "$tmp/err" < /dev/null
    if cmp -s "$tmp/out" "$exp"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "$t: FAIL output differs from ${exp##*/}:"
        diff "$exp" "$tmp/out" | head -n 10
        head -n 3 "$tmp/err"
    fi
done

for t in tests/suites/*.lisp; do
    [ -f "$t" ] || continue
    timeout $((600 * scale)) "$DESSIN" --test "$t" > "$tmp/out" 2>&1 < /dev/null
    rc=$?
    last=$(tail -n 1 "$tmp/out")
    case $last in
        *" passed, "*" failed")
            p=${last%% passed*}; f=${last#*passed, }; f=${f%% failed}
            case "$p$f" in *[!0-9]*) p=0 f=1 ;; esac
            pass=$((pass + p)) fail=$((fail + f))
            if [ "$f" -ne 0 ] || [ $rc -ne 0 ]; then
                [ "$f" -eq 0 ] && fail=$((fail + 1))
                echo "$t:"; grep -v '^PASS' "$tmp/out" | head -n 40
            fi ;;
        *)
            fail=$((fail + 1)); echo "$t: FAIL suite did not finish (exit $rc):"; tail -n 10 "$tmp/out" ;;
    esac
done

for t in tests/cli/*.sh; do
    [ -f "$t" ] || continue
    timeout $((600 * scale)) sh "$t" "$DESSIN" > "$tmp/out" 2>&1 < /dev/null
    count "${t##*/}" "$tmp/out" $?
done

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
