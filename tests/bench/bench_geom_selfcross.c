/* bench_geom_selfcross — time of mesh_self_crossings (centroid fans, the grid, the exact
 * tests) on meshes the size of the level-2 body (about 12,000 faces, 46,000 triangles): a
 * torus subdivided twice, and the same torus crumpled until it crosses itself in many places.
 * Median of 7 calls, CPU time. */
#include "geom/selfcross.h"
#include "geom/subdiv.h"
#include "shapes.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void run(const char *label, const Mesh *m)
{
    double t[7];
    long long n = 0;
    for (int i = 0; i < 7; i++) {
        double t0 = cpu_ms();
        if (mesh_self_crossings(m, &n, NULL, 0, NULL)) { printf("%s: %s\n", label, geom_error_message()); return; }
        t[i] = cpu_ms() - t0;
    }
    qsort(t, 7, sizeof *t, cmp_double);
    printf("self-crossings, %s (%d faces, %d triangles): %lld crossing pairs, %.1f ms\n",
           label, m->nf, m->fstart[m->nf], n, t[3]);
}

int main(void)
{
    Mesh torus = shape_torus(36, 20, 30, 9), fine;
    if (mesh_subdivide(&torus, 2, SUBDIV_DOO_SABIN, 10000000, &fine)) return 1;
    run("torus subdivided twice", &fine);
    unsigned long long r = 88172645463325252ULL;
    for (int v = 0; v < fine.nv; v++)
        for (int k = 0; k < 3; k++) {
            r ^= r << 13, r ^= r >> 7, r ^= r << 17;
            fine.xyz[3 * v + k] += ((double)(r >> 11) / 9007199254740992.0 - 0.5) * 1.5;
        }
    run("the same crumpled", &fine);
    mesh_free(&fine);
    mesh_free(&torus);
    return 0;
}
