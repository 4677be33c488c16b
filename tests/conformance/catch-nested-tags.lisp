(print (catch 'a (catch 'b (throw 'a 'to-a)) 'after-b))
