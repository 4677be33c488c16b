(defvar *d* 0) (catch 'out (let ((*d* 1)) (throw 'out nil))) (print *d*)
