(print (dotimes (i 10) (when (= i 4) (return (* i i)))))
