;;; OBJ as the clients read it: one g line per part, faces in the part of most of their
;;; vertices (so part borders follow the joint rings), s 1 with the normals, and READ-OBJ
;;; turning the groups back into parts.

(require "body")

(defvar *stamp* (get-internal-real-time))
(defun tmp (name) (format nil "/tmp/dessin-obj-parts-~a-~a" *stamp* name))

(defun file-lines (path)
  (with-open-file (in path)
    (loop for line = (read-line in nil nil) while line collect line)))

(defun starting (prefix lines)
  (remove-if-not (lambda (l) (and (>= (length l) (length prefix))
                                  (string= prefix l :end2 (length prefix))))
                 lines))

(defvar *body* (make-body))
(defvar *fine* (subdivide *body* 2))

(deftest one-group-per-part ()
  (let ((path (tmp "fine.obj")))
    (write-obj *fine* path :normals t)
    (let* ((lines (file-lines path))
           (groups (starting "g " lines)))
      ;; 61 parts, 61 g lines, in the parts' order
      (is-equal 61 (length groups))
      (is-equal (mapcar (lambda (p) (concatenate 'string "g " p)) (solid-parts *fine*)) groups)
      ;; every face written once; smooth shading for each group's faces
      (is-equal (solid-face-count *fine*) (length (starting "f " lines)))
      (is-equal 61 (length (starting "s 1" lines)))
      (is-equal (solid-vertex-count *fine*) (length (starting "vn " lines))))
    (delete-file path)))

(deftest no-normals-no-smoothing-line ()
  (let ((path (tmp "plain.obj")))
    (write-obj *body* path)
    (let ((lines (file-lines path)))
      (is-equal 0 (length (starting "s " lines)))
      (is-equal 0 (length (starting "vn " lines)))
      (is-equal 61 (length (starting "g " lines))))
    (delete-file path)))

(deftest a-written-body-reads-back-with-its-parts ()
  (dolist (solid (list *body* *fine*))
    (let ((path (tmp "back.obj")))
      (write-obj solid path :normals t)
      (let ((back (read-obj path)))
        (is-equal (solid-parts solid) (solid-parts back))
        (is-equal (solid-vertex-count solid) (solid-vertex-count back))
        (is-equal (solid-face-count solid) (solid-face-count back))
        (is-near (solid-volume solid) (solid-volume back) 1d-9)
        (is-equal 2 (solid-euler back))
        ;; written again, the same groups hold the same number of faces
        (let ((again (tmp "again.obj")))
          (write-obj back again :normals t)
          (is-equal (starting "g " (file-lines path)) (starting "g " (file-lines again)))
          (delete-file again)))
      (delete-file path))))

(deftest groups-in-a-hand-written-file ()
  (let ((path (tmp "hand.obj")))
    (with-open-file (out path :direction :output :if-exists :supersede)
      (format out "v 0 0 0~%v 1 0 0~%v 0 1 0~%v 0 0 1~%")
      (format out "g base~%f 1 3 2~%g top side~%f 1 2 4~%f 2 3 4~%f 3 1 4~%"))
    (let ((s (read-obj path)))
      (is-equal '("base" "top side") (solid-parts s))
      (is-equal 4 (solid-face-count s)))
    ;; no groups: one part named after the file
    (with-open-file (out path :direction :output :if-exists :supersede)
      (format out "v 0 0 0~%v 1 0 0~%v 0 1 0~%v 0 0 1~%f 1 3 2~%f 1 2 4~%f 2 3 4~%f 3 1 4~%"))
    (is-equal (list (subseq (tmp "hand") 5)) (solid-parts (read-obj path)))
    (delete-file path)))
