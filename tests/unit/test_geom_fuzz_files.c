/* The OFF and OBJ parsers under bad input: random text, valid files mutated token by token
 * (negative and huge counts, indices out of range, NaN and infinity, truncation) and every
 * prefix of a valid file. Each parse is a mesh whose every index is in range or a format
 * error naming a line of the text. */
#include "check.h"
#include "geom/meshio.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long rng_state;
static void rng_seed(unsigned long long s) { rng_state = s * 6364136223846793005ULL + 1442695040888963407ULL; }
static unsigned rng(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (unsigned)(rng_state >> 16);
}
static unsigned rng_below(unsigned n) { return n ? rng() % n : 0; }

typedef struct {
    int ok, format_errors, other_errors, bad_meshes, bad_lines;
    char first_problem[400];
} Tally;

static void problem(Tally *t, const char *what, const char *text, size_t len)
{
    if (t->first_problem[0]) return;
    snprintf(t->first_problem, sizeof t->first_problem, "%s on: %.*s", what, (int)(len > 200 ? 200 : len), text);
}

static int lines_in(const char *text, size_t len)
{
    int n = 1;
    for (size_t i = 0; i + 1 < len; i++) n += text[i] == '\n';
    return n;
}

/* A parsed mesh: faces of degree >= 3, offsets increasing from 0, every index a vertex,
 * every coordinate finite. */
static int mesh_valid(const Mesh *m)
{
    if (m->nv < 0 || m->nf < 1 || !m->fstart || !m->fv || !m->xyz || m->vpart) return 0;
    if (m->fstart[0] != 0) return 0;
    for (int f = 0; f < m->nf; f++) {
        if (m->fstart[f + 1] - m->fstart[f] < 3) return 0;
        for (int i = m->fstart[f]; i < m->fstart[f + 1]; i++)
            if (m->fv[i] < 0 || m->fv[i] >= m->nv) return 0;
    }
    for (long i = 0; i < 3L * m->nv; i++)
        if (!isfinite(m->xyz[i])) return 0;
    return 1;
}

/* The line a format error names: "...: line N: ..." */
static int error_line(const char *msg)
{
    const char *p = strstr(msg, ": line ");
    return p ? atoi(p + 7) : -1;
}

static void parse_one(int obj, const char *text, size_t len, Tally *t)
{
    Mesh m;
    int rc = obj ? mesh_parse_obj(text, len, "fuzz", &m) : mesh_parse_off(text, len, "fuzz", &m);
    if (rc == GEOM_OK) {
        t->ok++;
        if (!mesh_valid(&m)) { t->bad_meshes++; problem(t, "invalid mesh accepted", text, len); }
        mesh_free(&m);
    } else if (rc == GEOM_EFORMAT) {
        t->format_errors++;
        const char *msg = geom_error_message();
        int line = error_line(msg);
        if (line < 1 || line > lines_in(text, len)
            || strncmp(msg, "fuzz: line ", 11) != 0) {
            t->bad_lines++;
            problem(t, msg, text, len);
        }
        if (m.xyz || m.fv || m.fstart || m.nf) { t->bad_meshes++; problem(t, "error left a mesh behind", text, len); }
    } else {
        t->other_errors++;
        problem(t, geom_error_message(), text, len);
    }
}

static void report(const char *name, const Tally *t)
{
    printf("%s: %d meshes, %d format errors\n", name, t->ok, t->format_errors);
    if (t->first_problem[0]) printf("  first problem: %s\n", t->first_problem);
    char label[160];
    snprintf(label, sizeof label, "%s: every accepted mesh has its indices in range", name);
    CHECK_INT(label, 0, t->bad_meshes);
    snprintf(label, sizeof label, "%s: every error is a format error naming a line of the text", name);
    CHECK_INT(label, 0, t->bad_lines + t->other_errors);
}

/* ---- valid files to start from ---- */
static const char cube_off[] =
    "OFF\n# a unit cube\n8 6 12\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
static const char cube_obj[] =
    "# a unit cube\nmtllib x.mtl\no cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "vn 0 0 1\nvt 0 0\ng side\ns off\n"
    "f 1 4 3 2\nf 5/1 6/1 7/1 8/1\nf 1//1 2//1 6//1 5//1\nf 2/1/1 3/1/1 7/1/1 6/1/1\n"
    "f -6 -5 -1 -2\nf 4 1 5 8\n";

/* Replacement tokens that probe the parsers' edges. */
static const char *const odd_tokens[] = {
    "-1", "-0", "0", "1", "3", "7", "8", "9", "-9", "2147483647", "2147483648", "-2147483648",
    "99999999999999999999", "nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e999", "1e-999",
    "0x1p3", "1e", "--1", "+", "-", "1/2", "1//", "/1", "//", "1/2/3/4", "f", "v", "OFF", "#",
    "3.5", ".", "1e308", "4.9e-324", "\t", "\r", "", "\n", "\n\n", "a", "\xff", "1 2 3 4 5 6 7"
};
#define NODD ((unsigned)(sizeof odd_tokens / sizeof odd_tokens[0]))

