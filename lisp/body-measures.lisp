;;; body-measures.lisp -- measuring the figure of body.lisp as an anthropometrist would, on
;;; its surface subdivided twice: horizontal sections and their convex hulls (a tape measure
;;; spans the hollows of a section, so a girth is the perimeter of the hull), breadths and
;;; depths, heights, and the joint-centre distances from the joints' pivots.  BODY-MEASURES
;;; uses the kernel's SECTION-GIRTH and SECTION-EXTENT; the Lisp sections below (MEASURE-MESH,
;;; SECTION-MEASURE, CONVEX-HULL) are the same tape measure written out, to check the kernel
;;; and to measure any solid by hand.
;;;
;;; A mesh is read once into a MEASURE-MESH: (vertices faces zranges), vertices a vector of
;;; #(x y z), faces a vector of vectors of vertex indices, zranges a vector of (zmin . zmax).

(require "body")

(defun measure-mesh (solid)
  "SOLID's posed vertices and faces as vectors, with each face's z range, for sectioning."
  (let* ((v (map 'vector (lambda (p) (coerce p 'vector)) (solid-vertices solid)))
         (f (map 'vector (lambda (face) (coerce face 'vector)) (solid-faces solid)))
         (r (map 'vector (lambda (face)
                           (let ((lo 1d300) (hi -1d300))
                             (dotimes (k (length face) (cons lo hi))
                               (let ((z (aref (aref v (aref face k)) 2)))
                                 (when (< z lo) (setq lo z))
                                 (when (> z hi) (setq hi z))))))
                 f)))
    (list v f r)))

(defun section-points (mesh z &optional keep)
  "The points (x y) where the horizontal plane at height Z crosses the edges of MESH's
faces, those for which KEEP (a function of x and y, or nil for all) holds."
  (let ((v (first mesh)) (f (second mesh)) (r (third mesh)) (result nil))
    (dotimes (i (length f) result)
      (let ((range (aref r i)))
        (when (and (<= (car range) z) (< z (cdr range)))
          (let* ((face (aref f i)) (n (length face)))
            (dotimes (k n)
              (let* ((a (aref v (aref face k)))
                     (b (aref v (aref face (mod (+ k 1) n))))
                     (za (aref a 2)) (zb (aref b 2)))
                (when (or (and (<= za z) (< z zb)) (and (<= zb z) (< z za)))
                  (let* ((u (/ (- z za) (- zb za)))
                         (x (+ (aref a 0) (* u (- (aref b 0) (aref a 0)))))
                         (y (+ (aref a 1) (* u (- (aref b 1) (aref a 1))))))
                    (when (or (null keep) (funcall keep x y))
                      (push (list x y) result))))))))))))

(defun hull-cross (o a b)
  (- (* (- (first a) (first o)) (- (second b) (second o)))
     (* (- (second a) (second o)) (- (first b) (first o)))))

(defun convex-hull (points)
  "The convex hull of the 2-D POINTS, counter-clockwise (Andrew's monotone chain)."
  (let ((sorted (sort (copy-list points)
                      (lambda (p q) (or (< (first p) (first q))
                                        (and (= (first p) (first q)) (< (second p) (second q)))))))
        (lower nil) (upper nil))
    (dolist (p sorted)
      (loop while (and (rest lower) (<= (hull-cross (second lower) (first lower) p) 0))
            do (pop lower))
      (push p lower))
    (dolist (p (reverse sorted))
      (loop while (and (rest upper) (<= (hull-cross (second upper) (first upper) p) 0))
            do (pop upper))
      (push p upper))
    (append (reverse (rest lower)) (reverse (rest upper)))))

(defun hull-perimeter (hull)
  "The perimeter of the closed polygon HULL, a list of points (x y)."
  (let ((sum 0d0))
    (loop for (p . more) on hull
          for q = (if more (first more) (first hull))
          do (setq sum (+ sum (sqrt (+ (expt (- (first q) (first p)) 2)
                                       (expt (- (second q) (second p)) 2))))))
    sum))

