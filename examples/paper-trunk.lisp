;;; paper-trunk.lisp -- the trunk built the way the paper builds it, as one initial
;;; polyhedron of exactly 147 faces, subdivided once and drawn with the control polyhedron
;;; over the surface (front and three-quarter views).
;;; Run from the repository root:  ./dessin examples/paper-trunk.lisp [OUTPUT-FOLDER]
;;; (it writes paper-trunk-front.png, paper-trunk-three-quarter.png and the small
;;; paper-trunk.png there; the last is the picture committed beside this file).
;;;
;;; The chest is skinned from seven sagittal heptagons P1..P7 (plates in the planes x = 0,
;;; +-6, +-12, +-19, seven points each, from the bottom of the front round the top to the
;;; bottom of the back).  Its top faces between x = -6 and 6 are merged into the neck
;;; connection face (an octagon); gluing the hexagonal neck onto it deletes two vertices
;;; of the chest polyhedron (the middle ones at the front and back, on its shortest edges)
;;; so that the counts match.  Its end caps are the shoulder faces
;;; (heptagons); gluing a hexagonal joint solid (a null solid) onto each deletes one vertex,
;;; so the shoulder connection faces are hexagons like the arms' plates.  Its bottom faces
;;; between x = -12 and 12 are merged into the abdomen connection face, a 10-gon.  The
;;; abdomen, three transverse 10-gons through the crossings of their planes with the
;;; sagittal planes x = 0, +-w/2, +-w, has the deformation-control plate Q6 and ends in Q7,
;;; the connection face with the waist; the chest face, Q6 and Q7 all have ten vertices and
;;; are glued directly, and so is the waist (the pelvis: five sagittal hexagons, its top
;;; faces merged into a 10-gon, its leg faces the bottom quads of its outer bands).  The
;;; neck's last ring, Q10, is the connection face with the head.
;;;
;;; How 147 adds up (every glue removes the two faces it joins and adds a band of quads, one
;;; per vertex of the loop; a deleted vertex turns a quad into a triangle, keeping the count):
;;;   chest: 6 bands x 7 quads + 2 caps                          44
;;;          neck face (4 faces -> 1), abdomen face (4 -> 1)      -6   = 38
;;;   shoulders: per side, a band of 6 and the joint solid's outer face, less the cap
;;;                                                           2 x +6   = 50
;;;   neck:  6 hexagonal rings up to Q10: glue band 6 + 5 bands x 6 + Q10, less the
;;;          chest's neck face                                   +36   = 86
;;;   abdomen: 3 rings of 10 (Q6 the second, Q7 the last): glue band 10 + 2 bands x 10
;;;          + Q7, less the chest's abdomen face                 +30   = 116
;;;   waist: 4 bands x 6 + 2 side caps = 26, its top (4 faces -> 1) leaves 23; gluing it
;;;          to Q7 removes Q7 and its top face and adds a band of 10
;;;                                                              +31   = 147

(defun out (name) (format nil "~a/~a" (or (first *args*) ".") name))

(defun sagittal (x yz &key control)
  "The plate in the plane x = X through the points YZ, a list of (y z)."
  (plate (mapcar (lambda (p) (list x (first p) (second p))) yz) :control control))

(defun mirrored (half)
  "Plates in the planes of HALF, a list of (x ((y z) ...)) for x >= 0 from the middle
outward, and of their mirror images, in order from the figure's left to its right."
  (append (mapcar (lambda (s) (sagittal (- (first s)) (second s)))
                  (reverse (if (zerop (first (first half))) (rest half) half)))
          (mapcar (lambda (s) (sagittal (first s) (second s))) half)))

(defun faces-on (solid points)
  "Indices of SOLID's faces all of whose vertices are among POINTS."
  (let ((inside (mapcar (lambda (v)
                          (some (lambda (p) (< (reduce #'+ (mapcar (lambda (a b) (abs (- a b))) v p))
                                               1d-9))
                                points))
                        (solid-vertices solid)))
        (result nil)
        (i 0))
    (dolist (f (solid-faces solid) (nreverse result))
      (when (every (lambda (k) (nth k inside)) f) (push i result))
      (incf i))))

(defun merge-faces (solid plates indices name)
  "SOLID with the faces spanned by the points at INDICES of PLATES merged into the
connection face NAME."
  (let ((faces (faces-on solid (mapcan (lambda (p)
                                         (mapcar (lambda (k) (nth k (plate-points p))) indices))
                                       plates))))
    (connection solid faces :name name)))

;;; The seven sagittal sections P4..P7 (x = 0, 6, 12, 19; P1..P3 are their mirror images):
;;; bottom-front (the lowest rib in front), front (the chest), top-front (the collar bone),
;;; top (the shoulder line), top-back, back (the shoulder blade), bottom-back.  After one
;;; subdivision the chest is about 36 cm wide and 24 cm deep; the outer sections are the
;;; shoulders, where the arms join.
(defparameter *chest*
  '((0.0  ((10.0 110.0) (13.3 127.0) (7.0 142.5) (0.0 146.5) (-7.0 148.5) (-12.5 131.0) (-10.0 110.0)))
    (6.0  ((9.5 110.0) (13.8 126.5) (6.5 143.0) (0.0 146.3) (-6.5 147.8) (-12.8 131.0) (-9.5 110.0)))
    (12.0 ((6.0 110.5) (11.5 127.0) (5.0 142.0) (0.0 145.0) (-5.5 144.5) (-11.0 131.0) (-6.0 110.5)))
    (19.0 ((3.5 129.5) (5.5 137.0) (3.0 143.5) (-1.0 145.0) (-5.0 143.5) (-7.5 137.0) (-5.0 129.5)))))

