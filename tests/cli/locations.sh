#!/bin/sh
# Error lines name where the reader found the innermost call (README "Command line"): a call
# in a function of another loaded file, after collections; a column past 65535; a call of a
# lambda form. Usage: sh tests/cli/locations.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-loc.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

first_line() {   # name, expected start of the first stderr line, file
    line=$(cd "$t" && "$D" "$3" 2>&1 >/dev/null | head -n 1)
    case $line in
        "$2"*) echo "PASS $1" ;;
        *) printf 'FAIL %s: expected [%s...], got [%s]\n' "$1" "$2" "$line" ;;
    esac
}

printf '(defun helper (x)\n  (+ 1 (car x)))\n' > "$t/lib.lisp"
printf '(load "lib.lisp")\n(defun churn () (let ((l nil)) (dotimes (i 2000) (push (list i i) l)) (length l)))\n(churn)\n(gc)\n(defun g (y)\n   (helper y))\n(gc)\n(g 5)\n' > "$t/main.lisp"
first_line "a call in a loaded file's function, after collections" \
    "lib.lisp:2:8: error: CAR: argument LIST: the value 5 is not of type LIST" main.lisp

awk 'BEGIN { s = ""; for (i = 0; i < 70000; i++) s = s " "; print s "(car 5)" }' > "$t/wide.lisp"
first_line "a column past 65535" "wide.lisp:1:70001: error: CAR:" wide.lisp

printf '(defun f (x) (car x))\n(handler-case (f 1) (error () nil))\n(f (quote (1)))\n(funcall (lambda (z) (cdr z)) 3)\n' > "$t/lam.lisp"
first_line "the call inside a lambda, not an earlier form's" "lam.lisp:4:22: error: CDR:" lam.lisp
