#!/bin/sh
# Bad input at the command line (README "Command line", bad input): random bytes as a script end with status 1 and
# a FILE:LINE:COL: error line (never a crash or a hang), -e with garbage likewise, a write
# that fails leaves the file that was there, and an error in a script or at the REPL loses
# nothing written or defined before it. Usage: sh tests/cli/bad-input.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-bad-input.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

# ---- random bytes as a script: 40 files, fixed seeds ----
errors=0 clean=0 bad=0
i=0
while [ $i -lt 40 ]; do
    awk -v seed=$i 'BEGIN {
        srand(seed); s = "()(\047`,@#|\\\";:0123456789.+-/eE xyz\n"
        n = 50 + int(rand() * 400)
        for (k = 0; k < n; k++) {
            if (rand() < 0.7) printf "%s", substr(s, int(rand() * length(s)) + 1, 1)
            else printf "%c", int(rand() * 255) + 1
        }
    }' > "$t/rand.lisp"
    (cd "$t" && timeout 10 "$D" rand.lisp > out.txt 2> err.txt < /dev/null)
    rc=$?
    first=$(head -n 1 "$t/err.txt")
    if [ $rc -eq 1 ]; then
        if printf '%s\n' "$first" | grep -q '^rand\.lisp:[0-9][0-9]*:[0-9][0-9]*: error: .'; then
            errors=$((errors + 1))
        else
            bad=$((bad + 1)); echo "seed $i: exit 1 without a FILE:LINE:COL error line: [$first]"
        fi
    elif [ $rc -eq 0 ] && [ ! -s "$t/err.txt" ]; then
        clean=$((clean + 1))
    else
        bad=$((bad + 1)); echo "seed $i: exit status $rc: [$first]"
    fi
    i=$((i + 1))
done
check "random scripts: none crashed, hung or exited oddly" 0 $bad
if [ $errors -ge 35 ]; then echo "PASS random scripts: $errors of 40 end with an error line, $clean run clean"
else echo "FAIL random scripts: only $errors of 40 end with an error line ($clean clean)"; fi

# a script of nothing but NUL and high bytes, and one cut inside a string and a comment
printf '\000\377\376(\000' > "$t/nul.lisp"
(cd "$t" && timeout 10 "$D" nul.lisp > /dev/null 2> err.txt < /dev/null); rc=$?
check "NUL bytes: exit 1" 1 $rc
case $(head -n 1 "$t/err.txt") in nul.lisp:1:*": error: "*) echo "PASS NUL bytes: error line" ;;
    *) echo "FAIL NUL bytes: error line [$(head -n 1 "$t/err.txt")]" ;; esac
printf '(print 1)\n(print "abc\n' > "$t/cut.lisp"
(cd "$t" && timeout 10 "$D" cut.lisp > out.txt 2> err.txt < /dev/null); rc=$?
check "string cut by the end of the file: exit 1" 1 $rc
check "string cut: output before it stays" "1" "$(tr -d ' \n' < "$t/out.txt")"
case $(head -n 1 "$t/err.txt") in cut.lisp:2:8:*"error: "*) echo "PASS string cut: error at the string" ;;
    *) echo "FAIL string cut: error line [$(head -n 1 "$t/err.txt")]" ;; esac
printf '(print 2)\n#| never closed\n(print 3)\n' > "$t/com.lisp"
(cd "$t" && timeout 10 "$D" com.lisp > out.txt 2> err.txt < /dev/null); rc=$?
check "comment cut by the end of the file: exit 1" 1 $rc
check "comment cut: output before it stays" "2" "$(tr -d ' \n' < "$t/out.txt")"
awk 'BEGIN { for (i = 0; i < 100000; i++) printf "("; print "" }' > "$t/deep.lisp"
(cd "$t" && timeout 20 "$D" deep.lisp > /dev/null 2> err.txt < /dev/null); rc=$?
check "100000 open parentheses: exit 1" 1 $rc
case $(head -n 1 "$t/err.txt") in deep.lisp:1:*"nested more than"*) echo "PASS 100000 open parentheses: depth error" ;;
    *) echo "FAIL 100000 open parentheses: [$(head -n 1 "$t/err.txt")]" ;; esac

# ---- -e with garbage ----
for e in ')(' '"unterminated' '#|' '(1 2' '1/0' '#\Nonsense' ',x' '(car 5)' '(funcall 5)' \
         '123456789012345678901234567890' '(regular-plate 2 1)' '(plate 5)'; do
    timeout 10 "$D" -e "$e" > /dev/null 2> "$t/err.txt" < /dev/null; rc=$?
    first=$(head -n 1 "$t/err.txt")
    if [ $rc -eq 1 ] && printf '%s\n' "$first" | grep -q '^-e:[0-9][0-9]*:[0-9][0-9]*: error: .'; then
        echo "PASS -e $e: exit 1 and an error line"
    else
        echo "FAIL -e $e: exit $rc, [$first]"
    fi
done
out=$(timeout 10 "$D" -e '(+ 1 2)' -e ')' -e '(print 9)' 2> "$t/err.txt"); rc=$?
check "-e: the values before the bad one are printed" "3" "$out"
check "-e: the bad one ends the run with status 1" 1 $rc
timeout 10 "$D" -e > /dev/null 2>&1; rc=$?
check "-e without an expression is a usage error" 2 $rc
awk 'BEGIN { srand(7); for (k = 0; k < 300; k++) printf "%c", int(rand() * 255) + 1 }' > "$t/bytes"
timeout 10 "$D" -e "$(cat "$t/bytes")" > /dev/null 2> "$t/err.txt"; rc=$?
if [ $rc -eq 0 ] || [ $rc -eq 1 ]; then echo "PASS -e with random bytes: status $rc"; else echo "FAIL -e with random bytes: status $rc"; fi

