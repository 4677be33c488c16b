#!/bin/sh
# FORMAT's errors: each names the problem, exits 1 with the message on stderr; and random
# control strings end with status 0 or 1, never a crash or a hang. Usage: sh format_errors.sh DESSIN
DESSIN=${1:-./dessin}
tmp=${TMPDIR:-/tmp}/dessin-format.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT INT TERM

# expect_error NAME EXPR TEXT: EXPR fails with status 1 and TEXT in its message
expect_error() {
    "$DESSIN" -e "$2" > "$tmp/out" 2> "$tmp/err" < /dev/null
    rc=$?
    if [ $rc -eq 1 ] && grep -qF -- "$3" "$tmp/err"; then echo "PASS $1"
    else echo "FAIL $1: status $rc, stderr: $(head -c 200 "$tmp/err")"; fi
}

expect_error "format unsupported directive names it" '(format nil "~r" 5)' 'unsupported format directive ~R'
expect_error "format unsupported directive upper-cased" '(format nil "x ~<y~>")' 'unsupported format directive ~<'
expect_error "format missing argument" '(format nil "~a ~a" 1)' 'FORMAT: no more arguments'
expect_error "format unclosed iteration" '(format nil "~{~a" (list 1))' '~{ is never closed'
expect_error "format stray close" '(format nil "~a~]" 1)' '~] without a matching ~['
expect_error "format ~:[ needs two clauses" '(format nil "~:[a~;b~;c~]" t)' '~:[ needs exactly two clauses'
expect_error "format endless iteration refused" '(format nil "~{x~}" (list 1))' 'uses no arguments'
expect_error "format bad destination" '(format 5 "x")' 'FORMAT: argument DESTINATION'
expect_error "format bad control" '(format nil 5)' 'FORMAT: argument CONTROL-STRING'
expect_error "string-upcase bad argument" '(string-upcase 5)' 'STRING-UPCASE: argument STRING'
expect_error "char index out of range" '(char "abc" 3)' 'CHAR: index 3 is out of range'
expect_error "string= bad bounds" '(string= "abc" "abd" :end1 10)' 'STRING=: the bounding indices 0 and 10 are bad'
expect_error "coerce unknown type" '(coerce (list 1) (quote hash-table))' 'COERCE: argument RESULT-TYPE'

# random control strings over the directive alphabet, with a few arguments of each kind
bad=0
i=0
while [ $i -lt 80 ]; do
    ctl=$(awk -v seed=$i 'BEGIN {
        srand(seed); s = "~~~~~~aAsSdDfFeEgGcCpP%&|{}[];^*()?tT:@,,\047v#0123456789 xbo-+"
        n = int(rand() * 30) + 1
        for (k = 0; k < n; k++) printf "%s", substr(s, int(rand() * length(s)) + 1, 1)
    }')
    printf '(format t "%s" 1 2.5 (list 1 (list 2 3)) "s" #\\c nil 1/3 -7 t)\n' \
        "$(printf '%s' "$ctl" | sed 's/\\/\\\\/g; s/"/\\"/g')" > "$tmp/in.lisp"
    timeout 10 "$DESSIN" "$tmp/in.lisp" > /dev/null 2> "$tmp/err" < /dev/null
    rc=$?
    if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then
        bad=$((bad + 1))
        echo "seed $i: exit status $rc for $(cat "$tmp/in.lisp")"
        head -n 3 "$tmp/err"
    fi
    i=$((i + 1))
done
if [ $bad -eq 0 ]; then echo "PASS format survives 80 random control strings"
else echo "FAIL format: $bad of 80 random control strings crashed or hung"; fi
