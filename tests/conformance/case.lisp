(defun sound (a) (case a (dog 'woof) ((cat kitten) 'meow) (otherwise 'silence))) (print (mapcar #'sound '(dog cat kitten fish)))
