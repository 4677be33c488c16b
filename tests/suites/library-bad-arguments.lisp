;;; The sequence, hash-table and file functions, called with every combination of odd
;;; arguments, return a value or signal a Lisp error naming the function; none may crash or
;;; hang. Wrong types are type-errors, wrong counts program-errors.

(defparameter *library-functions*
  ;; (name minimum-argument-count)
  '((member 2) (member-if 2) (assoc 2) (assoc-if 2) (rassoc 2) (find 2) (find-if 2)
    (find-if-not 2) (position 2) (position-if 2) (count 2) (count-if 2) (remove 2)
    (remove-if 2) (remove-if-not 2) (delete 2) (delete-if 2) (substitute 3)
    (remove-duplicates 1) (delete-duplicates 1) (reduce 2) (sort 2) (stable-sort 2)
    (subseq 2) (copy-seq 1) (fill 2) (replace 2) (search 2) (mismatch 2) (every 2) (some 2)
    (notany 2) (notevery 2) (getf 2) (union 2) (intersection 2) (set-difference 2)
    (set-exclusive-or 2) (subsetp 2) (adjoin 2) (acons 3) (pairlis 2) (make-list 1)
    (subst 3) (sublis 2) (tree-equal 2) (nbutlast 1) (mapcon 2) (make-sequence 2)
    (list-length 1) (ldiff 2) (revappend 2) (copy-alist 1)
    (make-hash-table 0) (gethash 2) (remhash 2) (maphash 2) (clrhash 1)
    (hash-table-count 1) (hash-table-test 1) (open 1) (close 1) (probe-file 1)
    (make-string-input-stream 1) (array-dimensions 1) (array-dimension 2) (array-rank 1)
    (array-total-size 1) (intern 1) (char-not-lessp 1) (char-not-greaterp 1)))

(defparameter *odd-values*
  (list nil 5 -1 1.5 #\a "abc" #(1 2) '(1 2 . 3) 'sym :key '((a . 1) b) #'car #'< 1/2))

(defun outcome (thunk)
  ;; :value, or the condition type that ended the call
  (handler-case (progn (funcall thunk) :value)
    (type-error () 'type-error)
    (program-error () 'program-error)
    (error () 'error)))

(deftest library-functions-are-documented ()
  (dolist (entry *library-functions*)
    (is (fboundp (first entry)))
    (is (stringp (documentation (first entry) 'function)))))

(deftest too-few-arguments-are-program-errors ()
  (dolist (entry *library-functions*)
    (when (> (second entry) 0)
      (is-equal 'program-error
                (outcome (lambda () (apply (first entry)
                                           (make-list (1- (second entry))))))))))

(deftest odd-arguments-never-crash ()
  ;; every function with every pair (and triple, for three-argument ones) of odd values
  (let ((calls 0))
    (dolist (entry *library-functions*)
      (let ((name (first entry)) (n (max 1 (second entry))))
        (dolist (a *odd-values*)
          (dolist (b *odd-values*)
            (if (< n 3)
                (progn (outcome (lambda () (funcall name a b))) (incf calls))
                (dolist (c (list nil 5 "abc" '(1 2)))
                  (outcome (lambda () (funcall name a b c)))
                  (incf calls)))))))
    (is (> calls 10000))))

(deftest wrong-types-name-the-function ()
  (dolist (call '((remove 1 5) (find 1 sym) (position 1 #\a) (reduce + 7) (sort 5 <)
                  (subseq "abc" 2 1) (member 1 5) (gethash 1 (1 2)) (maphash list x)
                  (union 5 (1)) (copy-seq 9) (every evenp 5)))
    (let ((msg (handler-case (progn (apply (first call)
                                           (mapcar (lambda (x) (if (member x '(+ < list evenp))
                                                                   (symbol-function x) x))
                                                   (rest call)))
                                    nil)
                 (error (e) (format nil "~a" e)))))
      (is (stringp msg))
      (is (and msg (search (symbol-name (first call)) msg))))))

(deftest bad-keywords-are-program-errors ()
  (is-equal 'program-error (outcome (lambda () (remove 1 '(1) :bogus 2))))
  (is-equal 'program-error (outcome (lambda () (sort (list 1) #'< :test #'eq))))
  (is-equal 'program-error (outcome (lambda () (make-hash-table :weak t))))
  (is-equal 'program-error (outcome (lambda () (find 1 '(1) :key))))
  (is-equal 'program-error (outcome (lambda () (member 1 '(1) :test #'eq :test-not #'eq)))))

(deftest sorting-with-a-failing-predicate-keeps-the-elements ()
  ;; the predicate signals midway: every element is still in the list or vector
  (let* ((v (vector 5 3 9 1 7 2 8))
         (n 0))
    (outcome (lambda () (sort v (lambda (a b) (when (> (incf n) 5) (error "stop")) (< a b)))))
    (is-equal '(1 2 3 5 7 8 9) (sort (copy-seq (coerce v 'list)) #'<))))

(deftest readers-refuse-what-is-not-an-input-stream ()
  ;; (NIL would mean *standard-input*, so it is left out here)
  (dolist (f '(read-line read-char read peek-char))
    (dolist (x (list 5 "abc" 'sym #(1 2)))
      (is-equal 'type-error (outcome (lambda () (if (eq f 'peek-char)
                                                     (funcall f nil x)
                                                     (funcall f x))))))))

(deftest loop-bad-syntax-is-a-program-error ()
  (dolist (form '((loop for) (loop for x frob 3) (loop collect) (loop bogus 1)
                  (loop with) (loop repeat) (loop for x in '(1) collect x into)))
    (is-equal 'program-error (outcome (lambda () (eval form))))))
