(let ((x 'outer)) (let ((x 'inner)) (print x)) (print x))
