;;; test.lisp — the test framework of `dessin --test`: deftest defines a test, is / is-equal /
;;; is-near / signals check one thing each; a failure names the file, the line and the form
;;; with both values. %run-tests runs every test and ends with "N passed, M failed".

(defvar *tests* nil "The tests defined so far, newest first: (name . function).")
(defvar *checks-passed* 0 "Checks that passed in this run.")
(defvar *checks-failed* 0 "Checks that failed in this run.")
(defvar *current-test* nil "The name of the test being run.")

(defun %register-test (name fn)
  "Add the test NAME, replacing an earlier test of that name."
  (let ((cell nil))
    (dolist (c *tests*) (when (eq (car c) name) (setq cell c)))
    (if cell (rplacd cell fn) (push (cons name fn) *tests*))
    name))

(defmacro deftest (name lambda-list &body body)
  "Define the test NAME: BODY runs its checks when the tests run."
  `(%register-test ',name (lambda ,lambda-list ,@body)))

(defvar *fail-line-width* 100
  "A failed check's first line, FAIL file:line: test: form, is printed on one line when it is
at most this long; a longer form is laid out by the pretty printer under it.")

(defun %fail (location form fmt &rest args)
  (setq *checks-failed* (+ *checks-failed* 1))
  (let* ((head (format nil "FAIL ~a: ~a: " (or location "?") *current-test*))
         (flat (write-to-string form :pretty nil)))
    (if (<= (+ (length head) (length flat)) *fail-line-width*)
        (format t "~a~a" head flat)
        (format t "~a~s" head form)))
  (format t "~%     ")
  (apply #'format t fmt args)
  (terpri)
  nil)

(defun %pass ()
  (setq *checks-passed* (+ *checks-passed* 1))
  t)

(defun %check (location form thunk test describe)
  "Run THUNK; pass when (funcall TEST value) is true, else fail with DESCRIBE's text."
  (multiple-value-bind (value err)
      (handler-case (values (funcall thunk) nil)
        (error (c) (values nil c)))
    (cond (err (%fail location form "signalled an error: ~a" err))
          ((funcall test value) (%pass))
          (t (funcall describe value)))))

(defmacro is (form)
  "Check that FORM is true."
  (let ((loc (%form-location form)))
    `(%check ,loc ',form (lambda () ,form) (lambda (v) v)
             (lambda (v) (%fail ,loc ',form "expected true, got ~s" v)))))

(defmacro is-equal (expected form)
  "Check that FORM's value is EQUAL to EXPECTED's."
  (let ((loc (%form-location form)) (e (gensym)))
    `(let ((,e ,expected))
       (%check ,loc ',form (lambda () ,form) (lambda (v) (equal v ,e))
               (lambda (v) (%fail ,loc ',form "expected ~s, got ~s" ,e v))))))

(defmacro is-near (expected form &optional (tolerance 1.0d-6))
  "Check that FORM's value is a number within TOLERANCE (default 1e-6) of EXPECTED's."
  (let ((loc (%form-location form)) (e (gensym)) (tol (gensym)))
    `(let ((,e ,expected) (,tol ,tolerance))
       (%check ,loc ',form (lambda () ,form)
               (lambda (v) (and (numberp v) (<= (abs (- v ,e)) ,tol)))
               (lambda (v) (%fail ,loc ',form "expected ~s (within ~s), got ~s" ,e ,tol v))))))

(defmacro signals (type form)
  "Check that evaluating FORM signals a condition of TYPE."
  (let ((loc (%form-location form)))
    `(handler-case (progn ,form (%fail ,loc ',form "expected a ~s to be signalled, none was" ',type))
       (,type () (%pass))
       (condition (c) (%fail ,loc ',form "expected a ~s, got ~s: ~a" ',type (type-of c) c)))))

(defun %run-tests ()
  "Run every defined test in order, print each failure and the totals; true if all passed."
  (setq *checks-passed* 0 *checks-failed* 0)
  (dolist (test (reverse *tests*))
    (let ((*current-test* (car test))
          (before *checks-failed*))
      (handler-case (funcall (cdr test))
        (error (c)
          (setq *checks-failed* (+ *checks-failed* 1))
          (format t "FAIL ~a: signalled an error outside a check: ~a~%" (car test) c)))
      (when (= before *checks-failed*)
        (format t "PASS ~a~%" (car test)))))
  (format t "~d passed, ~d failed~%" *checks-passed* *checks-failed*)
  (= *checks-failed* 0))
