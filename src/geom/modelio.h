/* modelio.h — the saved-model format: a solid with its parts, rings, named faces, joints and
 * pose as one readable Lisp form, written by SAVE-MODEL and read back identical by LOAD-MODEL.
 * The kernel writes and reads the text itself (no Lisp): the binding only converts the
 * muscle functions, which the file holds by name.
 *
 * The form, one key per line (the writer's layout; the reader takes any whitespace, `;`
 * comments, keys in any order and in any case, and ignores what follows the form):
 *   (:dessin-model 1
 *    :name "solid name"
 *    :rest ((x y z) ...)            rest positions, one point per vertex
 *    :posed ((x y z) ...)           posed positions
 *    :faces ((v0 v1 v2 ...) ...)    vertex loops, counter-clockwise from outside
 *    :vertex-parts (p ...)          per vertex: a part index, or -1 - j for joint j's ring
 *    :parts (("name" joint) ...)    joint: the joint the part hangs below, -1 for the trunk
 *    :rings ((:role owner seq (v ...)) ...)   role :plate :control :connection or :joint
 *    :named (("name" face) ...)
 *    :joints (("name" ring parent-part child-part parent-ring child-ring (pivot) coefficient
 *              axes ((min max) (min max) (min max)) (angles) volume-level level-given
 *              muscle [(shift) [muscle-scale]]) ...))   Joint.shift and .muscle_scale,
 *              written when not 0 and 1
 * Reals are written in the shortest text that reads back to the same double (numfmt_lisp),
 * strings with `"` and `\` escaped; a muscle is NIL or the printed name of a symbol, which
 * the reader returns as text for the binding to read. On reading, every index is checked
 * against its table, every real must be finite, and the polyhedron must be closed and
 * oriented (topology.h), so what loads can be posed and drawn.
 *
 * Errors: GEOM_EIO for a file that cannot be opened, read or written; GEOM_EFORMAT for a
 * text that is not a saved model, the message "NAME: line L: not a saved model (WHAT)" with
 * the line of the offending item; GEOM_ENOMEM. Messages name no function. */
#ifndef DESSIN_MODELIO_H
#define DESSIN_MODELIO_H

#include "geom/mesh.h"

#include <stddef.h>

/* A model as the file holds it. */
typedef struct ModelFile {
    Model m;
    char *name;              /* the solid's name */
    char **muscles;          /* m.njoints entries: a muscle function's name as written, or NULL */
} ModelFile;

void model_file_free(ModelFile *f);

/* The text of m named `name` with the muscle names muscles[0 .. njoints-1] (NULL entries,
 * or muscles NULL, write NIL) into a malloc'd NUL-ended buffer *text of *len bytes. */
int model_format(const Model *m, const char *name, const char *const *muscles, char **text, size_t *len);
/* model_format written to path atomically (atomic.h): on failure no file is half-written. */
int model_save(const char *path, const Model *m, const char *name, const char *const *muscles);

/* Reads text (len bytes) into *out (zeroed first; nothing to free on failure). file_name
 * names the text in messages. */
int model_parse(const char *text, size_t len, const char *file_name, ModelFile *out);
/* model_parse of the file at path. */
int model_load(const char *path, ModelFile *out);

#endif
