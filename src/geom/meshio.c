/* meshio.c — the mesh file formats: buffered, atomic writers (OFF, OBJ, PLY, binary STL)
 * that print coordinates with the one shortest round-trip formatter, and line-counting OFF
 * and OBJ readers that reject malformed input with the line it is on. */
#include "geom/meshio.h"
#include "geom/measure.h"
#include "base/numfmt.h"
#include "geom/filereplace.h"
#include "base/interrupt.h"

#include <errno.h>
#include <stdarg.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ----- buffered output into an atomic file (filereplace.h) -------------------------------- */

typedef struct Out {
    AtomicFile af;
    int err;           /* a write failed (atomic_write has set the message) */
    size_t n;
    char buf[1 << 16];
} Out;

static Out *out_open(const char *path, int *rc)
{
    Out *o = malloc(sizeof *o);
    if (!o) {
        *rc = geom_fail(GEOM_ENOMEM, "out of memory");
        return NULL;
    }
    if ((*rc = atomic_open(&o->af, path))) {
        free(o);
        return NULL;
    }
    o->err = 0;
    o->n = 0;
    return o;
}

static void out_flush(Out *o)
{
    if (!o->err && interrupt_pending()) o->err = 2;   /* Ctrl-C: out_close drops the temporary */
    if (o->n && !o->err && atomic_write(&o->af, o->buf, o->n)) o->err = 1;
    o->n = 0;
}

static inline void out_bytes(Out *o, const void *p, size_t n)
{
    if (o->n + n > sizeof o->buf) out_flush(o);
    memcpy(o->buf + o->n, p, n);     /* n is never more than a number or a header line */
    o->n += n;
}

static inline void out_str(Out *o, const char *s) { out_bytes(o, s, strlen(s)); }
static inline void out_char(Out *o, char c) { out_bytes(o, &c, 1); }

static inline void out_double(Out *o, double x)
{
    char b[NUMFMT_BUFSIZE];
    out_bytes(o, b, numfmt_plain(x, b));
}

static inline void out_int(Out *o, long long v)
{
    char b[24], *p = b + sizeof b;
    unsigned long long u = v < 0 ? 0ULL - (unsigned long long)v : (unsigned long long)v;
    do { *--p = (char)('0' + u % 10); u /= 10; } while (u);
    if (v < 0) *--p = '-';
    out_bytes(o, p, (size_t)(b + sizeof b - p));
}

static inline void out_le(Out *o, uint64_t v, int bytes)
{
    unsigned char b[8];
    for (int i = 0; i < bytes; i++) b[i] = (unsigned char)(v >> (8 * i));
    out_bytes(o, b, (size_t)bytes);
}

static inline void out_f64(Out *o, double x) { uint64_t u; memcpy(&u, &x, 8); out_le(o, u, 8); }
static inline void out_f32(Out *o, float x) { uint32_t u; memcpy(&u, &x, 4); out_le(o, u, 4); }

/* Completes the file (renamed over PATH) or, after any error, removes the temporary. */
static int out_close(Out *o)
{
    out_flush(o);
    int rc;
    if (o->err == 2) {
        atomic_abort(&o->af);
        rc = geom_fail(GEOM_EINTR, "interrupted");
    } else if (o->err) {
        char why[400];
        snprintf(why, sizeof why, "%s", geom_error_message());
        atomic_abort(&o->af);
        rc = geom_fail(GEOM_EIO, "%s", why);
    } else {
        rc = atomic_commit(&o->af);
    }
    free(o);
    return rc;
}

/* What every writer needs of its mesh: indices in range, degrees >= 3, finite points. */
static int check_writable(const Mesh *m, const char *path)
{
    if (!m || !path || m->nv < 0 || m->nf < 0 || (m->nv && !m->xyz) || !m->fstart ||
        (m->nf && !m->fv))
        return geom_fail(GEOM_EINVAL, "bad mesh or path argument");
    for (int v = 0; v < 3 * m->nv; v++)
        if (!isfinite(m->xyz[v]))
            return geom_fail(GEOM_EINVAL, "vertex %d has a non-finite coordinate", v / 3);
    for (int f = 0; f < m->nf; f++) {
        if (MESH_DEGREE(m, f) < 3)
            return geom_fail(GEOM_EINVAL, "face %d has %d vertices", f, MESH_DEGREE(m, f));
        const int *fv = MESH_FACE(m, f);
        for (int i = 0; i < MESH_DEGREE(m, f); i++)
            if (fv[i] < 0 || fv[i] >= m->nv)
                return geom_fail(GEOM_EINVAL, "face %d names vertex %d of %d", f, fv[i], m->nv);
    }
    return GEOM_OK;
}

