#!/bin/sh
# SBCL's command line (--script, --eval, --load, --non-interactive, --noinform, --quit, in any
# order, as SBCL runs them), today's options beside them, and self-help: help, describe,
# apropos, apropos-list, lisp-implementation-*, --doc NAME..., the REPL's + ++ +++ / // ///,
# and a failed deftest check printing its form on one line. Usage: sh tests/cli/selfhelp.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-selfhelp.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

printf '(princ "one")\n(terpri)\n(princ *args*)\n(terpri)\n' > "$t/s.lisp"
printf '(princ "before")\n(terpri)\n(car 5)\n(princ "after")\n' > "$t/e.lisp"

# --script FILE ARG...: the file, its words in *args*, no REPL
out=$(echo '(princ "stdin read")' | "$D" --script "$t/s.lisp" a b); rc=$?
check "--script runs the file with its words in *args*" "one
(a b)" "$out"
check "--script exit status 0" 0 $rc
out=$("$D" --script "$t/e.lisp" 2> "$t/err"); rc=$?
check "--script: an error ends the script" "before" "$out"
check "--script: an error exits 1" 1 $rc
case $(cat "$t/err") in *"e.lisp:3:1: error: "*CAR*) echo "PASS --script error names file and line" ;;
    *) echo "FAIL --script error message [$(cat "$t/err")]" ;; esac
check "--script without a file reads standard input" "7" "$(echo '(princ (+ 3 4))' | "$D" --script)"

# --eval and --load run in the order given (SBCL prints 3, 1, 9 for these)
out=$("$D" --non-interactive --eval '(print (+ 1 2))' --load "$t/s.lisp" --eval '(print 9)' < /dev/null); rc=$?
check "--eval and --load in order" "
3 one
NIL

9 " "$out"
check "--non-interactive exit status 0" 0 $rc
out=$("$D" --eval '(princ 1)' --non-interactive --eval '(car 5)' --eval '(princ 2)' 2> "$t/err" < /dev/null); rc=$?
check "--non-interactive: an unhandled error stops the options" "1" "$out"
check "--non-interactive: an unhandled error exits 1" 1 $rc
case $(cat "$t/err") in *"--eval:1:1: error: "*CAR*) echo "PASS --eval error located in --eval" ;;
    *) echo "FAIL --eval error message [$(cat "$t/err")]" ;; esac
# --eval takes exactly one expression, as SBCL does
"$D" --non-interactive --eval '(princ 1) (princ 2)' > "$t/out" 2> "$t/err"; rc=$?
check "--eval with two expressions: an error, nothing run" "1 " "$rc $(cat "$t/out")"
check "--eval with two expressions: the message" '--eval: error: multiple expressions in --eval option: "(princ 1) (princ 2)"' "$(cat "$t/err")"
"$D" --non-interactive --eval ' ' > /dev/null 2> "$t/err"; rc=$?
check "--eval with no expression: an error" 1 $rc
out=$("$D" --non-interactive --load "$t/e.lisp" 2> /dev/null < /dev/null); rc=$?
check "--load error under --non-interactive exits 1" "1 before" "$rc $out"
out=$("$D" --load "$t/no-such.lisp" --non-interactive 2> "$t/err" < /dev/null); rc=$?
check "--load of a missing file exits 1" 1 $rc
case $(cat "$t/err") in *"cannot open"*"no-such.lisp"*) echo "PASS --load missing file message" ;;
    *) echo "FAIL --load missing file message [$(cat "$t/err")]" ;; esac

# without --non-interactive the REPL follows; an error goes to it, as to SBCL's debugger
out=$(echo '(princ (* 6 7))' | "$D" --noinform --eval '(princ "first ")'); rc=$?
check "--eval then the REPL on standard input" "first 42
42" "$out"
out=$(echo '(princ "repl")' | "$D" --eval '(car 5)' --eval '(princ "skipped")' 2> /dev/null); rc=$?
check "an error in --eval goes to the REPL" "repl
\"repl\"" "$out"
check "... which ends with status 0 at the end of input" 0 $rc
out=$(echo '(princ "not read")' | "$D" --eval '(princ "only")' --quit)
check "--quit: no REPL" "only" "$out"
out=$(echo '(princ "not read")' | "$D" --noinform --non-interactive --noinform --eval '(princ 5)')
check "options repeated and in any order" "5" "$out"
check "--end-toplevel-options: the rest are *args*" "(--eval x)" \
    "$("$D" --eval '(princ *args*)' --quit --end-toplevel-options --eval x)"

# today's options still work
check "-e prints values" "3" "$("$D" -e '(+ 1 2)')"
check "FILE ARG" "one
(x)" "$("$D" "$t/s.lisp" x)"
check "-i FILE then the REPL" "one
NIL
5" "$(echo '(+ 2 3)' | "$D" -i "$t/s.lisp")"
echo '(+ 1 2)' | "$D" -i "$t/no-such.lisp" > /dev/null 2>&1; check "-i of a missing file: usage error 2" 2 $?
"$D" --eval > /dev/null 2>&1; check "--eval without EXPR: usage error 2" 2 $?
"$D" --load > /dev/null 2>&1; check "--load without FILE: usage error 2" 2 $?

