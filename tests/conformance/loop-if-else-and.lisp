(print (loop for i from 1 to 6
             if (evenp i) collect i into e and sum i into es
             else collect i into o
             finally (return (list e es o))))
(print (loop for x in '(a 1 b 2) if (symbolp x) collect x into s else sum x into n finally (return (list s n))))
