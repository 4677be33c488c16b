/* libFuzzer target: the OFF and OBJ parsers over any bytes. The first byte picks the parser;
 * the rest is the file's text. A parse gives a mesh whose indices are all in range, or an
 * error code with a message; never a crash, a leak or an out-of-range index. */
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
    int rc = (data[0] & 1) ? mesh_parse_obj((const char *)data + 1, size - 1, "fuzz.obj", &m)
                           : mesh_parse_off((const char *)data + 1, size - 1, "fuzz.off", &m);
    if (rc == 0) check_mesh(&m);
    else if (!geom_error_message() || !*geom_error_message()) abort();
    mesh_free(&m);
    return 0;
}
