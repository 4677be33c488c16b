/* bench_speed — what a modeller feels, each figure beside its reference, in one process:
 * the Lisp SUBDIVIDE against mesh_subdivide alone on the same mesh (and CGAL's Doo-Sabin
 * when a comparison program is given), pictures of the level-3 body and of a million faces,
 * the PNG encoder's size and time at each level, a whole frame (pose, three levels, a
 * 1024x1024 picture), the pose alone at *volume-level* 3, and 100 frames of an animation.
 * Times are medians of repeated calls in this process ("warm": kept memory already mapped),
 * with the first call of the process given apart ("first").
 * Usage: bench_speed [CGAL-PROGRAM]; the library folder is $DESSIN_LISPDIR or ./lisp. */
#include "lisp/core.h"
#include "bind/bind_types.h"
#include "geom/meshio.h"
#include "geom/imagefile.h"
#include "geom/raster.h"
#include "geom/subdiv.h"
#include "shapes.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static double cpu_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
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

static V run(const char *text)
{
    V r = NIL;
    if (lisp_run_string(text, "bench", 0, &r)) { fprintf(stderr, "bench: failed: %s\n", text); exit(1); }
    return r;
}

static long faults(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_minflt;
}

static long last_faults;    /* page faults per call of the last timing, median */
static double last_cpu;     /* CPU milliseconds (every thread) per call of the last timing, median */

/* the median milliseconds of N evaluations of TEXT; *first gets the first one's */
static double time_lisp(const char *text, int n, double *first)
{
    double t[64], f[64], c[64];
    for (int i = 0; i < n; i++) {
        long f0 = faults();
        double t0 = now_ms(), c0 = cpu_now_ms();
        run(text);
        t[i] = now_ms() - t0;
        c[i] = cpu_now_ms() - c0;
        f[i] = (double)(faults() - f0);
        if (i == 0 && first) *first = t[0];
    }
    last_faults = (long)median(f, n);
    last_cpu = median(c, n);
    return median(t, n);
}

static double time_kernel_subdivide(const Mesh *m, int levels, int n, int *faces)
{
    double t[64], f[64];
    for (int i = 0; i < n; i++) {
        Mesh out;
        long f0 = faults();
        double t0 = now_ms();
        if (mesh_subdivide(m, levels, SUBDIV_DOO_SABIN, 1LL << 40, &out)) { fprintf(stderr, "%s\n", geom_error_message()); exit(1); }
        t[i] = now_ms() - t0;
        f[i] = (double)(faults() - f0);
        *faces = out.nf;
        mesh_free(&out);
    }
    last_faults = (long)median(f, n);
    return median(t, n);
}

static const Mesh *solid_mesh(const char *expr)
{
    V s = run(expr);
    return &bind_solid_arg("BENCH", "SOLID", s)->m.mesh;
}

/* CGAL's Doo-Sabin on the OFF file PATH, LEVELS steps: the program prints milliseconds */
static double cgal_ms(const char *prog, const char *path, int levels)
{
    if (!prog) return -1;
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s %d", prog, path, levels);
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    double ms = -1;
    if (fscanf(p, "%lf", &ms) != 1) ms = -1;
    pclose(p);
    return ms;
}

