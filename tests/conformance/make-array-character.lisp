(print (make-array 2 :element-type 'character :initial-element #\q))
(print (make-array 3 :element-type 'character :initial-contents '(#\a #\b #\c)))
(terpri)
