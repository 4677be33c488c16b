(print (tagbody 1 2)) (print (tagbody a (go b) b))
