/* Tests of the mesh files: exact bytes for a cube, write -> read round trips with identical
 * coordinates, PLY and STL layouts, malformed input named by line, and atomic writes that
 * leave the old file and no temporary behind when they fail. */
#include "check.h"
#include "geom/meshio.h"
#include "shapes.h"

#include <dirent.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];
static char label[200];
#define L(...) (snprintf(label, sizeof label, __VA_ARGS__), label)

static char *path_in(const char *name)
{
    static char p[4][400];
    static int k;
    k = (k + 1) % 4;
    snprintf(p[k], sizeof p[k], "%s/%s", dir, name);
    return p[k];
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    static char buf[1 << 20];
    *len = fread(buf, 1, sizeof buf - 1, f);
    buf[*len] = 0;
    fclose(f);
    return buf;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    fputs(text, f);
    fclose(f);
}

static int temporaries(const char *folder)
{
    DIR *d = opendir(folder);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d))) n += strstr(e->d_name, ".tmp") != NULL;
    if (d) closedir(d);
    return n;
}

static int same_mesh(const Mesh *a, const Mesh *b)
{
    return a->nv == b->nv && a->nf == b->nf &&
           memcmp(a->xyz, b->xyz, 3 * (size_t)a->nv * sizeof(double)) == 0 &&
           memcmp(a->fstart, b->fstart, ((size_t)a->nf + 1) * sizeof(int)) == 0 &&
           memcmp(a->fv, b->fv, (size_t)a->fstart[a->nf] * sizeof(int)) == 0;
}

static int count_lines_starting(const char *text, const char *prefix)
{
    int n = 0;
    size_t k = strlen(prefix);
    for (const char *p = text; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL)
        n += strncmp(p, prefix, k) == 0;
    return n;
}

static const char cube_off[] =
    "OFF\n8 6 0\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

static const char cube_obj[] =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
    "g lower\nf 1 3 4 2\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\ng upper\nf 5 6 8 7\n";

