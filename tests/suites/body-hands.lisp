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
  ;; a fist brings the index fingertip down below the palm, pointing leaves it straight out
  (let ((tip (nearest-vertex *the-hand* (list (+ *wrist-x* 19) 2.7 140.4))))
    (let ((h (make-hand-alone)))
      (pose h (hand-pose "fist" '(:right)))
      (is (< (third (nth tip (solid-vertices h))) 137)))
    (let ((h (make-hand-alone)))
      (pose h (hand-pose "pointing" '(:right)))
      (is-near (third (nth tip (solid-vertices *the-hand*))) (third (nth tip (solid-vertices h))) 1d-9))))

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
  ;; each joint alone, as far as the hand bends today without crossing its level-2 surface
  ;; (README: past these the volume solve or the neighbouring finger stops it)
  (let ((h (make-hand-alone)))
    (dolist (j '(("right-index-mcp" :y 60) ("right-middle-mcp" :y 70) ("right-little-mcp" :y 70)
                 ("right-index-mcp" :y -15) ("right-index-mcp" :z 20) ("right-little-mcp" :z -20)
                 ("right-middle-pip" :y 100) ("right-little-pip" :y 90) ("right-ring-dip" :y 90)
                 ("right-index-dip" :y -10)
                 ("right-thumb-cmc" :x -45) ("right-thumb-cmc" :y 60) ("right-thumb-cmc" :z 20)
                 ("right-thumb-mcp" :z -50) ("right-thumb-ip" :z -80) ("right-thumb-ip" :z 20)))
      (reset-pose h)
      (pose h (list j))
      (is-equal (list j 0) (list j (self-crossings h :level 2))))))
