(setf (get 'thing 'color) 'red) (print (get 'thing 'color)) (print (get 'thing 'size 'none))