static void out_point(Out *o, const char *prefix, const double *p)
{
    out_str(o, prefix);
    out_double(o, p[0]); out_char(o, ' ');
    out_double(o, p[1]); out_char(o, ' ');
    out_double(o, p[2]); out_char(o, '\n');
}

/* ----- writers ------------------------------------------------------------------------- */

int mesh_write_off(const Mesh *m, const char *path)
{
    int rc = check_writable(m, path);
    if (rc) return rc;
    Out *o = out_open(path, &rc);
    if (!o) return rc;
    out_str(o, "OFF\n");
    out_int(o, m->nv); out_char(o, ' ');
    out_int(o, m->nf); out_str(o, " 0\n");
    for (int v = 0; v < m->nv && !o->err; v++) out_point(o, "", m->xyz + 3 * (size_t)v);
    for (int f = 0; f < m->nf && !o->err; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        out_int(o, n);
        for (int i = 0; i < n; i++) { out_char(o, ' '); out_int(o, fv[i]); }
        out_char(o, '\n');
    }
    return out_close(o);
}

/* Smooth normals: each vertex gets the sum of its faces' area vectors (polygon_newell),
 * normalised. */
static double *vertex_normals(const Mesh *m)
{
    double *n = calloc(3 * (size_t)m->nv + 1, sizeof *n);
    if (!n) return NULL;
    for (int f = 0; f < m->nf; f++) {
        const int *fv = MESH_FACE(m, f);
        int d = MESH_DEGREE(m, f);
        double a[3];
        polygon_newell(m->xyz, fv, d, 1.0, a);
        for (int i = 0; i < d; i++)
            for (int k = 0; k < 3; k++) n[3 * (size_t)fv[i] + k] += a[k];
    }
    for (int v = 0; v < m->nv; v++) {
        double *p = n + 3 * (size_t)v, len = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (len > 0) { p[0] /= len; p[1] /= len; p[2] /= len; }
    }
    return n;
}

/* The part owning most of face f's vertices (ties to the lower part index), so that part
 * borders follow the joint rings; -1 when none of them has a part (all on joint rings). */
static int face_part(const Mesh *m, int f)
{
    if (!m->vpart) return 0;
    const int *fv = MESH_FACE(m, f);
    int n = MESH_DEGREE(m, f), best = -1, best_count = 0;
    for (int i = 0; i < n; i++) {
        int p = m->vpart[fv[i]], c = 0;
        if (p < 0) continue;
        for (int k = 0; k < n; k++) c += m->vpart[fv[k]] == p;
        if (c > best_count || (c == best_count && p < best)) best = p, best_count = c;
    }
    return best;
}