/* Split text into tokens (runs of non-space) and the gaps between, then replace, drop or
 * duplicate a few tokens. */
static size_t mutate_tokens(const char *src, char *out, size_t cap)
{
    size_t len = strlen(src), o = 0;
    int edits = 1 + (int)rng_below(3);
    /* positions of token starts */
    size_t starts[256];
    int nt = 0;
    for (size_t i = 0; i < len && nt < 256; i++)
        if (src[i] != ' ' && src[i] != '\n' && (i == 0 || src[i - 1] == ' ' || src[i - 1] == '\n'))
            starts[nt++] = i;
    int target[3] = { -1, -1, -1 }, action[3] = { 0, 0, 0 };
    for (int e = 0; e < edits; e++) { target[e] = (int)rng_below((unsigned)nt); action[e] = (int)rng_below(4); }
    for (int k = 0; k < nt; k++) {
        size_t s = starts[k], e = s;
        while (e < len && src[e] != ' ' && src[e] != '\n') e++;
        size_t gap_end = k + 1 < nt ? starts[k + 1] : len;
        int act = -1;
        for (int q = 0; q < edits; q++) if (target[q] == k) act = action[q];
        const char *tok = src + s;
        size_t tl = e - s;
        char rep[64];
        if (act == 0 || act == 1) {                  /* an odd token instead */
            snprintf(rep, sizeof rep, "%s", odd_tokens[rng_below(NODD)]);
            tok = rep; tl = strlen(rep);
        } else if (act == 2) {                       /* dropped */
            tl = 0;
        }
        for (int rep_n = act == 3 ? 2 : 1; rep_n-- > 0;) {
            if (o + tl + 1 >= cap) return o;
            memcpy(out + o, tok, tl); o += tl;
            if (rep_n) out[o++] = ' ';
        }
        if (o + (gap_end - e) >= cap) return o;
        memcpy(out + o, src + e, gap_end - e); o += gap_end - e;
    }
    if (rng_below(5) == 0 && o) o = rng_below((unsigned)o);   /* and sometimes truncated */
    return o;
}

static void test_random_text(void)
{
    static const char alphabet[] = "OFF0123456789 -+.eE\n\n#/vf\tnaix";
    Tally off = { 0 }, obj = { 0 };
    char buf[400];
    rng_seed(7);
    for (int iter = 0; iter < 20000; iter++) {
        size_t n = rng_below(sizeof buf);
        for (size_t i = 0; i < n; i++)
            buf[i] = rng_below(8) == 0 ? (char)rng_below(256) : alphabet[rng_below(sizeof alphabet - 1)];
        /* a header half the time, so the OFF parser gets past its first line */
        if (iter & 1 && n > 4) memcpy(buf, "OFF\n", 4);
        parse_one(0, buf, n, &off);
        parse_one(1, buf, n, &obj);
    }
    report("random text, OFF", &off);
    report("random text, OBJ", &obj);
    CHECK("random text: OFF errors", off.format_errors > 15000);
    CHECK("random text: OBJ errors", obj.format_errors > 15000);
}

static void test_mutated_files(void)
{
    Tally off = { 0 }, obj = { 0 };
    Tally base = { 0 };
    parse_one(0, cube_off, strlen(cube_off), &base);
    parse_one(1, cube_obj, strlen(cube_obj), &base);
    CHECK_INT("the unmutated cubes read", 2, base.ok);
    char buf[2048];
    rng_seed(8);
    for (int iter = 0; iter < 20000; iter++) {
        size_t n = mutate_tokens(cube_off, buf, sizeof buf);
        parse_one(0, buf, n, &off);
        n = mutate_tokens(cube_obj, buf, sizeof buf);
        parse_one(1, buf, n, &obj);
    }
    report("mutated OFF", &off);
    report("mutated OBJ", &obj);
    CHECK("mutated OFF: both outcomes", off.ok > 1000 && off.format_errors > 5000);
    CHECK("mutated OBJ: both outcomes", obj.ok > 1000 && obj.format_errors > 5000);
}

static void test_prefixes(void)
{
    Tally off = { 0 }, obj = { 0 };
    size_t n = strlen(cube_off);
    for (size_t i = 0; i <= n; i++) parse_one(0, cube_off, i, &off);
    report("every prefix of an OFF file", &off);
    /* the last face is complete only from the final "4 3 0 4 7" on; a shorter last index
     * ("4 3 0 4") is an error, so the accepted prefixes are the whole file and the whole
     * file without its newline */
    CHECK_INT("OFF prefixes: only the complete file reads", 2, off.ok);
    n = strlen(cube_obj);
    for (size_t i = 0; i <= n; i++) parse_one(1, cube_obj, i, &obj);
    report("every prefix of an OBJ file", &obj);
    CHECK("OBJ prefixes: the ones with a face read", obj.ok > 30 && obj.format_errors > 150);
}

