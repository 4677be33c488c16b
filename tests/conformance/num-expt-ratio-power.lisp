(print (expt 4 0.5))
(print (expt 8.0 1/3))
(print (expt 2.0 0.5))
(print (expt 1/4 0.5))
