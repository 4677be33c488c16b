(print (integerp (get-internal-real-time))) (print (> internal-time-units-per-second 0))
