(print (multiple-value-list (multiple-value-prog1 (values 1 2) (values 3 4) 'ignored)))