(defun section-measure (mesh z &optional keep)
  "(girth breadth depth) of the horizontal section of MESH at Z restricted by KEEP: the
convex hull's perimeter and the section's extents along x and y; nil when the plane misses."
  (let ((pts (section-points mesh z keep)))
    (when (rest (rest pts))
      (list (hull-perimeter (convex-hull pts))
            (- (reduce #'max pts :key #'first) (reduce #'min pts :key #'first))
            (- (reduce #'max pts :key #'second) (reduce #'min pts :key #'second))))))

(defun section-max (mesh z0 z1 index &optional keep (step 0.5))
  "The largest element INDEX (0 girth, 1 breadth, 2 depth) of the sections of MESH from Z0
to Z1 every STEP centimetres."
  (let ((best 0d0))
    (loop for z from z0 to z1 by step
          do (let ((m (section-measure mesh z keep)))
               (when (and m (> (nth index m) best)) (setq best (nth index m)))))
    best))

(defun sagittal-low-point (mesh zmin)
  "The lowest height above ZMIN where the midsagittal plane x = 0 meets MESH (the crotch)."
  (let ((v (first mesh)) (f (second mesh)) (low 1d300))
    (dotimes (i (length f) low)
      (let* ((face (aref f i)) (n (length face)))
        (dotimes (k n)
          (let* ((a (aref v (aref face k)))
                 (b (aref v (aref face (mod (+ k 1) n))))
                 (xa (aref a 0)) (xb (aref b 0)))
            (when (or (and (<= xa 0) (< 0 xb)) (and (<= xb 0) (< 0 xa)))
              (let ((z (+ (aref a 2) (* (/ (- xa) (- xb xa)) (- (aref b 2) (aref a 2))))))
                (when (and (> z zmin) (< z low)) (setq low z))))))))))

(defun mesh-extent (mesh axis keep)
  "The extent along AXIS (0, 1, 2) of MESH's vertices for which KEEP (of x y z) holds."
  (let ((lo 1d300) (hi -1d300))
    (dotimes (i (length (first mesh)) (- hi lo))
      (let ((p (aref (first mesh) i)))
        (when (funcall keep (aref p 0) (aref p 1) (aref p 2))
          (setq lo (min lo (aref p axis)) hi (max hi (aref p axis))))))))

(defun pivot-distance (a b)
  (sqrt (reduce #'+ (mapcar (lambda (p q) (expt (- p q) 2)) a b))))

(defparameter *body-reference-measures*
  ;; (name man woman), cm
  '(("stature" 175.6 162.8) ("arm span" 181.4 166.0) ("chest girth" 105.9 94.7)
    ("chest depth" 25.4 24.7) ("waist girth" 94.1 86.1) ("waist breadth" 32.6 30.0)
    ("hip breadth" 34.6 35.4) ("buttock depth" 24.6 23.3) ("crotch height" 84.6 78.2)
    ("thigh girth" 62.5 61.6) ("calf girth" 39.2 37.3) ("foot length" 27.1 24.6)
    ("neck girth" 39.8 33.0) ("head breadth" 15.4 14.8) ("head length" 20.0 19.0)
    ("thigh HJC-KJC" 42.6 39.5) ("shank KJC-AJC" 44.4 42.7) ("upper arm SJC-EJC" 28.4 26.4)
    ("forearm EJC-WJC" 27.1 24.4))
  "The reference measures of MAKE-BODY's two sexes, as (name man woman) in cm.  The man's
are the ANSUR II male means, his joint centres de Leva's (1996) scaled to 175.6 cm; the
woman's the female means, and her joint centres his times the survey's female / male ratio
of the same segment's landmark length (acromion-radiale, radiale-stylion,
trochanterion-epicondyle, epicondyle-malleolus), de Leva's women not being the survey's.
BODY-REFERENCE adds the volume: the mean mass over *BODY-DENSITY*.")

(defparameter *body-measure-places*
  ;; cm above the floor: the nipple, the navel, the range of the hip's and buttock's widest
  ;; sections, the calf's, the head's (breadth, length), the foot's section, and the point
  ;; on the neck's axis below the larynx with its forward tilt; the woman's are the man's
  ;; moved to her landmark heights (bustpoint 117.2, navel 98.0, crotch 78.2, chin 140.6,
  ;; vertex 162.8, ...)
  '((:male :nipple 129.1 :navel 105.7 :hip (86 100) :calf (20 45) :head (160 172)
     :head-length (166 172) :foot 5.6 :neck ((0 -0.2 150.0) 16.7))
    (:female :nipple 117.2 :navel 98.0 :hip (79.8 93.0) :calf (18.5 42.5) :head (148.1 159.4)
     :head-length (153.8 159.4) :foot 4.8 :neck ((0 -0.17 138.8) 16.7)))
  "Where BODY-MEASURES takes each measure of the two sexes, at their mean stature.")

(defun body-reference-entry (sex key)
  "The sex's :measures, as (name value), or its :at, the places of *BODY-MEASURE-PLACES*."
  (if (eq key :measures)
      (mapcar (lambda (m) (list (first m) (if (eq sex :female) (third m) (second m))))
              *body-reference-measures*)
      (rest (assoc sex *body-measure-places*))))

(defparameter *body-girth-measures*
  '("chest girth" "chest depth" "waist girth" "waist breadth" "hip breadth" "buttock depth"
    "thigh girth" "calf girth" "neck girth")
  "The measures a figure's mass changes: for a mass other than its sex's at its height,
BODY-REFERENCE gives them only as a guide.")

(defparameter *body-mass-lengths* '("arm span")
  "Lengths that a figure's mass changes too: the arms of a heavier figure leave wider
shoulders (so that they hang clear of its flanks), which lengthens the span; for a mass other
than the mean BODY-REFERENCE gives the mean's as a guide.")

(defun body-reference (&key (sex :male) height mass)
  "The reference measures of the figure (MAKE-BODY :SEX SEX :HEIGHT HEIGHT :MASS MASS), as
(name value checked) in the order of BODY-MEASURES: the sex's means with the lengths scaled
by the height over the sex's mean stature, and the volume MASS / *BODY-DENSITY* litres.  With
a MASS other than the mean at that height (the mean mass times the cube of the height ratio),
the girths, breadths and depths are a guide (CHECKED nil): the mean's scaled by the square
root of the mass ratio, as if the figure widened evenly; so is the arm span (the mean's).  The
lengths stay checked: a heavier figure is no taller, its head, feet and bones no longer."
  (let* ((stature (body-sex-entry sex :stature))
         (k (/ (or height stature) stature))
         (mean (* (body-sex-entry sex :mass) k k k))
         (mass (or mass mean))
         (ratio (/ mass mean))
         (even (< (abs (- ratio 1)) 1d-9)))
    (append (mapcar (lambda (m)
                      (let ((girth (member (first m) *body-girth-measures* :test #'string=))
                            (span (member (first m) *body-mass-lengths* :test #'string=)))
                        (list (first m)
                              (* (second m) k (if girth (sqrt ratio) 1))
                              (or even (not (or girth span))))))
                    (body-reference-entry sex :measures))
            (list (list "volume L" (/ mass *body-density*) t)))))

(defparameter *body-reference*
  (mapcar (lambda (r) (list (first r) (second r))) (body-reference))
  "The average man's reference measures as (name value): BODY-REFERENCE of the default figure.")

(defun scan-max (f z0 z1 &optional (step 0.5))
  "The largest value of F (a function of a height) from Z0 to Z1 every STEP."
  (let ((best 0d0))
    (loop for z from z0 to z1 by step
          do (setq best (max best (funcall f z))))
    best))

(defparameter *trunk-parts* '("chest" "neck" "head" "abdomen" "pelvis")
  "The parts on the midline, whose midsagittal section runs from the crown to the crotch.")


(defun body-measures (body &key (sex :male) height)
  "Measure BODY (a figure of MAKE-BODY at rest, of SEX and HEIGHT) as in BODY-REFERENCE,
returning (name value) in the same order.  The surface is BODY subdivided twice; sections are
the kernel's SECTION-GIRTH and SECTION-EXTENT (the convex hull of a plane section, as a tape
spans hollows), joint centres its JOINT-PIVOT.  The places are the sex's in
*BODY-MEASURE-PLACES*, scaled by HEIGHT over the sex's mean stature: chest at the nipple, waist
at the navel; hip breadth and buttock depth the widest and deepest sections of the hip
range; the crotch where the midsagittal section of the trunk ends below; the thigh the
largest girth of the right thigh within 6 cm below the crotch (the gluteal furrow), the calf
the right shank's largest over the calf range; foot length along the right foot's midline
plane; the neck perpendicular to the neck below the larynx; head breadth and length the
largest extents of the head's sections through the brain case (from the brow up, so the nose
does not count)."
  (let* ((stature (body-sex-entry sex :stature))
         (k (/ (or height stature) stature))
         (at (body-reference-entry sex :at))
         (s (subdivide body 2))
         (bounds (solid-bounds s))
         (top (third (second bounds)))
         (crotch (- top (second (section-extent s 0 :level 0 :axis :x :part *trunk-parts*))))
         (chest-z (* k (getf at :nipple)))
         (waist-z (* k (getf at :navel)))
         (extent (lambda (z) (section-extent s z :level 0)))
         (head (lambda (z) (section-extent s z :level 0 :part "head")))
         (p (lambda (name) (joint-pivot body name))))
    (flet ((range (key) (mapcar (lambda (z) (* k z)) (getf at key))))
      (list (list "stature" (- top (third (first bounds))))
            (list "arm span" (- (first (second bounds)) (first (first bounds))))
            (list "chest girth" (section-girth s chest-z :level 0))
            (list "chest depth" (second (funcall extent chest-z)))
            (list "waist girth" (section-girth s waist-z :level 0))
            (list "waist breadth" (first (funcall extent waist-z)))
            (list "hip breadth" (apply #'scan-max (lambda (z) (first (funcall extent z))) (range :hip)))
            (list "buttock depth" (apply #'scan-max (lambda (z) (second (funcall extent z)))
                                         (range :hip)))
            (list "crotch height" crotch)
            (list "thigh girth" (scan-max (lambda (z) (section-girth s z :level 0 :part "right-thigh"))
                                          (- crotch (* k 6)) (- crotch (* k 1))))
            (list "calf girth" (apply #'scan-max
                                      (lambda (z) (section-girth s z :level 0 :part "right-shank"))
                                      (range :calf)))
            (list "foot length" (first (section-extent s (* k (getf at :foot)) :level 0 :axis :x
                                                       :part "right-foot")))
            (list "neck girth" (neck-girth s k (getf at :neck)))
            (list "head breadth" (apply #'scan-max (lambda (z) (first (funcall head z)))
                                        (append (range :head) '(0.25))))
            (list "head length" (apply #'scan-max (lambda (z) (second (funcall head z)))
                                       (append (range :head-length) '(0.25))))
            (list "thigh HJC-KJC" (pivot-distance (funcall p "right-hip") (funcall p "right-knee")))
            (list "shank KJC-AJC" (pivot-distance (funcall p "right-knee") (funcall p "right-ankle")))
            (list "upper arm SJC-EJC" (pivot-distance (funcall p "right-shoulder")
                                                      (funcall p "right-elbow")))
            (list "forearm EJC-WJC" (pivot-distance (funcall p "right-elbow")
                                                    (funcall p "right-wrist")))
            (list "volume L" (/ (solid-volume s) 1000))))))

(defparameter *neck-measure* (getf (body-reference-entry :male :at) :neck)
  "Where the average man's neck girth is taken: a point on the neck's axis below the larynx
and the neck's forward tilt in degrees; the section is perpendicular to the tilted axis.")

(defun neck-girth (surface &optional (scale 1.0) (place *neck-measure*))
  "The girth of SURFACE's neck part (a subdivided figure) perpendicular to its axis at PLACE,
(point tilt) in centimetres before SCALE (the man's place by default)."
  (let* ((c (mapcar (lambda (u) (* scale u)) (first place)))
         (tilted (rotate surface :x (second place) :center c)))
    (section-girth tilted (third c) :level 0 :part "neck")))

(defun body-measure-table (&key (sex :male) height mass
                             (body (make-body :sex sex :height height :mass mass)) (stream t))
  "Print the measures of BODY (at rest; by default MAKE-BODY of SEX, HEIGHT and MASS) against
BODY-REFERENCE, one line each with the relative difference (a guide row marked so), and
return the rows (name measured reference checked)."
  (let ((table (mapcar (lambda (r ref) (list (first r) (second r) (second ref) (third ref)))
                       (body-measures body :sex sex :height height)
                       (body-reference :sex sex :height height :mass mass))))
    (dolist (row table table)
      (format stream "~&~20a ~8,2f ~8,2f ~7,1f %~a~%" (first row) (second row) (third row)
              (* 100 (/ (- (second row) (third row)) (third row)))
              (if (fourth row) "" "  (guide)")))))

(defun body-measures-off (table &optional (tolerance 0.03))
  "The checked rows of TABLE (rows of BODY-MEASURE-TABLE) off their reference by more than
TOLERANCE (relative)."
  (remove-if-not (lambda (row)
                   (and (fourth row)
                        (> (abs (/ (- (second row) (third row)) (third row))) tolerance)))
                 table))
