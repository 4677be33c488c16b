(setf (get 'planet 'moons) 1) (setf (get 'planet 'rings) nil) (print (symbol-plist 'planet))
