;; format-1mb: a report of 1 MB and more built by format into a string stream: integers with
;; commas and padding, fixed and exponent floats, iteration over lists.
(defun report-line (s i)
  (format s "~6d ~:d ~8,3f ~10,2e ~{~a~^,~}|~a~%"
          i (* i 1001) (/ i 7.0) (* i 1.5e3) (list i (mod i 7) (mod i 11)) (if (evenp i) 'even 'odd)))
(let* ((text (with-output-to-string (s)
               (dotimes (i 20000) (report-line s i))))
       (sum 0))
  (dotimes (i (length text)) (setq sum (mod (+ (* sum 31) (char-code (char text i))) 1000003)))
  (format t "format-1mb ~d ~d~%" (length text) sum))
