#!/bin/sh
# The live viewer's command line: --port N (and its errors), the viewer's address on stderr
# once, --watch without a file. No browser needed. Usage: sh tests/cli/view_cli.sh DESSIN
D=${1:-./dessin}
case $D in /*) ;; *) D=$(pwd)/$D ;; esac
t=${TMPDIR:-/tmp}/dessin-view-cli.$$
mkdir -p "$t"
trap 'rm -rf "$t"' EXIT INT TERM

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

"$D" --port > "$t/out" 2> "$t/err"; rc=$?
check "--port without a number: exit 2" 2 $rc
check "--port without a number: the message" "dessin: --port needs a port number from 1 to 65535" "$(cat "$t/err")"
"$D" --port 99999 -e '1' > "$t/out" 2> "$t/err"; rc=$?
check "--port out of range: exit 2" 2 $rc
"$D" --port 12ab -e '1' > "$t/out" 2> "$t/err"; rc=$?
check "--port not a number: exit 2" 2 $rc
"$D" --watch > "$t/out" 2> "$t/err"; rc=$?
check "--watch without a FILE: exit 2" 2 $rc
check "--watch without a FILE: the message" "dessin: --watch needs a FILE" "$(cat "$t/err")"

# --port N before -e, a script or --watch; the address printed once, with a 32-digit token
port=$((20000 + $$ % 20000))
printf '(defparameter *s* (skin (list (regular-plate 4 1) (translate (regular-plate 4 1) 0 0 1))))\n(show *s*)\n(show *s* :level 1)\n(print (eq (show *s*) *s*))\n' > "$t/s.lisp"
"$D" --port $port "$t/s.lisp" > "$t/out" 2> "$t/err"; rc=$?
check "a script that shows: exit 0" 0 $rc
check "show returns its solid" "
T " "$(cat "$t/out")"
n=$(grep -c '^viewer: ' "$t/err")
check "the address is printed once for three shows" 1 "$n"
if grep -Eq "^viewer: http://127\.0\.0\.1:$port/\?token=[0-9a-f]{32}\$" "$t/err"; then
    echo "PASS the address names --port's port and a 32-digit token"
else
    echo "FAIL the address: got [$(cat "$t/err")]"
fi
DESSIN_PORT=$((port + 1)) "$D" "$t/s.lisp" > "$t/out" 2> "$t/err"
if grep -Eq "^viewer: http://127\.0\.0\.1:$((port + 1))/\?token=" "$t/err"; then
    echo "PASS \$DESSIN_PORT chooses the port"
else
    echo "FAIL \$DESSIN_PORT: got [$(cat "$t/err")]"
fi
# two runs get different tokens
a=$("$D" --port $port "$t/s.lisp" 2>&1 >/dev/null | sed 's/.*token=//')
b=$("$D" --port $port "$t/s.lisp" 2>&1 >/dev/null | sed 's/.*token=//')
if [ -n "$a" ] && [ "$a" != "$b" ]; then echo "PASS every start makes a new token"; else echo "FAIL tokens [$a] [$b]"; fi
