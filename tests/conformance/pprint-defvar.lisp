;; DEFVAR, DEFPARAMETER, DEFCONSTANT
(print '(defvar *x* 1))
(print '(defparameter *table-of-values* (list 100000000 200000000 300000000 400000000 500000000) "doc"))
(print '(defconstant +c+ 3))
(print '(defvar *a-rather-long-variable-name* (make-hash-table :test 'equal) "a docstring that is long"))
