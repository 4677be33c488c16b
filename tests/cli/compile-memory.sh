#!/bin/sh
# The compiler and the collector: garbage made while a form is compiled (by a macro's
# expander) is collected as a function's is, and a form whose compilation fails leaves
# nothing behind. Peak memory is the process's VmHWM, read by (%room) in kilobytes.
# Usage: sh tests/cli/compile-memory.sh DESSIN
D=${1:-./dessin}
t=${TMPDIR:-/tmp}/dessin-cli-cmem.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}
below() {   # name, limit, value
    case $3 in ''|*[!0-9]*) echo "FAIL $1: no figure ($3)"; return ;; esac
    if [ "$3" -lt "$2" ]; then echo "PASS $1 ($3 < $2)"; else echo "FAIL $1: $3 is not below $2"; fi
}

# the stress build collects at every allocation: smaller counts there (the bounds still hold)
cells=20000000 warm=20000 fails=200000
case $D in *stress*) cells=20000 warm=200 fails=2000 ;; esac

# cells consed by a macro's expander, then the same work done by a function
cat > "$t/churn.lisp" <<'EOF'
(defun churn (n) (let ((s 0)) (dotimes (i n s) (setq s (+ s (car (list i)))))))
EOF
cat "$t/churn.lisp" - > "$t/macro.lisp" <<'EOF'
(defmacro at-compile-time (n) (churn n))
(print (at-compile-time CELLS))
(terpri)
(princ (%room))
EOF
cat "$t/churn.lisp" - > "$t/function.lisp" <<'EOF'
(print (churn CELLS))
(terpri)
(princ (%room))
EOF
sed -i "s/CELLS/$cells/" "$t/macro.lisp" "$t/function.lisp"
m=$("$D" "$t/macro.lisp" 2>&1)
f=$("$D" "$t/function.lisp" 2>&1)
check "the macro's expansion is the function's value" "$(echo "$f" | sed -n 2p)" "$(echo "$m" | sed -n 2p)"
mk=$(echo "$m" | tail -n 1)
fk=$(echo "$f" | tail -n 1)
below "peak kB of a macro consing $cells cells at compile time" 100000 "$mk"
case $fk in ''|*[!0-9]*) echo "FAIL function peak: no figure ($fk)" ;;
    *) below "macro peak kB within 30 MB of the function's ($fk kB)" $((fk + 30000)) "$mk" ;; esac

# a form whose compilation fails, 200000 times: the memory stays where it was
cat > "$t/fail.lisp" <<'EOF'
(defun fail-compiles (n)
  (dotimes (i n)
    (handler-case (eval '(let ((x 1) (y 2)) (flet ((f (a) (+ a x))) (let* ((z y)) (if)))))
      (error () nil))))
(fail-compiles WARM)
(gc)
(defparameter *before* (%room))
(fail-compiles FAILS)
(gc)
(princ (- (%room) *before*))
EOF
sed -i -e "s/WARM/$warm/" -e "s/FAILS/$fails/" "$t/fail.lisp"
case $D in
    *-san*) echo "SKIP memory growth over failed compiles (AddressSanitizer keeps freed blocks in quarantine)" ;;
    *) below "kB grown by $fails failed compiles" 8000 "$("$D" "$t/fail.lisp" 2>&1 | tail -n 1)" ;;
esac
printf '(print (handler-case (eval (quote (let ((x 1)) (if)))) (error (e) (princ-to-string e))))\n' > "$t/msg.lisp"
check "the failed compile names the problem" '"IF: too few arguments in (IF)"' "$("$D" "$t/msg.lisp" 2>&1 | sed -e '/^$/d' -e 's/ *$//')"

# and nothing is lost by the count of a leak checker
if case $D in *-san*|*stress*) true ;; *) false ;; esac; then
    echo "SKIP valgrind leak count (not over the sanitizer or stress build)"
elif command -v valgrind > /dev/null 2>&1; then
    cat > "$t/few.lisp" <<'EOF'
(dotimes (i 300)
  (handler-case (eval '(let ((x 1) (y 2)) (flet ((f (a) (+ a x))) (destructuring-bind (p . q) y (if)))))
    (error () nil)))
EOF
    valgrind --leak-check=full "$D" "$t/few.lisp" > "$t/vg.out" 2>&1
    lost=$(sed -n 's/.*definitely lost: \([0-9,]*\) bytes.*/\1/p' "$t/vg.out")
    check "valgrind: no byte definitely lost after failed compiles" "0" "${lost:-none}"
else
    echo "SKIP valgrind leak count (valgrind is not installed)"
fi
