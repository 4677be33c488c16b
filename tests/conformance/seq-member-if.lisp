(print (member-if #'evenp '(1 3 4 5)))
(print (member-if-not #'oddp '(1 3 4 5)))
(print (member-if #'zerop '(1 2 3)))
(print (member-if #'plusp '((a . -1) (b . 2)) :key #'cdr))
