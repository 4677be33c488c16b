/* Rendering speed: a closed mesh of 1,000,000 quads (a bumpy torus) drawn at 1024x1024
 * with 2x2 supersampling, in memory and to a PNG file; the median of three runs each, in
 * wall-clock time and in this process's CPU time (the two differ on a busy machine). */
#include "geom/raster.h"
#include "geom/vec3.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static double cpu_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static double median3(double *t)
{
    double a = t[0], b = t[1], c = t[2];
    if (a > b) { double x = a; a = b; b = x; }
    if (b > c) { double x = b; b = c; c = x; }
    if (a > b) { double x = a; a = b; b = x; }
    return b;
}

int main(void)
{
    enum { NU = 1000, NV = 1000 };
    Mesh m;
    memset(&m, 0, sizeof m);
    m.nv = NU * NV;
    m.nf = NU * NV;
    m.xyz = malloc(sizeof(double) * 3 * (size_t)m.nv);
    m.fstart = malloc(sizeof(int) * (size_t)(m.nf + 1));
    m.fv = malloc(sizeof(int) * 4 * (size_t)m.nf);
    m.vpart = malloc(sizeof(int) * (size_t)m.nv);
    if (!m.xyz || !m.fstart || !m.fv || !m.vpart) { fprintf(stderr, "out of memory\n"); return 1; }
    for (int i = 0; i < NU; i++)
        for (int j = 0; j < NV; j++) {
            double u = 2 * GEOM_PI * i / NU, v = 2 * GEOM_PI * j / NV;
            double r = 0.35 + 0.03 * sin(7 * u) * cos(5 * v);
            double R = 1 + r * cos(v);
            double *p = m.xyz + 3 * ((size_t)i * NV + j);
            p[0] = R * cos(u); p[1] = R * sin(u); p[2] = r * sin(v);
            m.vpart[(size_t)i * NV + j] = i * 4 / NU;
        }
    for (int i = 0; i < NU; i++)
        for (int j = 0; j < NV; j++) {
            int f = i * NV + j, *q = m.fv + 4 * (size_t)f;
            int i1 = (i + 1) % NU, j1 = (j + 1) % NV;
            m.fstart[f] = 4 * f;
            q[0] = i * NV + j; q[1] = i1 * NV + j; q[2] = i1 * NV + j1; q[3] = i * NV + j1;
        }
    m.fstart[m.nf] = 4 * m.nf;

    RenderOptions o;
    render_options_default(&o);
    o.width = o.height = 1024;
    o.samples = 2;
    o.palette = 1;
    view_angles(VIEW_THREE_QUARTER, &o.azimuth, &o.elevation);
    o.elevation = 35;

    double tm[3], tf[3], cm[3], cf[3];
    char path[256];
    snprintf(path, sizeof path, "%s/dessin-bench-%ld.png", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    for (int k = 0; k < 3; k++) {
        unsigned char *rgb;
        double t0 = now_ms(), c0 = cpu_ms();
        if (render_pixels(&m, &o, &rgb)) { fprintf(stderr, "%s\n", geom_error_message()); return 1; }
        tm[k] = now_ms() - t0;
        cm[k] = cpu_ms() - c0;
        free(rgb);
        t0 = now_ms(); c0 = cpu_ms();
        if (render_file(&m, &o, path)) { fprintf(stderr, "%s\n", geom_error_message()); return 1; }
        tf[k] = now_ms() - t0;
        cf[k] = cpu_ms() - c0;
    }
    unlink(path);
    printf("render 1000000 faces at 1024x1024, 2x2 samples, median of 3:\n"
           "  in memory: %.0f ms (cpu %.0f ms)\n  to PNG:    %.0f ms (cpu %.0f ms)\n",
           median3(tm), median3(cm), median3(tf), median3(cf));
    free(m.xyz); free(m.fstart); free(m.fv); free(m.vpart);
    return 0;
}
