;;; Condition reports given odd arguments: a circular list of format arguments is an error
;;; naming the function, never a crash; arguments made circular after the condition was made
;;; keep the message they gave then; a :report of the type wins over the format control.

(defun circular (&rest items)
  (let ((l (copy-list items)))
    (setf (cdr (last l)) l)
    l))

(defun message-of (thunk)
  (handler-case (progn (funcall thunk) nil)
    (error (e) (format nil "~a" e))))

(deftest circular-format-arguments-are-an-error-naming-the-function ()
  (let ((m (message-of (lambda ()
                         (make-condition 'simple-error :format-control "~a"
                                                       :format-arguments (circular 1 2))))))
    (is (stringp m))
    (is (search "MAKE-CONDITION" m))
    (is (search ":format-arguments" m)))
  (let ((m (message-of (lambda () (error 'simple-error :format-control "~a ~a"
                                                        :format-arguments (circular 'a))))))
    (is (search "ERROR: the :format-arguments are a circular list" m)))
  (signals error (make-condition 'simple-warning :format-control "~a"
                                                 :format-arguments (circular 1)))
  ;; and the interpreter goes on
  (is-equal "1 2" (princ-to-string (make-condition 'simple-error :format-control "~a ~a"
                                                                 :format-arguments (list 1 2)))))

(deftest arguments-made-circular-later-keep-their-message ()
  (let* ((args (list 1 (list 2 3)))
         (c (make-condition 'simple-error :format-control "~a and ~a" :format-arguments args)))
    (setf (cdr (last args)) args)
    (is-equal "1 and (2 3)" (princ-to-string c))
    (is-equal "at a column: 1 and (2 3)" (format nil "at a column: ~a" c))
    (is-equal "1 and (2 3)" (condition-message c))))

(define-condition reported-error (simple-error) ()
  (:report (lambda (c s) (format s "reported with ~s" (simple-condition-format-arguments c)))))

(deftest a-report-wins-over-the-format-control ()
  (let ((c (make-condition 'reported-error :format-control "raw ~a" :format-arguments '(7))))
    (is-equal "reported with (7)" (princ-to-string c))
    (is-equal "x reported with (7)" (format nil "x ~a" c))
    (is-equal "reported with (7)" (handler-case (error c) (simple-error (e) (princ-to-string e))))))
