/* bench_geom_subdiv — time and memory of mesh_subdivide (validation, tables and every step
 * included) on a torso-like trunk at levels 1-6 and a 20,000-face torus at levels 1-4.
 * Memory is given two ways: the bytes of the arrays the kernel holds at its peak (input
 * excluded), and the growth of the maximum resident set of a fresh child process. */
#include "geom/subdiv.h"
#include "shapes.h"

#include <stdio.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static long maxrss_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

/* RSS growth of one mesh_subdivide in a child that starts with only the input resident */
static long rss_growth_kb(const Mesh *m, int levels, int scheme)
{
    int fd[2];
    if (pipe(fd)) return -1;
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        close(fd[0]);
        long before = maxrss_kb();
        Mesh out;
        long grow = -1;
        if (mesh_subdivide(m, levels, scheme, 1LL << 40, &out) == GEOM_OK) {
            grow = maxrss_kb() - before;
            mesh_free(&out);
        }
        if (write(fd[1], &grow, sizeof grow) != sizeof grow) _exit(1);
        _exit(0);
    }
    close(fd[1]);
    long grow = -1;
    if (read(fd[0], &grow, sizeof grow) != sizeof grow) grow = -1;
    close(fd[0]);
    waitpid(pid, NULL, 0);
    return grow;
}

static void run(const char *name, const Mesh *m, int levels, int scheme)
{
    double t[11];
    int reps = 0, faces = 0;
    long long peak = 0;
    double total = 0;
    while (reps < 11 && (reps < 3 || total < 400)) {
        /* tiny cases: time a batch, so the clock's resolution does not matter */
        int batch = 1;
        double t0, t1;
        for (;;) {
            t0 = now_ms();
            for (int b = 0; b < batch; b++) {
                Mesh out;
                if (mesh_subdivide(m, levels, scheme, 1LL << 40, &out)) {
                    printf("%s: %s\n", name, geom_error_message());
                    return;
                }
                faces = out.nf;
                peak = subdivide_peak_bytes();
                mesh_free(&out);
            }
            t1 = now_ms();
            if (t1 - t0 > 2 || batch >= 1 << 16) break;
            batch *= 4;
        }
        t[reps++] = (t1 - t0) / batch;
        total += t1 - t0;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp_double);
    double ms = t[reps / 2];
    long rss = rss_growth_kb(m, levels, scheme);
    printf("%-14s %5d %10d %10.3f %9.1f %10.1f %10.1f\n", name, levels, faces, ms,
           ms * 1e6 / faces, (double)peak / faces, rss < 0 ? -1.0 : rss * 1024.0 / faces);
}

int main(void)
{
    Mesh trunk = shape_trunk(22, 7);     /* 21 x 7 quads and two heptagons: 149 faces */
    Mesh torus = shape_torus(125, 160, 30, 10);   /* 20,000 quads */
    printf("mesh_subdivide, Doo-Sabin unless marked; median of up to 11 runs\n");
    printf("(kernel B/face: arrays held at the peak, input excluded; "
           "RSS B/face: growth of a fresh child's max resident set)\n\n");
    printf("%-14s %5s %10s %10s %9s %10s %10s\n", "mesh", "level", "faces", "ms", "ns/face",
           "kernel B/f", "RSS B/f");
    char name[64];
    snprintf(name, sizeof name, "trunk %d", trunk.nf);
    for (int l = 1; l <= 6; l++) run(name, &trunk, l, SUBDIV_DOO_SABIN);
    snprintf(name, sizeof name, "torus %d", torus.nf);
    for (int l = 1; l <= 4; l++) run(name, &torus, l, SUBDIV_DOO_SABIN);
    snprintf(name, sizeof name, "trunk %d cc", trunk.nf);
    run(name, &trunk, 5, SUBDIV_CATMULL_CLARK);
    snprintf(name, sizeof name, "torus %d cc", torus.nf);
    run(name, &torus, 3, SUBDIV_CATMULL_CLARK);
    mesh_free(&trunk);
    mesh_free(&torus);
    return 0;
}
