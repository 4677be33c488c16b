;;; The body's connection faces come from the kernel's FACES-BETWEEN-RINGS (a strip of a
;;; skinned part between two of its rings), not from matching coordinates.  The old way is
;;; kept here, as the check: it picks the faces all of whose vertices are, to 1e-6, points
;;; of the plates spanning the strip.  Both give the same faces, names, vertices and volume,
;;; for the chest and the pelvis of the average man, the woman and a heavy man.

(require "body")

(defun same-point-p (a b)
  (< (+ (abs (- (first a) (first b))) (abs (- (second a) (second b))) (abs (- (third a) (third b))))
     1d-6))

(defun faces-among (solid points)
  "Indices of SOLID's faces all of whose vertices are among POINTS (to 1e-6)."
  (let ((inside (map 'vector (lambda (v) (some (lambda (p) (same-point-p v p)) points))
                     (solid-vertices solid)))
        (result nil) (i 0))
    (dolist (f (solid-faces solid) (nreverse result))
      (when (every (lambda (k) (aref inside k)) f) (push i result))
      (incf i))))

(defun merge-by-points (solid plates indices name)
  "SOLID with the faces spanned by the points INDICES of PLATES merged into the face NAME."
  (let ((points (loop for p in plates append (mapcar (lambda (k) (nth k (plate-points p))) indices))))
    (connection solid (faces-among solid points) :name name)))

(defun chest-by-points ()
  (let* ((plates (chest-plates))
         (chest (skin plates :name "chest")))
    (setq chest (merge-by-points chest (subseq plates 3 6) '(2 3 4) "neck"))
    (merge-by-points chest (subseq plates 2 7) '(0 6) "abdomen")))

(defun pelvis-by-points ()
  (let* ((plates (pelvis-plates))
         (pelvis (skin plates :name "pelvis")))
    (setq pelvis (rename-face pelvis "start" "left-side"))
    (setq pelvis (rename-face pelvis "end" "right-side"))
    (setq pelvis (merge-by-points pelvis plates '(0 5) "start"))
    (setq pelvis (merge-by-points pelvis (subseq plates 0 3) '(2 3) "left-leg"))
    (merge-by-points pelvis (subseq plates 4 7) '(2 3) "right-leg")))

(defmacro with-figure ((&rest args) &body body)
  "BODY evaluated as MAKE-BODY would build the figure of ARGS, for its trunk."
  `(let* ((*body-scale* (/ (or (getf ',args :height) (body-sex-entry (getf ',args :sex :male) :stature))
                           175.6))
          (*body-morph* (body-morph-for (getf ',args :sex :male)
                                        (or (getf ',args :height)
                                            (body-sex-entry (getf ',args :sex :male) :stature))
                                        (getf ',args :mass)))
          (*body-part* :trunk))
     ,@body))

(defun same-solid (a b)
  (list (equal (solid-faces a) (solid-faces b))
        (equal (solid-face-names a) (solid-face-names b))
        (equal (solid-vertices a) (solid-vertices b))
        (= (solid-volume a) (solid-volume b))))

(deftest the-kernel-selection-makes-the-same-chest-and-pelvis ()
  (dolist (pair (list (list "man" (lambda (f) (with-figure () (funcall f))))
                      (list "woman" (lambda (f) (with-figure (:sex :female) (funcall f))))
                      (list "heavy man" (lambda (f) (with-figure (:mass 110) (funcall f))))))
    (let ((in (second pair)))
      (is-equal (list (first pair) "chest" '(t t t t))
                (list (first pair) "chest" (same-solid (funcall in #'make-chest)
                                                       (funcall in #'chest-by-points))))
      (is-equal (list (first pair) "pelvis" '(t t t t))
                (list (first pair) "pelvis" (same-solid (funcall in #'make-pelvis)
                                                        (funcall in #'pelvis-by-points)))))))

(deftest the-strips-are-the-connection-faces ()
  ;; the chest's neck strip is 2 gaps by 2 quads, merged into an octagon; its abdomen strip
  ;; 4 gaps by 1 quad, merged into a 10-gon (CONNECTION puts each new face last)
  (let ((chest (skin (chest-plates) :name "chest")))
    (is-equal '(23 24 30 31) (faces-between-rings chest "chest" 3 5 :from 2 :to 4))
    (is-equal 4 (length (faces-between-rings chest "chest" 2 6 :from -1 :to 0)))
    (is-equal (length (solid-faces chest)) (length (faces-between-rings chest "chest" 0 8))))
  (let* ((faces (solid-faces (make-chest)))
         (n (length faces)))
    (is-equal 8 (length (nth (- n 2) faces)))
    (is-equal 10 (length (nth (- n 1) faces)))))

(deftest faces-between-rings-refuses-bad-arguments ()
  (let ((tube (skin (list (regular-plate 6 1) (regular-plate 6 1 :center '(0 0 1))) :name "tube")))
    (is-equal '(0 1) (faces-between-rings tube "tube" 0 1 :from 0 :to 2))
    (is-equal '(0 1 2 3 4 5 6 7) (faces-between-rings tube "tube" 0 1 :from 0 :to 5))
    (is-equal '(0 1 2 3 4 5 6 7) (faces-between-rings tube "tube" 0 1))
    (dolist (args '(("tube" 0 2) ("tube" 1 0) ("arm" 0 1) ("tube" -1 1) ("tube" 0 1 :from 0)
                    ("tube" 0 1 :from 0 :to 9) ("tube" 0 1 :from "a" :to 1) ("tube" 0 1 :side 2)))
      (let ((message (handler-case (progn (apply #'faces-between-rings tube args) nil)
                       (error (e) (format nil "~a" e)))))
        (is-equal (list args t) (list args (and message (search "FACES-BETWEEN-RINGS" message) t)))))))
