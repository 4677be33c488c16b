(print (multiple-value-list (truncate 1e15)))
(print (multiple-value-list (floor 1.5e18)))
(print (multiple-value-list (round 123456789.5)))
(print (multiple-value-list (ceiling -1e10)))
