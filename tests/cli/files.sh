#!/bin/sh
# Output files are written whole or not at all: WITH-OPEN-FILE writes to a temporary that
# replaces the file at close, so an error mid-write leaves the old file
# and no temporary behind; file errors name the path. Usage: sh tests/cli/files.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-cli-files.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

printf 'original\n' > "$t/data.txt"

# an error inside with-open-file: the old contents stay, no temporary is left
cat > "$t/abort.lisp" <<EOF
(handler-case
    (with-open-file (s "$t/data.txt" :direction :output :if-exists :supersede)
      (write-line "partial" s)
      (error "boom"))
  (error () (princ "caught")))
EOF
out=$("$D" "$t/abort.lisp" 2>&1)
check "error in with-open-file is caught" "caught" "$out"
check "error keeps the old file" "original" "$(cat "$t/data.txt")"
check "error leaves no temporary" "data.txt" "$(ls "$t" | grep data)"

# an unhandled error ends the script: the file is still the old one
cat > "$t/die.lisp" <<EOF
(with-open-file (s "$t/data.txt" :direction :output :if-exists :supersede)
  (write-line "half" s)
  (car 5))
EOF
"$D" "$t/die.lisp" > /dev/null 2>&1; rc=$?
check "unhandled error exit status" 1 $rc
check "unhandled error keeps the old file" "original" "$(cat "$t/data.txt")"

# a normal close replaces the file; the new file is readable by others as a plain file is
cat > "$t/ok.lisp" <<EOF
(with-open-file (s "$t/data.txt" :direction :output :if-exists :supersede)
  (write-line "replaced" s))
EOF
"$D" "$t/ok.lisp" > /dev/null 2>&1
check "close replaces the file" "replaced" "$(cat "$t/data.txt")"
check "close leaves no temporary" "data.txt" "$(ls "$t" | grep data)"
perm=$(ls -l "$t/data.txt" | cut -c 1-10)
case $perm in -rw-*) echo "PASS new file is readable and writable" ;;
    *) echo "FAIL new file permissions: $perm" ;; esac

# file errors name the path
printf '(open "%s/missing/x.txt")\n' "$t" > "$t/missing.lisp"
err=$("$D" "$t/missing.lisp" 2>&1 >/dev/null)
case $err in *"$t/missing/x.txt"*) echo "PASS file error names the path" ;;
    *) echo "FAIL file error message: [$err]" ;; esac
printf '(with-open-file (s "%s/missing/y.txt" :direction :output) (print 1 s))\n' "$t" > "$t/wmissing.lisp"
err=$("$D" "$t/wmissing.lisp" 2>&1 >/dev/null)
case $err in *"$t/missing/y.txt"*) echo "PASS output file error names the path" ;;
    *) echo "FAIL output file error message: [$err]" ;; esac

# a plain OPEN writes to the file itself, as SBCL does, even if the stream is never closed
cat > "$t/plain.lisp" <<EOF2
(defparameter *s* (open "$t/plain.txt" :direction :output :if-exists :supersede))
(write-line "unclosed" *s*)
EOF2
"$D" "$t/plain.lisp" > /dev/null 2>&1
check "unclosed OPEN stream is written at exit" "unclosed" "$(cat "$t/plain.txt" 2>/dev/null)"
