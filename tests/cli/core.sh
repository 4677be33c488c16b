#!/bin/sh
# The command line and the REPL (README "Command line", "REPL"): exit statuses, the error line, -e, -i,
# --test, *args*, piped REPL input. Usage: sh tests/cli/core.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-cli.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

# a script that works: exit 0, output kept
printf '(defun sq (x) (* x x))\n(print (sq 12))\n' > "$t/ok.lisp"
out=$("$D" "$t/ok.lisp"); rc=$?
check "script exit status 0" 0 $rc
check "script output" "
144 " "$out"

# an unhandled error: exit 1, FILE:LINE:COL: error: MESSAGE on stderr, earlier output kept
printf '(princ "before")\n(terpri)\n\n  (car (quote (1)))\n  (car 5)\n(princ "after")\n' > "$t/err.lisp"
(cd "$t" && "$D" err.lisp > out.txt 2> err.txt); rc=$?
check "error exit status 1" 1 $rc
check "output before the error stays" "before" "$(cat "$t/out.txt")"
first=$(head -n 1 "$t/err.txt")
case $first in
    "err.lisp:5:3: error: "*CAR*) echo "PASS error line FILE:LINE:COL: error: MESSAGE" ;;
    *) echo "FAIL error line format: got [$first]" ;;
esac

# the backtrace names the Lisp functions
printf '(defun inner (x) (car x))\n(defun outer (x) (inner x))\n(outer 7)\n' > "$t/bt.lisp"
"$D" "$t/bt.lisp" > /dev/null 2> "$t/bt.txt"
case $(cat "$t/bt.txt") in
    *INNER*OUTER*) echo "PASS backtrace names INNER and OUTER" ;;
    *) echo "FAIL backtrace: got [$(cat "$t/bt.txt")]" ;;
esac

# a reader error late in the file comes after the output of the forms before it
printf '(princ "one")\n(terpri)\n(princ "two")\n(terpri)\n(list 1 2\n' > "$t/late.lisp"
out=$("$D" "$t/late.lisp" 2> "$t/late.err"); rc=$?
check "late reader error: earlier output" "one
two" "$out"
check "late reader error: exit status 1" 1 $rc
case $(head -n 1 "$t/late.err") in
    *late.lisp:5:*error*) echo "PASS late reader error names line 5" ;;
    *) echo "FAIL late reader error message: [$(head -n 1 "$t/late.err")]" ;;
esac

# usage errors: exit 2
"$D" --no-such-option > /dev/null 2>&1; check "unknown option exit status 2" 2 $?
"$D" "$t/does-not-exist.lisp" > /dev/null 2>&1; check "missing file exit status 2" 2 $?
"$D" -e > /dev/null 2>&1; check "-e without EXPR exit status 2" 2 $?
"$D" --help > /dev/null 2>&1; check "--help exit status 0" 0 $?
case $("$D" --version) in "dessin "*) echo "PASS --version" ;; *) echo "FAIL --version" ;; esac

# (quit N)
"$D" -e '(quit 7)' > /dev/null 2>&1; check "(quit 7) exit status" 7 $?

# -e prints each value
check "-e prints values" "3
HELLO" "$("$D" -e '(+ 1 2)' -e "'hello")"
check "-e with several forms and values" "1
2
(A B)" "$("$D" -e '(values 1 2) (list (quote a) (quote b))')"
"$D" -e '(error "boom ~a" 1)' > /dev/null 2> "$t/e.err"; rc=$?
check "-e error exit status 1" 1 $rc
case $(head -n 1 "$t/e.err") in *"error: boom 1"*) echo "PASS -e error message" ;; *) echo "FAIL -e error message [$(cat "$t/e.err")]" ;; esac

# *args*
printf '(prin1 *args*)\n' > "$t/args.lisp"
check "script arguments in *args*" '("a" "b c" "3")' "$("$D" "$t/args.lisp" a "b c" 3)"

