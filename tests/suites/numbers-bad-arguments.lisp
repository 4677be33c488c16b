;;; The numeric functions and the reader's builtins, called with odd arguments, return a
;;; value or signal a Lisp error naming the function: wrong types are type-errors, wrong
;;; counts program-errors, impossible arithmetic arithmetic-errors. None may crash.

(defparameter *number-functions*
  ;; (name minimum-argument-count)
  '((+ 0) (- 1) (* 0) (/ 1) (1+ 1) (1- 1) (abs 1) (max 1) (min 1) (floor 1) (ceiling 1)
    (truncate 1) (round 1) (mod 2) (rem 2) (= 1) (/= 1) (< 1) (> 1) (<= 1) (>= 1)
    (zerop 1) (plusp 1) (minusp 1) (evenp 1) (oddp 1) (gcd 0) (lcm 0) (isqrt 1)
    (numerator 1) (denominator 1) (signum 1) (float 1) (sqrt 1) (exp 1) (log 1) (sin 1)
    (cos 1) (tan 1) (asin 1) (acos 1) (atan 1) (expt 2) (parse-integer 1)
    (read-from-string 1) (numberp 1) (integerp 1) (rationalp 1) (floatp 1) (realp 1)
    (sinh 1) (cosh 1) (tanh 1) (asinh 1) (acosh 1) (atanh 1) (logand 0) (logior 0) (logxor 0)
    (lognot 1) (ash 2) (integer-length 1) (logcount 1) (logbitp 2) (random 1)
    (make-random-state 0) (random-state-p 1)))

(defparameter *odd-values*
  (list nil 0 5 -1 0.0 -0.0 1.5 -2.5 1/2 -7/3 4611686018427387903 -4611686018427387904
        1d300 #\a "abc" "12" #(1 2) '(1 2) 'sym :key #'car))

(defun outcome (thunk)
  ;; :value, or the condition type that ended the call
  (handler-case (progn (funcall thunk) :value)
    (type-error () 'type-error)
    (program-error () 'program-error)
    (arithmetic-error () 'arithmetic-error)
    (reader-error () 'reader-error)
    (end-of-file () 'end-of-file)
    (parse-error () 'parse-error)
    (error () 'error)))

(deftest number-functions-are-documented ()
  (dolist (entry *number-functions*)
    (is (fboundp (first entry)))
    (is (stringp (documentation (first entry) 'function)))))

(deftest too-few-arguments-are-program-errors ()
  (dolist (entry *number-functions*)
    (when (> (second entry) 0)
      (is-equal 'program-error
                (outcome (lambda () (apply (first entry) (make-list (1- (second entry))))))))))

(deftest a-string-where-a-number-goes-is-a-type-error-naming-the-function ()
  (dolist (entry *number-functions*)
    (let ((name (first entry)))
      (unless (member name '(numberp integerp rationalp floatp realp random-state-p parse-integer
                             read-from-string))
        (let ((msg (handler-case (progn (apply name (make-list (max 1 (second entry))
                                                               :initial-element "x"))
                                        nil)
                     (type-error (e) (format nil "~a" e)))))
          (is (stringp msg))
          (is (and msg (search (symbol-name name) msg))))))))

(deftest odd-arguments-never-crash ()
  ;; every function with every pair of odd values: a value or one of the expected errors
  (let ((calls 0) (bad nil))
    (dolist (entry *number-functions*)
      (dolist (a *odd-values*)
        (dolist (b *odd-values*)
          (let ((r (outcome (lambda () (funcall (first entry) a b)))))
            (incf calls)
            (when (eq r 'error) (push (list (first entry) a b) bad))))))
    (is (> calls 20000))
    (is-equal nil bad)))

(deftest overflow-and-division-are-arithmetic-errors ()
  (is-equal 'arithmetic-error (outcome (lambda () (* 4611686018427387903 2))))
  (is-equal 'arithmetic-error (outcome (lambda () (expt 3 40))))
  (is-equal 'arithmetic-error (outcome (lambda () (/ 5 0))))
  (is-equal 'arithmetic-error (outcome (lambda () (floor 1e300 1e-300))))
  (is-equal 'arithmetic-error (outcome (lambda () (exp 1000.0))))
  (is-equal 'arithmetic-error (outcome (lambda () (sqrt -2.0)))))

(deftest bad-keywords-are-program-errors ()
  (is-equal 'program-error (outcome (lambda () (parse-integer "1" :base 10))))
  (is-equal 'program-error (outcome (lambda () (parse-integer "1" :start))))
  (is-equal 'program-error (outcome (lambda () (read-from-string "1" t nil :begin 0))))
  (is-equal 'type-error (outcome (lambda () (parse-integer "12" :radix 40))))
  (is-equal 'type-error (outcome (lambda () (parse-integer "12" :start 5))))
  (is-equal 'type-error (outcome (lambda () (read-from-string "12" t nil :end 9)))))
