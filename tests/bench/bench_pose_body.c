/* bench_pose_body — the pose of (make-body) as the viewer's sliders run it: two poses in
 * turn (so nothing is answered from a previous identical call), at *volume-level* 0 and 3.
 * For each level: the first pose of the process at that level (it builds the joints' kept
 * regions and zones) and the median of many warm poses after it, wall and CPU time, and the
 * level-3 surface's volume change against rest as a check that the rule still holds.
 * Usage: bench_pose_body; the library folder is $DESSIN_LISPDIR or ./lisp. */
#include "lisp/core.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { REPS = 61 };

static double clock_ms(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    return t[n / 2];
}

static void run(const char *text)
{
    V r = NIL;
    if (lisp_run_string(text, "bench", 0, &r)) { fprintf(stderr, "bench_pose_body: failed: %s\n", text); exit(1); }
}

int main(void)
{
    lisp_init(0, NULL);
    lisp_set_library_dir(getenv("DESSIN_LISPDIR") ? getenv("DESSIN_LISPDIR") : "lisp");
    run("(require \"body\")");
    run("(defparameter *body* (make-body))"
        "(defparameter *rest3* (solid-volume (subdivide *body* 3)))"
        "(defparameter *poses*"
        " (vector '((\"right-shoulder\" :y 82) (\"left-shoulder\" :y -82) (\"right-elbow\" :z 20)"
        "           (\"left-elbow\" :z -12) (\"neck\" :z 10) (\"right-hip\" :x 22) (\"right-knee\" :x -40)"
        "           (\"right-ankle\" :x -10))"
        "         '((\"right-shoulder\" :y 60) (\"left-shoulder\" :y -70) (\"right-elbow\" :z 35)"
        "           (\"left-elbow\" :z -25) (\"neck\" :z -5) (\"right-hip\" :x 10) (\"right-knee\" :x -60)"
        "           (\"right-ankle\" :x 5))))");
    printf("pose of (make-body), two poses in turn (median of %d warm; first = the process's first at that level):\n", REPS);
    static const int levels[] = {0, 3};
    for (int l = 0; l < 2; l++) {
        char text[256];
        double wall[REPS], cpu[REPS], first_wall = 0, first_cpu = 0;
        for (int i = -1; i < REPS; i++) {
            snprintf(text, sizeof text, "(let ((*volume-level* %d)) (pose *body* (aref *poses* %d)))",
                     levels[l], (i + 2) % 2);
            double w0 = clock_ms(CLOCK_MONOTONIC), c0 = clock_ms(CLOCK_PROCESS_CPUTIME_ID);
            run(text);
            double w = clock_ms(CLOCK_MONOTONIC) - w0, c = clock_ms(CLOCK_PROCESS_CPUTIME_ID) - c0;
            if (i < 0) first_wall = w, first_cpu = c;
            else wall[i] = w, cpu[i] = c;
        }
        printf("  *volume-level* %d: %.3f ms (cpu %.3f ms); first %.3f ms (cpu %.3f ms)\n", levels[l],
               median(wall, REPS), median(cpu, REPS), first_wall, first_cpu);
        fflush(stdout);
        run("(format t \"    level-3 surface volume against rest: ~,1,,,,,'ee~%\""
            " (/ (- (solid-volume (subdivide *body* 3)) *rest3*) *rest3*))");
    }
    return 0;
}
