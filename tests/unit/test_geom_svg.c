/* write-svg: edges counted visible and hidden on a cube whose answer is known, the file's
 * header, deterministic output, bad options refused with nothing written. */
#include "check.h"
#include "geom/mesh.h"
#include "geom/svg.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *p = malloc((size_t)len + 1);
    size_t n = fread(p, 1, (size_t)len, f);
    p[n] = 0;
    fclose(f);
    return p;
}

static int count(const char *s, const char *what)
{
    int n = 0;
    for (const char *p = s; (p = strstr(p, what)); p += strlen(what)) n++;
    return n;
}

/* lines in the group that opens at the first occurrence of MARK */
static int lines_in_group(const char *s, const char *mark)
{
    const char *g = strstr(s, mark);
    if (!g) return -1;
    const char *end = strstr(g, "</g>");
    int n = 0;
    for (const char *p = g; (p = strstr(p, "<line")) && p < end; p++) n++;
    return n;
}

static void make_cube(Mesh *m)
{
    static const int faces[24] = {0, 4, 6, 2, 1, 3, 7, 5, 0, 1, 5, 4, 2, 6, 7, 3, 0, 2, 3, 1, 4, 5, 7, 6};
    memset(m, 0, sizeof *m);
    m->nv = 8; m->nf = 6;
    m->xyz = malloc(24 * sizeof(double));
    m->fstart = malloc(7 * sizeof(int));
    m->fv = malloc(24 * sizeof(int));
    for (int i = 0; i < 8; i++) {
        m->xyz[3 * i] = i & 1 ? 1 : -1;
        m->xyz[3 * i + 1] = i & 2 ? 1 : -1;
        m->xyz[3 * i + 2] = i & 4 ? 1 : -1;
    }
    for (int f = 0; f <= 6; f++) m->fstart[f] = 4 * f;
    memcpy(m->fv, faces, sizeof faces);
}

int main(void)
{
    char dir[256], path[300], path2[300];
    snprintf(dir, sizeof dir, "%s/dessin-svg-%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/cube.svg", dir);
    snprintf(path2, sizeof path2, "%s/cube2.svg", dir);
    Mesh cube;
    make_cube(&cube);
    RenderOptions o;
    render_options_default(&o);
    o.width = 300; o.height = 200;
    view_named("three-quarter", &o.azimuth, &o.elevation, "write-svg");
    o.hidden = 1;
    CHECK_INT("write-svg three-quarter", 0, svg_write(&cube, &o, path));
    char *s = slurp(path);
    const char *head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                       "width=\"300\" height=\"200\" viewBox=\"0 0 300 200\">\n"
                       "<rect width=\"300\" height=\"200\" fill=\"#ffffff\"/>\n";
    CHECK("svg header", s && strncmp(s, head, strlen(head)) == 0);
    CHECK("svg ends with </svg>", s && strlen(s) > 7 && strcmp(s + strlen(s) - 7, "</svg>\n") == 0);
    CHECK_INT("three-quarter cube: 9 visible edges, solid", 9, s ? count(s, "<line") - lines_in_group(s, "stroke-dasharray") : -1);
    CHECK_INT("three-quarter cube: 3 hidden edges, dashed", 3, s ? lines_in_group(s, "stroke-dasharray") : -1);
    CHECK_INT("three-quarter cube: 12 edges in all", 12, s ? count(s, "<line") : -1);
    free(s);

    o.hidden = 0;
    svg_write(&cube, &o, path);
    s = slurp(path);
    CHECK_INT("without hidden: 9 lines", 9, s ? count(s, "<line") : -1);
    CHECK("without hidden: no dashes", s && !strstr(s, "dasharray"));
    free(s);

    view_named("front", &o.azimuth, &o.elevation, "write-svg");
    o.hidden = 1;
    svg_write(&cube, &o, path);
    s = slurp(path);
    CHECK_INT("front cube: 4 visible edges (the front face)", 4, s ? count(s, "<line") - lines_in_group(s, "stroke-dasharray") : -1);
    CHECK_INT("front cube: 8 hidden edges", 8, s ? lines_in_group(s, "stroke-dasharray") : -1);
    svg_write(&cube, &o, path2);
    char *s2 = slurp(path2);
    CHECK("write-svg twice gives the same text", s && s2 && strcmp(s, s2) == 0);
    free(s2);

    o.width = 0;
    CHECK_INT("write-svg bad width refused", GEOM_EINVAL, svg_write(&cube, &o, path));
    CHECK("the message names write-svg", strncmp(geom_error_message(), "write-svg:", 10) == 0);
    o.width = 300;
    o.elevation = 120;
    CHECK_INT("write-svg bad elevation refused", GEOM_EINVAL, svg_write(&cube, &o, path));
    char *s3 = slurp(path);
    CHECK("refused: the old file untouched", s && s3 && strcmp(s, s3) == 0);
    free(s3);
    free(s);
    o.elevation = 0;
    char bad[300];
    snprintf(bad, sizeof bad, "%s/none/x.svg", dir);
    CHECK_INT("write-svg to a missing folder is a file error", GEOM_EIO, svg_write(&cube, &o, bad));

    unlink(path);
    unlink(path2);
    rmdir(dir);
    mesh_free(&cube);
    return check_status();
}
