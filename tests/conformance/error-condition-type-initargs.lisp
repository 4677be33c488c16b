(print (handler-case (error 'type-error :datum 5 :expected-type 'string) (type-error (c) (list (type-error-datum c) (type-error-expected-type c)))))