/* Specific bad files: the error and its line. */
static void expect(const char *name, int is_obj, const char *text, const char *msg)
{
    Mesh m;
    int rc = is_obj ? mesh_parse_obj(text, strlen(text), "x", &m) : mesh_parse_off(text, strlen(text), "x", &m);
    char label[160];
    snprintf(label, sizeof label, "%s: format error", name);
    CHECK_INT(label, GEOM_EFORMAT, rc);
    if (rc == GEOM_OK) mesh_free(&m);
    snprintf(label, sizeof label, "%s: message", name);
    CHECK_STR(label, msg, geom_error_message());
}

static void test_specific(void)
{
    expect("huge vertex count", 0, "OFF\n2147483647 1 0\n0 0 0\n",
           "x: line 3: the file ends after 1 of 2147483647 vertices");
    expect("vertex count past int", 0, "OFF\n2147483648 1 0\n",
           "x: line 2: expected the vertex, face and edge counts, found \"2147483648\"");
    expect("huge face count", 0, "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
           "x: line 6: the file ends after 1 of 2000000000 faces");
    expect("negative face count", 0, "OFF 3 -1 0\n",
           "x: line 1: expected the vertex, face and edge counts, found \"-1\"");
    expect("huge face degree", 0, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483647 0 1 2\n",
           "x: line 6: face 0 lists 3 of its 2147483647 vertices");
    expect("negative face degree", 0, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n",
           "x: line 6: face 0 has -3 vertices (3 or more needed)");
    expect("negative index", 0, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
           "x: line 6: face 0: vertex index -1 out of range 0..2");
    expect("infinity", 0, "OFF\n3 1 0\n0 0 0\ninf 0 0\n0 1 0\n3 0 1 2\n",
           "x: line 4: vertex 1: \"inf\" is not a finite number");
    expect("overflowing coordinate", 0, "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n",
           "x: line 4: vertex 1: \"1e999\" is not a finite number");
    expect("obj nan", 1, "v 0 0 0\nv NaN 0 0\n", "x: line 2: v: \"NaN\" is not a finite number");
    expect("obj index past int", 1, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n",
           "x: line 4: f: \"99999999999\" is not a vertex reference");
    expect("obj negative index too far back", 1, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -2147483648\n",
           "x: line 4: f: \"-2147483648\" is not a vertex reference");
    expect("obj face before its vertices", 1, "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n",
           "x: line 1: f: vertex 1 does not exist (0 defined so far)");
    expect("obj truncated face", 1, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2", "x: line 4: f has 2 vertices (3 or more needed)");
    /* a coordinate of 120 digits is a number like any other; a token of 600 characters is
     * refused, the message showing its start */
    char text[1000] = "v 0 0 ";
    size_t at = strlen(text);
    memset(text + at, '1', 120);
    strcpy(text + at + 120, "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Mesh m;
    CHECK_INT("obj coordinate of 120 digits: read", GEOM_OK, mesh_parse_obj(text, strlen(text), "x", &m));
    CHECK_NEAR("obj coordinate of 120 digits: its value", 1.1111111111111111e119, m.nf == 1 ? m.xyz[2] : 0, 1e104);
    if (m.nf) mesh_free(&m);
    memset(text + at, '2', 600);
    strcpy(text + at + 600, "\n");
    expect("obj coordinate of 600 characters", 1, text, "x: line 1: v: \"22222222222222222222\" is not a finite number");
    memcpy(text + at - 4, "OFF\n", 4);
    expect("off count of 600 characters", 0, text + at - 4,
           "x: line 2: expected the vertex, face and edge counts, found \"22222222222222222222\"");
    /* a NUL byte inside a number */
    static const char nul_off[] = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\0junk\n3 0 1 2\n";
    Mesh m2;
    CHECK_INT("NUL inside a coordinate: format error", GEOM_EFORMAT, mesh_parse_off(nul_off, sizeof nul_off - 1, "x", &m2));
    CHECK_STR("NUL inside a coordinate: message", "x: line 5: vertex 2: \"0\" is not a finite number", geom_error_message());
    static const char nul_obj[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\0 9\n";
    CHECK_INT("NUL inside an index: format error", GEOM_EFORMAT, mesh_parse_obj(nul_obj, sizeof nul_obj - 1, "x", &m2));
    CHECK_STR("NUL inside an index: message", "x: line 4: f: \"3\" is not a vertex reference", geom_error_message());
}

int main(void)
{
    test_random_text();
    test_mutated_files();
    test_prefixes();
    test_specific();
    return check_status();
}
