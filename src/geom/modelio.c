/* modelio.c — writing and reading the saved-model format (modelio.h). The reader parses the
 * text into a small tree of lists and atoms first, then takes the model from it key by key,
 * so that every complaint can name the line of what it is about. */
#include "geom/modelio.h"
#include "geom/filereplace.h"
#include "geom/pose.h"
#include "geom/topology.h"
#include "base/numfmt.h"

#include <ctype.h>
#include <stddef.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static const char *const role_names[] = { "PLATE", "CONTROL", "CONNECTION", "JOINT" };

void model_file_free(ModelFile *f)
{
    if (!f) return;
    for (int j = 0; f->muscles && j < f->m.njoints; j++) free(f->muscles[j]);
    free(f->muscles);
    free(f->name);
    model_free(&f->m);
    memset(f, 0, sizeof *f);
}

/* ----- writing ------------------------------------------------------------------------------ */

typedef struct Buf { char *p; size_t n, cap; int failed; } Buf;

static void put(Buf *b, const char *s, size_t n)
{
    if (b->failed) return;
    if (b->n + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->n + n + 1) cap *= 2;
        char *p = realloc(b->p, cap);
        if (!p) { b->failed = 1; return; }
        b->p = p, b->cap = cap;
    }
    memcpy(b->p + b->n, s, n);
    b->n += n;
    b->p[b->n] = 0;
}

static void puts_(Buf *b, const char *s) { put(b, s, strlen(s)); }

static void put_int(Buf *b, const char *before, long long v)
{
    char t[32];
    puts_(b, before);
    put(b, t, (size_t)snprintf(t, sizeof t, "%lld", v));
}

static void put_double(Buf *b, double d)
{
    char t[NUMFMT_BUFSIZE];
    put(b, t, numfmt_lisp(d, t));
}

static void put_point(Buf *b, const double p[3])
{
    puts_(b, "(");
    for (int i = 0; i < 3; i++) {
        if (i) puts_(b, " ");
        put_double(b, p[i]);
    }
    puts_(b, ")");
}

static void put_string(Buf *b, const char *s)
{
    puts_(b, "\"");
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') put(b, "\\", 1);
        put(b, s, 1);
    }
    puts_(b, "\"");
}

/* KEY and its list of ("name" value) entries from a table of n structs of `stride` bytes,
 * each with a char * at name_at and an int at value_at (the parts, the named faces). */
static void put_entries(Buf *b, const char *key, const void *table, int n, size_t stride,
                        size_t name_at, size_t value_at)
{
    puts_(b, key);
    for (int i = 0; i < n; i++) {
        const char *e = (const char *)table + stride * (size_t)i;
        int value;
        char *name;
        memcpy(&name, e + name_at, sizeof name);
        memcpy(&value, e + value_at, sizeof value);
        puts_(b, i ? " (" : "(");
        put_string(b, name);
        put_int(b, " ", value);
        puts_(b, ")");
    }
}

