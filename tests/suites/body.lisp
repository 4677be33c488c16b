;;; The human figure of lisp/body.lisp: it builds as one closed solid with the expected parts
;;; and joints, a person's volume and height, keeps its volume in any pose and subdivides.

(require "body")

(defvar *body* (make-body) "One figure, built once for the checks that only read it.")

(defun relative (a b) (abs (/ (- a b) b)))

(defun plist-value (plist key)
  (cond ((null plist) nil)
        ((eq (first plist) key) (second plist))
        (t (plist-value (rest (rest plist)) key))))

(defparameter *right-hand-parts*
  '("right-carpus" "right-hand"
    "right-index-knuckle" "right-index-proximal" "right-index-middle" "right-index-distal"
    "right-middle-knuckle" "right-middle-proximal" "right-middle-middle" "right-middle-distal"
    "right-ring-knuckle" "right-ring-proximal" "right-ring-middle" "right-ring-distal"
    "right-little-knuckle" "right-little-proximal" "right-little-middle" "right-little-distal"
    "right-thenar" "right-thumb-metacarpal" "right-thumb-proximal" "right-thumb-distal"))

(defparameter *right-hand-joints*
  '("right-index-mcp" "right-index-pip" "right-index-dip"
    "right-middle-mcp" "right-middle-pip" "right-middle-dip"
    "right-ring-mcp" "right-ring-pip" "right-ring-dip"
    "right-little-mcp" "right-little-pip" "right-little-dip"
    "right-thumb-cmc" "right-thumb-mcp" "right-thumb-ip"))

