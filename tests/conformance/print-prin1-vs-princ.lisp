(prin1 (list "a b" #\c '|d e| :k))
(terpri)
(princ (list "a b" #\c '|d e| :k))
(terpri)
