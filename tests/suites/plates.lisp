;;; Plates (README "Modelling"): construction, readers, transforms, resampling, bad input.

(defun near-point (a b &optional (tol 1d-12))
  (every (lambda (x y) (<= (abs (- x y)) tol)) a b))

(deftest regular-plate-size-and-center ()
  (let ((p (regular-plate 6 1.0 :center '(1 2 3))))
    (is-equal 6 (plate-size p))
    (is-equal '(1.0 2.0 3.0) (plate-center p))
    (is (not (plate-control-p p)))))

(deftest regular-plate-normal-follows-the-given-normal ()
  (is-equal '(0.0 0.0 1.0) (plate-normal (regular-plate 5 2.0)))
  (is (near-point '(1.0 0.0 0.0) (plate-normal (regular-plate 7 1.0 :normal '(3 0 0))))))

(deftest regular-plate-points-lie-on-the-circle ()
  (let ((p (regular-plate 8 2.0 :center '(0 0 5))))
    (dolist (q (plate-points p))
      (is-near 2.0 (sqrt (+ (* (first q) (first q)) (* (second q) (second q)))) 1d-12)
      (is-near 5.0 (third q) 1d-12))))

(deftest regular-plate-first-point-on-x ()
  (is (near-point '(1.0 0.0 0.0) (first (plate-points (regular-plate 4 1.0))))))

(deftest ellipse-plate-radii ()
  (let ((pts (plate-points (regular-plate 4 2.0 :radius-y 1.0))))
    (is (near-point '(2.0 0.0 0.0) (first pts)))
    (is (near-point '(0.0 1.0 0.0) (second pts)))))

(deftest plate-from-points-centroid-is-the-mean ()
  (let ((p (plate '((0 0 0) (1 0 0) (1 1 0) (0 1 0)))))
    (is-equal 4 (plate-size p))
    (is-equal '(0.5 0.5 0.0) (plate-center p))
    (is-equal '(0.0 0.0 1.0) (plate-normal p))
    (is-equal '((0.0 0.0 0.0) (1.0 0.0 0.0) (1.0 1.0 0.0) (0.0 1.0 0.0)) (plate-points p))))

(deftest plate-center-and-control-given ()
  (let ((p (plate '((0 0 0) (2 0 0) (0 2 0)) :center '(0.5 0.5 0) :control t)))
    (is-equal '(0.5 0.5 0.0) (plate-center p))
    (is (plate-control-p p))))

(deftest plate-accepts-vectors ()
  (is-equal 3 (plate-size (plate (list #(0 0 0) #(1 0 0) #(0 1 0))))))

(deftest degenerate-plates-are-geometry-errors ()
  (signals geometry-error (plate '((0 0 0) (1 0 0))))
  (signals geometry-error (plate '((0 0 0) (1 0 0) (2 0 0))))
  (signals geometry-error (plate '((0 0 0) (0 0 0) (1 1 0))))
  (signals geometry-error (regular-plate 2 1.0))
  (signals geometry-error (regular-plate 6 0)))

(deftest non-numeric-points-are-type-errors ()
  (signals type-error (plate '((0 0 0) (1 a 0) (0 1 0))))
  (signals type-error (plate 5))
  (signals type-error (plate '((0 0) (1 0 0) (0 1 0))))
  (signals type-error (regular-plate 6.5 1.0))
  (signals type-error (plate-size 5)))

(deftest resample-grows-and-shrinks-back ()
  (let* ((p (regular-plate 6 1.0))
         (q (resample-plate p 8))
         (r (resample-plate q 6)))
    (is-equal 8 (plate-size q))
    (is-equal 6 (plate-size r))
    (is (every #'near-point (plate-points p) (plate-points r)))))

(deftest resample-puts-new-points-on-the-outline ()
  (let ((q (resample-plate (plate '((0 0 0) (4 0 0) (4 1 0) (0 1 0))) 6)))
    ;; the two long edges get the new points, at their midpoints
    (is (member '(2.0 0.0 0.0) (plate-points q) :test #'equal))
    (is (member '(2.0 1.0 0.0) (plate-points q) :test #'equal))))

(deftest translate-makes-a-new-plate ()
  (let* ((p (regular-plate 6 1.0))
         (q (translate p 1 2 3)))
    (is-equal '(1.0 2.0 3.0) (plate-center q))
    (is-equal '(0.0 0.0 0.0) (plate-center p))))

(deftest rotate-quarter-turn-about-z ()
  (let ((q (rotate (regular-plate 4 1.0) :z 90 :center '(0 0 0))))
    (is (near-point '(0.0 1.0 0.0) (first (plate-points q))))))

(deftest rotate-about-a-direction ()
  (let ((q (rotate (regular-plate 4 1.0) '(0 0 2) 180 :center '(0 0 0))))
    (is (near-point '(-1.0 0.0 0.0) (first (plate-points q))))))

(deftest scale-about-the-centroid ()
  (let ((q (scale (regular-plate 4 1.0 :center '(5 0 0)) 3)))
    (is-equal '(5.0 0.0 0.0) (plate-center q))
    (is (near-point '(8.0 0.0 0.0) (first (plate-points q))))))

(deftest transform-errors ()
  (signals geometry-error (scale (regular-plate 4 1.0) 0))
  (signals type-error (rotate (regular-plate 4 1.0) :w 90))
  (signals type-error (translate 5 1 2 3))
  (signals geometry-error (rotate (regular-plate 4 1.0) '(0 0 0) 90)))
