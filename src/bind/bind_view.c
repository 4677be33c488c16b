/* bind_view — the live viewer from Lisp: (show S &rest MORE &key name level overlay
 * wireframe) publishes solids to the page of the program's own HTTP server (src/view),
 * (view-wait &optional seconds) serves the page's requests for a while, and the requests
 * themselves -- a pick, a joint slider's move -- run here, on the interpreter's thread,
 * whenever it waits for input (base/waitio.h): the server thread never sees a Lisp value.
 *
 * What the page receives is a package of bytes (little-endian):
 *   u32 magic "DSV1", u32 kind (1 the whole model, 2 positions after a pose), u32 version,
 *   u32 length of the JSON that follows (padded with spaces to a multiple of 4), the JSON,
 *   then the buffers the JSON points to by byte offsets from the end of the JSON:
 *   per solid the displayed surface (float32 xyz per vertex, uint32 triangles fanned from
 *   each face, uint16 degree per face, uint16 part per vertex) and the control polyhedron
 *   (float32 xyz, uint32 edge pairs). After a pose only the float32 positions are sent. */
#include "bind/bind_types.h"
#include "bind/bind_init.h"
#include "lisp/core.h"
#include "base/interrupt.h"
#include "base/lineedit.h"
#include "base/waitio.h"
#include "geom/measure.h"
#include "geom/raster.h"
#include "geom/subdiv.h"
#include "view/server.h"
#include "view/view.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PKG_MAGIC 0x31565344u
#define MAX_SHOWN 64

/* What the binding keeps of each shown solid; the solid objects themselves are the value
 * of the internal symbol %VIEW-SHOWN (a vector), which roots them. */
typedef struct Shown {
    int level;
    char *label;
    int nv, nf, ntri, cnv, cne;
    float *pos, *cpos;          /* the displayed surface's and the control's positions */
    uint32_t *tri, *cedge;
    uint16_t *fdeg, *part;
    double volume;
} Shown;

static struct {
    int n;
    Shown items[MAX_SHOWN];
    int overlay, wireframe;
    char *title;
    unsigned version, pose_version;
    int port;
    int announced;
} G;

/* The solids shown, a vector (or NIL): a registered GC root, added by init_bind_view. */
static V shown = 0;

void view_set_port(int port) { G.port = port; }

int view_port_wanted(void)
{
    if (G.port > 0) return G.port;
    const char *e = getenv("DESSIN_PORT");
    if (e && *e) {
        char *end;
        long p = strtol(e, &end, 10);
        if (!*end && p >= 1 && p <= 65535) return (int)p;
    }
    return 7345;
}

void *view_grow(void *items, int *cap, int n, size_t size, int first)
{
    if (n < *cap) return items;
    int c = *cap ? *cap * 2 : first;
    void *p = realloc(items, size * (size_t)c);
    if (p) *cap = c;
    return p;
}

void view_json_string(StrBuf *b, const char *s)
{
    sb_putc(b, '"');
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\') { sb_putc(b, '\\'); sb_putc(b, (char)*p); }
        else if (*p == '\n') sb_puts(b, "\\n");
        else if (*p < 0x20 || *p == 0x7f) sb_printf(b, "\\u%04x", *p);
        else if (*p == '<') sb_puts(b, "\\u003c");
        else sb_putc(b, (char)*p);
    }
    sb_putc(b, '"');
}

void view_json_number(StrBuf *b, double d)
{
    if (!isfinite(d)) d = 0;
    sb_printf(b, "%.9g", d);
}

void view_set_banner(const char *text)
{
    StrBuf b;
    sb_init(&b);
    sb_puts(&b, "{\"kind\":\"banner\",\"text\":");
    view_json_string(&b, text ? text : "");
    sb_putc(&b, '}');
    view_server_event(VIEW_SLOT_BANNER, b.data);
    sb_free(&b);
}

static void shown_free(Shown *s)
{
    free(s->label);
    free(s->pos); free(s->cpos); free(s->tri); free(s->cedge); free(s->fdeg); free(s->part);
    memset(s, 0, sizeof *s);
}

/* The part of vertex v for the page: a joint ring's vertices go to the joint's child part
 * (or its parent), as SUBDIVIDE gives them. */
