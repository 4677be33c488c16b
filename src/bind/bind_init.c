/* bind_init — the table of the geometry builtins' libraries, and lisp_init: the dessin
 * program's start-up, the Lisp core (lisp_start) followed by this table. It lives here, in
 * the builtin layer, so that a program linking only the Lisp core (src/lisp, src/base,
 * src/geom) links without it and calls lisp_start(argc, argv, NULL). */
#include "bind/bind.h"
#include "bind/bind_init.h"

static const LispLib geometry_libs[] = {
    { "plate", init_bind_plate },
    { "solid", init_bind_solid },
    { "pose", init_bind_pose },
    { "files", init_bind_files },
    { "model", init_bind_model },
    { "render", init_bind_render },
    { "view", init_bind_view },
    { "select", init_bind_select },
    { NULL, NULL }
};

void lisp_init(int argc, char **argv) { lisp_start(argc, argv, geometry_libs); }
