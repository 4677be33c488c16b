(let ((l (list 1 2))) (pushnew 1 l) (pushnew 3 l) (print l) (pushnew "a" l :test #'equal) (pushnew "a" l :test #'equal) (print l))
