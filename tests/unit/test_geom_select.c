/* Selecting faces by rings (geom/select.h), kernel only: exact face counts on skinned
 * cylinders -- bands between rings, caps, strips of positions (wrapping, counted from the
 * end), a 6-gon to 8-gon band, a strip merged into one connection face -- and the errors. */
#include "check.h"
#include "plates.h"
#include "geom/glue.h"
#include "geom/plate.h"
#include "geom/select.h"
#include "geom/skin.h"
#include <stdlib.h>

/* The number of faces the span selects, or -1 on an error. */
static int count(const Model *m, int first, int last, int from, int to, int all)
{
    RingSpan sp = { 0, first, last, from, to, all };
    int *faces = NULL, n = 0;
    if (model_faces_between_rings(m, &sp, &faces, &n)) return -1;
    free(faces);
    return n;
}

/* Every face of the selection has all its vertices on rings first..last of part 0. */
static int all_on_rings(const Model *m, int first, int last, const int *faces, int n)
{
    for (int i = 0; i < n; i++) {
        const int *fv = MESH_FACE(&m->mesh, faces[i]);
        for (int k = 0; k < MESH_DEGREE(&m->mesh, faces[i]); k++) {
            int found = 0;
            for (int r = 0; r < m->nrings && !found; r++) {
                const Ring *g = &m->rings[r];
                if (g->seq < first || g->seq > last) continue;
                for (int j = 0; j < g->n; j++) found |= g->v[j] == fv[k];
            }
            if (!found) return 0;
        }
    }
    return 1;
}

int main(void)
{
    /* five hexagons up z: 4 gaps of 6 quads and the two caps, 26 faces */
    Plate p[5];
    const Plate *pp[5];
    for (int i = 0; i < 5; i++) { p[i] = ngon(6, 1, i, 0); pp[i] = &p[i]; }
    Model m;
    CHECK_INT("cylinder skins", GEOM_OK, skin(pp, 5, "tube", 1, 1, &m));
    CHECK_INT("cylinder faces", 26, m.mesh.nf);
    CHECK_INT("all rings: every face", 26, count(&m, 0, 4, 0, 0, 1));
    CHECK_INT("rings 1-3: two bands", 12, count(&m, 1, 3, 0, 0, 1));
    CHECK_INT("rings 0-1: a band and the start cap", 7, count(&m, 0, 1, 0, 0, 1));
    CHECK_INT("rings 3-4: a band and the end cap", 7, count(&m, 3, 4, 0, 0, 1));
    CHECK_INT("ring 0 alone: the start cap", 1, count(&m, 0, 0, 0, 0, 1));
    CHECK_INT("ring 2 alone: nothing", 0, count(&m, 2, 2, 0, 0, 1));
    CHECK_INT("rings 1-3, positions 2-3: a strip of 2", 2, count(&m, 1, 3, 2, 3, 0));
    CHECK_INT("rings 0-4, positions 2-4: a strip of 8", 8, count(&m, 0, 4, 2, 4, 0));
    CHECK_INT("positions 5 to 0 wrap: 2", 2, count(&m, 1, 3, 5, 0, 0));
    CHECK_INT("positions -1 to 0: the same 2", 2, count(&m, 1, 3, -1, 0, 0));
    CHECK_INT("one position: no face", 0, count(&m, 0, 4, 3, 3, 0));
    CHECK_INT("positions 1 to 0: the whole ring", 26, count(&m, 0, 4, 1, 0, 0));

    RingSpan sp = { 0, 1, 3, 2, 4, 0 };
    int *faces = NULL, n = 0;
    CHECK_INT("strip selects", GEOM_OK, model_faces_between_rings(&m, &sp, &faces, &n));
    CHECK_INT("strip of positions 2-4 on rings 1-3: 4 quads", 4, n);
    CHECK("strip faces ascending", n == 4 && faces[0] < faces[1] && faces[1] < faces[2] && faces[2] < faces[3]);
    CHECK("strip faces on rings 1-3", all_on_rings(&m, 1, 3, faces, n));

    /* merged into one connection face, the strip is that one face; the vertex inside it
     * (ring 2, position 3) is gone, and the strip at positions -1..0 is still 2 quads */
    Model c;
    CHECK_INT("strip merges", GEOM_OK, connection(&m, faces, n, "lid", &c));
    free(faces);
    CHECK_INT("merged: 23 faces", 23, c.mesh.nf);
    CHECK_INT("merged strip: one face", 1, count(&c, 1, 3, 2, 4, 0));
    sp.from = 2; sp.to = 4;
    CHECK_INT("merged strip selects", GEOM_OK, model_faces_between_rings(&c, &sp, &faces, &n));
    CHECK_INT("the merged face is the last", c.mesh.nf - 1, n == 1 ? faces[0] : -1);
    free(faces);
    CHECK_INT("after the merge, positions -1 to 0: still 2", 2, count(&c, 1, 3, -1, 0, 0));
    CHECK_INT("after the merge, all of rings 1-3", 9, count(&c, 1, 3, 0, 0, 1));

    /* errors: each names the part, none the caller */
    CHECK_INT("first > last", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){0, 3, 1, 0, 0, 1}, &faces, &n));
    CHECK("first > last: no faces", faces == NULL && n == 0);
    CHECK_INT("no ring 7", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){0, 1, 7, 0, 0, 1}, &faces, &n));
    CHECK_STR("no ring 7: the message", "part tube has no ring 7", geom_error_message());
    CHECK_INT("negative first", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){0, -1, 2, 0, 0, 1}, &faces, &n));
    CHECK_INT("no part 1", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){1, 0, 2, 0, 0, 1}, &faces, &n));
    CHECK_INT("no position 6", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){0, 0, 2, 0, 6, 0}, &faces, &n));
    CHECK_INT("no position -7", GEOM_EINVAL, model_faces_between_rings(&m, &(RingSpan){0, 0, 2, -7, 0, 0}, &faces, &n));
    model_free(&c);
    model_free(&m);

    /* a hexagon, an octagon and an octagon: the 6-to-8 band is 2 quads (where the arc
     * fractions agree, at 1/2 and at the end) and 10 triangles, the 8-to-8 one 8 quads */
    Plate q[3] = { ngon(6, 1, 0, 0), ngon(8, 1, 1, 0), ngon(8, 1, 2, 0) };
    const Plate *qq[3] = { &q[0], &q[1], &q[2] };
    CHECK_INT("6-8-8 skins", GEOM_OK, skin(qq, 3, "frustum", 1, 1, &m));
    CHECK_INT("6-8-8 faces", 22, m.mesh.nf);
    CHECK_INT("6-8 band and the start cap", 13, count(&m, 0, 1, 0, 0, 1));
    CHECK_INT("8-8 band and the end cap", 9, count(&m, 1, 2, 0, 0, 1));
    CHECK_INT("the octagon ring alone", 0, count(&m, 1, 1, 0, 0, 1));
    CHECK_INT("position 7 of the hexagon: an error", -1, count(&m, 0, 1, 0, 7, 0));
    CHECK_INT("positions 0 to -1 of the octagons: all 8 quads and the end cap", 9, count(&m, 1, 2, 0, -1, 0));
    model_free(&m);
    for (int i = 0; i < 5; i++) plate_free(&p[i]);
    for (int i = 0; i < 3; i++) plate_free(&q[i]);
    return check_status();
}
