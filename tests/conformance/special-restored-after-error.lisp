(defvar *e* 'before) (handler-case (let ((*e* 'during)) (error "x")) (error () nil)) (print *e*)