static int page_part(const Model *m, const int *vpart, int v)
{
    int p = vpart ? vpart[v] : 0;
    if (p >= 0) return p < 65535 ? p : 0;
    int j = -1 - p;
    if (j < m->njoints) {
        p = m->joints[j].child_part;
        if (p < 0) p = m->joints[j].parent_part;
    }
    return p < 0 ? 0 : p;
}

static long long max_faces(void)
{
    V mf = bind_special("*MAX-FACES*");
    if (IS_FIXNUM(mf) && FIXNUM_VAL(mf) > 0) return (long long)FIXNUM_VAL(mf);
    return GEOM_MAX_FACES;
}

/* The displayed surface of s: its posed polyhedron subdivided `level` times (a copy when 0). */
static int display_mesh(const char *fn, const SolidObj *s, int level, Mesh *out)
{
    (void)fn;
    if (level == 0) return mesh_copy(&s->m.mesh, out);
    return mesh_subdivide(&s->m.mesh, level, SUBDIV_DOO_SABIN, max_faces(), out);
}

static float *float_positions(const Mesh *m)
{
    float *p = malloc(sizeof(float) * 3 * (size_t)(m->nv ? m->nv : 1));
    if (!p) return NULL;
    for (int i = 0; i < 3 * m->nv; i++) p[i] = (float)m->xyz[i];
    return p;
}

