(dotimes (i 3)
  (format t "~[zero~;~:[odd-false~;one-true~]~;two~]~%" i (= i 1)))