;;; The abdomen's transverse sections as (z w front back control): ten points, where the
;;; plane z crosses the sagittal planes x = 0, +-w/2, +-w at the front (y of FRONT, for
;;; x = 0, w/2, w) and at the back.  Q6 is the third, the deformation-control plate; Q7 the
;;; last, the connection face with the waist.
(defparameter *abdomen*
  '((106.5 13.2 (11.2 10.6 6.3) (-9.3 -9.2 -6.2) nil)
    (102.0 14.2 (11.8 11.0 6.5) (-8.8 -9.0 -6.4) t)      ; Q6
    (97.5  15.0 (11.5 10.6 6.3) (-9.6 -10.0 -6.8) nil)))  ; Q7

(defun transverse (spec)
  (destructuring-bind (z w front back control) spec
    (let ((xs (list 0 (/ w 2) w)))
      ;; round the ring: the front from x = 0 to the right side, the back from the right
      ;; side to the left, the front from the left side back toward x = 0
      (plate (append (mapcar (lambda (x y) (list x y z)) xs front)
                     (reverse (mapcar (lambda (x y) (list x y z)) xs back))
                     (mapcar (lambda (x y) (list (- x) y z)) (rest xs) (rest back))
                     (reverse (mapcar (lambda (x y) (list (- x) y z)) (rest xs) (rest front))))
             :control control))))

;;; The waist (the pelvis) from five sagittal hexagons at x = 0, 7.5, 15 (and mirrored):
;;; top-front, front, bottom-front, bottom-back, buttock, top-back.
(defparameter *waist*
  '((0.0  ((11.0 94.0) (10.0 88.0) (6.0 80.5) (-9.0 80.5) (-13.0 87.5) (-10.5 94.0)))
    (7.5  ((10.5 94.0) (9.5 87.5) (7.5 80.0) (-11.0 80.0) (-14.5 87.5) (-10.0 94.0)))
    (15.0 ((6.3 94.5) (6.5 88.0) (5.0 82.0) (-6.5 82.0) (-9.0 88.0) (-6.8 94.5)))))

;;; The neck: six hexagons from its base to Q10, the connection face with the head, each
;;; (centre rx ry control); tilted forward like the neck face on the chest.
(defparameter *neck*
  '(((0 -0.4 147.6) 7.0 6.8 nil)
    ((0 -0.3 149.3) 6.7 6.6 nil)
    ((0 -0.2 151.0) 6.5 6.5 nil)
    ((0 -0.1 152.7) 6.5 6.5 t)        ; the neck's control plate
    ((0 0.0 154.3) 6.6 6.7 nil)
    ((0 0.2 156.0) 6.8 7.0 nil)))     ; Q10

