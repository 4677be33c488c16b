(let ((*standard-output* (make-string-output-stream))) (princ "captured") (setq *result* (get-output-stream-string *standard-output*))) (print *result*)
