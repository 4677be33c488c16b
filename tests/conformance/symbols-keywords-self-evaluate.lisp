(print :foo) (print (eq :foo (intern "FOO" "KEYWORD"))) (print (symbol-value :bar))