int model_format(const Model *m, const char *name, const char *const *muscles, char **text, size_t *len)
{
    Buf b = {0};
    const Mesh *me = &m->mesh;
    puts_(&b, "(:dessin-model 1\n :name ");
    put_string(&b, name ? name : "");
    puts_(&b, "\n :rest (");
    for (int v = 0; v < me->nv; v++) { if (v) puts_(&b, " "); put_point(&b, m->rest + 3 * v); }
    puts_(&b, ")\n :posed (");
    for (int v = 0; v < me->nv; v++) { if (v) puts_(&b, " "); put_point(&b, me->xyz + 3 * v); }
    puts_(&b, ")\n :faces (");
    for (int f = 0; f < me->nf; f++) {
        puts_(&b, f ? " (" : "(");
        for (int k = 0; k < MESH_DEGREE(me, f); k++) put_int(&b, k ? " " : "", MESH_FACE(me, f)[k]);
        puts_(&b, ")");
    }
    puts_(&b, ")\n :vertex-parts (");
    for (int v = 0; v < me->nv; v++) put_int(&b, v ? " " : "", me->vpart ? me->vpart[v] : 0);
    put_entries(&b, ")\n :parts (", m->parts, m->nparts, sizeof(Part), offsetof(Part, name), offsetof(Part, joint));
    puts_(&b, ")\n :rings (");
    for (int i = 0; i < m->nrings; i++) {
        const Ring *r = &m->rings[i];
        puts_(&b, i ? " (:" : "(:");
        puts_(&b, role_names[r->role]);
        put_int(&b, " ", r->owner);
        put_int(&b, " ", r->seq);
        puts_(&b, " (");
        for (int k = 0; k < r->n; k++) put_int(&b, k ? " " : "", r->v[k]);
        puts_(&b, "))");
    }
    put_entries(&b, ")\n :named (", m->named, m->nnamed, sizeof(NamedFace), offsetof(NamedFace, name),
                offsetof(NamedFace, face));
    puts_(&b, ")\n :joints (");
    for (int j = 0; j < m->njoints; j++) {
        const Joint *J = &m->joints[j];
        puts_(&b, j ? "\n  (" : "(");
        put_string(&b, J->name);
        put_int(&b, " ", J->ring);
        put_int(&b, " ", J->parent_part);
        put_int(&b, " ", J->child_part);
        put_int(&b, " ", J->parent_ring);
        put_int(&b, " ", J->child_ring);
        puts_(&b, " ");
        put_point(&b, J->pivot);
        puts_(&b, " ");
        put_double(&b, J->coefficient);
        put_int(&b, " ", J->axes);
        puts_(&b, " (");
        for (int a = 0; a < 3; a++) {
            puts_(&b, a ? " (" : "(");
            put_double(&b, J->limits[a][0]);
            puts_(&b, " ");
            put_double(&b, J->limits[a][1]);
            puts_(&b, ")");
        }
        puts_(&b, ") ");
        put_point(&b, J->angle);
        put_int(&b, " ", J->volume_level);
        put_int(&b, " ", J->level_given);
        puts_(&b, " ");
        puts_(&b, muscles && muscles[j] ? muscles[j] : "nil");
        if (J->shift[0] != 0 || J->shift[1] != 0 || J->shift[2] != 0 || J->muscle_scale != 1) {
            puts_(&b, " ");
            put_point(&b, J->shift);
        }
        if (J->muscle_scale != 1) {
            puts_(&b, " ");
            put_double(&b, J->muscle_scale);
        }
        puts_(&b, ")");
    }
    puts_(&b, "))\n");
    if (b.failed) { free(b.p); return geom_fail(GEOM_ENOMEM, "out of memory"); }
    *text = b.p;
    *len = b.n;
    return GEOM_OK;
}

int model_save(const char *path, const Model *m, const char *name, const char *const *muscles)
{
    char *text;
    size_t len;
    int rc = model_format(m, name, muscles, &text, &len);
    if (rc) return rc;
    AtomicFile af;
    rc = atomic_open(&af, path);
    if (rc == 0) {
        rc = atomic_write(&af, text, len);
        if (rc) atomic_abort(&af);
        else rc = atomic_commit(&af);
    }
    free(text);
    return rc;
}

/* ----- reading: the text as a tree ------------------------------------------------------------ */

enum { N_LIST, N_INT, N_REAL, N_STRING, N_KEYWORD, N_SYMBOL };

typedef struct Node {
    int kind, line;
    int first, next;         /* N_LIST: its first item; every node: the item after it (-1 none) */
    int n;                   /* N_LIST: its length */
    int big;                 /* N_INT: beyond long long */
    long long i;             /* N_INT */
    double d;                /* N_INT, N_REAL */
    size_t s, slen;          /* N_STRING, N_KEYWORD (name upcased), N_SYMBOL: text in the arena */
} Node;

typedef struct Parse {
    const char *t;
    size_t len, at;
    int line;
    const char *file;
    Node *node;
    int nn, cap;
    Buf str;                 /* the strings' and names' texts, each NUL-ended */
    int rc;                  /* the first failure, sticky */
} Parse;

