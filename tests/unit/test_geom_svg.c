/* write-svg: edges counted visible and hidden on a cube whose answer is known, the file's
 * header, deterministic output, bad options refused with nothing written. */
#include "check.h"
#include "files.h"
#include "shapes.h"
#include "geom/mesh.h"
#include "geom/svg.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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

int main(void)
{
    char dir[256], path[300], path2[300];
    snprintf(dir, sizeof dir, "%s/dessin-svg-%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/cube.svg", dir);
    snprintf(path2, sizeof path2, "%s/cube2.svg", dir);
    Mesh cube = shape_centred_cube(1);
    RenderOptions o;
    render_options_default(&o);
    o.width = 300; o.height = 200;
    view_named("three-quarter", &o.azimuth, &o.elevation);
    o.hidden = 1;
    CHECK_INT("write-svg three-quarter", 0, svg_write(&cube, &o, path));
    char *s = (char *)slurp(path, NULL);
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
    s = (char *)slurp(path, NULL);
    CHECK_INT("without hidden: 9 lines", 9, s ? count(s, "<line") : -1);
    CHECK("without hidden: no dashes", s && !strstr(s, "dasharray"));
    free(s);

    view_named("front", &o.azimuth, &o.elevation);
    o.hidden = 1;
    svg_write(&cube, &o, path);
    s = (char *)slurp(path, NULL);
    CHECK_INT("front cube: 4 visible edges (the front face)", 4, s ? count(s, "<line") - lines_in_group(s, "stroke-dasharray") : -1);
    CHECK_INT("front cube: 8 hidden edges", 8, s ? lines_in_group(s, "stroke-dasharray") : -1);
    svg_write(&cube, &o, path2);
    char *s2 = (char *)slurp(path2, NULL);
    CHECK("write-svg twice gives the same text", s && s2 && strcmp(s, s2) == 0);
    free(s2);

    o.width = 0;
    CHECK_INT("write-svg bad width refused", GEOM_EINVAL, svg_write(&cube, &o, path));
    CHECK_STR("the message names the width, not write-svg", "width 0 is not in 1..16384", geom_error_message());
    o.width = 300;
    o.elevation = 120;
    CHECK_INT("write-svg bad elevation refused", GEOM_EINVAL, svg_write(&cube, &o, path));
    char *s3 = (char *)slurp(path, NULL);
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
