;; PROGN is linear: one form per line when it does not fit
(print '(progn (a) (b) (c)))
(print '(progn (first-form 1 2 3) (second-form 4 5 6) (third-form 7 8 9) (fourth-form 10 11 12)))
(print '(prog1 (first-form 1 2 3) (second-form 4 5 6) (third-form 7 8 9) (fourth-form 10 11 12)))
(print '(prog2 (first-form 1 2 3) (second-form 4 5 6) (third-form 7 8 9) (fourth-form 10 11 12)))