/* Fills the buffers of sh from s. On failure (no memory, subdivision refused) sh is freed. */
static int build_shown(const char *fn, const SolidObj *s, int level, Shown *sh)
{
    Mesh d;
    memset(&d, 0, sizeof d);
    int rc = display_mesh(fn, s, level, &d);
    if (rc) return rc;
    const Mesh *c = &s->m.mesh;
    sh->level = level;
    sh->nv = d.nv;
    sh->nf = d.nf;
    long long ntri = 0;
    for (int f = 0; f < d.nf; f++) ntri += MESH_DEGREE(&d, f) - 2;
    if (ntri > 0x7fffffff) { mesh_free(&d); return geom_fail(GEOM_ETOOBIG, "too many triangles"); }
    sh->ntri = (int)ntri;
    int ne = 0;
    for (int f = 0; f < c->nf; f++) {
        const int *fv = MESH_FACE(c, f);
        int n = MESH_DEGREE(c, f);
        for (int k = 0; k < n; k++) if (fv[k] < fv[(k + 1) % n]) ne++;
    }
    sh->cnv = c->nv;
    sh->cne = ne;
    sh->pos = float_positions(&d);
    sh->cpos = float_positions(c);
    sh->tri = malloc(sizeof(uint32_t) * 3 * (size_t)(ntri ? ntri : 1));
    sh->fdeg = malloc(sizeof(uint16_t) * (size_t)(d.nf ? d.nf : 1));
    sh->part = malloc(sizeof(uint16_t) * (size_t)(d.nv ? d.nv : 1));
    sh->cedge = malloc(sizeof(uint32_t) * 2 * (size_t)(ne ? ne : 1));
    if (!sh->pos || !sh->cpos || !sh->tri || !sh->fdeg || !sh->part || !sh->cedge) {
        mesh_free(&d);
        shown_free(sh);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    size_t t = 0;
    for (int f = 0; f < d.nf; f++) {
        const int *fv = MESH_FACE(&d, f);
        int n = MESH_DEGREE(&d, f);
        sh->fdeg[f] = (uint16_t)(n < 65535 ? n : 65535);
        for (int k = 1; k + 1 < n; k++) {
            sh->tri[t++] = (uint32_t)fv[0];
            sh->tri[t++] = (uint32_t)fv[k];
            sh->tri[t++] = (uint32_t)fv[k + 1];
        }
    }
    for (int v = 0; v < d.nv; v++) sh->part[v] = (uint16_t)page_part(&s->m, d.vpart, v);
    size_t e = 0;
    for (int f = 0; f < c->nf; f++) {
        const int *fv = MESH_FACE(c, f);
        int n = MESH_DEGREE(c, f);
        for (int k = 0; k < n; k++)
            if (fv[k] < fv[(k + 1) % n]) { sh->cedge[e++] = (uint32_t)fv[k]; sh->cedge[e++] = (uint32_t)fv[(k + 1) % n]; }
    }
    sh->volume = mesh_volume(&d);
    mesh_free(&d);
    return 0;
}

/* New positions of sh after a pose of s (same topology). */
static int rebuild_positions(const char *fn, const SolidObj *s, Shown *sh)
{
    Mesh d;
    memset(&d, 0, sizeof d);
    int rc = display_mesh(fn, s, sh->level, &d);
    if (rc) return rc;
    if (d.nv != sh->nv || s->m.mesh.nv != sh->cnv) {
        mesh_free(&d);
        return geom_fail(GEOM_EINVAL, "the solid changed its vertices since SHOW");
    }
    for (int i = 0; i < 3 * d.nv; i++) sh->pos[i] = (float)d.xyz[i];
    for (int i = 0; i < 3 * sh->cnv; i++) sh->cpos[i] = (float)s->m.mesh.xyz[i];
    sh->volume = mesh_volume(&d);
    mesh_free(&d);
    return 0;
}

/* ----- packages --------------------------------------------------------------------------- */

typedef struct Pkg {
    StrBuf json;
    const void *buf[6 * MAX_SHOWN];
    size_t len[6 * MAX_SHOWN];
    int nbuf;
    size_t at;                  /* bytes of buffers so far */
} Pkg;

static size_t pad4(size_t n) { return (n + 3) & ~(size_t)3; }

/* Adds a buffer and writes its offset into the JSON. */
static void pkg_buf(Pkg *p, const char *key, const void *data, size_t len)
{
    sb_printf(&p->json, "\"%s\":%zu", key, p->at);
    p->buf[p->nbuf] = data;
    p->len[p->nbuf] = len;
    p->nbuf++;
    p->at += pad4(len);
}

static ViewBlob *pkg_finish(Pkg *p, unsigned kind, unsigned version)
{
    size_t jl = pad4(p->json.len);
    ViewBlob *b = view_blob_new(16 + jl + p->at);
    if (!b) return NULL;
    unsigned char *d = view_blob_data(b);
    uint32_t h[4] = { PKG_MAGIC, kind, version, (uint32_t)jl };
    memcpy(d, h, 16);
    memcpy(d + 16, p->json.data, p->json.len);
    memset(d + 16 + p->json.len, ' ', jl - p->json.len);
    size_t o = 16 + jl;
    for (int i = 0; i < p->nbuf; i++) {
        memcpy(d + o, p->buf[i], p->len[i]);
        memset(d + o + p->len[i], 0, pad4(p->len[i]) - p->len[i]);
        o += pad4(p->len[i]);
    }
    return b;
}

static void json_point(StrBuf *b, const double p[3])
{
    sb_putc(b, '[');
    for (int k = 0; k < 3; k++) { if (k) sb_putc(b, ','); view_json_number(b, p[k]); }
    sb_putc(b, ']');
}

/* The joints of s: name, posed pivot, and for each allowed axis its limits and angle. */
static void json_joints(StrBuf *b, const SolidObj *s, int full)
{
    sb_puts(b, "\"joints\":[");
    for (int j = 0; j < s->m.njoints; j++) {
        const Joint *J = &s->m.joints[j];
        double pivot[3];
        if (pose_joint_frame(&s->m, j, NULL, pivot)) memcpy(pivot, J->pivot, sizeof pivot);
        if (j) sb_putc(b, ',');
        sb_puts(b, "{\"pivot\":");
        json_point(b, pivot);
        sb_puts(b, ",\"angles\":");
        json_point(b, J->angle);
        if (full) {
            sb_puts(b, ",\"name\":");
            view_json_string(b, J->name ? J->name : "");
            sb_puts(b, ",\"axes\":[");
            int first = 1;
            for (int a = 0; a < 3; a++) {
                if (J->axes && !(J->axes & (1 << a))) continue;
                double lo = J->limits[a][0], hi = J->limits[a][1];
                if (!(lo < hi)) { lo = -180; hi = 180; }
                if (!first) sb_putc(b, ',');
                first = 0;
                sb_printf(b, "{\"axis\":%d,\"min\":", a);
                view_json_number(b, lo);
                sb_puts(b, ",\"max\":");
                view_json_number(b, hi);
                sb_putc(b, '}');
            }
            sb_putc(b, ']');
        }
        sb_putc(b, '}');
    }
    sb_putc(b, ']');
}

static SolidObj *shown_solid(int i)
{
    V vec = shown;
    return OPAQUE_DATA(VEC(vec)->items[i]);
}

static ViewBlob *full_package(void)
{
    Pkg p;
    memset(&p, 0, sizeof p);
    sb_init(&p.json);
    sb_printf(&p.json, "{\"kind\":\"full\",\"v\":%u,\"title\":", G.version);
    view_json_string(&p.json, G.title ? G.title : "");
    sb_printf(&p.json, ",\"overlay\":%s,\"wireframe\":%s,\"solids\":[", G.overlay ? "true" : "false",
              G.wireframe ? "true" : "false");
    for (int i = 0; i < G.n; i++) {
        Shown *sh = &G.items[i];
        const SolidObj *s = shown_solid(i);
        if (i) sb_putc(&p.json, ',');
        sb_puts(&p.json, "{\"name\":");
        view_json_string(&p.json, sh->label);
        sb_printf(&p.json, ",\"level\":%d,\"nv\":%d,\"nf\":%d,\"ntri\":%d,\"cnv\":%d,\"cnf\":%d,\"cne\":%d,\"volume\":",
                  sh->level, sh->nv, sh->nf, sh->ntri, sh->cnv, s->m.mesh.nf, sh->cne);
        view_json_number(&p.json, sh->volume);
        sb_puts(&p.json, ",\"parts\":[");
        for (int k = 0; k < s->m.nparts; k++) {
            if (k) sb_putc(&p.json, ',');
            view_json_string(&p.json, s->m.parts[k].name ? s->m.parts[k].name : "");
        }
        sb_puts(&p.json, "],");
        json_joints(&p.json, s, 1);
        sb_puts(&p.json, ",\"off\":{");
        pkg_buf(&p, "pos", sh->pos, sizeof(float) * 3 * (size_t)sh->nv); sb_putc(&p.json, ',');
        pkg_buf(&p, "tri", sh->tri, sizeof(uint32_t) * 3 * (size_t)sh->ntri); sb_putc(&p.json, ',');
        pkg_buf(&p, "fdeg", sh->fdeg, sizeof(uint16_t) * (size_t)sh->nf); sb_putc(&p.json, ',');
        /* one part: no part table; level 0: the control polyhedron is the surface itself */
        if (s->m.nparts > 1) pkg_buf(&p, "part", sh->part, sizeof(uint16_t) * (size_t)sh->nv);
        else sb_puts(&p.json, "\"part\":-1");
        sb_putc(&p.json, ',');
        if (sh->level > 0) {
            pkg_buf(&p, "cpos", sh->cpos, sizeof(float) * 3 * (size_t)sh->cnv); sb_putc(&p.json, ',');
            pkg_buf(&p, "cedge", sh->cedge, sizeof(uint32_t) * 2 * (size_t)sh->cne);
        } else sb_puts(&p.json, "\"cpos\":-1,\"cedge\":-1");
        sb_puts(&p.json, "}}");
    }
    sb_puts(&p.json, "]}");
    ViewBlob *b = pkg_finish(&p, 1, G.version);
    sb_free(&p.json);
    return b;
}

static ViewBlob *pose_package(void)
{
    Pkg p;
    memset(&p, 0, sizeof p);
    sb_init(&p.json);
    sb_printf(&p.json, "{\"kind\":\"pose\",\"v\":%u,\"base\":%u,\"solids\":[", G.pose_version, G.version);
    for (int i = 0; i < G.n; i++) {
        Shown *sh = &G.items[i];
        if (i) sb_putc(&p.json, ',');
        sb_puts(&p.json, "{\"volume\":");
        view_json_number(&p.json, sh->volume);
        sb_putc(&p.json, ',');
        json_joints(&p.json, shown_solid(i), 0);
        sb_puts(&p.json, ",\"off\":{");
        pkg_buf(&p, "pos", sh->pos, sizeof(float) * 3 * (size_t)sh->nv); sb_putc(&p.json, ',');
        if (sh->level > 0) pkg_buf(&p, "cpos", sh->cpos, sizeof(float) * 3 * (size_t)sh->cnv);
        else sb_puts(&p.json, "\"cpos\":-1");
        sb_puts(&p.json, "}}");
    }
    sb_puts(&p.json, "]}");
    ViewBlob *b = pkg_finish(&p, 2, G.pose_version);
    sb_free(&p.json);
    return b;
}

static void scene_event(const char *kind, unsigned v)
{
    char buf[128];
    snprintf(buf, sizeof buf, "{\"kind\":\"%s\",\"v\":%u,\"base\":%u}", kind, v, G.version);
    view_server_event(VIEW_SLOT_SCENE, buf);
}

/* ----- the page's requests ---------------------------------------------------------------- */

/* A line for the user, made while the REPL waits: above the line being edited, if any. */
static void say(const char *text)
{
    V out = lisp_stdout();
    if (lisp_stream_column(out) > 0) lisp_stream_write(out, "\n", 1);
    fflush(stdout);
    lineedit_print_above(text);
    fflush(stdout);
}

static void notice(const char *text)
{
    fprintf(stderr, "viewer: %s\n", text);
    fflush(stderr);
    StrBuf b;
    sb_init(&b);
    sb_puts(&b, "{\"kind\":\"notice\",\"text\":");
    view_json_string(&b, text);
    sb_putc(&b, '}');
    view_server_event(VIEW_SLOT_NONE, b.data);
    sb_free(&b);
}

/* The kernel's last message as a notice, named once (kernel messages name no function). */
static void notice_error(const char *fn)
{
    char text[600];
    snprintf(text, sizeof text, "%s: %s", fn, geom_error_message());
    notice(text);
}

/* The pick: "X Y WIDTH HEIGHT FITTED AZIMUTH ELEVATION DISTANCE FOV TX TY TZ". With FITTED
 * the camera is RENDER's own for that size and view (distance 0, fitted to the solids: 1
 * with their control polyhedra, as RENDER's :overlay frames them, 2 their surfaces alone);
 * otherwise the page's orbit camera: the eye DISTANCE from the target T. */
static void do_pick(const char *body)
{
    double a[12];
    int n = 0;
    const char *p = body;
    while (n < 12) {
        char *end;
        double d = strtod(p, &end);
        if (end == p || !isfinite(d)) break;
        a[n++] = d;
        p = end;
    }
    if (n != 12 || G.n == 0) { notice("pick: a malformed request"); return; }
    RenderOptions o;
    render_options_default(&o);
    o.width = (int)a[2];
    o.height = (int)a[3];
    o.azimuth = a[5];
    o.elevation = a[6];
    o.fov = a[8];
    if (o.width < 1 || o.width > 16384 || o.height < 1 || o.height > 16384 || !(o.fov > 0 && o.fov < 170)
        || !(o.elevation >= -90 && o.elevation <= 90)) { notice("pick: a camera out of range"); return; }
    /* the control polyhedra, merged into one mesh so that they hide each other */
    Mesh m;
    memset(&m, 0, sizeof m);
    int nv = 0, nc = 0, nf = 0;
    for (int i = 0; i < G.n; i++) {
        const Mesh *c = &shown_solid(i)->m.mesh;
        nv += c->nv; nf += c->nf; nc += c->fstart[c->nf];
    }
    m.nv = nv; m.nf = nf;
    m.xyz = malloc(sizeof(double) * 3 * (size_t)(nv ? nv : 1));
    m.fstart = malloc(sizeof(int) * (size_t)(nf + 1));
    m.fv = malloc(sizeof(int) * (size_t)(nc ? nc : 1));
    if (!m.xyz || !m.fstart || !m.fv) { free(m.xyz); free(m.fstart); free(m.fv); notice("pick: out of memory"); return; }
    int vo = 0, fo = 0, co = 0;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (int i = 0; i < G.n; i++) {
        const Mesh *c = &shown_solid(i)->m.mesh;
        memcpy(m.xyz + 3 * vo, c->xyz, sizeof(double) * 3 * (size_t)c->nv);
        for (int f = 0; f < c->nf; f++) m.fstart[fo + f] = co + c->fstart[f];
        for (int k = 0; k < c->fstart[c->nf]; k++) m.fv[co + k] = c->fv[k] + vo;
        vo += c->nv; fo += c->nf; co += c->fstart[c->nf];
    }
    m.fstart[nf] = co;
    for (int v = 0; v < nv; v++)
        for (int k = 0; k < 3; k++) {
            if (m.xyz[3 * v + k] < lo[k]) lo[k] = m.xyz[3 * v + k];
            if (m.xyz[3 * v + k] > hi[k]) hi[k] = m.xyz[3 * v + k];
        }
    if (!a[4]) {
        /* the orbit camera: RENDER's camera at that distance from a frame centred on T */
        o.distance = a[7];
        o.has_frame = 1;
        for (int k = 0; k < 3; k++) {
            double h = nv ? 0.5 * (hi[k] - lo[k]) : 1;
            o.frame[k] = a[9 + k] - h;
            o.frame[k + 3] = a[9 + k] + h;
        }
        if (!(o.distance > 0)) { free(m.xyz); free(m.fstart); free(m.fv); notice("pick: a camera out of range"); return; }
    }
    /* FITTED 2: the page frames the shown surfaces alone (their control polyhedra hidden) */
    Mesh fit;
    memset(&fit, 0, sizeof fit);
    if (a[4] == 2) {
        for (int i = 0; i < G.n; i++) fit.nv += G.items[i].nv;
        fit.xyz = malloc(sizeof(double) * 3 * (size_t)(fit.nv ? fit.nv : 1));
        if (!fit.xyz) { free(m.xyz); free(m.fstart); free(m.fv); notice("pick: out of memory"); return; }
        size_t at = 0;
        for (int i = 0; i < G.n; i++)
            for (size_t k = 0; k < 3 * (size_t)G.items[i].nv; k++) fit.xyz[at++] = G.items[i].pos[k];
        o.fit = &fit;
    }
    int vertex = -1;
    int rc = render_pick(&m, &o, floor(a[0]), floor(a[1]), &vertex);
    free(m.xyz); free(m.fstart); free(m.fv); free(fit.xyz);
    if (rc) { notice_error("pick"); return; }
    if (vertex < 0) {
        view_server_event(VIEW_SLOT_NONE, "{\"kind\":\"picked\",\"solid\":-1}");
        return;
    }
    int si = 0;
    while (si < G.n - 1 && vertex >= shown_solid(si)->m.mesh.nv) { vertex -= shown_solid(si)->m.mesh.nv; si++; }
    V vec = shown;
    V solid = VEC(vec)->items[si];
    const SolidObj *s = OPAQUE_DATA(solid);
    double pt[3];
    memcpy(pt, s->m.mesh.xyz + 3 * vertex, sizeof pt);
    V point = NIL, l = NIL;
    GC_PROTECT2(point, l);
    point = bind_make_point(pt);
    l = lisp_cons(point, NIL);
    l = lisp_cons(MAKE_FIXNUM(vertex), l);
    l = lisp_cons(solid, l);
    SYM(lisp_intern("*PICKED*"))->value = l;
    GC_UNPROTECT(2);
    StrBuf b;
    sb_init(&b);
    sb_printf(&b, "picked: vertex %d of %s at ", vertex, G.items[si].label);
    bind_put_point(&b, pt);
    sb_putc(&b, '\n');
    say(b.data);
    b.len = 0;
    sb_printf(&b, "{\"kind\":\"picked\",\"solid\":%d,\"vertex\":%d,\"point\":", si, vertex);
    json_point(&b, pt);
    sb_putc(&b, '}');
    view_server_event(VIEW_SLOT_NONE, b.data);
    sb_free(&b);
}

typedef struct PoseReq { int solid, joint, axis; double deg; } PoseReq;

/* Poses the shown solid through Lisp's POSE (muscle functions, volume rule) with the
 * settings collected for it. */
static int apply_poses(const PoseReq *q, int nq)
{
    int any = 0;
    for (int si = 0; si < G.n; si++) {
        V settings = NIL, item = NIL, solid = VEC(shown)->items[si];
        GC_PROTECT3(settings, item, solid);
        int count = 0;
        for (int i = nq - 1; i >= 0; i--) {
            if (q[i].solid != si) continue;
            int dup = 0;   /* only the latest move of each joint axis */
            for (int k = i + 1; k < nq; k++)
                if (q[k].solid == si && q[k].joint == q[i].joint && q[k].axis == q[i].axis) dup = 1;
            if (dup) continue;
            static const char *const axes[3] = { "X", "Y", "Z" };
            item = lisp_make_double(q[i].deg);
            item = lisp_cons(item, NIL);
            item = lisp_cons(lisp_keyword(axes[q[i].axis]), item);
            item = lisp_cons(MAKE_FIXNUM(q[i].joint), item);
            settings = lisp_cons(item, settings);
            count++;
        }
        if (count) {
            V args[2] = { solid, settings }, result = NIL, cond = NIL;
            GC_PROTECT(cond);
            if (lisp_funcall_catching(lisp_intern("POSE"), 2, args, &result, &cond)) {
                V msg = lisp_condition_message(cond);
                notice(STR(msg)->data);
            }
            GC_UNPROTECT(1);
            SolidObj *s = OPAQUE_DATA(solid);
            int rc = rebuild_positions("SHOW", s, &G.items[si]);
            if (rc) notice_error("SHOW");
            else any = 1;
        }
        GC_UNPROTECT(3);
    }
    return any;
}

static PoseReq *pose_queue;
static int pose_cap;

DEFUN("%VIEW-SERVICE", view_service, 0, 0, "()",
      "Run the requests the viewer's page has sent (picks and joint moves); internal.")
{
    ViewRequest r;
    int nq = 0;
    while (view_server_take(&r)) {
        if (r.kind == VIEW_REQ_PICK) { do_pick(r.body); continue; }
        int si, j, axis;
        double deg;
        if (sscanf(r.body, "%d %d %d %lf", &si, &j, &axis, &deg) != 4 || si < 0 || si >= G.n || axis < 0 || axis > 2
            || j < 0 || j >= shown_solid(si)->m.njoints || !isfinite(deg)) {
            notice("pose: a malformed request");
            continue;
        }
        PoseReq *q = view_grow(pose_queue, &pose_cap, nq, sizeof *q, 64);
        if (!q) break;
        pose_queue = q;
        pose_queue[nq++] = (PoseReq){ si, j, axis, deg };
    }
    if (nq && apply_poses(pose_queue, nq)) {
        G.pose_version++;
        ViewBlob *b = pose_package();
        if (b) {
            view_server_set_pose(b);
            scene_event("pose", G.pose_version);
        }
    }
    return NIL;
}


static void service_cb(void *ctx)
{
    (void)ctx;
    V result = NIL, cond = NIL;
    GC_PROTECT2(result, cond);
    if (lisp_funcall_catching(lisp_intern("%VIEW-SERVICE"), 0, NULL, &result, &cond))
        lisp_report_error(cond);
    GC_UNPROTECT(2);
}

/* Starts the server on first use and says where it is, once. */
static void ensure_server(const char *fn)
{
    if (view_server_running()) return;
    char err[256];
    if (view_server_start(view_port_wanted(), err, sizeof err))
        lisp_error("ERROR", "%s: the viewer cannot start: %s", fn, err);
    waitio_set_source(view_server_request_fd(), service_cb, NULL);
    if (!G.announced) {
        fprintf(stderr, "viewer: %s\n", view_server_url());
        fflush(stderr);
        G.announced = 1;
    }
}

static int is_keyword(V v) { return IS_SYMBOL(v) && (SYM(v)->h.flags & SYM_KEYWORD); }

DEFUN("SHOW", show, 1, -1, "(solid &rest more &key name level overlay wireframe)",
      "Publish SOLID (and the solids MORE) to the live viewer, a page in the browser at the\n"
      "address printed once on standard error (`viewer: http://127.0.0.1:PORT/?token=...`);\n"
      "the first SHOW starts the program's own server on 127.0.0.1, at port 7345, $DESSIN_PORT\n"
      "or --port N (the next free one when taken). Every later SHOW replaces what every open\n"
      "page draws. LEVEL K draws each solid subdivided K times by Doo-Sabin, with the solid\n"
      "itself as the control-polyhedron overlay (OVERLAY, default true with LEVEL, toggles it;\n"
      "WIREFRAME draws the surface's edges). NAME titles the page and names a single solid\n"
      "(else each solid's own name is used). A click on the page picks the nearest control\n"
      "vertex (printing `picked: vertex I of NAME at (x y z)` and setting\n"
      "*PICKED* to (solid index point)); the page's joint sliders pose the solid itself, so\n"
      "JOINT-ANGLE reads the pose made there. Requests from the page run while the REPL waits\n"
      "for input, or during VIEW-WAIT. Returns SOLID.")
{
    int npos = 1;
    while (npos < argc && !is_keyword(argv[npos])) npos++;
    V kv[4];
    lisp_keys(self, argc, argv, npos, kv);
    if (npos > MAX_SHOWN) lisp_error("ERROR", "%s: at most %d solids at once", self->name, MAX_SHOWN);
    for (int i = 0; i < npos; i++) bind_solid_arg(self->name, i ? "MORE" : "SOLID", argv[i]);
    int level = 0;
    if (kv[1] != UNBOUND && !NILP(kv[1])) level = bind_count(self->name, "LEVEL", kv[1], 8);
    if (kv[0] != UNBOUND && !NILP(kv[0])) bind_name_text(self->name, "NAME", kv[0]);   /* checked first */
    int overlay = bind_flag(kv[2], level > 0), wireframe = bind_flag(kv[3], 0);
    ensure_server(self->name);
    char *title = NULL;
    if (kv[0] != UNBOUND && !NILP(kv[0])) title = bind_name(self->name, "NAME", kv[0]);
    /* everything is built before anything shown changes */
    Shown fresh[MAX_SHOWN];
    memset(fresh, 0, sizeof fresh);
    for (int i = 0; i < npos; i++) {
        const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[i]);
        int rc = build_shown(self->name, s, level, &fresh[i]);
        /* NAME names a single solid; several keep their own names */
        const char *label = title && npos == 1 ? title : s->name ? s->name : "solid";
        if (!rc && !(fresh[i].label = strdup(label))) rc = geom_fail(GEOM_ENOMEM, "out of memory");
        if (rc) {
            for (int k = 0; k <= i; k++) shown_free(&fresh[k]);
            free(title);
            bind_geom_error(self->name, rc);
        }
    }
    V vec = lisp_make_vector((size_t)npos, NIL);
    for (int i = 0; i < npos; i++) VEC(vec)->items[i] = argv[i];
    for (int i = 0; i < G.n; i++) shown_free(&G.items[i]);
    memcpy(G.items, fresh, sizeof(Shown) * (size_t)npos);
    G.n = npos;
    free(G.title);
    G.title = title;
    G.overlay = overlay;
    G.wireframe = wireframe;
    shown = vec;
    G.version++;
    ViewBlob *b = full_package();
    if (!b) lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name);
    view_server_set_full(b);
    view_server_set_pose(NULL);
    scene_event("full", G.version);
    return argv[0];
}