int mesh_write_obj(const Mesh *m, const char *path, int normals,
                   const char *const *part_names, int nparts)
{
    int rc = check_writable(m, path);
    if (rc) return rc;
    if (part_names && nparts < 0) return geom_fail(GEOM_EINVAL, "nparts is %d", nparts);
    for (int i = 0; part_names && i < nparts; i++) {
        const char *s = part_names[i];
        if (!s || !*s || strpbrk(s, "\n\r"))
            return geom_fail(GEOM_EINVAL, "part name %d is empty or holds a line break", i);
    }
    for (int v = 0; part_names && m->vpart && v < m->nv; v++)
        if (m->vpart[v] >= nparts)
            return geom_fail(GEOM_EINVAL, "vertex %d is in part %d of %d", v, m->vpart[v], nparts);
    /* faces in groups: the faces of part 0, of part 1 ..., then those of no part, each
     * group in the faces' order */
    int ng = part_names ? nparts + 1 : 1;
    int *order = malloc(sizeof(int) * ((size_t)m->nf + 1)), *gstart = calloc((size_t)ng + 1, sizeof(int));
    int *fgroup = malloc(sizeof(int) * ((size_t)m->nf + 1));
    if (!order || !gstart || !fgroup) {
        free(order); free(gstart); free(fgroup);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int f = 0; f < m->nf; f++) {
        int g = part_names ? face_part(m, f) : 0;
        fgroup[f] = g >= 0 && g < nparts ? g : ng - 1;
        if (!part_names) fgroup[f] = 0;
        gstart[fgroup[f] + 1]++;
    }
    for (int g = 0; g < ng; g++) gstart[g + 1] += gstart[g];
    for (int f = 0; f < m->nf; f++) order[gstart[fgroup[f]]++] = f;
    for (int g = ng; g > 0; g--) gstart[g] = gstart[g - 1];
    gstart[0] = 0;
    free(fgroup);
    double *nrm = NULL;
    if (normals && !(nrm = vertex_normals(m))) { free(order); free(gstart); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    Out *o = out_open(path, &rc);
    if (!o) { free(nrm); free(order); free(gstart); return rc; }
    for (int v = 0; v < m->nv && !o->err; v++) out_point(o, "v ", m->xyz + 3 * (size_t)v);
    for (int v = 0; nrm && v < m->nv && !o->err; v++) out_point(o, "vn ", nrm + 3 * (size_t)v);
    for (int g = 0; g < ng && !o->err; g++) {
        if (gstart[g] == gstart[g + 1]) continue;
        if (part_names) {
            out_str(o, "g ");
            out_str(o, g < nparts ? part_names[g] : "joint");
            out_char(o, '\n');
        }
        /* the normals are smooth ones: say so, as importers otherwise draw flat faces */
        if (nrm) out_str(o, "s 1\n");
        for (int k = gstart[g]; k < gstart[g + 1] && !o->err; k++) {
            int f = order[k];
            const int *fv = MESH_FACE(m, f);
            out_char(o, 'f');
            for (int i = 0; i < MESH_DEGREE(m, f); i++) {
                out_char(o, ' ');
                out_int(o, fv[i] + 1LL);
                if (nrm) { out_str(o, "//"); out_int(o, fv[i] + 1LL); }
            }
            out_char(o, '\n');
        }
    }
    free(nrm);
    free(order);
    free(gstart);
    return out_close(o);
}

int mesh_write_ply(const Mesh *m, const char *path, int binary)
{
    int rc = check_writable(m, path);
    if (rc) return rc;
    int maxdeg = 0;
    for (int f = 0; f < m->nf; f++) if (MESH_DEGREE(m, f) > maxdeg) maxdeg = MESH_DEGREE(m, f);
    const int wide = maxdeg > 255;
    Out *o = out_open(path, &rc);
    if (!o) return rc;
    out_str(o, binary ? "ply\nformat binary_little_endian 1.0\n" : "ply\nformat ascii 1.0\n");
    out_str(o, "comment written by dessin\nelement vertex ");
    out_int(o, m->nv);
    out_str(o, "\nproperty double x\nproperty double y\nproperty double z\nelement face ");
    out_int(o, m->nf);
    out_str(o, wide ? "\nproperty list int int vertex_indices\nend_header\n"
                    : "\nproperty list uchar int vertex_indices\nend_header\n");
    for (int v = 0; v < m->nv && !o->err; v++) {
        const double *p = m->xyz + 3 * (size_t)v;
        if (binary) { out_f64(o, p[0]); out_f64(o, p[1]); out_f64(o, p[2]); }
        else out_point(o, "", p);
    }
    for (int f = 0; f < m->nf && !o->err; f++) {
        const int *fv = MESH_FACE(m, f);
        int n = MESH_DEGREE(m, f);
        if (binary) {
            out_le(o, (uint32_t)n, wide ? 4 : 1);
            for (int i = 0; i < n; i++) out_le(o, (uint32_t)fv[i], 4);
        } else {
            out_int(o, n);
            for (int i = 0; i < n; i++) { out_char(o, ' '); out_int(o, fv[i]); }
            out_char(o, '\n');
        }
    }
    return out_close(o);
}

int mesh_write_stl(const Mesh *m, const char *path)
{
    int rc = check_writable(m, path);
    if (rc) return rc;
    long long tris = 0;
    for (int f = 0; f < m->nf; f++) tris += MESH_DEGREE(m, f) - 2;
    if (tris > UINT32_MAX)
        return geom_fail(GEOM_EINVAL, "%lld triangles do not fit an STL file", tris);
    Out *o = out_open(path, &rc);
    if (!o) return rc;
    char header[80];
    memset(header, ' ', sizeof header);
    memcpy(header, "binary STL written by dessin", 28);   /* must not start with "solid" */
    out_bytes(o, header, sizeof header);
    out_le(o, (uint64_t)tris, 4);
    for (int f = 0; f < m->nf && !o->err; f++) {
        const int *fv = MESH_FACE(m, f);
        const double *a = m->xyz + 3 * (size_t)fv[0];
        for (int i = 1; i + 1 < MESH_DEGREE(m, f); i++) {
            const double *b = m->xyz + 3 * (size_t)fv[i], *c = m->xyz + 3 * (size_t)fv[i + 1];
            double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            double len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            for (int k = 0; k < 3; k++) out_f32(o, len > 0 ? (float)(nrm[k] / len) : 0.0f);
            for (int k = 0; k < 3; k++) out_f32(o, (float)a[k]);
            for (int k = 0; k < 3; k++) out_f32(o, (float)b[k]);
            for (int k = 0; k < 3; k++) out_f32(o, (float)c[k]);
            out_le(o, 0, 2);
        }
    }
    return out_close(o);
}

/* ----- readers ------------------------------------------------------------------------- */

typedef struct Parse {
    const char *name;
    const char *p, *end;     /* the rest of the text */
    const char *ls, *le;     /* the current line, comment removed */
    int line;
    Mesh m;
    size_t vcap, fcap, ccap;
} Parse;

static int parse_fail(Parse *ps, const char *what, ...)
{
    char msg[300];
    va_list ap;
    va_start(ap, what);
    vsnprintf(msg, sizeof msg, what, ap);
    va_end(ap);
    mesh_free(&ps->m);
    return geom_fail(GEOM_EFORMAT, "%s: line %d: %s", ps->name, ps->line ? ps->line : 1, msg);
}

/* A Ctrl-C, polled every 16384 lines: the mesh read so far is dropped. */
static int parse_stopped(Parse *ps, int *rc)
{
    if ((ps->line & 0x3fff) != 0 || !interrupt_pending()) return 0;
    mesh_free(&ps->m);
    *rc = geom_fail(GEOM_EINTR, "interrupted");
    return 1;
}

/* Advances to the next line; 0 at the end of the text. */
static int next_line(Parse *ps)
{
    if (ps->p >= ps->end) return 0;
    const char *s = ps->p, *e = memchr(s, '\n', (size_t)(ps->end - s));
    if (!e) e = ps->end;
    ps->p = e < ps->end ? e + 1 : e;
    ps->line++;
    const char *hash = memchr(s, '#', (size_t)(e - s));
    ps->ls = s;
    ps->le = hash ? hash : e;
    return 1;
}

/* Room for any number a program writes (a coordinate printed with 100 decimals included). */
#define TOKEN_MAX 512

/* Next token of the line into tok (NUL-ended, at most TOKEN_MAX - 1 chars); 0 when none, -1
 * too long or holding a NUL byte, tok then holding its start so that messages show what was
 * there. */
static int next_token(Parse *ps, char tok[TOKEN_MAX])
{
    const char *s = ps->ls;
    while (s < ps->le && (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\f' || *s == '\v')) s++;
    const char *e = s;
    while (e < ps->le && !(*e == ' ' || *e == '\t' || *e == '\r' || *e == '\f' || *e == '\v')) e++;
    ps->ls = e;
    if (e == s) return 0;
    size_t n = (size_t)(e - s) < TOKEN_MAX ? (size_t)(e - s) : TOKEN_MAX - 1;
    memcpy(tok, s, n);
    tok[n] = 0;
    /* a NUL inside a token would hide the rest of it from strtod and the index parser */
    if (memchr(s, 0, (size_t)(e - s))) return -1;
    return (size_t)(e - s) < TOKEN_MAX ? 1 : -1;
}

static int blank_line(Parse *ps)
{
    const char *s = ps->ls;
    while (s < ps->le && (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\f' || *s == '\v')) s++;
    return s == ps->le;
}

static int parse_double(const char *tok, double *x)
{
    char *end;
    errno = 0;
    *x = strtod(tok, &end);
    return end != tok && *end == 0 && isfinite(*x);
}

/* A decimal integer (optional sign) that fits a long long range check against INT_MAX. */
static int parse_int(const char *tok, const char *stop, long long *v)
{
    const char *s = tok;
    int neg = 0;
    if (*s == '-' || *s == '+') neg = *s++ == '-';
    if (s == stop || !(*s >= '0' && *s <= '9')) return 0;
    long long x = 0;
    for (; s < stop && *s; s++) {
        if (!(*s >= '0' && *s <= '9')) return 0;
        x = x * 10 + (*s - '0');
        if (x > INT_MAX) return 0;
    }
    *v = neg ? -x : x;
    return 1;
}

static int grow(void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap) return 1;
    size_t c = *cap ? *cap : 64;
    while (c < need) c *= 2;
    void *q = realloc(*p, c * size);
    if (!q) return 0;
    *p = q;
    *cap = c;
    return 1;
}

static int add_vertex(Parse *ps, const double *p)
{
    if (ps->m.nv == INT_MAX) return parse_fail(ps, "too many vertices");
    if (!grow((void **)&ps->m.xyz, &ps->vcap, 3 * ((size_t)ps->m.nv + 1), sizeof(double)))
        return parse_fail(ps, "out of memory");
    memcpy(ps->m.xyz + 3 * (size_t)ps->m.nv++, p, 3 * sizeof(double));
    return GEOM_OK;
}

static int begin_face(Parse *ps)
{
    if (ps->m.nf >= INT_MAX - 1) return parse_fail(ps, "too many faces");
    if (!grow((void **)&ps->m.fstart, &ps->fcap, (size_t)ps->m.nf + 2, sizeof(int)))
        return parse_fail(ps, "out of memory");
    if (ps->m.nf == 0) ps->m.fstart[0] = 0;
    ps->m.fstart[ps->m.nf + 1] = ps->m.fstart[ps->m.nf];
    return GEOM_OK;
}

static int add_corner(Parse *ps, int v)
{
    size_t used = (size_t)ps->m.fstart[ps->m.nf + 1];
    if (used >= INT_MAX) return parse_fail(ps, "too many face corners");
    if (!grow((void **)&ps->m.fv, &ps->ccap, used + 1, sizeof(int)))
        return parse_fail(ps, "out of memory");
    ps->m.fv[used] = v;
    ps->m.fstart[ps->m.nf + 1] = (int)used + 1;
    return GEOM_OK;
}

static int finish(Parse *ps, Mesh *out)
{
    if (ps->m.nf == 0) return parse_fail(ps, "no faces in the file");
    if (!ps->m.xyz) ps->m.xyz = malloc(sizeof(double));
    *out = ps->m;
    return GEOM_OK;
}

static void parse_init(Parse *ps, const char *name, const char *text, size_t len)
{
    memset(ps, 0, sizeof *ps);
    ps->name = name ? name : "(text)";
    ps->p = text;
    ps->end = text + len;
}

/* OFF, or its variants whose extra per-vertex values (colours, normals, texture
 * coordinates) are ignored anyway: [ST][C][N]OFF */
static int off_header(const char *tok)
{
    size_t n = strlen(tok);
    if (n < 3 || strcmp(tok + n - 3, "OFF") != 0) return 0;
    for (size_t i = 0; i + 3 < n; i++)
        if (!strchr("STCN", tok[i])) return 0;
    return 1;
}

/* Goes to the next non-blank line, which holds record i of the n vertices or faces (WHAT):
 * 0, or the code of an interrupt or of the file ending first. */
static int off_record(Parse *ps, long long i, long long n, const char *what)
{
    int rc;
    if (parse_stopped(ps, &rc)) return rc;
    do {
        if (!next_line(ps)) return parse_fail(ps, "the file ends after %lld of %lld %s", i, n, what);
    } while (blank_line(ps));
    return 0;
}

int mesh_parse_off(const char *text, size_t len, const char *name, Mesh *out)
{
    Parse ps;
    char tok[TOKEN_MAX];
    long long counts[3] = {-1, -1, 0};
    int have = 0, rc, t;
    if (!out) return geom_fail(GEOM_EINVAL, "no output mesh");
    memset(out, 0, sizeof *out);
    parse_init(&ps, name, text, len);

    /* header: OFF, then nv nf [ne] on that line or the next non-blank one */
    while (next_line(&ps) && blank_line(&ps)) {}
    if (ps.line == 0 || next_token(&ps, tok) != 1 || !off_header(tok))
        return parse_fail(&ps, "expected the header \"OFF\"");
    const char *after = ps.ls;
    if (next_token(&ps, tok) == 1 && strcmp(tok, "BINARY") == 0)
        return parse_fail(&ps, "binary OFF is not read, only text");
    ps.ls = after;    /* a count on the header line is read below */
    for (;;) {
        while (have < 3 && (t = next_token(&ps, tok)) != 0) {
            if (t < 0 || !parse_int(tok, tok + strlen(tok), &counts[have]) || counts[have] < 0)
                return parse_fail(&ps, "expected the vertex, face and edge counts, found \"%.20s\"", tok);
            have++;
        }
        if (have >= 2) break;
        if (have == 1) return parse_fail(&ps, "expected the face count after the vertex count");
        if (!next_line(&ps)) return parse_fail(&ps, "expected the vertex, face and edge counts");
    }
    if (next_token(&ps, tok)) return parse_fail(&ps, "unexpected text after the counts");
    const long long nv = counts[0], nf = counts[1];
    for (long long v = 0; v < nv; v++) {
        if ((rc = off_record(&ps, v, nv, "vertices"))) return rc;
        double p[3];
        for (int k = 0; k < 3; k++) {
            t = next_token(&ps, tok);
            if (t == 0) return parse_fail(&ps, "vertex %lld needs 3 coordinates, found %d", v, k);
            if (t < 0 || !parse_double(tok, &p[k]))
                return parse_fail(&ps, "vertex %lld: \"%.20s\" is not a finite number", v, tok);
        }
        if ((rc = add_vertex(&ps, p))) return rc;
    }
    for (long long f = 0; f < nf; f++) {
        if ((rc = off_record(&ps, f, nf, "faces"))) return rc;
        long long n;
        t = next_token(&ps, tok);
        if (t != 1 || !parse_int(tok, tok + strlen(tok), &n))
            return parse_fail(&ps, "face %lld: expected its vertex count", f);
        if (n < 3) return parse_fail(&ps, "face %lld has %lld vertices (3 or more needed)", f, n);
        if ((rc = begin_face(&ps))) return rc;
        for (long long i = 0; i < n; i++) {
            long long v;
            t = next_token(&ps, tok);
            if (t == 0) return parse_fail(&ps, "face %lld lists %lld of its %lld vertices", f, i, n);
            if (t < 0 || !parse_int(tok, tok + strlen(tok), &v))
                return parse_fail(&ps, "face %lld: \"%.20s\" is not a vertex index", f, tok);
            if (v < 0 || v >= nv)
                return parse_fail(&ps, "face %lld: vertex index %lld out of range 0..%lld", f, v, nv - 1);
            if ((rc = add_corner(&ps, (int)v))) return rc;
        }
        ps.m.nf++;
    }
    while (next_line(&ps))
        if (!blank_line(&ps)) return parse_fail(&ps, "unexpected text after the last face");
    return finish(&ps, out);
}

static int cmp_ll(const void *a, const void *b)
{
    long long x = *(const long long *)a, y = *(const long long *)b;
    return (x > y) - (x < y);
}

/* The groups of an OBJ file as parsing finds them. */
typedef struct Groups {
    char **names;
    int n, cap;
    int cur;              /* the group faces go to now; -1: the unnamed one; -2: the one
                             named by the last g line, made when a face goes to it */
    const char *pend_s, *pend_e;
    int unnamed;          /* its index once a face went to it, else -1 */
    int seen;             /* a g line was read */
    int *fgroup;          /* per face */
    size_t fcap;
} Groups;

static void groups_free(Groups *g)
{
    for (int i = 0; i < g->n; i++) free(g->names[i]);
    free(g->names);
    free(g->fgroup);
    memset(g, 0, sizeof *g);
}

static int group_add(Groups *g, const char *name, size_t len)
{
    for (int i = 0; i < g->n; i++)
        if (g->names[i] && strlen(g->names[i]) == len && memcmp(g->names[i], name, len) == 0) return i;
    if (g->n == g->cap) {
        int cap = g->cap ? 2 * g->cap : 8;
        char **nn = realloc(g->names, sizeof(char *) * (size_t)cap);
        if (!nn) return -1;
        g->names = nn;
        g->cap = cap;
    }
    char *c = malloc(len + 1);
    if (!c) return -1;
    memcpy(c, name, len);
    c[len] = 0;
    g->names[g->n] = c;
    return g->n++;
}

static int parse_obj(const char *text, size_t len, const char *name, const char *dflt,
                     Mesh *out, char ***part_names, int *nparts)
{
    Parse ps;
    char tok[TOKEN_MAX];
    int rc, t;
    Groups gr;
    memset(&gr, 0, sizeof gr);
    gr.cur = gr.unnamed = -1;
    if (part_names) *part_names = NULL, *nparts = 0;
    if (!out) return geom_fail(GEOM_EINVAL, "no output mesh");
    memset(out, 0, sizeof *out);
    parse_init(&ps, name, text, len);
#define OBJ_FAIL(...) do { groups_free(&gr); return parse_fail(&ps, __VA_ARGS__); } while (0)
#define OBJ_RC(call) do { if ((rc = (call))) { groups_free(&gr); return rc; } } while (0)
    while (next_line(&ps)) {
        if (parse_stopped(&ps, &rc)) { groups_free(&gr); return rc; }
        const char *line = ps.ls;
        t = next_token(&ps, tok);
        if (t == 0) continue;
        if (t < 0) continue;                  /* an unknown long keyword: skipped */
        if (strcmp(tok, "v") == 0) {
            double p[3];
            for (int k = 0; k < 3; k++) {
                t = next_token(&ps, tok);
                if (t == 0) OBJ_FAIL("v needs 3 coordinates, found %d", k);
                if (t < 0 || !parse_double(tok, &p[k]))
                    OBJ_FAIL("v: \"%.20s\" is not a finite number", tok);
            }
            OBJ_RC(add_vertex(&ps, p));
        } else if (strcmp(tok, "f") == 0) {
            OBJ_RC(begin_face(&ps));
            int n = 0;
            while ((t = next_token(&ps, tok)) != 0) {
                long long v;
                const char *slash = t > 0 ? strchr(tok, '/') : NULL;
                if (t < 0 || !parse_int(tok, slash ? slash : tok + strlen(tok), &v))
                    OBJ_FAIL("f: \"%.20s\" is not a vertex reference", tok);
                for (const char *c = slash; c && *c; c++)
                    if (!(*c == '/' || *c == '-' || (*c >= '0' && *c <= '9')))
                        OBJ_FAIL("f: \"%.20s\" is not a vertex reference", tok);
                if (v == 0) OBJ_FAIL("f: vertex index 0 (indices start at 1)");
                long long idx = v > 0 ? v - 1 : ps.m.nv + v;
                if (idx < 0 || idx >= ps.m.nv)
                    OBJ_FAIL("f: vertex %lld does not exist (%d defined so far)", v, ps.m.nv);
                OBJ_RC(add_corner(&ps, (int)idx));
                n++;
            }
            if (n < 3) OBJ_FAIL("f has %d vertices (3 or more needed)", n);
            if (part_names) {
                if (gr.cur == -2 && (gr.cur = group_add(&gr, gr.pend_s, (size_t)(gr.pend_e - gr.pend_s))) < 0)
                    OBJ_FAIL("out of memory");
                if (gr.cur < 0) {
                    if (gr.unnamed < 0 && (gr.unnamed = group_add(&gr, dflt, strlen(dflt))) < 0)
                        OBJ_FAIL("out of memory");
                    gr.cur = gr.unnamed;
                }
                if ((size_t)ps.m.nf >= gr.fcap) {
                    size_t cap = gr.fcap ? 2 * gr.fcap : 1024;
                    int *ng = realloc(gr.fgroup, sizeof(int) * cap);
                    if (!ng) OBJ_FAIL("out of memory");
                    gr.fgroup = ng;
                    gr.fcap = cap;
                }
                gr.fgroup[ps.m.nf] = gr.cur;
            }
            ps.m.nf++;
        } else if (strcmp(tok, "g") == 0 && part_names) {
            /* the group's name is the rest of the line, spaces inside kept; "g" alone is
             * the unnamed group */
            const char *s0 = ps.ls, *e0 = ps.le;
            (void)line;
            while (s0 < e0 && (*s0 == ' ' || *s0 == '\t')) s0++;
            while (e0 > s0 && (e0[-1] == ' ' || e0[-1] == '\t' || e0[-1] == '\r')) e0--;
            if (memchr(s0, 0, (size_t)(e0 - s0))) OBJ_FAIL("g: the group name holds a NUL byte");
            gr.seen = 1;
            if (e0 == s0) gr.cur = -1;
            else gr.cur = -2, gr.pend_s = s0, gr.pend_e = e0;
        }
        /* vt, vn, vp, o, s, usemtl, mtllib, l and the rest carry nothing a Mesh holds */
    }
    if ((rc = finish(&ps, out))) { groups_free(&gr); return rc; }
    if (!part_names || !gr.seen) { groups_free(&gr); return GEOM_OK; }
    /* each vertex goes to the group of most of the faces around it (ties to the earlier
     * group); one no face uses, to the first group */
    Mesh *m = out;
    int nc = m->fstart[m->nf];
    long long *key = malloc(sizeof(long long) * ((size_t)nc + 1));
    m->vpart = malloc(sizeof(int) * ((size_t)m->nv + 1));
    if (!key || !m->vpart) {
        free(key);
        mesh_free(m);
        groups_free(&gr);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int f = 0; f < m->nf; f++)
        for (int i = m->fstart[f]; i < m->fstart[f + 1]; i++)
            key[i] = (long long)m->fv[i] * (gr.n + 1) + gr.fgroup[f];
    qsort(key, (size_t)nc, sizeof *key, cmp_ll);
    for (int v = 0; v < m->nv; v++) m->vpart[v] = -1;
    int *best = calloc((size_t)m->nv + 1, sizeof(int));
    if (!best) {
        free(key);
        mesh_free(m);
        groups_free(&gr);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    for (int i = 0; i < nc;) {
        int j = i;
        while (j < nc && key[j] == key[i]) j++;
        int v = (int)(key[i] / (gr.n + 1)), g = (int)(key[i] % (gr.n + 1));
        if (j - i > best[v]) best[v] = j - i, m->vpart[v] = g;   /* groups ascend: ties keep the earlier */
        i = j;
    }
    for (int v = 0; v < m->nv; v++) if (m->vpart[v] < 0) m->vpart[v] = 0;
    free(best);
    free(key);
    *part_names = gr.names;
    *nparts = gr.n;
    free(gr.fgroup);
    return GEOM_OK;
#undef OBJ_FAIL
#undef OBJ_RC
}

int mesh_parse_obj(const char *text, size_t len, const char *name, Mesh *out)
{
    return parse_obj(text, len, name, NULL, out, NULL, NULL);
}

int mesh_parse_obj_parts(const char *text, size_t len, const char *name, const char *dflt,
                         Mesh *out, char ***part_names, int *nparts)
{
    if (!part_names || !nparts || !dflt) return geom_fail(GEOM_EINVAL, "no part outputs");
    return parse_obj(text, len, name, dflt, out, part_names, nparts);
}

void mesh_free_part_names(char **names, int n)
{
    for (int i = 0; names && i < n; i++) free(names[i]);
    free(names);
}

/* The whole file in memory, NUL-ended. */
static char *slurp(const char *path, size_t *len, int *rc)
{
    if (!path) { *rc = geom_fail(GEOM_EINVAL, "no path"); return NULL; }
    FILE *f = fopen(path, "rb");
    if (!f) { *rc = geom_fail(GEOM_EIO, "cannot open \"%s\": %s", path, strerror(errno)); return NULL; }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        if (interrupt_pending()) { free(buf); fclose(f); *rc = geom_fail(GEOM_EINTR, "interrupted"); return NULL; }
        if (n + 1 >= cap) {
            char *b = realloc(buf, cap * 2);
            if (!b) { free(buf); buf = NULL; break; }
            buf = b;
            cap *= 2;
        }
        size_t k = fread(buf + n, 1, cap - n - 1, f);
        n += k;
        if (k == 0) break;
    }
    if (!buf) { fclose(f); *rc = geom_fail(GEOM_ENOMEM, "out of memory reading \"%s\"", path); return NULL; }
    if (ferror(f)) {
        *rc = geom_fail(GEOM_EIO, "cannot read \"%s\": %s", path, strerror(errno));
        fclose(f); free(buf);
        return NULL;
    }
    fclose(f);
    buf[n] = 0;
    *len = n;
    return buf;
}

/* Reads PATH whole and parses it as OFF (format 0), OBJ (1) or OBJ with parts (2, as
 * mesh_parse_obj_parts). */
static int read_mesh_file(const char *path, int format, const char *dflt, Mesh *out, char ***part_names, int *nparts)
{
    size_t len;
    int rc;
    if (out) memset(out, 0, sizeof *out);
    char *text = slurp(path, &len, &rc);
    if (!text) return rc;
    if (format == 0) rc = mesh_parse_off(text, len, path, out);
    else if (format == 2) rc = mesh_parse_obj_parts(text, len, path, dflt, out, part_names, nparts);
    else rc = mesh_parse_obj(text, len, path, out);
    free(text);
    return rc;
}

int mesh_read_off(const char *path, Mesh *out)
{
    return read_mesh_file(path, 0, NULL, out, NULL, NULL);
}

int mesh_read_obj_parts(const char *path, const char *dflt, Mesh *out, char ***part_names, int *nparts)
{
    return read_mesh_file(path, 2, dflt, out, part_names, nparts);
}

int mesh_read_obj(const char *path, Mesh *out)
{
    return read_mesh_file(path, 1, NULL, out, NULL, NULL);
}
