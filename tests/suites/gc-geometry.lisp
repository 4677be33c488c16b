;;; The collector counts the C memory geometry objects hold: a solid's vertex and face arrays
;;; and a plate's points go into the live size and toward the next collection, so a loop that
;;; makes large solids without keeping them collects in time.

(defun live-bytes ()
  "The live size a collection made now finds."
  (gc)
  (nth-value 1 (%gc-statistics)))

(defun three-plate-tube (n)
  (skin (list (regular-plate n 1.0)
              (regular-plate n 1.0 :center '(0 0 1))
              (regular-plate n 1.0 :center '(0 0 2)))))

(defun solid-array-bytes (s)
  "The bytes of S's arrays: posed and rest coordinates (3 doubles each) and a part id (an
int) per vertex, the face offsets (faces + 1 ints) and the corners (an int each)."
  (let ((corners (reduce #'+ (mapcar #'length (solid-faces s)))))
    (+ (* (solid-vertex-count s) (+ 24 24 4))
       (* 4 (+ (solid-face-count s) 1))
       (* 4 corners))))

(deftest a-kept-solid-counts-its-arrays-in-the-live-size ()
  (let* ((before (live-bytes))
         (s (subdivide (three-plate-tube 16) 3))
         (arrays (solid-array-bytes s))
         (grown (- (live-bytes) before)))
    (is-equal 2560 (solid-vertex-count s))
    (is-equal 184332 arrays)
    ;; the arrays, plus a few hundred bytes of names, parts and the object itself
    (is (<= arrays grown (+ arrays 4096)))
    (setf s nil)
    (is (< (abs (- (live-bytes) before)) 4096))))

(deftest a-kept-plate-counts-its-points ()
  (let* ((before (live-bytes))
         (p (regular-plate 4000 1.0))
         (grown (- (live-bytes) before)))
    (is-equal 4000 (length (plate-points p)))
    (is (<= (* 4000 3 8) grown (+ (* 4000 3 8) 1024)))))

(deftest making-many-large-solids-collects-in-time ()
  ;; each collection is due once the bytes made since the last pass the trigger (twice the
  ;; live size, at least 8 MB): the solids' arrays count, so 200 of them (about 37 MB) that
  ;; are dropped at once bring several collections without any Lisp allocation to speak of
  (let* ((live (live-bytes))
         (each (solid-array-bytes (subdivide (three-plate-tube 16) 3)))
         (trigger (max (* 8 1024 1024) (* 2 live)))
         (c0 (%gc-statistics)))
    (dotimes (i 200) (subdivide (three-plate-tube 16) 3))
    (let ((collections (- (%gc-statistics) c0)))
      (is (>= collections (- (floor (* 200 each) trigger) 1)))
      (is (>= collections 2)))
    (is (< (live-bytes) (+ live (* 4 each))))))

(deftest skin-weights-count-once-made ()
  ;; the weights are an int and a double per vertex, held by the solid from then on
  (let* ((s (subdivide (three-plate-tube 8) 2))
         (before (live-bytes)))
    (skin-weights s)
    (let ((grown (- (live-bytes) before)))
      (is-equal (* 12 (solid-vertex-count s)) grown))))
