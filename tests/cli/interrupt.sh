#!/bin/sh
# Ctrl-C (SIGINT) reaches the C work: a script stopped in render, write-svg, subdivide, write-obj or
# read-off ends with "interrupted" (exit 1) and leaves no file and no temporary; in the REPL a
# pose stopped anywhere leaves the solid as one consistent pose. Usage: sh tests/cli/interrupt.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
ROOT=$(pwd)
t=${TMPDIR:-/tmp}/dessin-int.$$
mkdir -p "$t/out"
trap 'rm -rf "$t"' EXIT INT TERM

# wait (at most 120 s) until the file $1 holds the text $2
wait_for() {
    i=0
    while [ $i -lt 1200 ]; do
        grep -q "$2" "$1" 2>/dev/null && return 0
        sleep 0.1; i=$((i + 1))
    done
    return 1
}

# run_stopped NAME SCRIPT-BODY: the script prints :GO before the long call and :DONE after;
# SIGINT 0.3 s after :GO
run_stopped() {
    name=$1
    printf '%s\n' "$2" > "$t/$name.lisp"
    "$D" "$t/$name.lisp" > "$t/$name.out" 2> "$t/$name.err" &
    pid=$!
    if wait_for "$t/$name.out" ":GO"; then
        sleep 0.3
        kill -INT $pid
    fi
    wait $pid
    rc=$?
    [ $rc -eq 1 ] && echo "PASS $name: the script ends with status 1" || echo "FAIL $name: status $rc"
    grep -q "error: interrupted" "$t/$name.err" && echo "PASS $name: the error is \"interrupted\"" \
        || echo "FAIL $name: stderr [$(cat "$t/$name.err")]"
    grep -q ":DONE" "$t/$name.out" && echo "FAIL $name: the call ran to its end" \
        || echo "PASS $name: the call did not run to its end"
    n=$(ls -A "$t/out" | wc -l)
    [ "$n" -eq 0 ] && echo "PASS $name: no file and no temporary left" \
        || echo "FAIL $name: left in the folder: $(ls -A "$t/out")"
}

F="$ROOT/examples/frame.off"
run_stopped render "(defvar m (read-off \"$F\"))
(print :go) (finish-output)
(render m \"$t/out/a.png\" :width 8000 :height 8000 :samples 4)
(print :done)"

run_stopped write-svg "(defvar m (subdivide (read-off \"$F\") 9))
(print :go) (finish-output)
(write-svg m \"$t/out/a.svg\")
(print :done)"

run_stopped subdivide "(defvar m (read-off \"$F\"))
(print :go) (finish-output)
(defvar big nil)
(dotimes (i 40) (setq big (subdivide m 9)))   ; 4 M faces a call, seconds in all: the 0.3 s Ctrl-C lands in one
(print :done)"

run_stopped write-obj "(defvar m (subdivide (read-off \"$F\") 9))
(print :go) (finish-output)
(write-obj m \"$t/out/a.obj\")
(print :done)"

# a big file to read: written first, then read again and again
"$D" -e "(write-off (subdivide (read-off \"$F\") 8) \"$t/big.off\")" > /dev/null
run_stopped read-off "(print :go) (finish-output)
(dotimes (i 100) (read-off \"$t/big.off\"))
(print :done)"

# Ctrl-C is a serious condition but not an error (as SBCL's interactive-interrupt): a
# handler of errors lets it through, and a --test run ends at it
printf '%s\n' '(print :go) (finish-output)' \
    '(ignore-errors (handler-case (loop) (error () (print :caught))))' '(print :after)' > "$t/ie.lisp"
"$D" "$t/ie.lisp" > "$t/ie.out" 2> "$t/ie.err" &
pid=$!
wait_for "$t/ie.out" ":GO" && sleep 0.3 && kill -INT $pid
wait $pid; rc=$?
case "$rc $(tr -d '\n' < "$t/ie.out")" in
    "1 :GO ") echo "PASS ignore-errors and handler-case of error let Ctrl-C through" ;;
    *) echo "FAIL Ctrl-C caught by an error handler: status $rc, [$(cat "$t/ie.out")]" ;;
esac
check_type=$("$D" -e "(list (subtypep 'interactive-interrupt 'serious-condition) (subtypep 'interactive-interrupt 'error))")
[ "$check_type" = "(T NIL)" ] && echo "PASS interactive-interrupt is serious, not an error" || echo "FAIL interactive-interrupt type: $check_type"
printf '%s\n' '(deftest spin () (print :go) (finish-output) (is (loop)))' '(deftest later () (is t))' > "$t/spin-test.lisp"
"$D" --test "$t/spin-test.lisp" > "$t/st.out" 2> "$t/st.err" &
pid=$!
wait_for "$t/st.out" ":GO" && sleep 0.3 && kill -INT $pid
wait $pid; rc=$?
if [ $rc -eq 1 ] && ! grep -q "PASS LATER" "$t/st.out" && grep -q "interrupted" "$t/st.err"; then
    echo "PASS Ctrl-C ends a --test run"
else
    echo "FAIL Ctrl-C in --test: status $rc [$(cat "$t/st.out")] [$(cat "$t/st.err")]"
fi

# the REPL: a pose stopped anywhere (muscles, the volume solve) leaves one consistent pose,
# and the REPL goes on with the next form
mkfifo "$t/in"
("$D" < "$t/in" > "$t/pose.out" 2> "$t/pose.err" & echo $! > "$t/pose.pid"; wait) &
exec 3> "$t/in"
cat >&3 <<'EOF'
(require "body")
(defvar b (make-body))
(defvar n 0)
(progn (print :go) (terpri) (finish-output) nil)
(loop (rotate-joint b "right-elbow" :y (if (evenp (incf n)) -10 -40)))
EOF
if wait_for "$t/pose.out" ":GO"; then sleep 1; kill -INT "$(cat "$t/pose.pid")"; fi
cat >&3 <<'EOF'
(let ((a (joint-angle b "right-elbow" :y)) (v (solid-vertices b)))
  (rotate-joint b "right-elbow" :y 0)
  (rotate-joint b "right-elbow" :y a)
  (list :consistent (member a '(-10 -40)) (equalp v (solid-vertices b))))
EOF
exec 3>&-
wait
case $(cat "$t/pose.out") in
    *"(:CONSISTENT (-"*") T)"*) echo "PASS pose: after Ctrl-C the solid holds the pose of its angles" ;;
    *) echo "FAIL pose: [$(tail -n 3 "$t/pose.out")] [$(head -n 3 "$t/pose.err")]" ;;
esac
grep -q "interrupted" "$t/pose.err" && echo "PASS pose: the REPL reports interrupted" \
    || echo "FAIL pose: no interrupted in [$(head -n 3 "$t/pose.err")]"
