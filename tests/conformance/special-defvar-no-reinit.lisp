(defvar *b* 1) (defvar *b* 2) (print *b*) (defparameter *c* 1) (defparameter *c* 2) (print *c*)
