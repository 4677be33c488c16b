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

# ---- an atomic replace keeps every promise of the file it replaces ----
# the replaced file's mode: a 600 file stays 600 (WITH-OPEN-FILE and a kernel writer)
printf 'secret\n' > "$t/private.txt"; chmod 600 "$t/private.txt"
printf 'secret\n' > "$t/private.off"; chmod 640 "$t/private.off"
cat > "$t/modes.lisp" <<EOF
(with-open-file (s "$t/private.txt" :direction :output :if-exists :supersede) (write-line "new" s))
(write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center '(0 0 1)))) "$t/private.off")
EOF
"$D" "$t/modes.lisp" > /dev/null 2>&1
check "with-open-file keeps a 600 file's mode" "-rw-------" "$(ls -l "$t/private.txt" | cut -c 1-10)"
check "with-open-file wrote the new contents" "new" "$(cat "$t/private.txt")"
check "write-off keeps a 640 file's mode" "-rw-r-----" "$(ls -l "$t/private.off" | cut -c 1-10)"
check "write-off wrote an OFF file" "OFF" "$(head -n 1 "$t/private.off")"

# the owner, where allowed (root may give a file back to its owner)
if [ "$(id -u)" = 0 ]; then
    printf 'theirs\n' > "$t/owned.txt"; chown 65534:65534 "$t/owned.txt"
    printf '(with-open-file (s "%s/owned.txt" :direction :output :if-exists :supersede) (write-line "new" s))\n' "$t" > "$t/own.lisp"
    "$D" "$t/own.lisp" > /dev/null 2>&1
    check "the replaced file's owner is kept" "65534:65534 new" "$(stat -c %u:%g "$t/owned.txt") $(cat "$t/owned.txt")"
else
    echo "SKIP the replaced file's owner (needs root to give a file to another user)"
fi

# a symbolic link is written through: the link stays, its target takes the new contents
mkdir -p "$t/real"
printf 'old\n' > "$t/real/target.txt"; chmod 600 "$t/real/target.txt"
ln -s real/target.txt "$t/link.txt"
ln -s "$t/real/target.off" "$t/link.off"
cat > "$t/links.lisp" <<EOF
(with-open-file (s "$t/link.txt" :direction :output :if-exists :supersede) (write-line "through" s))
(write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center '(0 0 1)))) "$t/link.off")
EOF
"$D" "$t/links.lisp" > /dev/null 2>&1
check "with-open-file leaves the link a link" "real/target.txt" "$(readlink "$t/link.txt")"
check "with-open-file writes the link's target" "through -rw-------" "$(cat "$t/real/target.txt") $(ls -l "$t/real/target.txt" | cut -c 1-10)"
check "write-off leaves a link to a new file a link" "$t/real/target.off" "$(readlink "$t/link.off")"
check "write-off writes the link's target" "OFF" "$(head -n 1 "$t/real/target.off" 2>/dev/null)"
check "no temporary beside the link or the target" "" "$(ls "$t" "$t/real" | grep '[.]tmp')"

# the data reaches the disk before the rename: fsync of the file, rename, fsync of the folder
if command -v strace > /dev/null 2>&1; then
    printf '(with-open-file (s "%s/synced.txt" :direction :output :if-exists :supersede) (write-line "x" s))\n(write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center (list 0 0 1)))) "%s/synced.off")\n' "$t" "$t" > "$t/sync.lisp"
    strace -f -e trace=fsync,rename -o "$t/strace.log" "$D" "$t/sync.lisp" > /dev/null 2>&1
    calls=$(sed -n 's/^[0-9]* *\(fsync\|rename\)(.*/\1/p' "$t/strace.log" | tr '\n' ' ')
    check "fsync file, rename, fsync folder (twice)" "fsync rename fsync fsync rename fsync " "$calls"
else
    echo "SKIP fsync before the rename (strace is not installed)"
fi

# a write error is an error for every way of writing, naming the real cause
# (through a link of our own: a writer that replaced its target would replace the link, never
# the system's /dev/full)
ln -s /dev/full "$t/full"
cat > "$t/full.lisp" <<'EOF'
(defun try (name thunk)
  (format t "~a: ~a~%" name (handler-case (progn (funcall thunk) "no error")
                              (file-error (e) (if (search "No space left on device" (princ-to-string e))
                                                  "file-error, no space" (princ-to-string e)))
                              (error (e) (format nil "other error ~a" e)))))
(try "open+close" (lambda () (let ((s (open "FULL" :direction :output :if-exists :supersede)))
                               (write-line "data" s) (close s))))
(try "append" (lambda () (let ((s (open "FULL" :direction :output :if-exists :append)))
                           (write-line "data" s) (close s))))
(try "big write" (lambda () (let ((s (open "FULL" :direction :output :if-exists :append)))
                              (write-string (make-string 100000 :initial-element #\x) s))))
(try "with-open-file" (lambda () (with-open-file (s "FULL" :direction :output :if-exists :supersede)
                                   (write-line "data" s))))
(try "write-off" (lambda () (write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center '(0 0 1))))
                                       "FULL")))
EOF
check "a full disk is an error for each way of writing" "open+close: file-error, no space
append: file-error, no space
big write: file-error, no space
with-open-file: file-error, no space
write-off: file-error, no space" "$(sed "s|FULL|$t/full|" "$t/full.lisp" > "$t/full2.lisp"; "$D" "$t/full2.lisp" 2>&1)"
check "the link to /dev/full is still a link to it" "/dev/full c" "$(readlink "$t/full") $(ls -lL "$t/full" | cut -c 1)"

# a file cut by a size limit (RLIMIT_FSIZE, SIGXFSZ ignored): an error, and WITH-OPEN-FILE
# leaves the old file whole and no temporary
printf 'old\n' > "$t/limited.txt"
cat > "$t/limit.lisp" <<EOF
(print (handler-case (let ((s (open "$t/cut.txt" :direction :output :if-exists :supersede)))
                       (dotimes (i 2000) (write-line "0123456789012345678901234567890123456789" s))
                       (close s) "no error")
         (file-error (e) (if (search "File too large" (princ-to-string e)) "file too large" (princ-to-string e)))))
(print (handler-case (with-open-file (s "$t/limited.txt" :direction :output :if-exists :supersede)
                       (dotimes (i 2000) (write-line "0123456789012345678901234567890123456789" s)) "no error")
         (file-error (e) (if (search "File too large" (princ-to-string e)) "file too large" (princ-to-string e)))))
EOF
out=$( (trap '' XFSZ; ulimit -f 64; exec "$D" "$t/limit.lisp") 2>&1 | tr -d '\n')
check "a size limit is an error naming it (open, with-open-file)" '"file too large" "file too large" ' "$out"
check "the limited file keeps its old contents" "old" "$(cat "$t/limited.txt")"
check "the limited write leaves no temporary" "" "$(ls "$t" | grep 'limited.txt.tmp')"

# SIGINT and SIGTERM during a write remove the temporary (and leave the old file)
for sig in INT TERM; do
    printf 'old\n' > "$t/big-$sig.txt"
    printf '(with-open-file (s "%s/big-%s.txt" :direction :output :if-exists :supersede)\n  (loop (write-line "a line of text that keeps the file growing" s)))\n' "$t" "$sig" > "$t/forever-$sig.lisp"
    # in the foreground (an asynchronous command would ignore SIGINT); timeout sends the signal
    timeout -s $sig 1 "$D" "$t/forever-$sig.lisp" > /dev/null 2>&1
    check "SIG$sig in with-open-file removes the temporary" "" "$(ls "$t" | grep "big-$sig.txt.tmp")"
    check "SIG$sig in with-open-file keeps the old file" "old" "$(cat "$t/big-$sig.txt")"
done
printf '(defparameter *s* (subdivide (skin (list (regular-plate 6 1.0) (regular-plate 6 1.0 :center (list 0 0 1)))) 5))\n(print (length (solid-faces *s*)))\n(finish-output)\n(loop (write-obj *s* "%s/big.obj"))\n' "$t" > "$t/objs.lisp"
timeout -s TERM 2 "$D" "$t/objs.lisp" > "$t/objs.out" 2>&1
check "SIGTERM in write-obj removes the temporary" "" "$(ls "$t" | grep 'big.obj.tmp')"
check "SIGTERM in write-obj leaves the last whole OBJ file" "$(tr -d ' \n' < "$t/objs.out")" "$(grep -c '^f ' "$t/big.obj")"

# a directory is neither loaded nor written over
mkdir -p "$t/adir"
cat > "$t/dirs.lisp" <<EOF
(print (handler-case (load "$t/adir") (file-error (e) (princ-to-string e))))
(print (handler-case (with-open-file (s "$t/adir" :direction :output :if-exists :supersede) (print 1 s))
         (file-error (e) (princ-to-string e))))
(print (handler-case (with-open-file (s "$t/adir/" :direction :output) (print 1 s))
         (file-error (e) (princ-to-string e))))
(print (handler-case (with-open-file (s "$t/nodir/" :direction :output) (print 1 s))
         (file-error (e) (princ-to-string e))))
(print (handler-case (write-off (skin (list (regular-plate 4 1.0) (regular-plate 4 1.0 :center '(0 0 1)))) "$t/adir/")
         (file-error (e) (princ-to-string e))))
EOF
check "load and writes refuse a directory by name" "\"LOAD: cannot load $t/adir: Is a directory\"
\"OPEN: cannot write $t/adir: Is a directory\"
\"OPEN: cannot write $t/adir/: the name ends in / (a folder's name, not a file's)\"
\"OPEN: cannot write $t/nodir/: the name ends in / (a folder's name, not a file's)\"
\"WRITE-OFF: cannot write $t/adir/: the name ends in / (a folder's name, not a file's)\"" "$("$D" "$t/dirs.lisp" 2>&1 | sed -e '/^$/d' -e 's/ *$//')"
check "the directory is still a directory, empty" "" "$(ls -A "$t/adir")"