enum { MAX_DEPTH = 32, MAX_LIST = 1 << 28 };

/* The first complaint stays; every later call only returns it. */
static int bad(Parse *P, int line, const char *what)
{
    if (!P->rc) P->rc = geom_fail(GEOM_EFORMAT, "%s: line %d: not a saved model (%s)", P->file, line, what);
    return P->rc;
}

static int nomem(Parse *P)
{
    if (!P->rc) P->rc = geom_fail(GEOM_ENOMEM, "out of memory reading %s", P->file);
    return P->rc;
}

static int new_node(Parse *P, int kind)
{
    if (P->nn == P->cap) {
        int cap = P->cap ? 2 * P->cap : 1024;
        Node *n = cap > P->cap ? realloc(P->node, sizeof(Node) * (size_t)cap) : NULL;
        if (!n) return nomem(P), -1;
        P->node = n, P->cap = cap;
    }
    Node *n = &P->node[P->nn];
    memset(n, 0, sizeof *n);
    n->kind = kind, n->line = P->line, n->first = n->next = -1;
    return P->nn++;
}

static const char *text_of(const Parse *P, int k) { return P->str.p + P->node[k].s; }

static int is_delimiter(char c)
{
    return isspace((unsigned char)c) || c == '(' || c == ')' || c == '"' || c == ';' || c == '\'' || c == '`' || c == ',';
}

/* Skips white space and ; comments, counting lines. */
static void skip_blank(Parse *P)
{
    while (P->at < P->len) {
        char c = P->t[P->at];
        if (c == '\n') P->line++, P->at++;
        else if (isspace((unsigned char)c)) P->at++;
        else if (c == ';') while (P->at < P->len && P->t[P->at] != '\n') P->at++;
        else break;
    }
}

/* A number as the Lisp reader reads one (an integer, or a float with . or an exponent marker
 * e d f s l); 0 when the token is no number. */
static int read_number(const char *tok, size_t n, Node *out)
{
    size_t k = 0, digits = 0, frac = 0;
    int dot = 0, expo = 0;
    if (k < n && (tok[k] == '+' || tok[k] == '-')) k++;
    for (; k < n && isdigit((unsigned char)tok[k]); k++) digits++;
    if (k < n && tok[k] == '.') {
        dot = 1, k++;
        for (; k < n && isdigit((unsigned char)tok[k]); k++) frac++;
    }
    if (digits + frac == 0) return 0;
    char buf[128];
    if (n >= sizeof buf) return 0;
    memcpy(buf, tok, n);
    buf[n] = 0;
    if (k < n && strchr("eEdDfFsSlL", tok[k])) {
        buf[k] = 'e', k++, expo = 1;
        if (k < n && (tok[k] == '+' || tok[k] == '-')) k++;
        size_t ed = 0;
        for (; k < n && isdigit((unsigned char)tok[k]); k++) ed++;
        if (!ed) return 0;
    }
    if (k != n) return 0;
    out->d = strtod(buf, NULL);
    if (!expo && (!dot || frac == 0) && digits) {   /* "12" and "12." are integers */
        if (dot) buf[n - 1] = 0;
        errno = 0;
        out->i = strtoll(buf, NULL, 10);
        out->big = errno == ERANGE;
        out->kind = N_INT;
    } else
        out->kind = N_REAL;
    return 1;
}

