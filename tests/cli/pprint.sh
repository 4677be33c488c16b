#!/bin/sh
# The REPL and -e print their results as prin1 does under *print-pretty*: long lists broken
# and indented as SBCL prints them. Usage: sh tests/cli/pprint.sh DESSIN
D=${1:-./dessin}

check() {   # name, expected, actual
    if [ "$2" = "$3" ]; then echo "PASS $1"
    else printf 'FAIL %s: expected [%s], got [%s]\n' "$1" "$2" "$3"; fi
}

out=$("$D" -e "(loop for i below 40 collect i)")
check "-e prints a long list broken at the margin" "(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28
 29 30 31 32 33 34 35 36 37 38 39)" "$out"

out=$("$D" -e "'(if a b)")
check "-e prints IF on lines of its own" "(IF A
    B)" "$out"

out=$("$D" -e "(let ((*print-pretty* nil)) (print (loop for i below 30 collect i)) nil)")
check "-e under *print-pretty* nil prints flat" "
(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29) 
NIL" "$out"

out=$(printf "(values (loop for i below 30 collect i) '(let ((a 1)) a))\n" | "$D")
check "REPL prints each value pretty from column 0" "(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28
 29)
(LET ((A 1))
  A)" "$out"

out=$(printf "(princ \"abc\")\n'(a b c d e f g h i j k l m n o p q r s t u v w x y z a b c d e f g h i j k l m n)\n" | "$D")
check "REPL starts a result on a fresh line, an 81-column list breaks" "abc
\"abc\"
(A B C D E F G H I J K L M N O P Q R S T U V W X Y Z A B C D E F G H I J K L M
 N)" "$out"
