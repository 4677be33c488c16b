;;; The face of the figure in numbers, measured on the level-2 surface of MAKE-BODY at rest:
;;; the nose tip leads the head at the height of the nose, the midline profile runs nose
;;; base, upper lip, mouth line, lower lip, chin in that order and in the face's thirds, the
;;; eyes lie in hollows behind the brow and the cheek, the ears stand out at the sides between
;;; the eyes and the nose, the head is its own mirror image, and neither the head at rest nor
;;; the neck's poses (nodding, looking up and round, tilting) make the surface cross itself.

(require "body")

(defvar *figure* (make-body) "The figure at rest, built once.")
(defvar *head-alone* (make-head) "The head alone, built once.")
(defvar *surface* (subdivide *figure* 2) "Its level-2 surface.")
(defvar *head-points*
  (remove-if-not (lambda (p) (and (> (third p) 150) (< -5 (first p) 5) (> (second p) 4)))
                 (solid-vertices *surface*))
  "The level-2 surface's points of the face: above the shoulders, within 5 cm of the
midline and more than 4 cm in front (the nose, eyes, mouth and chin).")

;; The measures below compare coordinates with bounds worked out once per query, so that
;; they allocate little: the suite runs with a collection at every allocation too.

(defun front-y (x z &optional (r 0.5) (points *head-points*))
  "The front of the surface at (X, Z): the largest y of POINTS within R of X and of Z, or
NIL."
  (let ((x0 (- x r)) (x1 (+ x r)) (z0 (- z r)) (z1 (+ z r)) (best nil))
    (dolist (p points best)
      (when (and (< x0 (first p) x1) (< z0 (third p) z1)
                 (or (null best) (> (second p) best)))
        (setq best (second p))))))

(defun midline-profile (&optional (points *head-points*))
  "The face's profile on the midline, ((z y) ...) every 0.25 cm upward, where the surface
has points within 0.3 cm of the midline."
  (let ((result nil))
    (loop for z from 150 to 176 by 0.25
          do (let ((y (front-y 0 z 0.3 points)))
               (when y (push (list z y) result))))
    (nreverse result)))

(defun profile-turns (profile)
  "The points of PROFILE (a list of (z y) in order) where it turns, from rising to falling
or back, by more than 0.05 cm: its ridges and hollows in order."
  (let ((turns nil) (dir 0) (peak (first profile)))
    (dolist (p (rest profile) (nreverse turns))
      (cond ((and (>= dir 0) (> (second p) (second peak))) (setq peak p dir 1))
            ((and (<= dir 0) (< (second p) (second peak))) (setq peak p dir -1))
            ((> (abs (- (second p) (second peak))) 0.05)
             (when (/= dir 0) (push peak turns))
             (setq dir (- dir) peak p))))))

(defvar *profile* (midline-profile))

(defvar *landmarks*
  ;; the most forward point of the profile is the nose tip; going down from it the profile
  ;; turns at the nose base (subnasale, a hollow), the upper lip (a ridge), the mouth line
  ;; (stomion), the lower lip, the groove under it and the point of the chin; going up, at
  ;; the root of the nose (sellion) and the brow (glabella)
  (let* ((tip (let ((best (first *profile*)))
                (dolist (p *profile* best) (when (> (second p) (second best)) (setq best p)))))
         (down (profile-turns (reverse (remove-if (lambda (p) (> (first p) (first tip))) *profile*))))
         (up (profile-turns (remove-if (lambda (p) (< (first p) (first tip))) *profile*))))
    (append (list (list :brow (second up)) (list :root (first up)) (list :tip tip))
            (mapcar #'list '(:base :upper-lip :mouth :lower-lip :groove :chin) down)))
  "The face's landmarks on the midline profile, (name (z y)).")

(defun landmark (name) (second (assoc name *landmarks*)))

(defun menton ()
  "The bottom of the chin: the lowest point near the midline no more than 3 cm behind the
point of the chin."
  (let ((low nil) (y (- (second (landmark :chin)) 3)))
    (dolist (p *head-points* low)
      (when (and (< -0.5 (first p) 0.5) (> (second p) y)
                 (or (null low) (< (third p) low)))
        (setq low (third p))))))

(deftest the-nose-tip-leads-the-head ()
  (let ((tip (landmark :tip))
        (lead (first *head-points*)))
    (dolist (p *head-points*) (when (> (second p) (second lead)) (setq lead p)))
    ;; the most forward point of the head (of the whole figure above the shoulders: the
    ;; bounds' front) is the nose tip, on the midline (within the surface's spacing), between
    ;; the base of the nose and the eyes (164.2)
    (is-near (second (second (solid-bounds (subdivide *head-alone* 2)))) (second lead) 1d-9)
    (is (< (abs (first lead)) 0.5))
    (is-near (second tip) (second lead) 0.05)
    (is (< 159 (third lead) 162.5))
    ;; it stands 2.5 cm or more in front of the root of the nose and the lips, and the
    ;; rest of the face (brow, chin) lies 2 cm or more behind it
    (is (> (- (second tip) (second (landmark :root))) 2.5))
    (is (> (- (second tip) (second (landmark :upper-lip))) 1.5))
    (is (> (- (second tip) (max (second (landmark :brow)) (second (landmark :chin)))) 2))))

(deftest the-profile-runs-nose-lips-chin ()
  ;; going down the midline: nose tip, nose base (a hollow), upper lip (a ridge), mouth line
  ;; (a hollow), lower lip (a ridge), the groove, the chin (a ridge), every one lower
  (let ((order '(:brow :root :tip :base :upper-lip :mouth :lower-lip :groove :chin)))
    (is (every #'identity (mapcar #'landmark order)))
    (loop for (a b) on order while b
          do (is (> (first (landmark a)) (first (landmark b))))))
  (is (> (second (landmark :brow)) (+ (second (landmark :root)) 0.2)))
  (is (> (second (landmark :upper-lip)) (second (landmark :base))))
  (is (> (second (landmark :upper-lip)) (+ (second (landmark :mouth)) 0.4)))
  (is (> (second (landmark :lower-lip)) (+ (second (landmark :mouth)) 0.3)))
  (is (> (second (landmark :lower-lip)) (+ (second (landmark :groove)) 0.2)))
  (is (> (second (landmark :chin)) (+ (second (landmark :groove)) 0.2)))
  ;; the face's thirds: brow to nose base as long as nose base to the bottom of the chin
  ;; (within a fifth), the mouth a third of the way down from the nose base to the chin,
  ;; the eyes (164.2) between nose base and brow, the chin's bottom at the menton (152.0)
  (let* ((brow (first (landmark :brow)))
         (base (first (landmark :base)))
         (mouth (first (landmark :mouth)))
         (bottom (menton)))
    (is (< 0.8 (/ (- brow base) (- base bottom)) 1.25))
    (is (< 0.2 (/ (- base mouth) (- base bottom)) 0.45))
    (is (< base 164.2 brow))
    (is-near 152.0 bottom 1.0)))

(deftest the-eyes-are-in-hollows ()
  ;; at each eye (x = +-3.2, the eyes' height 164.2) the surface lies a centimetre or more
  ;; behind the brow above it and the cheek below it, and behind the root of the nose
  (dolist (x '(3.2 -3.2))
    (let ((eye (front-y x 164.2))
          (brow (front-y x 166.4))
          (cheek (front-y x 161.8)))
      (is (< eye (- brow 1.0)))
      (is (< eye (- cheek 1.0)))
      (is (< eye (- (second (landmark :root)) 1.5)))))
  ;; and the two hollows are alike
  (is-near (front-y 3.2 164.2) (front-y -3.2 164.2) 1d-9))

(defun breadth (z parts) (first (section-extent *surface* z :level 0 :part parts)))

(deftest the-ears-stand-out-at-the-sides ()
  (let ((all '("head" "right-ear" "left-ear")))
    ;; the ears are parts of their own, after the head
    (let* ((parts (solid-parts *figure*))
           (at (position "head" parts :test #'string=)))
      (is-equal all (subseq parts at (+ at 3))))
    ;; between the eyes (164.2) and the nose (the ear hole at 162.5) each ear stands out
    ;; more than 1.5 cm beyond the skull's side ...
    (dolist (z '(161.5 162.5 164.2))
      (is (> (- (breadth z all) (breadth z "head")) 3)))
    ;; ... and neither reaches the forehead or the mouth
    (dolist (z (list 168.5 (first (landmark :mouth))))
      (is-near (breadth z "head") (breadth z all) 1d-9))
    ;; each ear is there on its own
    (is (> (breadth 162.5 "right-ear") 0.5))
    (is (> (breadth 162.5 "left-ear") 0.5))
    (is-equal '(0.0 0.0) (section-extent *surface* 168.5 :level 0 :part "right-ear"))))

(defun sorted-points (points)
  "POINTS rounded to 1e-7 cm and sorted by x, then y, then z."
  (sort (mapcar (lambda (p) (mapcar (lambda (c) (round c 1d-7)) p)) points)
        (lambda (a b)
          (or (< (first a) (first b))
              (and (= (first a) (first b))
                   (or (< (second a) (second b))
                       (and (= (second a) (second b)) (< (third a) (third b)))))))))

(defun mirror-offsets (solid)
  "How far SOLID's points are from their mirror images: the largest difference (in units of
1e-7 cm) between its sorted points and its mirrored sorted points."
  (let ((a (sorted-points (solid-vertices solid)))
        (b (sorted-points (mapcar (lambda (p) (list (- (first p)) (second p) (third p)))
                                  (solid-vertices solid)))))
    (reduce #'max (mapcar (lambda (p q) (reduce #'max (mapcar (lambda (u v) (abs (- u v))) p q)))
                          a b))))

(deftest the-head-is-its-own-mirror-image ()
  (let ((head *head-alone*))
    (is-equal '("head" "right-ear" "left-ear") (solid-parts head))
    (is (<= (mirror-offsets head) 1))
    (is (<= (mirror-offsets (subdivide head 1)) 1))
    ;; the check can fail: a nostril moved off its mirror is found
    (let ((nostril (nearest-vertex head '(1.8 12 159))))
      (move-vertex head nostril 0 0.05 0)
      (is (> (mirror-offsets head) 1000))
      (move-vertex head nostril 0 -0.05 0))))

(defparameter *neck-poses*
  '(("nod" (("neck" :x -40)))
    ("look up" (("neck" :x 40)))
    ("look right" (("neck" :z 60)))
    ("look left" (("neck" :z -60)))
    ("tilt right" (("neck" :y 40)))
    ("tilt left" (("neck" :y -40)))
    ("look down and round" (("neck" :x -30) ("neck" :z 45)))
    ("look up and round" (("neck" :x 30) ("neck" :z -45))))
  "The neck's everyday poses: nodding, looking up, turning and tilting the head.")

(deftest the-face-does-not-cross-itself ()
  ;; at rest the level-2 surface of the head, its ears and the neck cross nowhere
  (is-equal 0 (self-crossings *figure* :level 2))
  (is-equal 0 (self-crossings *head-alone* :level 2))
  ;; nor in any of the neck's poses
  (dolist (p *neck-poses*)
    (reset-pose *figure*)
    (pose *figure* (second p))
    (is-equal (list (first p) 0) (list (first p) (self-crossings *figure* :level 2))))
  (reset-pose *figure*))

(deftest the-face-follows-the-figure ()
  ;; a shorter figure (MAKE-BODY binds *BODY-SCALE* to its height over 175.6) has the same
  ;; face scaled: the nose tip, its head's most forward point, is the same point scaled
  (let* ((k (/ 162.8 175.6))
         (plain (second (solid-bounds (subdivide *head-alone* 2))))
         (small (second (solid-bounds (subdivide (let ((*body-scale* k)) (make-head)) 2)))))
    (is-near (* k (second plain)) (second small) 1d-9)
    (is-near (* k (third plain)) (third small) 1d-9)
    (is-near (* k (second (landmark :tip))) (second small) 1d-9))
  ;; a head out of proportion to the stature (*HEAD-SCALE*) is scaled about the neck
  ;; joint's centre, which stays where the stature puts it: a woman's head, 0.96 of a man's
  ;; on a stature 0.93 of his
  (let* ((k (/ 162.8 175.6))
         (plain (solid-bounds (subdivide *head-alone* 2)))
         (hers (solid-bounds (subdivide (let ((*body-scale* k) (*head-scale* 0.96)) (make-head)) 2)))
         (anchor *head-anchor*))
    (dotimes (i 3)
      (is-near (+ (* k (nth i anchor)) (* 0.96 (- (nth i (first plain)) (nth i anchor))))
               (nth i (first hers)) 1d-9)
      (is-near (* 0.96 (- (nth i (second plain)) (nth i (first plain))))
               (- (nth i (second hers)) (nth i (first hers))) 1d-9))
    ;; on the figure it joins the neck without a crossing, the crown 0.7 cm higher
    (let* ((figure (let ((*head-scale* 0.96)) (make-body :height 162.8)))
           (top (third (second (solid-bounds figure)))))
      (is-equal 0 (self-crossings figure :level 2))
      (is-near (+ (* k 154.4) (* 0.96 (- (third (second (solid-bounds *head-alone*))) 154.4))) top 1d-9)))
  ;; a heavier figure's head is a little broader (the head takes the least of a mass
  ;; change), no more at the crown than at the jaw, and still its own mirror image
  (let* ((plain (make-body))
         (heavy (make-body :mass 110))
         (jaw (lambda (b) (first (section-extent b 155 :level 2 :part "head"))))
         (crown (lambda (b) (first (section-extent b 174 :level 2 :part "head")))))
    (is (< 1.0 (/ (funcall jaw heavy) (funcall jaw plain)) 1.05))
    (is (<= (/ (funcall crown heavy) (funcall crown plain)) (/ (funcall jaw heavy) (funcall jaw plain))))
    (is (<= (mirror-offsets heavy) 1))))

(defun face-normal (points)
  "The unit normal of the face through POINTS (its first three), by the cross product."
  (destructuring-bind (a b c &rest more) points
    (declare (ignore more))
    (let* ((u (mapcar #'- b a)) (v (mapcar #'- c a))
           (n (list (- (* (second u) (third v)) (* (third u) (second v)))
                    (- (* (third u) (first v)) (* (first u) (third v)))
                    (- (* (first u) (second v)) (* (second u) (first v)))))
           (len (sqrt (reduce #'+ (mapcar #'* n n)))))
      (mapcar (lambda (c) (/ c len)) n))))

(defun sharpest-fold (solid inside)
  "The largest angle in degrees between the normals of two faces of SOLID that share an
edge, among the faces whose first vertex (x y z) satisfies INSIDE."
  (let ((points (coerce (solid-vertices solid) 'vector))
        (edges (make-hash-table :test 'equal))
        (worst 0))
    (dolist (f (solid-faces solid) worst)
      (when (apply inside (aref points (first f)))
        (let ((n (face-normal (mapcar (lambda (i) (aref points i)) f))))
          (loop for (a b) on (append f (list (first f))) while b
                do (let* ((key (if (< a b) (list a b) (list b a)))
                          (m (gethash key edges)))
                     (if m
                         (setq worst (max worst (* (/ 180 pi)
                                                   (acos (max -1 (min 1 (reduce #'+ (mapcar #'* n m))))))))
                         (setf (gethash key edges) n)))))))))

(deftest no-slit-under-the-chin ()
  ;; where the jaw and the chin meet the neck (in front of the nape, below the mouth) the
  ;; level-1 surface folds by less than 50 degrees between neighbouring faces: the head
  ;; this one replaced folded by 173 there (the dark slit under the chin), and one whose
  ;; ring at the neck was not turned to meet the neck joint's by 71
  (let ((fold (sharpest-fold (subdivide *figure* 1)
                             (lambda (x y z) (and (< 149 z 158) (< -7.5 x 7.5) (< -1 y 9.5))))))
    (is (< 10 fold 50))))