static void exact_bytes(void)
{
    Mesh cube = shape_cube(0);
    size_t len;
    CHECK_INT("cube off: written", GEOM_OK, mesh_write_off(&cube, path_in("cube.off")));
    CHECK_STR("cube off: exact bytes", cube_off, read_all(path_in("cube.off"), &len));
    int part[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    const char *names[2] = {"lower", "upper"};
    cube.vpart = malloc(sizeof part);
    memcpy(cube.vpart, part, sizeof part);
    CHECK_INT("cube obj: written", GEOM_OK, mesh_write_obj(&cube, path_in("cube.obj"), 0, names, 2));
    CHECK_STR("cube obj: exact bytes with groups", cube_obj, read_all(path_in("cube.obj"), &len));

    CHECK_INT("cube obj: one g line per part", 2, count_lines_starting(read_all(path_in("cube.obj"), &len), "g "));

    /* a face is in the part of most of its vertices, not of its first: vertex 0 in upper */
    cube.vpart[0] = 1;
    CHECK_INT("cube obj majority: written", GEOM_OK, mesh_write_obj(&cube, path_in("cubem.obj"), 0, names, 2));
    CHECK("cube obj majority: the bottom (3 of 4 lower) in lower, two sides in upper",
          strstr(read_all(path_in("cubem.obj"), &len),
                 "g lower\nf 1 3 4 2\nf 3 7 8 4\nf 2 4 8 6\ng upper\nf 5 6 8 7\nf 1 2 6 5\nf 1 5 7 3\n") != NULL);
    cube.vpart[0] = 0;

    /* smooth normals: "s 1" before the faces of each group */
    CHECK_INT("cube obj normals: written", GEOM_OK, mesh_write_obj(&cube, path_in("cuben.obj"), 1, names, 2));
    CHECK("cube obj normals: s 1 after each g",
          strstr(read_all(path_in("cuben.obj"), &len), "g lower\ns 1\nf 1//1 ") != NULL
          && strstr(read_all(path_in("cuben.obj"), &len), "g upper\ns 1\nf 5//5 ") != NULL);
    CHECK_INT("cube obj without normals: no s line", 0, count_lines_starting(read_all(path_in("cube.obj"), &len), "s "));

    /* joint-ring vertices (vpart < 0) belong to no part: a face of them only is "joint" */
    for (int v = 4; v < 8; v++) cube.vpart[v] = -1;
    CHECK_INT("cube obj joint group: written", GEOM_OK, mesh_write_obj(&cube, path_in("cubej.obj"), 0, names, 2));
    CHECK("cube obj joint group: faces of ring vertices only in g joint, last",
          strstr(read_all(path_in("cubej.obj"), &len),
                 "g lower\nf 1 3 4 2\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\ng joint\nf 5 6 8 7\n") != NULL);
    cube.vpart[4] = 2;
    CHECK_INT("cube obj: part id beyond the names refused", GEOM_EINVAL,
              mesh_write_obj(&cube, path_in("cubex.obj"), 0, names, 2));
    for (int v = 4; v < 8; v++) cube.vpart[v] = 1;

    CHECK_INT("cube obj normals: written", GEOM_OK, mesh_write_obj(&cube, path_in("cuben.obj"), 1, NULL, 0));
    const char *t = read_all(path_in("cuben.obj"), &len);
    CHECK("cube obj normals: corner 0 points along -(1,1,1)",
          strstr(t, "vn -0.5773502691896258 -0.5773502691896258 -0.5773502691896258\n") != NULL);
    CHECK("cube obj normals: corner 7 points along (1,1,1)",
          strstr(t, "vn 0.5773502691896258 0.5773502691896258 0.5773502691896258\n") != NULL);
    CHECK("cube obj normals: faces name their normals", strstr(t, "f 1//1 3//3 4//4 2//2\n") != NULL);
    CHECK("cube obj normals: no groups without names", strstr(t, "\ng ") == NULL);
    Mesh back;
    CHECK_INT("cube obj normals: reads back", GEOM_OK, mesh_read_obj(path_in("cuben.obj"), &back));
    CHECK("cube obj normals: same mesh", same_mesh(&cube, &back));
    mesh_free(&back);

    CHECK_INT("cube ply ascii: written", GEOM_OK, mesh_write_ply(&cube, path_in("cube.ply"), 0));
    t = read_all(path_in("cube.ply"), &len);
    CHECK_STR("cube ply ascii: exact bytes",
              "ply\nformat ascii 1.0\ncomment written by dessin\nelement vertex 8\n"
              "property double x\nproperty double y\nproperty double z\nelement face 6\n"
              "property list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
              "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n", t);

    CHECK_INT("cube ply binary: written", GEOM_OK, mesh_write_ply(&cube, path_in("cubeb.ply"), 1));
    t = read_all(path_in("cubeb.ply"), &len);
    const char *body = strstr(t, "end_header\n");
    CHECK("cube ply binary: little-endian header", strstr(t, "format binary_little_endian 1.0\n") != NULL && body);
    body += strlen("end_header\n");
    CHECK_INT("cube ply binary: size", (body - t) + 8 * 24 + 6 * (1 + 16), len);
    const unsigned char *u = (const unsigned char *)body + 24;   /* vertex 1 x = 1.0 */
    uint64_t bits = 0;
    for (int i = 0; i < 8; i++) bits |= (uint64_t)u[i] << (8 * i);
    double x;
    memcpy(&x, &bits, 8);
    CHECK("cube ply binary: vertex 1 x is 1.0", x == 1.0);
    u = (const unsigned char *)body + 8 * 24;
    CHECK("cube ply binary: first face 4: 0 2 3 1",
          u[0] == 4 && u[1] == 0 && u[5] == 2 && u[9] == 3 && u[13] == 1 && u[14] == 0);

    CHECK_INT("cube stl: written", GEOM_OK, mesh_write_stl(&cube, path_in("cube.stl")));
    t = read_all(path_in("cube.stl"), &len);
    CHECK_INT("cube stl: 84 + 12 triangles x 50 bytes", 84 + 12 * 50, len);
    const unsigned char *s = (const unsigned char *)t;
    CHECK_INT("cube stl: triangle count", 12, s[80] | s[81] << 8 | s[82] << 16 | s[83] << 24);
    CHECK("cube stl: header does not start with solid", strncmp(t, "solid", 5) != 0);
    float nz;
    uint32_t nb = (uint32_t)s[92] | (uint32_t)s[93] << 8 | (uint32_t)s[94] << 16 | (uint32_t)s[95] << 24;
    memcpy(&nz, &nb, 4);
    CHECK("cube stl: bottom facet normal is -z", nz == -1.0f);
    mesh_free(&cube);
}

static void round_trips(void)
{
    /* awkward doubles: thirds, tiny and huge magnitudes, subnormals, negative zero */
    Mesh m = shape_trunk(6, 9);
    double odd[] = {1.0 / 3, -2.0 / 3, 0.1, 1e-300, -2.5e17, 5e-324, -0.0, 123456.789,
                    6.02214076e23, 1.7976931348623157e308, -1e-7, 0.30000000000000004};
    for (int i = 0; i < 3 * m.nv; i++) m.xyz[i] = m.xyz[i] * (1 + 1e-13 * i) + odd[i % 12] * (i % 5 == 0);
    Mesh back;
    CHECK_INT("round trip off: written", GEOM_OK, mesh_write_off(&m, path_in("rt.off")));
    CHECK_INT("round trip off: read", GEOM_OK, mesh_read_off(path_in("rt.off"), &back));
    CHECK("round trip off: identical coordinates and faces", same_mesh(&m, &back));
    mesh_free(&back);
    CHECK_INT("round trip obj: written", GEOM_OK, mesh_write_obj(&m, path_in("rt.obj"), 1, NULL, 0));
    CHECK_INT("round trip obj: read", GEOM_OK, mesh_read_obj(path_in("rt.obj"), &back));
    CHECK("round trip obj: identical coordinates and faces", same_mesh(&m, &back));
    CHECK("round trip obj: read has no parts", back.vpart == NULL);
    mesh_free(&back);
    int big = 300;
    Mesh p = shape_prism(big);
    CHECK_INT("ply with a 300-gon: written", GEOM_OK, mesh_write_ply(&p, path_in("big.ply"), 1));
    size_t len;
    CHECK("ply with a 300-gon: int counts", strstr(read_all(path_in("big.ply"), &len), "property list int int") != NULL);
    mesh_free(&p);
    mesh_free(&m);
}

static void readers(void)
{
    Mesh m;
    const char *obj =
        "# a tetrahedron in every face form\r\n"
        "mtllib x.mtl\no tet\nv 0 0 0\nv 1 0 0 1.0\nv 0 1 0\n\tv 0 0 1   # apex\n"
        "vt 0 0\nvn 0 0 1\ns off\ng side\n"
        "f 1 3 2\nf 1/1 2/1 4/1\nf 2/1/1 3/1/1 4/1/1\nf -4//1 -1//1 -2//1\n";
    CHECK_INT("obj forms: read", GEOM_OK, mesh_parse_obj(obj, strlen(obj), "tet.obj", &m));
    CHECK_INT("obj forms: 4 vertices", 4, m.nv);
    CHECK_INT("obj forms: 4 faces", 4, m.nf);
    int want[12] = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
    CHECK("obj forms: indices (negative ones too)", memcmp(m.fv, want, sizeof want) == 0);
    CHECK("obj forms: extra w ignored", m.xyz[3] == 1 && m.xyz[4] == 0);
    mesh_free(&m);

    const char *off = "# comment\nOFF 4 4 6\n0 0 0\n1 0 0 # x\n0 1 0 255 0 0\n0 0 1\n\n"
                      "3 0 2 1\n3 0 1 3 9 9 9\n3 1 2 3\n3 0 3 2\n";
    CHECK_INT("off counts on the header line, colours: read", GEOM_OK, mesh_parse_off(off, strlen(off), "t.off", &m));
    CHECK("off: 4 vertices, 4 faces", m.nv == 4 && m.nf == 4 && m.fv[5] == 3);
    mesh_free(&m);
    const char *coff = "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n3 0 1 2\n";
    CHECK_INT("coff: read, colours ignored", GEOM_OK, mesh_parse_off(coff, strlen(coff), "c.off", &m));
    CHECK("coff: 3 vertices, 1 face", m.nv == 3 && m.nf == 1 && m.xyz[3] == 1 && m.xyz[4] == 0);
    mesh_free(&m);
    const char *hexa = "OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n";
    CHECK_INT("off pentagon: read", GEOM_OK, mesh_parse_off(hexa, strlen(hexa), "p.off", &m));
    CHECK_INT("off pentagon: degree 5", 5, MESH_DEGREE(&m, 0));
    mesh_free(&m);

    static const struct { const char *text, *message; } bad_off[] = {
        { "OF\n", "b.off: line 1: expected the header \"OFF\"" },
        { "4OFF\n", "b.off: line 1: expected the header \"OFF\"" },
        { "\n\nOFF BINARY\n", "b.off: line 3: binary OFF is not read, only text" },
        { "", "b.off: line 1: expected the header \"OFF\"" },
        { "OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n", "b.off: line 4: vertex 1: \"x\" is not a finite number" },
        { "OFF\n3 1 0\n0 0 0\n1 0\n", "b.off: line 4: vertex 1 needs 3 coordinates, found 2" },
        { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n", "b.off: line 5: vertex 2: \"nan\" is not a finite number" },
        { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "b.off: line 6: face 0: vertex index 3 out of range 0..2" },
        { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "b.off: line 6: face 0 has 2 vertices (3 or more needed)" },
        { "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "b.off: line 6: the file ends after 1 of 2 faces" },
        { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "b.off: line 6: face 0 lists 2 of its 3 vertices" },
        { "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "b.off: line 7: unexpected text after the last face" },
        { "OFF\n-3 1 0\n", "b.off: line 2: expected the vertex, face and edge counts, found \"-3\"" },
        { "OFF\n3\n", "b.off: line 2: expected the face count after the vertex count" },
        { "OFF\n0 0 0\n", "b.off: line 2: no faces in the file" },
    };
    for (size_t i = 0; i < sizeof bad_off / sizeof bad_off[0]; i++) {
        int rc = mesh_parse_off(bad_off[i].text, strlen(bad_off[i].text), "b.off", &m);
        CHECK_INT(L("malformed off %zu: format error", i), GEOM_EFORMAT, rc);
        CHECK_STR(L("malformed off %zu: message names the line", i), bad_off[i].message, geom_error_message());
        CHECK(L("malformed off %zu: no mesh", i), m.xyz == NULL && m.nf == 0);
    }
    static const struct { const char *text, *message; } bad_obj[] = {
        { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "b.obj: line 4: f: vertex 4 does not exist (3 defined so far)" },
        { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "b.obj: line 4: f has 2 vertices (3 or more needed)" },
        { "v 0 0 0\nv 1 0\n", "b.obj: line 2: v needs 3 coordinates, found 2" },
        { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n", "b.obj: line 4: f: vertex index 0 (indices start at 1)" },
        { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "b.obj: line 4: f: vertex -4 does not exist (3 defined so far)" },
        { "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a/1\n", "b.obj: line 4: f: \"a/1\" is not a vertex reference" },
        { "# nothing\n", "b.obj: line 1: no faces in the file" },
    };
    for (size_t i = 0; i < sizeof bad_obj / sizeof bad_obj[0]; i++) {
        int rc = mesh_parse_obj(bad_obj[i].text, strlen(bad_obj[i].text), "b.obj", &m);
        CHECK_INT(L("malformed obj %zu: format error", i), GEOM_EFORMAT, rc);
        CHECK_STR(L("malformed obj %zu: message names the line", i), bad_obj[i].message, geom_error_message());
    }
    write_text(path_in("bad.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    CHECK_INT("malformed off file: format error", GEOM_EFORMAT, mesh_read_off(path_in("bad.off"), &m));
    CHECK("malformed off file: names the file and line 6",
          strstr(geom_error_message(), "bad.off: line 6: face 0: vertex index 7 out of range 0..2") != NULL);
    CHECK_INT("missing file: io error", GEOM_EIO, mesh_read_off(path_in("none.off"), &m));
    CHECK("missing file: says why", strstr(geom_error_message(), "No such file") != NULL);
    /* random bytes: a value or an error, never a crash */
    unsigned seed = 12345;
    char junk[512];
    int survived = 1;
    for (int k = 0; k < 2000; k++) {
        size_t n = 1 + (seed = seed * 1103515245 + 12345) % sizeof junk;
        for (size_t i = 0; i < n; i++) {
            seed = seed * 1103515245 + 12345;
            junk[i] = k & 1 ? (char)(seed >> 16) : "OFF0123456789 -.\n#/vfe"[(seed >> 16) % 22];
        }
        int rc1 = mesh_parse_off(junk, n, "j", &m);
        if (rc1 == GEOM_OK) mesh_free(&m); else survived &= rc1 == GEOM_EFORMAT;
        int rc2 = mesh_parse_obj(junk, n, "j", &m);
        if (rc2 == GEOM_OK) mesh_free(&m); else survived &= rc2 == GEOM_EFORMAT;
    }
    CHECK("random text: every parse a mesh or a format error", survived);
}

static void atomic_writes(void)
{
    Mesh cube = shape_cube(0);
    size_t len;
    char missing[400];
    snprintf(missing, sizeof missing, "%s/no/such/folder/x.off", dir);
    CHECK_INT("missing folder: io error", GEOM_EIO, mesh_write_off(&cube, missing));
    CHECK("missing folder: message names the path", strstr(geom_error_message(), "no/such/folder/x.off") != NULL);

    /* the target is a folder: the rename fails after a complete write */
    mkdir(path_in("adir"), 0755);
    CHECK_INT("target is a folder: io error", GEOM_EIO, mesh_write_off(&cube, path_in("adir")));
    struct stat st;
    CHECK("target is a folder: still a folder", stat(path_in("adir"), &st) == 0 && S_ISDIR(st.st_mode));
    CHECK_INT("target is a folder: no temporary left", 0, temporaries(dir));

    /* a write that fails half-way (file size limit): the old file stays as it was */
    write_text(path_in("old.off"), "old contents\n");
    Mesh big = shape_torus(60, 60, 3, 1);
    struct rlimit old, lim;
    getrlimit(RLIMIT_FSIZE, &old);
    lim = old;
    lim.rlim_cur = 4096;
    signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &lim);
    int rc = mesh_write_off(&big, path_in("old.off"));
    int rc2 = mesh_write_stl(&big, path_in("old.off"));
    setrlimit(RLIMIT_FSIZE, &old);
    CHECK_INT("write cut short: io error", GEOM_EIO, rc);
    CHECK_INT("stl cut short: io error", GEOM_EIO, rc2);
    CHECK_STR("write cut short: old file untouched", "old contents\n", read_all(path_in("old.off"), &len));
    CHECK_INT("write cut short: no temporary left", 0, temporaries(dir));
    mesh_free(&big);

    if (geteuid() != 0) {
        mkdir(path_in("ro"), 0755);
        write_text(path_in("ro/k.off"), "kept\n");
        chmod(path_in("ro"), 0555);
        CHECK_INT("read-only folder: io error", GEOM_EIO, mesh_write_off(&cube, path_in("ro/k.off")));
        CHECK_STR("read-only folder: old file untouched", "kept\n", read_all(path_in("ro/k.off"), &len));
        CHECK_INT("read-only folder: no temporary left", 0, temporaries(path_in("ro")));
        chmod(path_in("ro"), 0755);
        unlink(path_in("ro/k.off"));
        rmdir(path_in("ro"));
    }
    /* a successful write replaces the old file, with an ordinary file mode */
    CHECK_INT("replace: written", GEOM_OK, mesh_write_off(&cube, path_in("old.off")));
    CHECK_STR("replace: new contents", cube_off, read_all(path_in("old.off"), &len));
    mode_t mask = umask(0);
    umask(mask);
    CHECK("replace: mode follows the umask", stat(path_in("old.off"), &st) == 0 &&
          (st.st_mode & 0777) == (0666 & ~mask));

    cube.xyz[5] = NAN;
    CHECK_INT("non-finite point refused", GEOM_EINVAL, mesh_write_obj(&cube, path_in("nan.obj"), 0, NULL, 0));
    CHECK_STR("non-finite point: message", "vertex 1 has a non-finite coordinate", geom_error_message());
    CHECK("non-finite point: no file", access(path_in("nan.obj"), F_OK) != 0);
    cube.xyz[5] = 0;
    cube.fv[3] = 8;
    CHECK_INT("bad index refused", GEOM_EINVAL, mesh_write_stl(&cube, path_in("bad.stl")));
    mesh_free(&cube);
    rmdir(path_in("adir"));
}

/* OBJ groups read back as parts. */
static void obj_groups(void)
{
    static const char text[] =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 1 1\nv 2 2 2\n"
        "f 1 2 3\n"                        /* before any g: the unnamed group */
        "g never used\ng  arm  \n"        /* a name without faces is no part; spaces trimmed */
        "f 1 2 4\nf 2 3 4\n"
        "g leg\nf 2 3 5\nf 3 4 5\nf 4 2 5\n"
        "g arm\nf 1 3 4\n"                /* a group resumed */
        "g\nf 1 4 5\n";                   /* a bare g: back to the unnamed group */
    Mesh m;
    char **names = NULL;
    int n = -1;
    CHECK_INT("obj groups: parsed", GEOM_OK, mesh_parse_obj_parts(text, sizeof text - 1, "g.obj", "file", &m, &names, &n));
    CHECK_INT("obj groups: three parts", 3, n);
    if (n == 3) {
        CHECK_STR("obj groups: the unnamed group first, named by the caller", "file", names[0]);
        CHECK_STR("obj groups: then arm (name trimmed)", "arm", names[1]);
        CHECK_STR("obj groups: then leg", "leg", names[2]);
    }
    CHECK_INT("obj groups: all faces", 8, m.nf);
    CHECK("obj groups: vertex parts", m.vpart != NULL);
    if (m.vpart) {
        /* vertex 1: faces 1 (file), 2 arm, 7 arm, 8 file -> tie file/arm: the earlier, file;
         * vertex 2: f1 file, f2 arm, f3 arm, f4 leg, f6 leg -> arm and leg 2 each: arm;
         * vertex 5: f4 f5 f6 leg, f8 file -> leg; vertex 6: no face -> part 0 */
        CHECK_INT("obj groups: vertex 1 tie to the earlier group", 0, m.vpart[0]);
        CHECK_INT("obj groups: vertex 2 in arm", 1, m.vpart[1]);
        CHECK_INT("obj groups: vertex 4 in arm (f2 f3 f7 arm, f5 f6 leg, f8 file)", 1, m.vpart[3]);
        CHECK_INT("obj groups: vertex 5 in leg", 2, m.vpart[4]);
        CHECK_INT("obj groups: an unused vertex in the first part", 0, m.vpart[5]);
    }
    mesh_free(&m);
    mesh_free_part_names(names, n);

    /* no g line: no parts, as before */
    static const char plain[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK_INT("obj without groups: parsed", GEOM_OK, mesh_parse_obj_parts(plain, sizeof plain - 1, "p.obj", "p", &m, &names, &n));
    CHECK("obj without groups: no parts, no vertex parts", n == 0 && names == NULL && m.vpart == NULL);
    mesh_free(&m);
    /* a bad file frees what it read and gives no names */
    static const char bad[] = "v 0 0 0\ng a\nf 1 2 3\n";
    CHECK_INT("obj groups: a bad face is a format error", GEOM_EFORMAT, mesh_parse_obj_parts(bad, sizeof bad - 1, "b.obj", "b", &m, &names, &n));
    CHECK("obj groups: no names after an error", names == NULL && n == 0);

    /* a written solid reads back with its parts and its faces' parts */
    Mesh cube = shape_cube(0);
    int part[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    const char *pn[2] = {"lower", "upper"};
    cube.vpart = malloc(sizeof part);
    memcpy(cube.vpart, part, sizeof part);
    CHECK_INT("cube with parts: written", GEOM_OK, mesh_write_obj(&cube, path_in("cubep.obj"), 1, pn, 2));
    CHECK_INT("cube with parts: read", GEOM_OK, mesh_read_obj_parts(path_in("cubep.obj"), "cubep", &m, &names, &n));
    CHECK_INT("cube with parts: two parts", 2, n);
    if (n == 2) CHECK("cube with parts: their names", !strcmp(names[0], "lower") && !strcmp(names[1], "upper"));
    /* the four sides went to lower (a tie of vertices, the lower part): a top vertex has
     * one upper face and two lower ones around it, so every vertex reads back in lower */
    int lower = m.vpart != NULL && m.nv == 8;
    for (int v = 0; lower && v < 8; v++) lower = m.vpart[v] == 0;
    CHECK("cube with parts: each vertex in the group of most of its faces", lower);
    mesh_free(&m);
    mesh_free_part_names(names, n);
    mesh_free(&cube);
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s/dessin-meshio-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(dir)) { printf("FAIL cannot make a scratch folder\n"); return 1; }
    exact_bytes();
    round_trips();
    readers();
    atomic_writes();
    obj_groups();
    /* clean the scratch folder */
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') unlink(path_in(e->d_name));
    if (d) closedir(d);
    rmdir(dir);
    return check_status();
}
