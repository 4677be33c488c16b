(print (handler-case (no-such-function-here 1) (undefined-function () 'undefined)))