/* One form at P->at; its node index, -1 on failure or at the end of the text (*end set). */
static int read_form(Parse *P, int depth, int *end)
{
    *end = 0;
    skip_blank(P);
    if (P->rc) return -1;
    if (P->at >= P->len) { *end = 1; return -1; }
    char c = P->t[P->at];
    if (c == ')') { bad(P, P->line, "a ) with no ( before it"); return -1; }
    if (c == '(') {
        if (depth >= MAX_DEPTH) { bad(P, P->line, "lists nested too deep"); return -1; }
        int k = new_node(P, N_LIST), last = -1;
        if (k < 0) return -1;
        int line = P->line;
        P->at++;
        for (;;) {
            skip_blank(P);
            if (P->at >= P->len) { bad(P, line, "the text ends inside a list begun here"); return -1; }
            if (P->t[P->at] == ')') { P->at++; return k; }
            int e, item = read_form(P, depth + 1, &e);
            if (item < 0) return -1;
            if (P->node[k].n >= MAX_LIST) { bad(P, line, "a list too long"); return -1; }
            if (last < 0) P->node[k].first = item;
            else P->node[last].next = item;
            last = item;
            P->node[k].n++;
        }
    }
    if (c == '"') {
        int k = new_node(P, N_STRING), line = P->line;
        if (k < 0) return -1;
        P->node[k].s = P->str.n;
        for (P->at++;; P->at++) {
            if (P->at >= P->len) { bad(P, line, "the text ends inside a string begun here"); return -1; }
            char ch = P->t[P->at];
            if (ch == '"') break;
            if (ch == '\\') {
                if (++P->at >= P->len) { bad(P, line, "the text ends inside a string begun here"); return -1; }
                ch = P->t[P->at];
            }
            if (ch == '\n') P->line++;
            if (ch == 0) { bad(P, P->line, "a NUL character in a string"); return -1; }
            put(&P->str, &ch, 1);
        }
        P->at++;
        P->node[k].slen = P->str.n - P->node[k].s;
        put(&P->str, "", 1);
        if (P->str.failed) { nomem(P); return -1; }
        return k;
    }
    if (c == '\'' || c == '`' || c == ',' || c == '#') { bad(P, P->line, "a reader macro"); return -1; }
    /* a token: a number, a keyword or a symbol; |...| and \ escape as the Lisp reader's do */
    size_t start = P->at;
    int bars = 0, escaped = 0;
    while (P->at < P->len) {
        char ch = P->t[P->at];
        if (ch == '\n') P->line += bars;   /* a line break inside |...| */
        if (bars) { if (ch == '|') bars = 0; P->at++; continue; }
        if (ch == '|') { bars = 1, escaped = 1; P->at++; continue; }
        if (ch == '\\') { escaped = 1; P->at += 2; continue; }
        if (is_delimiter(ch)) break;
        P->at++;
    }
    if (P->at > P->len || bars) { bad(P, P->line, "the text ends inside a name"); return -1; }
    const char *tok = P->t + start;
    size_t n = P->at - start;
    if (memchr(tok, 0, n)) { bad(P, P->line, "a NUL character"); return -1; }
    int k = new_node(P, N_SYMBOL);
    if (k < 0) return -1;
    Node *nd = &P->node[k];
    if (!escaped && read_number(tok, n, nd)) return k;
    nd->s = P->str.n;
    if (!escaped && n > 1 && tok[0] == ':') {
        nd->kind = N_KEYWORD;
        for (size_t i = 1; i < n; i++) { char u = (char)toupper((unsigned char)tok[i]); put(&P->str, &u, 1); }
    } else
        put(&P->str, tok, n);   /* a symbol's text as written, for the binding to read */
    P->node[k].slen = P->str.n - P->node[k].s;
    put(&P->str, "", 1);
    if (P->str.failed) { nomem(P); return -1; }
    return k;
}

/* ----- reading: the model from the tree ------------------------------------------------------- */

static int is_nil(const Parse *P, int k)
{
    return P->node[k].kind == N_SYMBOL && strcasecmp(text_of(P, k), "nil") == 0;
}

/* The length of list k (NIL is the empty list); -1 after a complaint. */
static int list_len(Parse *P, int k, const char *what)
{
    if (P->rc) return -1;
    if (k >= 0 && is_nil(P, k)) return 0;
    if (k < 0 || P->node[k].kind != N_LIST) return bad(P, k < 0 ? 1 : P->node[k].line, what), -1;
    return P->node[k].n;
}

