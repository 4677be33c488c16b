;;; The hand of hand.lisp on a stub of forearm (MAKE-HAND-ALONE): a palm, a thumb and four
;;; fingers of three segments each, their joints named like the body's, the ANSUR II man's
;;; hand length and breadth on the level-2 surface, and the hand poses of *HAND-POSES*
;;; without a crossing of the level-2 surface.

(require "body")

(defvar *the-hand* (make-hand-alone :right))
(defvar *hand-surface* (subdivide *the-hand* 2))
(defvar *wrist-x* (first (joint-pivot *the-hand* "right-wrist")))

(deftest hand-parts-and-joints ()
  (is-equal 23 (length (solid-parts *the-hand*)))
  (is (member "right-index-middle" (solid-parts *the-hand*) :test #'string=))
  (is (member "right-thumb-metacarpal" (solid-parts *the-hand*) :test #'string=))
  (is-equal '("right-wrist" "right-index-mcp" "right-index-pip" "right-index-dip"
              "right-middle-mcp" "right-middle-pip" "right-middle-dip" "right-ring-mcp"
              "right-ring-pip" "right-ring-dip" "right-little-mcp" "right-little-pip"
              "right-little-dip" "right-thumb-cmc" "right-thumb-mcp" "right-thumb-ip")
            (solid-joints *the-hand*))
  (is-equal 2 (solid-euler *the-hand*))
  ;; the limits are the table's: PIP flexion 100, DIP 90, MCP 90 and spread 20
  (is-equal '((:y 0.0 100.0)) (getf (joint-info *the-hand* "right-middle-pip") :limits))
  (is-equal '((:y -30.0 90.0) (:z -20.0 20.0)) (getf (joint-info *the-hand* "right-index-mcp") :limits))
  (let ((h (make-hand-alone)))
    (signals error (rotate-joint h "right-index-pip" :y 120)))
  ;; the left hand's y and z limits are the right's mirrored
  (is-equal '((:y -90.0 10.0)) (getf (joint-info (make-hand-alone :left) "left-ring-dip") :limits)))

(deftest hand-fingers-are-resampled-onto-the-palm ()
  ;; the palm's knuckle quads took the fingers' hexagons: each MCP ring has 6 vertices
  ;; though the palm's section strips end in quads
  (dolist (f '("index" "middle" "ring" "little"))
    (let ((rings (getf (joint-info *the-hand* (format nil "right-~a-mcp" f)) :region-rings)))
      (is-equal 2 (length rings)))))

(deftest hand-measures-within-3-percent ()
  (let* ((tip (first (second (solid-bounds *hand-surface*))))
         (length (- tip *wrist-x*))
         (breadth (first (section-extent *hand-surface* (+ *wrist-x* 8) :level 0 :axis :x
                                         :part "right-hand")))
         (palm (- (loop for d from 8 to 14 by 0.05
                        when (< 0 (first (section-extent *hand-surface* (+ *wrist-x* d) :level 0
                                                         :axis :x :part "right-hand")))
                          maximize d)
                  0)))
    (format t "~&hand length ~,2f (19.3), breadth ~,2f (8.8), palm length ~,2f (11.7)~%"
            length breadth palm)
    (is (< (abs (- length 19.3)) (* 0.03 19.3)))
    (is (< (abs (- breadth 8.8)) (* 0.03 8.8)))
    (is (< (abs (- palm 11.7)) (* 0.03 11.7)))))

(deftest hand-poses-do-not-cross ()
  (is-equal 0 (self-crossings *the-hand* :level 2))
  (dolist (p *hand-poses*)
    (let ((h (make-hand-alone :right)))
      (pose h (hand-pose (first p) '(:right)))
      (let ((n (self-crossings h :level 2)))
        (format t "~&~10a ~d crossing pairs~%" (first p) n)
        (is-equal (list (first p) 0) (list (first p) n)))))
  ;; the left hand in the mirrored poses too
  (let ((h (make-hand-alone :left)))
    (pose h (hand-pose "fist" '(:left)))
    (is-equal 0 (self-crossings h :level 2))))

(deftest hand-poses-bend-the-fingers ()
  ;; a fist curls the index fingertip back under the palm, 6.9 cm from the wrist's pivot
  ;; (18.4 at rest) and 1.6 below its rest height; pointing leaves it straight out
  (let ((tip (nearest-vertex *the-hand* (list (+ *wrist-x* 19) 2.7 140.4))))
    (let ((h (make-hand-alone)))
      (pose h (hand-pose "fist" '(:right)))
      (let ((p (nth tip (solid-vertices h))) (p0 (nth tip (solid-vertices *the-hand*))))
        (is (< (- (first p) *wrist-x*) 8))
        (is (< (third p) (- (third p0) 1.2)))))
    (let ((h (make-hand-alone)))
      (pose h (hand-pose "pointing" '(:right)))
      (is-near (third (nth tip (solid-vertices *the-hand*))) (third (nth tip (solid-vertices h))) 1d-9))))

;;; The fist closes: every finger's MCP at 90, PIP 100 and DIP 65, the thumb over the index
;;; and middle fingers, posed at every volume level on either hand and on other figures
;;; without a crossing of the level-2 surface, its fingertips just short of the palm.

(defun hand-pose-angle (name joint axis)
  "The angle the hand pose NAME gives the right hand's JOINT (without its side) about AXIS."
  (third (find-if (lambda (a) (and (string= (first a) joint) (eq (second a) axis)))
                  (second (assoc name *hand-poses* :test #'string=)))))

(deftest fist-angles-are-a-closed-fist ()
  (dolist (f '("index" "middle" "ring" "little"))
    (is-equal (list f 90 100 65)
              (list f (hand-pose-angle "fist" (format nil "~a-mcp" f) :y)
                    (hand-pose-angle "fist" (format nil "~a-pip" f) :y)
                    (hand-pose-angle "fist" (format nil "~a-dip" f) :y))))
  ;; the thumb's angles lie within its joints' limits
  (let ((h (make-hand-alone)))
    (dolist (a (hand-pose "fist" '(:right)))
      (when (search "thumb" (first a))
        (let ((range (assoc (second a) (getf (joint-info h (first a)) :limits))))
          (is (<= (second range) (third a) (third range))))))))

(defun pose-or-message (solid settings level)
  "Poses SOLID at *VOLUME-LEVEL* LEVEL: NIL, or the error's message."
  (let ((*volume-level* level))
    (reset-pose solid)
    (handler-case (progn (pose solid settings) nil)
      (error (e) (format nil "~a" e)))))

(deftest fist-poses-at-every-volume-level ()
  (dolist (side '(:right :left))
    (let ((h (make-hand-alone side)))
      (dolist (level '(0 1 2 3))
        (is-equal (list side level nil) (list side level (pose-or-message h (hand-pose "fist" (list side)) level)))
        (is-near 100 (abs (joint-angle h (format nil "~(~a~)-ring-pip" side) :y)) 0)
        (is-equal (list side level 0) (list side level (self-crossings h :level 2)))))))

(deftest hand-poses-on-other-figures ()
  ;; both hands at once: on the average man every pose at every level; on the average woman
  ;; and a 110 kg man the fist at every level, the others at levels 0 and 3
  (loop for b in (list (make-body) (make-body :sex :female) (make-body :mass 110))
        for every-level in '(t nil nil)
        do (dolist (p *hand-poses*)
             (dolist (level (if (or every-level (string= (first p) "fist")) '(0 1 2 3) '(0 3)))
               (let ((e (pose-or-message b (hand-pose (first p)) level)))
                 (is-equal (list (first p) level nil) (list (first p) level e))
                 (unless e
                   (is-equal (list (first p) level 0)
                             (list (first p) level (self-crossings b :level 2)))))))))

(defun still-faces (rest posed)
  "One flag per face of POSED (a posed solid's level-K surface; REST the same surface at
rest): true when none of the face's vertices moved."
  (let ((rv (coerce (solid-vertices rest) 'vector))
        (pv (coerce (solid-vertices posed) 'vector)))
    (map 'vector (lambda (f) (every (lambda (i) (equal (aref rv i) (aref pv i))) f))
         (solid-faces posed))))

(defun gap-to-faces (surface flags points)
  "The distance, to 0.01, from the nearest of POINTS to a face of SURFACE flagged in FLAGS,
or NIL when none comes within 2."
  (flet ((near (r pts)
           (remove-if-not (lambda (p) (some (lambda (f) (aref flags f)) (faces-near surface p r)))
                          pts)))
    (let* ((hi (find-if (lambda (r) (near r points)) '(0.25 0.5 1.0 2.0)))
           (lo (if (eql hi 0.25) 0 (and hi (/ hi 2))))
           (pts (and hi (near hi points))))
      (when pts
        (loop while (> (- hi lo) 0.01)
              do (let* ((mid (/ (+ lo hi) 2)) (in (near mid pts)))
                   (if in (setq hi mid pts in) (setq lo mid))))
        hi))))

(deftest fist-fingertips-come-to-the-palm ()
  ;; the distance from each fingertip (the level-2 surface's points of the distal phalanx
  ;; beyond its middle) to the part of the hand the fist leaves still (palm, knuckles,
  ;; carpus): measured 0.13 (index), 0.27 (middle), 0.22 (ring) and 0.90 (little); no
  ;; crossing, so no fingertip passes through the palm
  (let* ((h (make-hand-alone))
         (rest (subdivide h 2))
         (rv (solid-vertices rest)))
    (pose h (hand-pose "fist" '(:right)))
    (let* ((posed (subdivide h 2))
           (pv (coerce (solid-vertices posed) 'vector))
           (still (still-faces rest posed)))
      (is-equal 0 (self-crossings h :level 2))
      (dolist (f *fingers*)
        (let* ((v (+ (second (hand-origin)) (second f)))
               (from (+ *wrist-x* (/ (+ (fifth f) (nth 5 f)) 2)))
               (k 0)
               (tip nil))
          (loop for p in rv for i from 0
                when (and (> (first p) from) (< (abs (- (second p) v)) 1.2) (evenp (incf k)))
                  do (push (aref pv i) tip))
          (let ((gap (gap-to-faces posed still tip)))
            (format t "~&~(~a~) fingertip to palm ~,2f~%" (first f) gap)
            (is (> (length tip) 40))
            (is (and gap (< gap 2.0)))))))))

(deftest finger-joints-pose-at-their-limits ()
  ;; every finger joint alone at each end of each of its ranges, at volume levels 0 and 3
  (let ((h (make-hand-alone)))
    (dolist (f '("index" "middle" "ring" "little"))
      (dolist (j '("mcp" "pip" "dip"))
        (let ((name (format nil "right-~a-~a" f j)))
          (dolist (range (getf (joint-info h name) :limits))
            (dolist (angle (rest range))
              (dolist (level '(0 3))
                (is-equal (list name (first range) angle level nil)
                          (list name (first range) angle level
                                (pose-or-message h (list (list name (first range) angle)) level)))))))))))

(deftest hand-pose-checks-its-arguments ()
  (signals error (hand-pose "wave"))
  (signals error (hand-pose "fist" '(:middle)))
  (is-equal '("left-thumb-cmc" :z -10) (first (hand-pose "open" '(:left))))
  (is-equal (* 2 (length (second (assoc "fist" *hand-poses* :test #'string=))))
            (length (hand-pose "fist"))))

(deftest hands-are-built-once-and-handed-out-as-copies ()
  ;; a hand posed by its user leaves the next hand and the next figure at rest
  (let ((h (make-hand :right)))
    (pose h (hand-pose "fist" '(:right)))
    (let ((again (make-hand :right)))
      (is-near 0 (joint-angle again "right-index-pip" :y) 0)
      (is (not (equal (solid-vertices h) (solid-vertices again))))
      (is-equal (solid-vertices (make-hand :right)) (solid-vertices again))))
  (is-near 0 (joint-angle (make-body) "right-index-pip" :y) 0)
  ;; a number changed in a table builds the hand anew
  (let* ((before (first (second (solid-bounds (make-hand :right)))))
         (*fingers* (mapcar (lambda (f) (if (eq (first f) 'middle)
                                            (append (subseq f 0 5) (list (+ (nth 5 f) 1))
                                                    (last f 2))
                                            f))
                            *fingers*))
         (after (first (second (solid-bounds (make-hand :right))))))
    (is (< (+ before 0.5) after)))
  (signals error (make-hand :middle)))

(deftest hands-scale-with-the-figure ()
  ;; lengths scale with *body-scale*, the breadth and thickness also with *body-girth-scale*
  (let* ((b0 (solid-bounds *the-hand*))
         (small (let ((*body-scale* 0.9)) (make-hand-alone)))
         (wide (let ((*body-girth-scale* 1.15)) (make-hand-alone)))
         (b1 (solid-bounds small))
         (b2 (solid-bounds wide)))
    (is-near (* 0.9 (- (first (second b0)) *wrist-x*))
             (- (first (second b1)) (first (joint-pivot small "right-wrist"))) 1d-6)
    ;; the palm's breadth (the stub of forearm is not girth-scaled, so take the palm alone)
    (let ((at (+ *wrist-x* 6)))
      (is-near (* 1.15 (first (section-extent *the-hand* at :level 0 :axis :x :part "right-hand")))
               (first (section-extent wide at :level 0 :axis :x :part "right-hand")) 1d-6))
    (is-near (- (first (second b0)) (first (first b0)))
             (- (first (second b2)) (first (first b2))) 1d-6)))

(deftest hand-joints-reach-these-angles-alone ()
  ;; each joint alone, as far as it bends without crossing its level-2 surface (README:
  ;; spreading a finger toward the middle one passes through it)
  (let ((h (make-hand-alone)))
    (dolist (j '(("right-index-mcp" :y 90) ("right-middle-mcp" :y 90) ("right-ring-mcp" :y 90)
                 ("right-little-mcp" :y 90) ("right-index-mcp" :y -15) ("right-little-mcp" :y -30)
                 ("right-index-mcp" :z 20) ("right-little-mcp" :z -20)
                 ("right-middle-pip" :y 100) ("right-little-pip" :y 100) ("right-ring-dip" :y 90)
                 ("right-index-dip" :y -10)
                 ("right-thumb-cmc" :x -45) ("right-thumb-cmc" :y 60) ("right-thumb-cmc" :z 20)
                 ("right-thumb-mcp" :z -50) ("right-thumb-ip" :z -80) ("right-thumb-ip" :z 20)))
      (reset-pose h)
      (pose h (list j))
      (is-equal (list j 0) (list j (self-crossings h :level 2))))))