# piped REPL: results only, definitions survive an error
check "echo (+ 1 2) | dessin" 3 "$(echo '(+ 1 2)' | "$D")"
out=$(printf '(defun f (x) (* 2 x))\n(car 1)\n(f 21)\n(+ 1\n 2) (+ 3 4)\n' | "$D" 2> "$t/repl.err"); rc=$?
check "piped REPL keeps definitions after an error" "F
42
3
7" "$out"
check "piped REPL exit status 0 at end of input" 0 $rc
case $(cat "$t/repl.err") in *error*) echo "PASS piped REPL reports the error on stderr" ;; *) echo "FAIL piped REPL error report [$(cat "$t/repl.err")]" ;; esac
check "REPL * ** ***" "1
2
3
(3 2 1)" "$(printf '1\n2\n3\n(list * ** ***)\n' | "$D")"

# -i loads the file, then the REPL reads stdin
printf '(defun twice (x) (* 2 x))\n' > "$t/lib.lisp"
check "-i FILE then REPL" 20 "$(echo '(twice 10)' | "$D" -i "$t/lib.lisp")"

# --test: 0 when all pass, 1 on a failure, summary line last
printf '(deftest good () (is (= 2 (+ 1 1))) (is-equal (list 1 2) (list 1 2)))\n' > "$t/good.lisp"
printf '(deftest bad () (is-equal 5 (+ 2 2)))\n' > "$t/bad.lisp"
out=$("$D" --test "$t/good.lisp"); rc=$?
check "--test all passing: exit 0" 0 $rc
check "--test summary" "2 passed, 0 failed" "$(echo "$out" | tail -n 1)"
out=$("$D" --test "$t/good.lisp" "$t/bad.lisp"); rc=$?
check "--test with a failure: exit 1" 1 $rc
check "--test failure summary" "2 passed, 1 failed" "$(echo "$out" | tail -n 1)"
case $out in
    *"bad.lisp:1"*"(+ 2 2)"*"expected 5, got 4"*) echo "PASS --test failure names file, line, form and values" ;;
    *) echo "FAIL --test failure text: [$out]" ;;
esac

# --doc lists builtins with their docstrings
case $("$D" --doc) in *"(car list)"*"Return the first element"*) echo "PASS --doc" ;; *) echo "FAIL --doc" ;; esac
case $("$D" -e "(help 'mapcar)") in *"(mapcar function list &rest more-lists)"*) echo "PASS (help 'mapcar)" ;; *) echo "FAIL help" ;; esac

# Ctrl-C (SIGINT) stops a running evaluation; the REPL goes on with the next form
mkfifo "$t/in"
("$D" < "$t/in" > "$t/int.out" 2> "$t/int.err" & echo $! > "$t/int.pid"; wait) &
exec 3> "$t/in"
echo '(defun spin () (do () (nil)))' >&3
echo '(spin)' >&3
sleep 1
kill -INT "$(cat "$t/int.pid")"
sleep 1
echo '(+ 40 2)' >&3
exec 3>&-
wait
check "SIGINT interrupts the evaluation, the REPL continues" "SPIN
42" "$(cat "$t/int.out")"
case $(cat "$t/int.err") in *interrupted*) echo "PASS SIGINT reports interrupted" ;; *) echo "FAIL SIGINT report [$(cat "$t/int.err")]" ;; esac

# an executable script's #! line is skipped; line numbers still count it
printf '#!/usr/bin/env dessin\n(princ (+ 1 2))\n(car 5)\n' > "$t/shebang.lisp"
out=$("$D" "$t/shebang.lisp" 2> "$t/shebang.err")
check "#! line skipped" 3 "$out"
case $(head -n 1 "$t/shebang.err") in *shebang.lisp:3:1:*) echo "PASS #! script error on line 3" ;; *) echo "FAIL #! line numbers [$(cat "$t/shebang.err")]" ;; esac
