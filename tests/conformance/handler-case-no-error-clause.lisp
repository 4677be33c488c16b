(print (handler-case (values 1 2) (error () 'err) (:no-error (a b) (list 'ok a b))))
(print (handler-case (error "x") (error () 'err) (:no-error (a) (list 'ok a))))
(print (multiple-value-list (handler-case (floor 7 2) (:no-error (&rest vals) (values-list (reverse vals))))))