(defun left-names (names)
  (mapcar (lambda (n) (concatenate 'string "left-" (subseq n 6))) names))

(deftest body-parts-and-joints ()
  (is-equal (append '("chest" "right-upper-arm" "right-forearm") *right-hand-parts*
                    '("left-upper-arm" "left-forearm") (left-names *right-hand-parts*)
                    '("neck" "head" "right-ear" "left-ear" "abdomen" "pelvis"
                      "right-thigh" "right-shank" "right-foot" "left-thigh" "left-shank" "left-foot"))
            (solid-parts *body*))
  (is-equal (append '("right-shoulder" "right-elbow" "right-wrist") *right-hand-joints*
                    '("left-shoulder" "left-elbow" "left-wrist") (left-names *right-hand-joints*)
                    '("neck" "waist" "right-hip" "right-knee" "right-ankle"
                      "left-hip" "left-knee" "left-ankle"))
            (solid-joints *body*)))

(deftest body-is-closed-genus-0 ()
  ;; a tree of cylinders glued end to end is a sphere
  (is-equal 2 (solid-euler *body*))
  (is-equal 2 (- (+ (solid-vertex-count *body*) (solid-face-count *body*))
                 (solid-edge-count *body*)))
  ;; every edge of a closed surface has two faces: 2E = sum of the face degrees
  (is-equal (* 2 (solid-edge-count *body*))
            (apply #'+ (mapcar #'length (solid-faces *body*)))))

(deftest body-counts ()
  (is-equal 2295 (solid-face-count *body*))
  (is-equal 2336 (solid-vertex-count *body*))
  (is-equal 151 (solid-face-count (make-trunk))))

(deftest body-volume-is-a-persons ()
  ;; a 176 cm man is about 70-85 L; the control polyhedron is larger than its surface
  (let ((litres (/ (solid-volume *body*) 1000)))
    (is (< 65 litres 85))))

(deftest body-height-and-span ()
  (let ((bounds (solid-bounds *body*)))
    (is-near 175.6 (- (third (second bounds)) (third (first bounds))) 1.0)
    (is (< (abs (third (first bounds))) 0.5))
    ;; arms out: the span is fingertip to fingertip (ANSUR 181.4, within 3 %), symmetric
    (is-near 181.4 (- (first (second bounds)) (first (first bounds))) 5.4)
    (is-near 0.0 (+ (first (second bounds)) (first (first bounds))) 1d-9)))

(defun mirror-partners (solid)
  "A vector holding, for each vertex of SOLID, the index of the vertex at its mirror image in
the plane x = 0 (within 1e-9 cm in each coordinate), or NIL where there is none."
  (let* ((pts (coerce (solid-vertices solid) 'vector))
         (partners (make-array (length pts) :initial-element nil)))
    (dotimes (i (length pts) partners)
      (let* ((p (aref pts i))
             (q (list (- (first p)) (second p) (third p)))
             (j (nearest-vertex solid q)))
        (when (< (reduce #'max (mapcar (lambda (a b) (abs (- a b))) (aref pts j) q)) 1d-9)
          (setf (aref partners i) j))))))

(defun mirror-misses (solid)
  "How many of SOLID's vertices have no vertex at their mirror image in the plane x = 0
(within 1e-9 cm)."
  (count nil (mirror-partners solid)))

(defun mirror-face-misses (solid)
  "How many of SOLID's faces have no face on the mirror images of their vertices (each
vertex's mirror found as MIRROR-MISSES finds it): with its vertices, this makes SOLID's
connectivity its own mirror image, so that every subdivision of it is too."
  (let ((partners (mirror-partners solid))
        (faces (make-hash-table :test 'equal))
        (misses 0))
    (flet ((face-key (f) (sort (copy-list f) #'<)))
      (dolist (f (solid-faces solid))
        (setf (gethash (face-key f) faces) t))
      (dolist (f (solid-faces solid) misses)
        (let ((mirrored (mapcar (lambda (v) (aref partners v)) f)))
          (unless (and (every #'identity mirrored) (gethash (face-key mirrored) faces))
            (setq misses (+ misses 1))))))))

(deftest body-left-is-the-mirror-of-the-right ()
  ;; every vertex of the control polyhedron has its mirror image, and every face its
  ;; mirrored face: the glue bands pair left and right alike (no twist at the waist), and
  ;; the skins between rings of different sizes are their own mirror images.  Doo-Sabin
  ;; computes each new point from its face alone, the same way on a face and on its mirror,
  ;; so every subdivided surface is its own mirror image too; that is checked vertex by
  ;; vertex on the level-1 surface of the trunk (the whole figure's would take minutes with
  ;; a collection at every allocation)
  (is-equal 0 (mirror-misses *body*))
  (is-equal 0 (mirror-face-misses *body*))
  (is-equal 0 (mirror-misses (subdivide (make-trunk) 1)))
  ;; the checks can fail: one vertex moved off the mirror is missed twice (it and its
  ;; partner), and the faces round it lose their mirrored faces
  (let ((b (translate *body* 0 0 0)))
    (move-vertex b (nearest-vertex b '(11 -15.8 88)) 0 0.01 0)
    (is-equal 2 (mirror-misses b))
    (is (< 0 (mirror-face-misses b))))
  ;; a pose given mirrored on the two sides keeps the mirror (posing moves vertices and
  ;; keeps the faces, so the level-2 surface of the pose is mirrored too)
  (let ((b (translate *body* 0 0 0)))
    (pose b '(("right-shoulder" :y 85) ("left-shoulder" :y -85) ("right-elbow" :z 40)
              ("left-elbow" :z -40) ("right-hip" :x 60) ("left-hip" :x 60) ("right-knee" :x -70)
              ("left-knee" :x -70) ("waist" :x 40) ("neck" :x -20)))
    (is-equal 0 (mirror-misses b))
    (is-equal 0 (mirror-face-misses b))))

(deftest body-height-option-scales ()
  (let* ((small (make-body :height 162.8))
         (bounds (solid-bounds small))
         (k (/ 162.8 175.6)))
    (is-near (* k 175.6) (- (third (second bounds)) (third (first bounds))) 1.0)
    (is-near (* k k k) (/ (solid-volume small) (solid-volume *body*)) 1d-9))
  (signals error (make-body :height -170))
  (signals error (make-body :height "tall"))
  (signals error (make-body :weight 70)))

(deftest body-every-joint-keeps-volume ()
  (let* ((body (translate *body* 0 0 0))
         (v0 (solid-volume body))
         (regions (mapcar (lambda (j) (joint-region-volume body j)) (solid-joints body))))
    (pose body '(("right-shoulder" :y 60) ("left-shoulder" :y -60)
                 ("right-shoulder" :z 20) ("left-shoulder" :x 15)
                 ("right-elbow" :z 45) ("left-elbow" :y 50)
                 ("right-wrist" :y 20) ("left-wrist" :z -15)
                 ("neck" :x -30) ("neck" :z 15) ("waist" :x -15) ("waist" :y 10)
                 ("right-hip" :x 30) ("left-hip" :z 10)
                 ("right-knee" :x -40) ("left-knee" :x -60)
                 ("right-ankle" :x 10) ("left-ankle" :x -10)))
    (is (< (relative (solid-volume body) v0) 1d-9))
    (is-equal 2 (solid-euler body))
    (let ((i 0))
      (dolist (j (solid-joints body))
        (is (< (relative (joint-region-volume body j) (nth i regions)) 1d-9))
        (setq i (+ i 1))))
    (reset-pose body)
    (is-near v0 (solid-volume body) 1d-6)))

(deftest body-limbs-follow-their-joints ()
  (let* ((body (translate *body* 0 0 0))
         (pivot (joint-pivot body "right-shoulder"))
         (tip (nearest-vertex body '(95 0 140)))
         (left-tip (nearest-vertex body '(-95 0 140)))
         (rest (nth tip (solid-vertices body)))
         (left-rest (nth left-tip (solid-vertices body))))
    ;; the fingertips are the mirror images of each other, half the span out
    (is-near 92.0 (first rest) 0.5)
    (is-near (- (first rest)) (first left-rest) 1d-9)
    ;; lowering the right arm 90 degrees about y (+y turns +x toward -z) swings the
    ;; fingertip down about the shoulder's pivot (16, -1, 140.5): 74.7 cm below it
    (rotate-joint body "right-shoulder" :y 90)
    (let ((p (nth tip (solid-vertices body))))
      (is-near (+ (first pivot) (- (third rest) (third pivot))) (first p) 1d-9)
      (is-near (second rest) (second p) 1d-9)
      (is-near (- (third pivot) (- (first rest) (first pivot))) (third p) 1d-9))
    ;; the left arm is the mirror image: -90 brings it down on the other side
    (rotate-joint body "left-shoulder" :y -90)
    (let ((p (nth left-tip (solid-vertices body))))
      (is-near (- (+ (first pivot) (- (third rest) (third pivot)))) (first p) 1d-9)
      (is-near (- (third pivot) (- (first rest) (first pivot))) (third p) 1d-9))
    ;; the limits of the joint table hold: a knee does not bend forward
    (signals error (rotate-joint body "right-knee" :x 30))))

(deftest body-subdivides ()
  (let ((s (subdivide *body* 2)))
    (is-equal 2 (solid-euler s))
    (is-equal (solid-parts *body*) (solid-parts s))
    (is-equal 37034 (solid-face-count s))
    (let ((litres (/ (solid-volume s) 1000)))
      (is (< 62 litres (/ (solid-volume *body*) 1000))))))

(deftest muscle-functions ()
  (is-equal nil (elbow-muscle :x 40))
  (is-near -0.6 (plist-value (elbow-muscle :z 90) :parent-shift))
  (is-near 1.6 (plist-value (elbow-muscle :y -90) :child-shift))
  (is-equal (joint-limits 'shoulder :right)
            (mapcar (lambda (l) (if (eq (first l) :x) l (list (first l) (- (third l)) (- (second l)))))
                    (joint-limits 'shoulder :left)))
  (signals error (joint-entry 'tail))
  ;; the shoulder tells lowering from raising, so the left side's muscle mirrors the angle
  (is-equal (shoulder-muscle :y 85) (left-shoulder-muscle :y -85))
  (is-equal (shoulder-muscle :z 90) (left-shoulder-muscle :z -90))
  (is (not (equal (shoulder-muscle :y 85) (shoulder-muscle :y -85))))
  (is-equal 'left-shoulder-muscle (joint-muscle 'shoulder :left))
  (is-equal 'elbow-muscle (joint-muscle 'elbow :left)))

(defun degree-counts (solid)
  "An alist (degree . how many faces) of SOLID's faces, by ascending degree."
  (let ((counts nil))
    (dolist (f (solid-faces solid))
      (let ((cell (assoc (length f) counts)))
        (if cell (rplacd cell (+ (cdr cell) 1)) (push (cons (length f) 1) counts))))
    (sort counts #'< :key #'car)))

(deftest chest-of-sagittal-sections ()
  (let ((chest (make-chest)))
    (is-equal '("start" "end" "neck" "abdomen") (solid-face-names chest))
    ;; nine sections of seven points: 8 strips of 7 quads, the two 7-gon caps (shoulder
    ;; faces), the neck octagon from the 4 quads round the middle section's top vertex
    ;; (which goes) and the abdomen 10-gon from the 4 bottom quads of the five middle ones
    (is-equal '((4 . 48) (7 . 2) (8 . 1) (10 . 1)) (degree-counts chest))
    (is-equal 62 (solid-vertex-count chest))
    (is-equal 2 (solid-euler chest))))

(deftest pelvis-faces ()
  (let ((pelvis (make-pelvis)))
    (is-equal '("left-side" "right-side" "start" "left-leg" "right-leg")
              (solid-face-names pelvis))
    ;; seven hexagonal sections: 6 strips of 6 quads, 2 caps, the 14-gon top from 6 quads,
    ;; two hexagonal leg faces from 2 quads each, two crotch quads between them
    (is-equal '((4 . 26) (6 . 4) (14 . 1)) (degree-counts pelvis))))