static int first(const Parse *P, int k) { return k >= 0 && P->node[k].kind == N_LIST ? P->node[k].first : -1; }
static int next(const Parse *P, int k) { return k >= 0 ? P->node[k].next : -1; }

static int get_int(Parse *P, int k, const char *what, int lo, int hi)
{
    if (P->rc) return 0;
    const Node *n = &P->node[k];
    if (n->kind != N_INT || n->big || n->i < lo || n->i > hi) return bad(P, n->line, what), 0;
    return (int)n->i;
}

static double get_real(Parse *P, int k, const char *what)
{
    if (P->rc) return 0;
    const Node *n = &P->node[k];
    if ((n->kind != N_INT && n->kind != N_REAL) || !isfinite(n->d)) return bad(P, n->line, what), 0;
    return n->d;
}

static void get_point(Parse *P, int k, const char *what, double p[3])
{
    if (list_len(P, k, what) != 3) { if (!P->rc) bad(P, P->node[k].line, what); return; }
    int e = first(P, k);
    for (int i = 0; i < 3; i++, e = next(P, e)) p[i] = get_real(P, e, what);
}

static char *get_string(Parse *P, int k, const char *what)
{
    if (P->rc) return NULL;
    if (P->node[k].kind != N_STRING) return bad(P, P->node[k].line, what), NULL;
    char *s = strdup(text_of(P, k));
    if (!s) nomem(P);
    return s;
}

/* The value after the keyword `key` in the form's property list (after its first two items). */
static int plist_get(Parse *P, int form, const char *key)
{
    if (P->rc) return -1;
    for (int p = next(P, next(P, first(P, form))); p >= 0 && next(P, p) >= 0; p = next(P, next(P, p)))
        if (P->node[p].kind == N_KEYWORD && strcmp(text_of(P, p), key) == 0) return next(P, p);
    bad(P, P->node[form].line, key);
    return -1;
}

/* The items of list k into items[0 .. want-1], when it has exactly `want`. */
static int items(Parse *P, int k, const char *what, int want, int *item)
{
    if (list_len(P, k, what) != want) return P->rc ? P->rc : bad(P, P->node[k].line, what);
    int e = first(P, k);
    for (int i = 0; i < want; i++, e = next(P, e)) item[i] = e;
    return GEOM_OK;
}

