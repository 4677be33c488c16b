(defvar *dv* 1 "A documented variable.") (print (documentation '*dv* 'variable)) (defparameter *dp* 2 "Another.") (print (documentation '*dp* 'variable))