# lisp-implementation-*
check "lisp-implementation-type" '"dessin"' "$("$D" -e '(lisp-implementation-type)')"
check "lisp-implementation-version is --version's" "dessin $("$D" -e '(princ (lisp-implementation-version))' | tail -n 1 | sed 's/"//g')" \
    "$("$D" --version)"

# help: a symbol or a string, the library's functions before loading
out=$("$D" -e '(help "make-body")')
case $out in "(make-body &key (sex :male) height mass)
  Build the whole figure"*"(require \"body\") loads it
T") echo "PASS help of a string names make-body before body.lisp is loaded" ;;
    *) echo "FAIL help \"make-body\": [$out]" ;; esac
out=$("$D" -e "(help 'deftest)")
case $out in "(deftest name lambda-list &body body)   [macro]
  Define the test NAME"*"test.lisp"*) echo "PASS help 'deftest before test.lisp is loaded" ;;
    *) echo "FAIL help 'deftest: [$out]" ;; esac
check "help of a loaded function in lower case" "(car list)
  Return the first element of LIST (NIL for NIL).
T" "$("$D" -e '(help "car")')"
check "help after the library is loaded: the loaded definition" "(is form)   [macro]
  Check that FORM is true.
T" "$("$D" -e '(require "test")' -e "(help 'is)" | tail -n 3)"
check "help of an unknown name" "ZQ-NOTHING has no function definition.
T" "$("$D" -e '(help "zq-nothing")')"
case $("$D" -e '(help 5)' 2>&1) in *"HELP: argument NAME: the value 5 is not of type"*) echo "PASS help of a number is a type error" ;;
    *) echo "FAIL help 5" ;; esac

# --doc NAME...: just those entries
out=$("$D" --doc car make-body)
case $out in "(car list)
  Return the first element of LIST (NIL for NIL).

(make-body &key (sex :male) height mass)"*) echo "PASS --doc NAME... prints just those" ;;
    *) echo "FAIL --doc car make-body: [$(echo "$out" | head -n 5)]" ;; esac
"$D" --doc car zq-nothing > "$t/out" 2> "$t/err"; rc=$?
check "--doc of an unknown name exits 1" 1 $rc
check "--doc of an unknown name says so" "dessin: --doc: no function, macro or variable named zq-nothing" "$(cat "$t/err")"
n=$("$D" --doc | grep -c '^(')
[ "$n" -gt 300 ] && echo "PASS --doc alone prints every entry ($n)" || echo "FAIL --doc alone: $n entries"

# describe, as SBCL lays it out
check "describe a fixnum" "42
  [fixnum]" "$("$D" -e '(describe 42)')"
check "describe a string" '"ab"
  [simple-string]

Element-type: CHARACTER
Length: 2' "$("$D" -e '(describe "ab")')"
check "describe a user function" "ZQ
  [symbol]

ZQ names a function:
  Lambda-list: (X &OPTIONAL Y)
  Documentation:
    Doc of zq." "$("$D" -e '(defun zq (x &optional y) "Doc of zq." (list x y))' -e "(describe 'zq)" | tail -n +2)"
check "describe a variable" "*ZQ*
  [symbol]

*ZQ* names a special variable:
  Value: (1 2)
  Documentation:
    A list." "$("$D" -e '(defvar *zq* (list 1 2) "A list.")' -e "(describe '*zq*)" | tail -n +2)"
check "describe returns no values" "NIL" "$("$D" -e "(multiple-value-list (describe 1 (make-string-output-stream)))")"

# apropos and apropos-list
check "apropos-list" "(*ZQ-A* ZQ-B ZQ-C)" \
    "$("$D" -e '(defvar *zq-a* 1)' -e '(defun zq-b ())' -e '(defmacro zq-c ())' -e '(apropos-list "zq-")' | tail -n 1)"
check "apropos marks fbound and bound" "*ZQ-A* (bound)
ZQ-B (fbound)" "$("$D" -e '(defvar *zq-a* 1)' -e '(defun zq-b ())' -e '(apropos "ZQ-")' | tail -n 2)"
check "apropos names the library's unloaded functions" "MAKE-BODY (in the library's body.lisp, not loaded)" \
    "$("$D" -e '(apropos "make-bod")')"
check "apropos-list of a symbol designator" "T" "$("$D" -e "(not (null (member 'car (apropos-list 'car))))")"

# the REPL's + ++ +++ / // /// and -, as SBCL sets them
out=$(printf '(+ 1 2)\n(values 4 5)\n(car 5)\n(list + ++ / //)\n-\n(list +++ ///)\n' | "$D" 2> /dev/null)
check "REPL + ++ / // -" "3
4
5
((VALUES 4 5) (+ 1 2) (4 5) (3))
-
((VALUES 4 5) (4 5))" "$out"

# a failed check prints its form on one line when the line fits
printf '(deftest mid ()\n  (is-equal 5 (+ 1 2 (let ((a 1) (b 2)) (+ a b)) (length (list 1 2 3 4 5 6 7 8 9 10)))))\n' > "$t/ft.lisp"
out=$(cd "$t" && "$D" --test ft.lisp)
check "a failed check's form on one line" "FAIL ft.lisp:2: MID: (+ 1 2 (LET ((A 1) (B 2)) (+ A B)) (LENGTH (LIST 1 2 3 4 5 6 7 8 9 10)))
     expected 5, got 16
0 passed, 1 failed" "$out"
