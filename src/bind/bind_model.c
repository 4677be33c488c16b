/* bind_model — save-model and load-model: the file format is the kernel's (geom/modelio.h);
 * this file converts the muscle functions, which the file holds by name, and the errors. */
#include "bind/bind_types.h"
#include "bind/bind_init.h"
#include "geom/modelio.h"

#include <stdlib.h>
#include <string.h>

DEFUN("SAVE-MODEL", save_model, 2, 2, "(solid path)",
      "Write SOLID with its parts, rings, joints and pose to PATH as one Lisp form that\n"
      "LOAD-MODEL reads back identical (coordinates in the shortest text that reads back to\n"
      "the same double). Muscle functions are saved by name, so they must be given as symbols\n"
      "naming functions. The file is written atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    const char *path = bind_path(self->name, argv[1]);
    const Model *m = &s->m;
    for (int j = 0; j < m->njoints; j++) {
        V mu = VEC(s->muscles)->items[j];
        if (!NILP(mu) && !IS_SYMBOL(mu))
            lisp_error("GEOMETRY-ERROR", "%s: the muscle function of joint %s is not a symbol, so it cannot be saved by name", self->name, m->joints[j].name);
    }
    /* the muscles' printed names, NUL-separated in one buffer, and a table into it */
    StrBuf b;
    sb_init(&b);
    size_t *at = malloc(sizeof(size_t) * (size_t)(m->njoints + 1));
    const char **names = calloc((size_t)(m->njoints + 1), sizeof(char *));
    if (!at || !names) { free(at); free(names); sb_free(&b); lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name); }
    for (int j = 0; j < m->njoints; j++) {
        V mu = VEC(s->muscles)->items[j];
        at[j] = b.len;
        if (!NILP(mu)) lisp_print_to(&b, mu, 1);
        sb_putc(&b, 0);
    }
    for (int j = 0; j < m->njoints; j++)
        if (!NILP(VEC(s->muscles)->items[j])) names[j] = b.data + at[j];
    int rc = model_save(path, m, s->name, names);
    free(at);
    free(names);
    sb_free(&b);
    if (rc) bind_geom_error(self->name, rc);
    return argv[1];
}

DEFUN("LOAD-MODEL", load_model, 1, 1, "(path)",
      "Read a solid written by SAVE-MODEL: the same vertices, faces, parts, rings, joints,\n"
      "pose and muscle function names. A file that is not such a form is a file-error.")
{
    const char *path = bind_path(self->name, argv[0]);
    /* the model read is on the cleanup stack until it is a solid, so that a signal while
     * its muscles are read frees it; its name and muscle names become Lisp strings first */
    Model *m = bind_model_scratch(self->name);
    V names = NIL, name = NIL, sym = NIL, cond = NIL;
    GC_PROTECT4(names, name, sym, cond);
    ModelFile f;
    int rc = model_load(path, &f);
    if (rc) bind_geom_error(self->name, rc);
    *m = f.m;
    memset(&f.m, 0, sizeof f.m);
    int nj = m->njoints;
    names = lisp_make_vector((size_t)nj, NIL);
    for (int j = 0; j < nj; j++)
        if (f.muscles[j]) {
            sym = lisp_make_cstring(f.muscles[j]);
            VEC(names)->items[j] = sym;
        }
    name = lisp_make_cstring(f.name);
    model_file_free(&f);
    /* a muscle is the symbol its name reads as */
    for (int j = 0; j < nj; j++) {
        V text = VEC(names)->items[j];
        if (NILP(text)) continue;
        if (lisp_funcall_catching(lisp_intern("READ-FROM-STRING"), 1, &text, &sym, &cond) || !IS_SYMBOL(sym))
            lisp_error("FILE-ERROR", "%s: %s: not a saved model (joint muscle)", self->name, path);
        VEC(names)->items[j] = sym;
    }
    Model done = *m;
    memset(m, 0, sizeof *m);
    V r = bind_wrap_solid(&done, STR(name)->data, names);
    GC_UNPROTECT(4);
    return r;
}

void init_bind_model(void)
{
    REGISTER(save_model);
    REGISTER(load_model);
}
