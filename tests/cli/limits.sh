#!/bin/sh
# The limits of the language (README "The language"): 100,000-deep non-tail recursion works; deeper signals a catchable
# storage-condition; heavy consing runs in bounded memory (peak RSS, VmHWM, barely grows).
# Usage: sh tests/cli/limits.sh DESSIN
D=${1:-./dessin}
# The collect-at-every-allocation build makes each allocation a full collection over the
# whole stack, so the cases that allocate at every level use smaller sizes there.
deep_alloc=100000000 nest=200000
case $D in *stress*) deep_alloc=3000 nest=3000 ;; esac

check() {
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

check "100,000-deep recursion" 100000 \
    "$("$D" -e '(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1)))))' -e '(deep 100000)' | tail -n 1)"

out=$("$D" -e '(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1)))))' \
      -e '(handler-case (deep 100000000) (storage-condition (c) (format nil "caught ~a" c)))' \
      -e '(deep 1000)' 2>&1)
check "overflow caught by handler-case, then recursion works again" '"caught stack overflow"
1000' "$(echo "$out" | tail -n 2)"

out=$("$D" -e '(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1)))))' -e '(deep 100000000)' 2>&1); rc=$?
check "unhandled overflow: exit status 1, no crash" 1 $rc
case $out in *"stack overflow"*) echo "PASS unhandled overflow message" ;; *) echo "FAIL overflow message [$out]" ;; esac

out=$("$D" -e '(defun deep-apply (n) (if (= n 0) 0 (+ 1 (apply (function deep-apply) (list (- n 1))))))' \
      -e "(handler-case (deep-apply $deep_alloc) (storage-condition () :caught))" 2>&1)
case $deep_alloc in
    3000) check "deep recursion through apply" 3000 "$(echo "$out" | tail -n 1)" ;;
    *) check "overflow through apply is caught" ":CAUGHT" "$(echo "$out" | tail -n 1)" ;;
esac

out=$("$D" -e '(defun nest (n) (if (= n 0) nil (list (nest (- n 1)))))' \
      -e "(handler-case (length (prin1-to-string (nest $nest))) (storage-condition () :caught))" 2>&1)
case $out in *[0-9]*|*:CAUGHT*) echo "PASS deep structure printing ends in a value or an error" ;; *) echo "FAIL deep print [$out]" ;; esac

# bounded memory: 10^8 short-lived conses (10^5 in the collect-at-every-allocation build,
# where each allocation is a full collection); the peak RSS may grow by at most 32 MB
# between a run a hundredth as long and the full run.
n=1000000
case $D in *stress*) n=1000 ;; esac
prog='(defun build (k) (let ((l nil)) (dotimes (i k l) (push i l))))
(defun churn (rounds) (let ((s 0)) (dotimes (r rounds s) (setq s (+ s (length (build 100)))))))'
small=$("$D" -e "$prog" -e "(churn $((n / 100)))" -e '(%room)' | tail -n 1)
big=$("$D" -e "$prog" -e "(churn $n)" -e '(%room)' | tail -n 2)
total=$(echo "$big" | head -n 1)
peak=$(echo "$big" | tail -n 1)
check "heavy consing: every cons counted" $((n * 100)) "$total"
if [ -n "$small" ] && [ -n "$peak" ] && [ "$peak" -le $((small + 32768)) ]; then
    echo "PASS bounded memory: peak RSS ${peak} kB after $((n * 100)) conses (${small} kB after $n)"
else
    echo "FAIL bounded memory: peak RSS ${peak} kB after $((n * 100)) conses, ${small} kB after $n"
fi
