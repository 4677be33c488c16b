;;; defstruct objects print as #S(...), slot per line when long, princ without quotes; equalp compares slots
(defstruct body-spec name (parts nil) (joints nil) (height 175.6))
(print (make-body-spec :name "a figure with a rather long name for its print" :parts '(head neck chest abdomen pelvis upper-arm forearm hand) :joints '(neck waist shoulder elbow wrist)))
(print (list (make-body-spec) (make-body-spec)))
(print (equalp (make-body-spec :name "A") (make-body-spec :name "a")))
(print (equal (make-body-spec) (make-body-spec)))
(let ((s (make-body-spec))) (print (eq s s)) (print (eql s (copy-body-spec s))))
(print (princ-to-string (make-body-spec :name "nm")))
