(format t "~s ~s ~s ~s~%" "a\"b" #\x 'sym 1.5)
(format t "~s~%" '(1 "a" #\b (c . d)))
(format t "[~8s]~%" "ab")
(format t "[~8@s]~%" "ab")
