(let ((words '("apple" "Apple" "apricot" "ban" "banana" "")))
  (dolist (a words)
    (format t "~s:~{ ~a~}~%" a
            (mapcar (lambda (b) (list (string< a b) (string-lessp a b))) words))))