static void build(Parse *P, int form, ModelFile *out)
{
    Model *m = &out->m;
    int rest = plist_get(P, form, "REST"), posed = plist_get(P, form, "POSED");
    int faces = plist_get(P, form, "FACES"), vparts = plist_get(P, form, "VERTEX-PARTS");
    int parts = plist_get(P, form, "PARTS"), rings = plist_get(P, form, "RINGS");
    int named = plist_get(P, form, "NAMED"), joints = plist_get(P, form, "JOINTS");
    if (P->rc) return;
    int nv = list_len(P, rest, "REST");
    if (P->rc) return;
    int np_ = list_len(P, posed, "POSED"), nvp = list_len(P, vparts, "VERTEX-PARTS");
    if (P->rc) return;
    if (np_ != nv || nvp != nv) { bad(P, P->node[posed].line, "vertex counts"); return; }
    int nf = list_len(P, faces, "FACES"), np = list_len(P, parts, "PARTS");
    int nr = list_len(P, rings, "RINGS"), nn = list_len(P, named, "NAMED");
    int nj = list_len(P, joints, "JOINTS");
    if (P->rc) return;
    size_t corners = 0;
    for (int f = first(P, faces); f >= 0 && !P->rc; f = next(P, f)) corners += (size_t)list_len(P, f, "FACES");
    if (P->rc) return;
    if (corners > INT_MAX) { bad(P, P->node[faces].line, "FACES"); return; }
    int rc = model_alloc(m, nv, nf, (int)corners);
    m->parts = calloc((size_t)(np ? np : 1), sizeof(Part));
    m->rings = calloc((size_t)(nr ? nr : 1), sizeof(Ring));
    m->named = calloc((size_t)(nn ? nn : 1), sizeof(NamedFace));
    m->joints = calloc((size_t)(nj ? nj : 1), sizeof(Joint));
    out->muscles = calloc((size_t)(nj ? nj : 1), sizeof(char *));
    if (rc || !m->parts || !m->rings || !m->named || !m->joints || !out->muscles) { nomem(P); return; }
    m->nparts = np, m->nrings = nr, m->nnamed = nn, m->njoints = nj;
    int i = 0;
    for (int p = first(P, rest); p >= 0; p = next(P, p), i++) get_point(P, p, "REST", m->rest + 3 * i);
    i = 0;
    for (int p = first(P, posed); p >= 0; p = next(P, p), i++) get_point(P, p, "POSED", m->mesh.xyz + 3 * i);
    i = 0;
    for (int p = first(P, vparts); p >= 0; p = next(P, p), i++)
        m->mesh.vpart[i] = get_int(P, p, "VERTEX-PARTS", -nj, np - 1);   /* -1 - j: joint j's ring */
    int c = 0;
    i = 0;
    for (int f = first(P, faces); f >= 0; f = next(P, f), i++) {
        m->mesh.fstart[i] = c;
        for (int k = first(P, f); k >= 0; k = next(P, k)) m->mesh.fv[c++] = get_int(P, k, "FACES", 0, nv - 1);
    }
    m->mesh.fstart[nf] = c;
    i = 0;
    for (int p = first(P, parts); p >= 0 && !P->rc; p = next(P, p), i++) {
        int e[2];
        if (items(P, p, "PARTS", 2, e)) return;
        m->parts[i].name = get_string(P, e[0], "PARTS");
        m->parts[i].joint = get_int(P, e[1], "PARTS", -1, nj - 1);
    }
    i = 0;
    for (int p = first(P, rings); p >= 0 && !P->rc; p = next(P, p), i++) {
        int e[4], role = -1;
        if (items(P, p, "RINGS", 4, e)) return;
        for (int k = 0; k < 4; k++)
            if (P->node[e[0]].kind == N_KEYWORD && strcmp(text_of(P, e[0]), role_names[k]) == 0) role = k;
        if (role < 0) { bad(P, P->node[e[0]].line, "ring role"); return; }
        Ring *r = &m->rings[i];
        r->role = role;
        r->owner = get_int(P, e[1], "RINGS", -1, 1 << 28);
        r->seq = get_int(P, e[2], "RINGS", -1, 1 << 28);
        int n = list_len(P, e[3], "RINGS");
        if (P->rc) return;
        r->n = n;
        if (!(r->v = malloc(sizeof(int) * (size_t)(n ? n : 1)))) { nomem(P); return; }
        int k = 0;
        for (int q = first(P, e[3]); q >= 0; q = next(P, q)) r->v[k++] = get_int(P, q, "RINGS", 0, nv - 1);
    }
    i = 0;
    for (int p = first(P, named); p >= 0 && !P->rc; p = next(P, p), i++) {
        int e[2];
        if (items(P, p, "NAMED", 2, e)) return;
        m->named[i].name = get_string(P, e[0], "NAMED");
        m->named[i].face = get_int(P, e[1], "NAMED", 0, nf - 1);
    }
    i = 0;
    for (int p = first(P, joints); p >= 0 && !P->rc; p = next(P, p), i++) {
        int f[16];
        int nf = list_len(P, p, "JOINTS");
        if (items(P, p, "JOINTS", nf >= 14 && nf <= 16 ? nf : 14, f)) return;
        Joint *J = &m->joints[i];
        J->name = get_string(P, f[0], "joint name");
        J->ring = get_int(P, f[1], "joint ring", -1, nr - 1);
        J->parent_part = get_int(P, f[2], "joint parent", -1, np - 1);
        J->child_part = get_int(P, f[3], "joint child", -1, np - 1);
        J->parent_ring = get_int(P, f[4], "joint parent ring", -1, nr - 1);
        J->child_ring = get_int(P, f[5], "joint child ring", -1, nr - 1);
        get_point(P, f[6], "joint pivot", J->pivot);
        J->coefficient = get_real(P, f[7], "joint coefficient");
        J->axes = get_int(P, f[8], "joint axes", 0, 7);
        int lim[3];
        if (items(P, f[9], "joint limits", 3, lim)) return;
        for (int a = 0; a < 3; a++) {
            int pair[2];
            if (items(P, lim[a], "joint limits", 2, pair)) return;
            J->limits[a][0] = get_real(P, pair[0], "joint limits");
            J->limits[a][1] = get_real(P, pair[1], "joint limits");
        }
        get_point(P, f[10], "joint angles", J->angle);
        if (nf >= 15) get_point(P, f[14], "joint pivot shift", J->shift);
        J->muscle_scale = nf == 16 ? get_real(P, f[15], "joint muscle scale") : 1;
        if (!P->rc && !(J->muscle_scale > 0)) { bad(P, P->node[f[15]].line, "joint muscle scale"); return; }
        J->volume_level = get_int(P, f[11], "joint volume level", 0, POSE_MAX_VOLUME_LEVEL);
        J->level_given = get_int(P, f[12], "joint volume level", 0, 1);
        if (P->rc) return;
        if (!is_nil(P, f[13]) && !(P->node[f[13]].kind == N_LIST && P->node[f[13]].n == 0)) {
            int kw = P->node[f[13]].kind == N_KEYWORD;
            if (P->node[f[13]].kind != N_SYMBOL && !kw) { bad(P, P->node[f[13]].line, "joint muscle"); return; }
            size_t n = strlen(text_of(P, f[13])) + 2;
            if (!(out->muscles[i] = malloc(n))) { nomem(P); return; }
            snprintf(out->muscles[i], n, "%s%s", kw ? ":" : "", text_of(P, f[13]));
        }
    }
    if (P->rc) return;
    /* the mesh must be a closed oriented manifold, as every solid is */
    MeshCheck chk;
    if (mesh_check(&m->mesh, &chk) || !mesh_check_ok(&chk)) bad(P, P->node[faces].line, "the polyhedron is not closed and oriented");
}

