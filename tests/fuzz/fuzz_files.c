/* libFuzzer target: the OFF and OBJ parsers over any bytes. The first byte picks the parser
 * (even: OFF; odd: OBJ with its groups as parts); the rest is the file's text. A parse gives
 * a mesh whose indices are all in range (and every vertex in one of the named parts), or an
 * error code with a message and no names; never a crash, a leak or an out-of-range index. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "geom/meshio.h"

static void check_mesh(const Mesh *m)
{
    if (m->nv < 0 || m->nf < 0) abort();
    if (m->nf && m->fstart[0] != 0) abort();
    for (int f = 0; f < m->nf; f++) {
        if (MESH_DEGREE(m, f) < 3) abort();
        for (int i = m->fstart[f]; i < m->fstart[f + 1]; i++)
            if (m->fv[i] < 0 || m->fv[i] >= m->nv) abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    Mesh m = { 0 };
    char **names = NULL;
    int nparts = -1;
    int rc = (data[0] & 1)
        ? mesh_parse_obj_parts((const char *)data + 1, size - 1, "fuzz.obj", "fuzz", &m, &names, &nparts)
        : mesh_parse_off((const char *)data + 1, size - 1, "fuzz.off", &m);
    if (rc == 0) {
        check_mesh(&m);
        if (data[0] & 1) {
            if (nparts < 0 || (nparts > 0) != (m.vpart != NULL)) abort();
            for (int i = 0; i < nparts; i++) if (!names[i] || !*names[i]) abort();
            for (int v = 0; m.vpart && v < m.nv; v++) if (m.vpart[v] < 0 || m.vpart[v] >= nparts) abort();
        }
    } else {
        if (!geom_error_message() || !*geom_error_message()) abort();
        if (names) abort();
    }
    mesh_free_part_names(names, nparts > 0 ? nparts : 0);
    mesh_free(&m);
    return 0;
}
