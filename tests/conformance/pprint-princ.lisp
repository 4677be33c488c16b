;; princ lays out as prin1 does, without escapes
(terpri)
(princ (list "aaaaaaaaaaaaaaaaaaaa" "bbbbbbbbbbbbbbbbbbbbbbbb" "cccccccccccccccccccccccccc" "ddddddddddddddddd" #\e))
(terpri)
(prin1 (list "aaaaaaaaaaaaaaaaaaaa" "bbbbbbbbbbbbbbbbbbbbbbbb" "cccccccccccccccccccccccccc" "ddddddddddddddddd" #\e))
(terpri)
(princ (loop for i below 30 collect (format nil "s~d" i)))
