(print (multiple-value-list (unwind-protect (values 1 2 3) (values 4 5))))