int main(int argc, char **argv)
{
    const char *cgal = argc > 1 && argv[1][0] ? argv[1] : NULL;
    const char *tmpdir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char torus_off[512], cmd[2048];
    snprintf(torus_off, sizeof torus_off, "%s/dessin-bench-torus-%ld.off", tmpdir, (long)getpid());
    lisp_init(0, NULL);
    lisp_set_library_dir(getenv("DESSIN_LISPDIR") ? getenv("DESSIN_LISPDIR") : "lisp");
    run("(require \"body\")");
    run("(defparameter *body* (make-body))"
        "(defparameter *pose* '((\"right-shoulder\" :y 82) (\"left-shoulder\" :y -82)"
        " (\"right-elbow\" :z 20) (\"left-elbow\" :z -12) (\"neck\" :z 10)"
        " (\"right-hip\" :x 22) (\"right-knee\" :x -40) (\"right-ankle\" :x -10)))"
        "(pose *body* *pose*)");

    /* ---- subdivision ---- */
    Mesh torus = shape_torus(125, 160, 30, 10);
    if (mesh_write_off(&torus, torus_off)) { fprintf(stderr, "%s\n", geom_error_message()); return 1; }
    snprintf(cmd, sizeof cmd, "(defparameter *torus* (read-off \"%s\"))", torus_off);
    run(cmd);
    run("(defparameter *body2* (subdivide *body* 2))");
    printf("subdivision, 3 Doo-Sabin steps (median of 9 calls in one process; first = the first call;\n"
           "faults: page faults per call, median -- fresh memory, what kept blocks avoid):\n");
    printf("%-16s %6s %8s %10s %7s %9s %7s %10s %7s %8s\n", "mesh", "faces", "out", "kernel ms",
           "faults", "Lisp ms", "faults", "Lisp first", "ratio", "CGAL ms");
    struct { const char *name, *expr, *lisp; } subs[] = {
        {"torus", "*torus*", "(progn (subdivide *torus* 3) nil)"},
        {"body at level 2", "*body2*", "(progn (subdivide *body2* 3) nil)"},
    };
    for (int i = 0; i < 2; i++) {
        const Mesh *m = solid_mesh(subs[i].expr);
        double first = 0;
        time_lisp(subs[i].lisp, 1, &first);
        /* the two alternate, call by call, so that the machine's other load falls on both */
        int faces = 0;
        double tk[9], tl[9], fk[9], fl[9];
        for (int r = 0; r < 9; r++) {
            tk[r] = time_kernel_subdivide(m, 3, 1, &faces);
            fk[r] = (double)last_faults;
            tl[r] = time_lisp(subs[i].lisp, 1, NULL);
            fl[r] = (double)last_faults;
        }
        double kern = median(tk, 9), lisp = median(tl, 9);
        long kf = (long)median(fk, 9), lf = (long)median(fl, 9);
        double cg = -1;
        if (cgal) {
            char off[512];
            snprintf(off, sizeof off, "%s/dessin-bench-sub-%ld.off", tmpdir, (long)getpid());
            if (mesh_write_off(m, off) == 0) cg = cgal_ms(cgal, off, 3);
            unlink(off);
        }
        char cgs[32];
        if (cg >= 0) snprintf(cgs, sizeof cgs, "%.0f", cg); else snprintf(cgs, sizeof cgs, "%s", "absent");
        printf("%-16s %6d %8d %10.1f %7ld %9.1f %7ld %10.1f %6.2fx %8s\n", subs[i].name, m->nf, faces,
               kern, kf, lisp, lf, first, lisp / kern, cgs);
    }
    if (!cgal) printf("(CGAL: no reference program; tests/bench/run.sh passes $DESSIN_CGAL_BENCH when it is set)\n");
    unlink(torus_off);

    /* ---- pictures ---- */
    run("(defparameter *body3* (subdivide *body* 3))");
    const Mesh *b3 = solid_mesh("*body3*");
    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 1024;
    double t[16], cpu[16];
    for (int k = 0; k < 9; k++) {
        unsigned char *rgb;
        double t0 = now_ms(), c0 = cpu_now_ms();
        if (render_pixels(b3, &o, &rgb)) return 1;
        t[k] = now_ms() - t0;
        cpu[k] = cpu_now_ms() - c0;
        free(rgb);
    }
    double mem1 = median(t, 9), memcpu = median(cpu, 9);
    char png[512], ppm[512];
    snprintf(png, sizeof png, "%s/dessin-bench-%ld.png", tmpdir, (long)getpid());
    snprintf(ppm, sizeof ppm, "%s/dessin-bench-%ld.ppm", tmpdir, (long)getpid());
    snprintf(cmd, sizeof cmd, "(render *body3* \"%s\" :width 1024 :height 1024)", png);
    double topng = time_lisp(cmd, 9, NULL), topng_cpu = last_cpu;
    snprintf(cmd, sizeof cmd, "(render *body3* \"%s\" :width 1024 :height 1024)", ppm);
    double toppm = time_lisp(cmd, 9, NULL);
    int threads = render_set_threads(1);
    double one[9];
    for (int k = 0; k < 9; k++) {
        unsigned char *rgb;
        double t0 = now_ms();
        if (render_pixels(b3, &o, &rgb)) return 1;
        one[k] = now_ms() - t0;
        free(rgb);
    }
    render_set_threads(threads);
    printf("\npicture of the level-3 body (%d faces), 1024x1024, 2x2 samples (median of 9):\n"
           "  in memory %.1f ms (cpu %.1f ms; 1 thread %.1f ms); Lisp RENDER to PNG %.1f ms (cpu %.1f ms),\n"
           "  to PPM %.1f ms\n", b3->nf, mem1, memcpu, median(one, 9), topng, topng_cpu, toppm);

    /* PNG levels on that picture */
    unsigned char *rgb;
    if (render_pixels(b3, &o, &rgb)) return 1;
    printf("PNG of that picture at each compression level (default %d):\n  level   bytes      ms  cpu ms\n",
           png_set_level(-1));
    for (int level = 0; level <= PNG_MAX_LEVEL; level++) {
        int old = png_set_level(level);
        double lt[5], lc[5];
        for (int k = 0; k < 5; k++) {
            double t0 = now_ms(), c0 = cpu_now_ms();
            if (image_write(png, 1024, 1024, rgb)) return 1;
            lt[k] = now_ms() - t0;
            lc[k] = cpu_now_ms() - c0;
        }
        FILE *f = fopen(png, "rb");
        long size = -1;
        if (f) { fseek(f, 0, SEEK_END); size = ftell(f); fclose(f); }
        printf("  %5d %8ld %7.1f %7.1f\n", level, size, median(lt, 5), median(lc, 5));
        png_set_level(old);
    }
    free(rgb);
    unlink(png);
    unlink(ppm);

    /* ---- a whole frame ---- */
    snprintf(cmd, sizeof cmd,
             "(let ((*volume-level* 0)) (pose *body* *pose*)"
             " (render (subdivide *body* 3) \"%s\" :width 1024 :height 1024))", png);
    double first = 0, frame = time_lisp(cmd, 9, &first), frame_cpu = last_cpu;
    double pose0 = time_lisp("(let ((*volume-level* 0)) (pose *body* *pose*))", 9, NULL);
    /* posing at *volume-level* 3 belongs to the posing code; measured here, and its error
     * reported when the body cannot be posed so */
    V failed = run("(handler-case (let ((*volume-level* 3)) (pose *body* *pose*) nil)"
                   " (error (c) (princ-to-string c)))");
    printf("\na whole frame: pose the body (*volume-level* 0), 3 levels, a 1024x1024 PNG:\n"
           "  %.1f ms (cpu %.1f ms; first %.1f ms); the pose alone %.2f ms\n", frame, frame_cpu,
           first, pose0);
    if (NILP(failed)) {
        double pose3 = time_lisp("(let ((*volume-level* 3)) (pose *body* *pose*))", 9, NULL);
        printf("  the pose alone at *volume-level* 3: %.2f ms\n", pose3);
    } else {
        run("(format t \"  the pose at *volume-level* 3 fails: ~a~%\" (handler-case (let ((*volume-level* 3))"
            " (pose *body* *pose*) nil) (error (c) (princ-to-string c))))");
        fflush(stdout);
    }
    run("(let ((*volume-level* 0)) (pose *body* *pose*))");
    unlink(png);

    /* ---- an animation ---- */
    snprintf(png, sizeof png, "%s/dessin-bench-anim-%ld.png", tmpdir, (long)getpid());
    snprintf(cmd, sizeof cmd,
             "(let ((frames nil) (box (solid-bounds *body*)))"
             " (dotimes (i 100)"
             "  (rotate-joint *body* \"right-elbow\" :z (* 1.2 i))"
             "  (push (subdivide *body* 2) frames))"
             " (write-apng (nreverse frames) \"%s\" :width 512 :height 512 :frame box :delay 40))", png);
    double t0 = now_ms(), c0 = cpu_now_ms();
    run(cmd);
    double anim = now_ms() - t0, anim_cpu = cpu_now_ms() - c0;
    FILE *f = fopen(png, "rb");
    long size = -1;
    if (f) { fseek(f, 0, SEEK_END); size = ftell(f); fclose(f); }
    printf("\n100 frames of the posed body (elbow bending; 2 levels each) at 512x512 into one APNG:\n"
           "  %.0f ms (cpu %.0f ms), %ld bytes\n", anim, anim_cpu, size);
    unlink(png);
    mesh_free(&torus);
    return 0;
}
