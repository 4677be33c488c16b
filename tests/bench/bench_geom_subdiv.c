/* bench_geom_subdiv — time and memory of mesh_subdivide (validation, tables and every step
 * included) on a torso-like trunk at levels 1-6 and a 20,000-face torus at levels 1-4.
 * Memory is given two ways: the bytes of the arrays the kernel holds at its peak (input
 * excluded), and the growth of the maximum resident set of a fresh child process. */
#include "geom/subdiv.h"
#include "shapes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

/* One call in a fresh process: this program run again as `bench_geom_subdiv --cold I`,
 * which makes case I's input and prints the growth of its maximum resident set (KiB) and
 * the call's milliseconds; every page the call writes is new to that process. */
static const char *self_path;

static long cold_run(int i, double *cold_ms)
{
    int fd[2];
    *cold_ms = -1;
    if (pipe(fd)) return -1;
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        close(fd[0]);
        dup2(fd[1], 1);
        char arg[16];
        snprintf(arg, sizeof arg, "%d", i);
        execl(self_path, self_path, "--cold", arg, (char *)NULL);
        _exit(127);
    }
    close(fd[1]);
    char buf[128] = {0};
    ssize_t got = read(fd[0], buf, sizeof buf - 1);
    close(fd[0]);
    waitpid(pid, NULL, 0);
    long kb = -1;
    if (got <= 0 || sscanf(buf, "%ld %lf", &kb, cold_ms) != 2) return -1;
    return kb;
}

typedef struct Case { const char *name; const Mesh *m; int levels, scheme; long rss_kb; double cold_ms; } Case;

