(print (block outer (block inner (return-from outer 'out)) 'not-here))
