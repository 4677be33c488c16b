(print (multiple-value-list (read-from-string "" nil :eof)))
(print (multiple-value-list (read-from-string "   ; only a comment" nil 'done)))
(print (handler-case (read-from-string "") (end-of-file () 'eof-error)))
