/* model.c — subdividing a solid with its parts, renaming a connection face (model.h). */
#include "geom/model.h"
#include "geom/glue.h"
#include "geom/subdiv.h"

#include <stdlib.h>
#include <string.h>

int model_subdivide(const Model *m, int levels, int scheme, long long max_faces, Mesh *out)
{
    int rc = mesh_subdivide(&m->mesh, levels, scheme, max_faces, out);
    if (rc) return rc;
    /* joint-ring vertices (part -1 - j) are given to the joint's child part, or its parent */
    if (out->vpart)
        for (int v = 0; v < out->nv; v++)
            if (out->vpart[v] < 0) {
                int j = -1 - out->vpart[v], part = -1;
                if (j < m->njoints) {
                    part = m->joints[j].child_part;
                    if (part < 0) part = m->joints[j].parent_part;
                }
                out->vpart[v] = part < 0 ? 0 : part;
            }
    return GEOM_OK;
}

int model_rename_face(const Model *m, const char *old_name, const char *new_name, Model *out)
{
    if (!old_name || !new_name) return geom_fail(GEOM_EINVAL, "no face name");
    int from = model_find_face(m, old_name), clash = model_find_face(m, new_name);
    if (from < 0) return geom_fail(GEOM_EINVAL, "no face named %s", old_name);
    if (clash >= 0 && clash != from) return geom_fail(GEOM_EINVAL, "a face named %s exists already", new_name);
    char *name = strdup(new_name);
    if (!name) return geom_fail(GEOM_ENOMEM, "out of memory");
    Model c;
    int rc = model_copy(m, &c);
    if (rc) { free(name); return rc; }
    for (int i = 0; i < c.nnamed; i++)
        if (c.named[i].face == from) { free(c.named[i].name); c.named[i].name = name; name = NULL; break; }
    free(name);
    *out = c;
    return GEOM_OK;
}
