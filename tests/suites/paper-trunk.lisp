;;; examples/paper-trunk.lisp: the paper's trunk, stage by stage.  The face count adds up
;;; the way the example's header says (44, 38, 50, 86, 116, 147), the connection faces have
;;; the vertex counts the paper asks for (hexagonal shoulders and neck after glue deletes
;;; vertices of the chest, ten vertices at the chest face, Q6 and Q7), and the whole is a
;;; closed polyhedron that subdivides without crossing itself.

(defvar *paper-trunk-load-only* t)
(load "examples/paper-trunk.lisp")

(defvar *trunk* (make-paper-trunk) "The trunk, built once for the checks that only read it.")

(defun degree-counts (solid)
  "((degree . how many faces) ...) of SOLID, by ascending degree."
  (let ((counts nil))
    (dolist (f (solid-faces solid))
      (let ((e (assoc (length f) counts)))
        (if e (incf (cdr e)) (push (cons (length f) 1) counts))))
    (sort counts #'< :key #'car)))

(defun face-through (solid point)
  "The vertex count of the one face of SOLID within 0.5 of POINT that is not a quad or
triangle (a connection face), or the list of candidates when there is not exactly one."
  (let ((big (remove-if (lambda (k) (<= (length (nth k (solid-faces solid))) 4))
                        (faces-near solid point 0.5))))
    (if (= (length big) 1) (length (nth (first big) (solid-faces solid))) big)))

(deftest paper-trunk-seven-heptagons ()
  ;; the chest alone: 7 plates of 7 points skinned, 6 bands of 7 quads and two caps
  (let ((plain (skin (mirrored *chest*) :name "chest")))
    (is-equal 7 (length (mirrored *chest*)))
    (is (every (lambda (p) (= 7 (length (plate-points p)))) (mirrored *chest*)))
    ;; each in a plane x = const
    (is (every (lambda (p) (let ((x (first (first (plate-points p)))))
                             (every (lambda (q) (= x (first q))) (plate-points p))))
               (mirrored *chest*)))
    (is-equal '(-19.0 -12.0 -6.0 0.0 6.0 12.0 19.0)
              (mapcar (lambda (p) (first (first (plate-points p)))) (mirrored *chest*)))
    (is-equal 44 (solid-face-count plain))
    (is-equal 49 (solid-vertex-count plain))
    (is-equal '((4 . 42) (7 . 2)) (degree-counts plain))))

(deftest paper-trunk-stages-add-up-to-147 ()
  (let* ((chest (paper-chest))
         (a (rename-face (glue chest (paper-shoulder :right)) "end" "right-shoulder"))
         (b (rename-face (glue a (paper-shoulder :left) :at "start") "end" "left-shoulder"))
         (c (rename-face (glue b (paper-neck) :at "neck") "end" "head"))
         (d (glue c (paper-abdomen) :at "abdomen"))
         (e (glue c (paper-abdomen) (paper-waist) :at "abdomen")))
    ;; merging 4 faces into the neck octagon and 4 into the abdomen 10-gon
    (is-equal 38 (solid-face-count chest))
    (is-equal '((4 . 34) (7 . 2) (8 . 1) (10 . 1)) (degree-counts chest))
    (is-equal 44 (solid-face-count a))
    (is-equal 50 (solid-face-count b))
    (is-equal 86 (solid-face-count c))
    (is-equal 116 (solid-face-count d))
    (is-equal 147 (solid-face-count e))
    (is-equal 147 (solid-face-count *trunk*))
    ;; the waist alone: 4 bands of 6 and 2 caps, less 3 merged into its top; its leg
    ;; faces are single quads, renamed
    (is-equal 23 (solid-face-count (paper-waist)))
    (is-equal '((4 . 20) (6 . 2) (10 . 1)) (degree-counts (paper-waist)))))

(deftest paper-trunk-deletes-chest-vertices-to-match ()
  ;; each shoulder deletes one vertex of the chest (7 -> 6), the neck two (8 -> 6): the
  ;; vertex count of every stage is the vertices added minus those deleted
  (let* ((chest (paper-chest))
         (a (glue chest (paper-shoulder :right))))
    ;; 49 less the one inside the neck face (the abdomen face has none inside)
    (is-equal 48 (solid-vertex-count chest))
    ;; a joint solid adds its 6 ring vertices; one of the cap's 7 is deleted
    (is-equal (+ 48 6 -1) (solid-vertex-count a))
    ;; a deleted vertex turns a quad into a triangle
    (is-equal 1 (cdr (assoc 3 (degree-counts a))))
    (is-equal 2 (length (remove-if-not (lambda (f) (= 7 (length f))) (solid-faces chest))))
    (is-equal 1 (length (remove-if-not (lambda (f) (= 7 (length f))) (solid-faces a))))
    ;; the whole trunk: four triangles (one per shoulder, two at the neck), no heptagon left
    (is-equal '((3 . 4) (4 . 138) (6 . 5)) (degree-counts *trunk*))
    ;; chest, two joint rings less one each, the neck's rings less two, the abdomen's
    ;; rings, the waist's five sections
    (is-equal (+ 48 (- 6 1) (- 6 1) (- (* 6 6) 2) (* 3 10) (* 5 6))
              (solid-vertex-count *trunk*))
    (is-equal 152 (solid-vertex-count *trunk*))))

(deftest paper-trunk-connection-faces ()
  (is-equal '("right-shoulder" "left-shoulder" "head" "left-side" "right-side"
              "left-leg" "right-leg")
            (solid-face-names *trunk*))
  ;; hexagons where the arms and the head join
  (is-equal 6 (face-through *trunk* '(20.0 -1.0 137.5)))
  (is-equal 6 (face-through *trunk* '(-20.0 -1.0 137.5)))
  (is-equal 6 (face-through *trunk* '(0 0.2 155.6)))
  (is-equal '("chest" "neck" "abdomen" "waist") (solid-parts *trunk*))
  (is-equal '("right-shoulder" "left-shoulder") (solid-joints *trunk*)))

(deftest paper-trunk-equal-counts-glued-directly ()
  ;; chest face, Q6, Q7 and the waist's top have ten vertices: no resampling there
  (let ((rings (mapcar #'transverse *abdomen*)))
    (is-equal '(10 10 10) (mapcar (lambda (p) (length (plate-points p))) rings))
    (is-equal '(nil t nil) (mapcar #'plate-control-p rings))
    ;; every ring is a simple loop round its centre: the angles of its points turn once
    (dolist (p rings)
      (let* ((c (plate-center p))
             (turn 0))
        (let ((pts (plate-points p)))
          (dotimes (i (length pts))
            (let* ((a (nth i pts)) (b (nth (mod (+ i 1) (length pts)) pts))
                   (u (atan (- (second a) (second c)) (- (first a) (first c))))
                   (v (atan (- (second b) (second c)) (- (first b) (first c))))
                   (d (- v u)))
              (when (> d pi) (decf d (* 2 pi)))
              (when (< d (- pi)) (incf d (* 2 pi)))
              (incf turn d))))
        (is-near (* 2 pi) (abs turn) 1d-9))))
  (let ((d (glue (paper-chest) (paper-abdomen) :at "abdomen")))
    ;; 48 + 30 ring vertices: nothing added or deleted at the abdomen face
    (is-equal 78 (solid-vertex-count d))
    ;; the chest's 38 less its abdomen face, a glue band of 10, 2 bands of 10 and Q7
    (is-equal (+ 38 -1 10 20 1) (solid-face-count d))
    (is-equal '((4 . 64) (7 . 2) (8 . 1) (10 . 1)) (degree-counts d))))

(deftest paper-trunk-closed-and-smooth ()
  (is-equal 2 (solid-euler *trunk*))
  (is-equal (* 2 (solid-edge-count *trunk*))
            (apply #'+ (mapcar #'length (solid-faces *trunk*))))
  (let ((s (subdivide *trunk* 1)))
    ;; F' = F + E + V
    (is-equal (+ 147 297 152) (solid-face-count s))
    (is-equal (* 2 297) (solid-vertex-count s))
    (is-equal 2 (solid-euler s)))
  (is-equal 0 (self-crossings *trunk*))
  (is-equal 0 (self-crossings *trunk* :level 1))
  (is-equal 0 (self-crossings *trunk* :level 2)))

(deftest paper-trunk-is-a-mans ()
  ;; the chest about 36 cm wide and 24 deep on the subdivided surface; a trunk's volume
  (let* ((s (subdivide *trunk* 1))
         (chest (section-extent s 127 :level 0)))
    (is (< 34 (first chest) 38))
    (is (< 22 (second chest) 26))
    (is (< 30000 (solid-volume s) (solid-volume *trunk*) 45000)))
  (let ((b (solid-bounds *trunk*)))
    (is-near 40.0 (- (first (second b)) (first (first b))) 1d-9)
    (is (< 75 (- (third (second b)) (third (first b))) 80))))