DEFUN("VIEW-WAIT", view_wait, 0, 1, "(&optional seconds)",
      "Serve the viewer page's requests (picks, joint sliders) for SECONDS (a non-negative\n"
      "real; without it, until Ctrl-C), as the REPL does while it waits for input: for\n"
      "scripts that show a model and let the page pose it. Returns NIL.")
{
    double secs = -1;
    if (argc > 0 && !NILP(argv[0])) {
        secs = bind_real(self->name, "SECONDS", argv[0]);
        if (secs < 0) lisp_type_error(self->name, "SECONDS", argv[0], "(REAL 0)");
        if (secs > 1e7) secs = 1e7;
    }
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        int wait = 200;
        if (secs >= 0) {
            struct timespec t;
            clock_gettime(CLOCK_MONOTONIC, &t);
            double left = secs - ((double)(t.tv_sec - t0.tv_sec) + (t.tv_nsec - t0.tv_nsec) * 1e-9);
            if (left <= 0) break;
            if (left * 1000 < wait) wait = (int)(left * 1000) + 1;
        }
        waitio_readable(-1, wait);
        if (interrupt_pending()) { interrupt_clear(); lisp_interrupted = 1; }
        if (lisp_interrupted) lisp_check_interrupt();
    }
    return NIL;
}

void init_bind_view(void)
{
    bind_define_special("*PICKED*", NIL,
        "The last vertex picked on the viewer's page: (solid index point), or NIL.");
    shown = NIL;
    gc_add_root(&shown);
    REGISTER(show);
    REGISTER(view_wait);
    REGISTER(view_service);
}
