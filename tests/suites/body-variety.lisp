;;; Women and men of any size: MAKE-BODY's :sex, :height and :mass.  The average woman
;;; measures within 3 % of the ANSUR II female means on every measure the man is checked on;
;;; a light and a heavy man and woman keep their lengths within 3 % and weigh what they
;;; should (volume = mass / *body-density*); every figure has the same parts, joints and
;;; faces, is its own mirror image, and takes the ten everyday poses without crossing
;;; itself.  The tables are printed.

(require "body-measures")

(defparameter *figures*
  '((:sex :female) (:sex :male :mass 60) (:sex :male :mass 110)
    (:sex :female :mass 50) (:sex :female :mass 95))
  "The figures checked here besides the average man (whose suite is body-measures).")

(defvar *man* (make-body))

(defvar *built* nil "(arguments . figure) of each figure built so far.")

(defun figure-of (args)
  "A copy (TRANSLATE by nothing) of the figure MAKE-BODY builds from ARGS, built once: the
checks below pose and measure the same five figures again and again."
  (let ((hit (assoc args *built* :test #'equal)))
    (unless hit
      (setq hit (cons args (apply #'make-body args)))
      (push hit *built*))
    (translate (cdr hit) 0 0 0)))

(defvar *tables*
  (mapcar (lambda (args)
            (format t "~&~%~{~(~s~) ~}~%" args)
            (list args (apply #'body-measure-table :body (figure-of args) args)))
          *figures*)
  "(make-body-arguments table) of every figure, the table from BODY-MEASURE-TABLE.")

(defun table-of (&rest args) (second (assoc args *tables* :test #'equal)))
(defun measure-of (table name) (second (assoc name table :test #'string=)))

(deftest the-woman-is-within-3-percent ()
  (let ((table (table-of :sex :female)))
    (is-equal 20 (length table))
    ;; every row is checked for her: she is her sex's mean
    (is (every #'fourth table))
    (is-equal nil (body-measures-off table 0.03))))

(deftest light-and-heavy-figures-keep-their-lengths-and-weigh-their-mass ()
  (dolist (entry (rest *tables*))
    (let ((table (second entry)))
      ;; the lengths, head and volume are checked, the girths (and the span) a guide
      (is-equal 10 (count-if #'fourth table))
      (is-equal (list (first entry) nil) (list (first entry) (body-measures-off table 0.03)))
      (let ((mass (getf (first entry) :mass)))
        (is-near (/ mass *body-density*) (measure-of table "volume L") (* 0.03 (/ mass *body-density*)))))))

(deftest mass-widens-the-belly-most ()
  ;; from light to heavy the waist grows, the head barely
  (dolist (sex '(:male :female))
    (let* ((light (table-of :sex sex :mass (if (eq sex :male) 60 50)))
           (heavy (table-of :sex sex :mass (if (eq sex :male) 110 95)))
           (grow (lambda (name) (/ (measure-of heavy name) (measure-of light name)))))
      (is (> (funcall grow "waist girth") 1.3))
      (is (> (funcall grow "chest girth") 1.2))
      (is (> (funcall grow "thigh girth") 1.2))
      (is (< (funcall grow "head breadth") 1.05))
      (is (< (abs (- (funcall grow "stature") 1)) 0.002)))))

(deftest every-figure-has-the-same-parts-joints-and-faces ()
  (dolist (args *figures*)
    (let ((b (figure-of args)))
      (is-equal (solid-parts *man*) (solid-parts b))
      (is-equal (solid-joints *man*) (solid-joints b))
      (is-equal (solid-face-names *man*) (solid-face-names b))
      ;; the same polyhedron but for the palms: glue joins the carpus and the knuckles to
      ;; the palm by resampling, which follows the figure's shape, and may share a corner
      ;; more or less (a vertex of each palm, so at most two in all)
      (is-equal (solid-face-count *man*) (solid-face-count b))
      (is-equal 2 (solid-euler b))
      (is (<= (abs (- (solid-vertex-count *man*) (solid-vertex-count b))) 2)))))

(defun mirror-gap (solid)
  "The largest distance from a vertex of SOLID's control polyhedron, mirrored in x = 0, to
the vertex nearest it."
  (let ((worst 0)
        (points (coerce (solid-vertices solid) 'vector)))
    (dotimes (i (length points) worst)
      (let* ((p (aref points i))
             (m (list (- (first p)) (second p) (third p)))
             (q (aref points (nearest-vertex solid m))))
        (setq worst (max worst (reduce #'+ (mapcar (lambda (a b) (abs (- a b))) m q))))))))

(deftest every-figure-is-its-own-mirror-image ()
  (dolist (args *figures*)
    (is-equal (list args t) (list args (< (mirror-gap (figure-of args)) 1d-9)))))

(deftest the-mean-figures-are-the-defaults ()
  ;; the man's mean mass and stature, given, build the default figure itself
  (is-equal (solid-vertices *man*) (solid-vertices (make-body :sex :male :height 175.6 :mass 85.5)))
  (is-equal (solid-vertices (figure-of '(:sex :female)))
            (solid-vertices (make-body :sex :female :height 162.8 :mass 67.8)))
  ;; without a mass, the figure keeps its build at any height: scaled as a whole
  (let* ((w (figure-of '(:sex :female))) (small (make-body :sex :female :height 150))
         (k (/ 150 162.8)))
    (is-near (* k k k) (/ (solid-volume small) (solid-volume w)) 1d-9)
    (is-near (* k (third (second (solid-bounds w)))) (third (second (solid-bounds small))) 1d-9))
  ;; a mass at another height: the volume still follows the mass
  (let ((tall (make-body :sex :male :height 190 :mass 80)))
    (is-near (/ 80 *body-density*) (/ (solid-volume (subdivide tall 2)) 1000) 2.4)))

(defun make-body-error (&rest args)
  "The message of the error MAKE-BODY signals for ARGS, or nil."
  (handler-case (progn (apply #'make-body args) nil)
    (error (e) (format nil "~a" e))))

(deftest bad-arguments-name-make-body-and-the-argument ()
  (dolist (case '(((:sex :child) "SEX") ((:sex "female") "SEX") ((:sex nil) "SEX")
                  ((:height 0) "HEIGHT") ((:height -170) "HEIGHT") ((:height 1000) "HEIGHT")
                  ((:height "tall") "HEIGHT") ((:mass 0) "MASS") ((:mass -60) "MASS")
                  ((:mass 400) "MASS") ((:mass 20) "MASS") ((:mass "heavy") "MASS")
                  ((:sex :female :height 150 :mass 140) "MASS")))
    (let ((message (apply #'make-body-error (first case))))
      (is-equal (list (first case) t)
                (list (first case) (and (stringp message) (search "MAKE-BODY" message) t)))
      (is-equal (list (first case) t)
                (list (first case) (and (stringp message) (search (second case) message) t))))))

;;; The ten everyday poses on every figure

(deftest everyday-poses-hold-for-every-figure ()
  (dolist (args *figures*)
    (let ((counts nil)
          (figure (figure-of args)))
      (dolist (p *everyday-poses*)
        ;; each pose on a fresh copy of the figure (TRANSLATE by nothing copies it)
        (let ((b (translate figure 0 0 0))
              (*volume-level* 0))
          (let* ((v0 (solid-volume b))
                 (n (progn (pose b (second p)) (self-crossings b :level 2))))
            (push n counts)
            ;; the paper's rule keeps the control polyhedron's volume
            (is-equal (list args (first p) t)
                      (list args (first p) (< (abs (/ (- (solid-volume b) v0) v0)) 1d-9)))
            (is-equal (list args (first p) 0) (list args (first p) n)))))
      (format t "~&~{~(~s~) ~}crossing pairs: ~{~d~^ ~}~%" args (nreverse counts)))))

(deftest the-volume-rule-holds-at-level-3-on-every-figure ()
  ;; *volume-level* 3 keeps the level-3 surface's volume, on the woman and the heavy man
  (dolist (args '((:sex :female) (:sex :male :mass 110)))
    (dolist (name '("sitting" "elbows flexed"))
      (let* ((*volume-level* 3)
             (b (figure-of args))
             (v0 (solid-volume (subdivide b 3))))
        (pose b (second (assoc name *everyday-poses* :test #'string=)))
        (is-equal (list args name t)
                  (list args name (< (abs (/ (- (solid-volume (subdivide b 3)) v0) v0)) 1d-9)))))))
