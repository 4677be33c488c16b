;; lambda lists: &optional, &key and &rest parts break before the keyword
(print '(defun a-function-with-many-parameters (first second &optional (third 3) (fourth 4 fourth-p) &rest others) (list first second third fourth others)))
(print '(defun key-function (&key (alpha 1) (beta 2) ((:gamma-keyword gamma) 3 gamma-supplied-p) delta) (list alpha beta gamma delta)))
(print '(defmacro my-macro ((var list &optional result) &body body &aux (x 1)) (list var list result body x)))
(print '(lambda (&optional (a (list 100000000 200000000 300000000 400000000 500000000 600000000))) a))
(print '(destructuring-bind (a (b c) &key d) (list 1 (list 2 3) :d 4) (list a b c d)))