# ---- a write that fails leaves the file that was there ----
cd "$t" || exit 1
cat > write.lisp <<'EOF'
(defun hexz (z) (regular-plate 6 1.0 :center (list 0 0 z)))
(defparameter *s* (subdivide (skin (list (hexz 0) (hexz 1))) 4))
(dolist (writer (list (lambda (p) (write-off *s* p)) (lambda (p) (write-obj *s* p :normals t))
                      (lambda (p) (write-stl *s* p)) (lambda (p) (write-ply *s* p))
                      (lambda (p) (save-model *s* p)) (lambda (p) (render *s* p :width 400 :height 400 :samples 1))))
  (format t "~a~%" (handler-case (progn (funcall writer "keep.dat") "written")
                     (file-error () "file-error"))))
EOF
echo "the old contents" > keep.dat
# a file size limit makes every write fail half-way (the signal ignored, the write sees EFBIG)
out=$( (trap '' XFSZ; ulimit -f 8; timeout 60 "$D" write.lisp) 2> err.txt); rc=$?
check "writes over the size limit: each a file-error" "file-error file-error file-error file-error file-error file-error" "$(echo $out)"
check "writes over the size limit: the old file is intact" "the old contents" "$(cat keep.dat)"
check "writes over the size limit: no temporary left" "keep.dat" "$(ls | grep keep)"
# a write into a path under a plain file fails before anything is written
"$D" -e '(write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center (list 0 0 1)))) "keep.dat/x.off")' > /dev/null 2> err.txt; rc=$?
check "write under a plain file: exit 1" 1 $rc
check "write under a plain file: the file is intact" "the old contents" "$(cat keep.dat)"
# with-open-file aborted by an error keeps what was there
"$D" -e '(with-open-file (s "keep.dat" :direction :output :if-exists :supersede) (write-string "half" s) (car 5))' > /dev/null 2>&1; rc=$?
check "with-open-file aborted by an error: exit 1" 1 $rc
check "with-open-file aborted by an error: old contents kept" "the old contents" "$(cat keep.dat)"

# ---- an error in a script loses nothing already written ----
printf '(write-off (skin (list (regular-plate 5 1.0) (regular-plate 5 1.0 :center (list 0 0 2)))) "done.off")\n(princ "wrote")\n(plate (list 1 2))\n(princ "never")\n' > part.lisp
out=$("$D" part.lisp 2> err.txt); rc=$?
check "script error after a write: exit 1" 1 $rc
check "script error after a write: output before it" "wrote" "$out"
check "script error after a write: the file is whole" "OFF 10 7 0" "$(head -n 2 done.off | tr '\n' ' ' | sed 's/ $//')"
case $(head -n 1 err.txt) in part.lisp:3:1:*"PLATE"*) echo "PASS script error after a write: the error names PLATE" ;;
    *) echo "FAIL script error after a write: [$(head -n 1 err.txt)]" ;; esac

# ---- the REPL keeps its definitions through bad input ----
out=$(printf '(defun twice (x) (* 2 x))\n)\n(car 5)\n#\\Nonsense\n(plate 5)\n(subdivide 7)\n(twice 21)\n' | timeout 20 "$D" 2> err.txt); rc=$?
check "REPL after five bad inputs: exit 0" 0 $rc
case $out in *42*) echo "PASS REPL after five bad inputs: TWICE still defined" ;; *) echo "FAIL REPL: output [$out]" ;; esac
check "REPL: five error lines" 5 "$(grep -c 'error: ' err.txt)"

# ---- a muscle that poses its own solid: stack overflow, caught ----
# (AddressSanitizer cannot follow the jump out of a stack this deep and reports false errors
# after it, so the sanitizer build leaves this case out, as it fails limits.sh's.)
case $D in *-san) echo "note: self-posing muscle case not run under the sanitizer"; exit 0 ;; esac
# under the stress build every allocation is a full collection: 250,000 frames take hours
case $D in *-stress) echo "note: self-posing muscle case not run under the stress build"; exit 0 ;; esac
cat > muscle.lisp <<'EOF'
(defun hexz (z &key control) (regular-plate 6 1.0 :center (list 0 0 z) :control control))
(defvar *limb* nil)
(setq *limb* (glue (skin (list (hexz 0) (hexz 1 :control t) (hexz 2)) :name "upper")
                   (null-solid (hexz 3) :name "elbow"
                               :muscle (lambda (axis angle) (rotate-joint *limb* "elbow" axis (+ angle 1)) nil))
                   (skin (list (hexz 4) (hexz 5 :control t) (hexz 6)) :name "fore")))
(format t "~a~%" (handler-case (progn (rotate-joint *limb* "elbow" :x 10) "none")
                   (storage-condition (c) (format nil "~a" c))))
(format t "~a~%" (solid-face-count *limb*))
EOF
out=$(timeout 60 "$D" muscle.lisp 2> err.txt); rc=$?
check "self-posing muscle: exit 0" 0 $rc
case $out in *"stack overflow"*) echo "PASS self-posing muscle: a stack overflow, caught" ;; *) echo "FAIL self-posing muscle: [$out]" ;; esac
check "self-posing muscle: the solid is still there" 38 "$(echo "$out" | tail -n 1)"