/* median milliseconds of up to 11 runs (at least 3, or until 400 ms are spent) */
static double cpu_ms(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
           (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

/* median wall milliseconds; *cpu gets the median CPU milliseconds (user + system) */
static double time_case(const Case *c, int *faces, long long *peak, double *cpu)
{
    double t[11], u[11], total = 0;
    int reps = 0;
    while (reps < 11 && (reps < 3 || total < 400)) {
        /* tiny cases: time a batch, so the clock's resolution does not matter */
        int batch = 1;
        double t0, t1, c0;
        for (;;) {
            t0 = now_ms();
            c0 = cpu_ms();
            for (int b = 0; b < batch; b++) {
                Mesh out;
                if (mesh_subdivide(c->m, c->levels, c->scheme, 1LL << 40, &out)) {
                    printf("%s: %s\n", c->name, geom_error_message());
                    return -1;
                }
                *faces = out.nf;
                *peak = subdivide_peak_bytes();
                mesh_free(&out);
            }
            t1 = now_ms();
            if (t1 - t0 > 2 || batch >= 1 << 16) break;
            batch *= 4;
        }
        u[reps] = (cpu_ms() - c0) / batch;
        t[reps++] = (t1 - t0) / batch;
        total += t1 - t0;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp_double);
    qsort(u, (size_t)reps, sizeof u[0], cmp_double);
    *cpu = u[reps / 2];
    return t[reps / 2];
}

int main(int argc, char **argv)
{
    self_path = argv[0];
    Mesh trunk = shape_trunk(22, 7);     /* 21 x 7 quads and two heptagons: 149 faces */
    Mesh torus = shape_torus(125, 160, 30, 10);   /* 20,000 quads */
    Case cases[] = {
        {"trunk 149", &trunk, 1, SUBDIV_DOO_SABIN, 0, 0}, {"trunk 149", &trunk, 2, SUBDIV_DOO_SABIN, 0, 0},
        {"trunk 149", &trunk, 3, SUBDIV_DOO_SABIN, 0, 0}, {"trunk 149", &trunk, 4, SUBDIV_DOO_SABIN, 0, 0},
        {"trunk 149", &trunk, 5, SUBDIV_DOO_SABIN, 0, 0}, {"trunk 149", &trunk, 6, SUBDIV_DOO_SABIN, 0, 0},
        {"torus 20000", &torus, 1, SUBDIV_DOO_SABIN, 0, 0}, {"torus 20000", &torus, 2, SUBDIV_DOO_SABIN, 0, 0},
        {"torus 20000", &torus, 3, SUBDIV_DOO_SABIN, 0, 0}, {"torus 20000", &torus, 4, SUBDIV_DOO_SABIN, 0, 0},
        {"trunk 149 cc", &trunk, 5, SUBDIV_CATMULL_CLARK, 0, 0},
        {"torus 20000 cc", &torus, 3, SUBDIV_CATMULL_CLARK, 0, 0},
    };
    const int n = (int)(sizeof cases / sizeof cases[0]);
    subdivide_set_threads(2);
    if (argc == 3 && strcmp(argv[1], "--cold") == 0) {
        int i = atoi(argv[2]);
        if (i < 0 || i >= n) return 2;
        long before = maxrss_kb();
        Mesh out;
        double t0 = now_ms();
        if (mesh_subdivide(cases[i].m, cases[i].levels, cases[i].scheme, 1LL << 40, &out)) return 1;
        double ms = now_ms() - t0;
        printf("%ld %.6f\n", maxrss_kb() - before, ms);
        return 0;
    }
    for (int i = 0; i < n; i++) {
        /* the median of three fresh processes */
        long kb[3];
        double ms[3];
        for (int r = 0; r < 3; r++) kb[r] = cold_run(i, &ms[r]);
        qsort(ms, 3, sizeof ms[0], cmp_double);
        for (int a = 0; a < 3; a++)
            for (int b = a + 1; b < 3; b++)
                if (kb[b] < kb[a]) { long x = kb[a]; kb[a] = kb[b]; kb[b] = x; }
        cases[i].rss_kb = kb[1];
        cases[i].cold_ms = ms[1];
    }

    printf("mesh_subdivide (validation, tables and every step), Doo-Sabin unless marked cc;\n"
           "median of up to 11 repeated calls, with 1 thread and with 2 threads per step; each\n"
           "call frees its result before the next, whose arrays are then the kept blocks of\n"
           "recycle.h (memory already mapped, as when a program subdivides again and again);\n"
           "cpu: user + system time of the 1-thread runs (what the machine's other load does not inflate)\n"
           "kernel B/f: bytes of the arrays held at the peak (input excluded), counted by the kernel\n"
           "RSS B/f: growth of the maximum resident set of a fresh process making the same call;\n"
           "cold ns/f: that call's time, every page it writes new to the process (2 threads);\n"
           "RSS and cold: the median of three such processes\n\n");
    printf("%-14s %5s %9s %9s %9s %9s %9s %9s %9s %10s %8s\n", "mesh", "level", "faces", "ms 1thr",
           "ns/f 1thr", "cpu ns/f", "ms 2thr", "ns/f 2thr", "cold ns/f", "kernel B/f", "RSS B/f");
    for (int i = 0; i < n; i++) {
        int faces = 0;
        long long peak = 0;
        double cpu1, cpu2;
        subdivide_set_threads(1);
        double ms1 = time_case(&cases[i], &faces, &peak, &cpu1);
        subdivide_set_threads(2);
        double ms2 = time_case(&cases[i], &faces, &peak, &cpu2);
        if (ms1 < 0 || ms2 < 0) continue;
        printf("%-14s %5d %9d %9.3f %9.1f %9.1f %9.3f %9.1f %9.1f %10.1f %8.1f\n", cases[i].name,
               cases[i].levels, faces, ms1, ms1 * 1e6 / faces, cpu1 * 1e6 / faces, ms2,
               ms2 * 1e6 / faces, cases[i].cold_ms * 1e6 / faces, (double)peak / faces,
               cases[i].rss_kb < 0 ? -1.0 : cases[i].rss_kb * 1024.0 / faces);
    }
    mesh_free(&trunk);
    mesh_free(&torus);
    return 0;
}