(defun paper-chest ()
  "The chest: the seven heptagons skinned from the left shoulder (face \"start\") to the
right (\"end\"), with the connection faces neck (its top faces between x = -6 and 6, an
octagon) and abdomen (its bottom faces between x = -12 and 12, a 10-gon)."
  (let* ((p (mirrored *chest*))
         (chest (skin p :name "chest"))
         (chest (merge-faces chest (subseq p 2 5) '(2 3 4) "neck")))
    (merge-faces chest (subseq p 1 6) '(0 6) "abdomen")))

(defun paper-neck ()
  "The neck, skinned through the hexagons of *NECK*; its end face is Q10."
  (skin (mapcar (lambda (r)
                  (regular-plate 6 (second r) :radius-y (third r) :center (first r)
                                 :normal '(0 0.35 1) :control (fourth r)))
                *neck*)
        :name "neck"))

(defun paper-shoulder (side)
  "The hexagonal joint solid (a null solid) at the :RIGHT or :LEFT shoulder face, facing
out along x: the arm, made of hexagons, would be glued on its outer face."
  (let ((s (if (eq side :right) 1 -1)))
    (null-solid (regular-plate 6 6.6 :radius-y 7.8 :center (list (* s 20.0) -1.0 137.5)
                               :normal (list s 0 0))
                :name (format nil "~(~a~)-shoulder" side)
                :pivot (list (* s 18.0) -1.0 138.5))))

(defun paper-abdomen ()
  "The abdomen, skinned through the four 10-gons of *ABDOMEN*: Q6 its control plate, Q7
(its end face) the connection face with the waist."
  (skin (mapcar #'transverse *abdomen*) :name "abdomen"))

(defun paper-waist ()
  "The waist, skinned from its left side to its right: its side caps renamed left-side and
right-side, its top faces merged into the 10-gon \"start\" (to be glued below Q7), and
the leg faces left-leg and right-leg, the bottom quads of its outer bands (a thigh of
more vertices glued there adds vertices on their edges, as the paper's Fig. 2b does)."
  (let* ((w (mirrored *waist*))
         (waist (skin w :name "waist"))
         (waist (rename-face waist "start" "left-side"))
         (waist (rename-face waist "end" "right-side"))
         (waist (merge-faces waist w '(0 5) "start"))
         (waist (merge-faces waist (subseq w 0 2) '(2 3) "left-leg")))
    (merge-faces waist (subseq w 3 5) '(2 3) "right-leg")))

(defun make-paper-trunk ()
  "The paper's trunk: chest, neck, shoulder joint solids, abdomen and waist, one
polyhedron of 147 faces with the connection faces head (Q10), right- and left-shoulder,
left- and right-leg (and the waist's two side caps)."
  (let ((trunk (paper-chest)))
    ;; the hexagonal joint solids on the heptagonal caps: glue deletes one vertex each.
    ;; (A glue's "end" is its last solid's end face, and A's own "end" loses its name,
    ;; so each new "end" is renamed at once and the shoulders are glued before the neck.)
    (setq trunk (rename-face (glue trunk (paper-shoulder :right)) "end" "right-shoulder"))
    (setq trunk (rename-face (glue trunk (paper-shoulder :left) :at "start")
                             "end" "left-shoulder"))
    ;; the hexagonal neck on the octagonal neck face: glue deletes two vertices of the chest
    (setq trunk (rename-face (glue trunk (paper-neck) :at "neck") "end" "head"))
    ;; chest face, Q6 and Q7 have ten vertices each, and so has the waist's top: glued
    ;; directly, nothing resampled
    (glue trunk (paper-abdomen) (paper-waist) :at "abdomen")))

;;; Loaded with *PAPER-TRUNK-LOAD-ONLY* true (as the test suite does), the file only
;;; defines the functions above; run as a script it prints the counts and draws.
(defvar *paper-trunk-load-only* nil)

(unless *paper-trunk-load-only*
(let* ((trunk (make-paper-trunk))
       (surface (subdivide trunk 1)))
  (format t "paper trunk: ~a faces, ~a vertices, ~a edges, Euler characteristic ~a~%"
          (solid-face-count trunk) (solid-vertex-count trunk) (solid-edge-count trunk)
          (solid-euler trunk))
  (format t "faces by degree: ~a~%"
          (let ((counts nil))
            (dolist (f (solid-faces trunk))
              (let ((e (assoc (length f) counts)))
                (if e (incf (cdr e)) (push (cons (length f) 1) counts))))
            (sort counts #'< :key #'car)))
  (format t "connection faces: ~a~%" (solid-face-names trunk))
  (format t "parts: ~a; joints: ~a~%" (solid-parts trunk) (solid-joints trunk))
  (format t "after one subdivision: ~a faces, ~a vertices~%"
          (solid-face-count surface) (solid-vertex-count surface))
  (let ((chest (section-extent surface 127 :level 0)))
    (format t "chest at z = 127 after one subdivision: ~,1f cm wide, ~,1f cm deep~%"
            (first chest) (second chest)))
  (format t "volume: control ~,2f L, surface ~,2f L~%"
          (/ (solid-volume trunk) 1000) (/ (solid-volume surface) 1000))
  ;; the front and three-quarter views at 800 x 800, and a small three-quarter view (the
  ;; README's picture, examples/paper-trunk.png)
  (dolist (picture '(("paper-trunk-front.png" :front 800)
                     ("paper-trunk-three-quarter.png" :three-quarter 800)
                     ("paper-trunk.png" :three-quarter 360)))
    (destructuring-bind (name view size) picture
      (let ((path (out name)))
        (render surface path :view view :overlay trunk :width size :height size)
        (format t "wrote ~a (~a x ~a)~%" path size size))))))