int model_parse(const char *text, size_t len, const char *file_name, ModelFile *out)
{
    memset(out, 0, sizeof *out);
    Parse P = { text, len, 0, 1, file_name ? file_name : "model", NULL, 0, 0, {0}, GEOM_OK };
    int end, form = read_form(&P, 0, &end);
    if (!P.rc && end) bad(&P, P.line, "the text is empty");
    if (!P.rc) {
        int head = first(&P, form);
        if (P.node[form].kind != N_LIST || head < 0 || P.node[head].kind != N_KEYWORD
            || strcmp(text_of(&P, head), "DESSIN-MODEL") != 0 || next(&P, head) < 0
            || P.node[next(&P, head)].kind != N_INT || P.node[next(&P, head)].i != 1 || P.node[next(&P, head)].big)
            bad(&P, P.node[form].line, "no (:dessin-model 1 ...) form");
    }
    int name = plist_get(&P, form, "NAME");
    if (!P.rc && P.node[name].kind != N_STRING) bad(&P, P.node[name].line, "NAME");
    if (!P.rc && !(out->name = strdup(text_of(&P, name)))) nomem(&P);
    if (!P.rc) build(&P, form, out);
    free(P.node);
    free(P.str.p);
    if (P.rc) model_file_free(out);
    return P.rc;
}

int model_load(const char *path, ModelFile *out)
{
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "rb");
    if (!f) return geom_fail(GEOM_EIO, "cannot open %s", path);
    Buf b = {0};
    char chunk[65536];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) put(&b, chunk, n);
    int err = ferror(f);
    fclose(f);
    if (err) { free(b.p); return geom_fail(GEOM_EIO, "cannot read %s", path); }
    if (b.failed) { free(b.p); return geom_fail(GEOM_ENOMEM, "out of memory reading %s", path); }
    int rc = model_parse(b.p ? b.p : "", b.n, path, out);
    free(b.p);
    return rc;
}
