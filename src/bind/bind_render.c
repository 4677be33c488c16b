/* bind_render — pictures from Lisp (README "Pictures"): render (PNG or PPM), write-svg, and pick,
 * which uses the very same camera as render. One parser turns the keywords into the
 * kernel's RenderOptions for all of them (write-apng too); each takes only the keywords that mean something to it. */
#include "bind/bind_types.h"
#include "geom/imagefile.h"
#include "bind/bind_init.h"
#include "geom/raster.h"
#include "geom/svg.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum { K_WIDTH, K_HEIGHT, K_VIEW, K_AZIMUTH, K_ELEVATION, K_DISTANCE, K_FOV, K_SHADING,
       K_COLOR, K_BACKGROUND, K_WIREFRAME, K_OVERLAY, K_SAMPLES, K_HIDDEN, K_FRAME, K_DELAY, K_NKEYS };
static const char *const render_keys[] = { "WIDTH", "HEIGHT", "VIEW", "AZIMUTH", "ELEVATION",
    "DISTANCE", "FOV", "SHADING", "COLOR", "BACKGROUND", "WIREFRAME", "OVERLAY", "SAMPLES",
    "HIDDEN", "FRAME", "DELAY", NULL };

/* Parses the keywords from argv[start] by self's arglist (each builtin's arglist names the
 * options that mean something to it: PICK those that place the camera, OVERLAY too since
 * the framing includes it, WRITE-SVG those that shape a line drawing; any other keyword is
 * the usual unknown-keyword program-error) into kv, indexed by K_; the rest are UNBOUND. */
static void parse_keys(const struct BuiltinSpec *self, int argc, V *argv, int start,
                       V kv[K_NKEYS])
{
    V got[K_NKEYS];
    int at[K_NKEYS];
    for (int i = 0; i < self->nkeys; i++) {   /* distinct names, so at most K_NKEYS */
        int k = 0;
        while (render_keys[k] && strcmp(render_keys[k], self->keys[i]) != 0) k++;
        if (!render_keys[k]) lisp_builtin_defect(self->name, "has a keyword that is no picture option", self->keys[i]);
        at[i] = k;
    }
    lisp_keys_n(self, argc, argv, start, got, (size_t)self->nkeys);
    for (int k = 0; k < K_NKEYS; k++) kv[k] = UNBOUND;
    for (int i = 0; i < self->nkeys; i++) kv[at[i]] = got[i];
}

static void color_arg(const char *fn, const char *arg, V v, double rgb[3])
{
    bind_point(fn, arg, v, rgb);
    for (int i = 0; i < 3; i++)
        if (rgb[i] < 0 || rgb[i] > 1)
            lisp_error("TYPE-ERROR", "%s: %s components must be reals from 0 to 1", fn, arg);
}

static int size_arg(const char *fn, const char *arg, V v)
{
    if (!IS_FIXNUM(v)) lisp_type_error(fn, arg, v, "INTEGER");
    intptr_t n = FIXNUM_VAL(v);
    if (n < 1 || n > 16384) lisp_error("TYPE-ERROR", "%s: %s must be from 1 to 16384, not %ld", fn, arg, (long)n);
    return (int)n;
}

/* Fills o from the keyword values kv (K_NKEYS of them). Part colours go into scratch
 * memory, freed when the builtin returns. */
static void parse_options(const char *fn, const SolidObj *s, V *kv, RenderOptions *o)
{
    render_options_default(o);
    if (kv[K_WIDTH] != UNBOUND) o->width = size_arg(fn, "WIDTH", kv[K_WIDTH]);
    if (kv[K_HEIGHT] != UNBOUND) o->height = size_arg(fn, "HEIGHT", kv[K_HEIGHT]);
    if (kv[K_VIEW] != UNBOUND && !NILP(kv[K_VIEW])) {
        const char *vn = lisp_designator_name(kv[K_VIEW]);
        if (!vn || !IS_SYMBOL(kv[K_VIEW]))
            lisp_type_error(fn, "VIEW", kv[K_VIEW], "(MEMBER :FRONT :BACK :LEFT :RIGHT :TOP :THREE-QUARTER)");
        BIND_CHECK(fn, view_named(vn, &o->azimuth, &o->elevation));
    }
    if (kv[K_AZIMUTH] != UNBOUND) o->azimuth = bind_real(fn, "AZIMUTH", kv[K_AZIMUTH]);
    if (kv[K_ELEVATION] != UNBOUND) o->elevation = bind_real(fn, "ELEVATION", kv[K_ELEVATION]);
    if (kv[K_DISTANCE] != UNBOUND) o->distance = bind_real(fn, "DISTANCE", kv[K_DISTANCE]);
    if (kv[K_FOV] != UNBOUND) o->fov = bind_real(fn, "FOV", kv[K_FOV]);
    if (kv[K_SHADING] != UNBOUND) {
        if (kv[K_SHADING] == lisp_keyword("FLAT")) o->flat = 1;
        else if (kv[K_SHADING] == lisp_keyword("SMOOTH")) o->flat = 0;
        else lisp_type_error(fn, "SHADING", kv[K_SHADING], "(MEMBER :SMOOTH :FLAT)");
    }
    if (kv[K_BACKGROUND] != UNBOUND) color_arg(fn, "BACKGROUND", kv[K_BACKGROUND], o->background);
    if (kv[K_SAMPLES] != UNBOUND) {
        if (!IS_FIXNUM(kv[K_SAMPLES]) || FIXNUM_VAL(kv[K_SAMPLES]) < 1 || FIXNUM_VAL(kv[K_SAMPLES]) > 4)
            lisp_type_error(fn, "SAMPLES", kv[K_SAMPLES], "(INTEGER 1 4)");
        o->samples = (int)FIXNUM_VAL(kv[K_SAMPLES]);
    }
    o->wireframe = bind_flag(kv[K_WIREFRAME], 0);
    o->hidden = bind_flag(kv[K_HIDDEN], 0);
    if (kv[K_FRAME] != UNBOUND && !NILP(kv[K_FRAME])) {
        /* ((xmin ymin zmin) (xmax ymax zmax)), as SOLID-BOUNDS gives */
        V f = kv[K_FRAME];
        if (!IS_CONS(f) || !IS_CONS(CDR(f)) || !NILP(CDR(CDR(f))))
            lisp_type_error(fn, "FRAME", f, "a box ((xmin ymin zmin) (xmax ymax zmax))");
        bind_point(fn, "FRAME", CAR(f), o->frame);
        bind_point(fn, "FRAME", CAR(CDR(f)), o->frame + 3);
        for (int k = 0; k < 3; k++)
            if (o->frame[k] > o->frame[k + 3])
                lisp_error("TYPE-ERROR", "%s: FRAME's first corner must be the low one, (%g %g %g) is not below (%g %g %g)",
                           fn, o->frame[0], o->frame[1], o->frame[2], o->frame[3], o->frame[4], o->frame[5]);
        o->has_frame = 1;
    }
    if (kv[K_OVERLAY] != UNBOUND && !NILP(kv[K_OVERLAY]))
        o->overlay = &bind_solid_arg(fn, "OVERLAY", kv[K_OVERLAY])->m.mesh;
    V c = kv[K_COLOR];
    if (c == UNBOUND || NILP(c)) return;
    if (c == lisp_keyword("PARTS")) { o->palette = 1; return; }
    int np = s->m.nparts;
    if (IS_CONS(c) && lisp_is_real(CAR(c))) {      /* one colour (r g b) */
        color_arg(fn, "COLOR", c, o->color);
        return;
    }
    if (!IS_CONS(c) && !IS_FUNCTION(c) && !IS_SYMBOL(c))
        lisp_type_error(fn, "COLOR", c, "colour (r g b), list of colours, :PARTS or function of a part name");
    double *pc = lisp_cleanup_alloc(sizeof(double) * 3 * (size_t)(np ? np : 1), fn);
    V l = c;
    for (int i = 0; i < np; i++) {
        double rgb[3] = { o->color[0], o->color[1], o->color[2] };
        if (IS_CONS(c)) {                            /* a list of colours, one per part */
            if (IS_CONS(l)) { color_arg(fn, "COLOR", CAR(l), rgb); l = CDR(l); }
        } else {                                     /* a function of the part name */
            V name = lisp_make_cstring(s->m.parts[i].name);
            V r = lisp_funcall1(c, name);
            if (!NILP(r)) color_arg(fn, "COLOR", r, rgb);
        }
        memcpy(pc + 3 * i, rgb, sizeof rgb);
    }
    o->part_colors = pc;
    o->npart_colors = np;
}

/* The PNG compression level *PNG-LEVEL* asks for (checked), to set around a write. */
static int png_level_arg(const char *fn)
{
    V v = bind_special("*PNG-LEVEL*");
    if (!IS_FIXNUM(v) || FIXNUM_VAL(v) < 0 || FIXNUM_VAL(v) > PNG_MAX_LEVEL)
        lisp_error("TYPE-ERROR", "%s: *PNG-LEVEL* must be an integer from 0 to %d", fn, PNG_MAX_LEVEL);
    return (int)FIXNUM_VAL(v);
}

/* What the three builtins share: the solid argv[0] in *s and, from the keywords from
 * argv[start] (those of self's arglist), the options in o. */
static void picture_args(const struct BuiltinSpec *self, int argc, V *argv, int start,
                      const SolidObj **s, RenderOptions *o)
{
    const char *fn = self->name;
    V kv[K_NKEYS];
    parse_keys(self, argc, argv, start, kv);
    *s = bind_solid_arg(fn, "SOLID", argv[0]);
    parse_options(fn, *s, kv, o);
}

DEFUN("RENDER", render, 2, -1,
      "(solid path &key width height view azimuth elevation distance fov shading color\n"
      " background wireframe overlay samples frame)",
      "Draw SOLID to PATH, a PNG (a binary PPM when PATH ends in .ppm; any other name is a\n"
      "file-error), with the program's own\n"
      "rasterizer: z-buffer, smooth shading by interpolated vertex normals (SHADING :flat for\n"
      "one normal per face), a key and a fill light with a soft specular term, SAMPLES x\n"
      "SAMPLES supersampling (default 2), the bounding box framed. VIEW is :front :back :left\n"
      ":right :top or :three-quarter, or give AZIMUTH and ELEVATION in degrees; DISTANCE and\n"
      "FOV (0 = orthographic) set the camera. COLOR is (r g b) in 0..1, a list of colours one\n"
      "per part, :parts for a palette, or a function of the part name. OVERLAY draws another\n"
      "solid's edges over the surface (hidden ones dimmed); WIREFRAME draws SOLID's own.\n"
      "FRAME, a box ((xmin ymin zmin) (xmax ymax zmax)) as SOLID-BOUNDS gives, is framed\n"
      "instead of the solid, so that pictures of a moving solid share one camera.\n"
      "Default 800 x 800. The same input gives the same bytes (at one *png-level*). Returns PATH.")
{
    const char *path = bind_path(self->name, argv[1]);
    size_t len = strlen(path);
    if (!image_is_ppm(path) && !(len >= 4 && strcasecmp(path + len - 4, ".png") == 0))
        lisp_error("FILE-ERROR", "%s: cannot write %s: the pictures it writes are PNG (.png) and binary PPM (.ppm)", self->name, path);
    const SolidObj *s;
    RenderOptions o;
    picture_args(self, argc, argv, 2, &s, &o);
    int level = png_set_level(png_level_arg(self->name));
    int e = render_file(&s->m.mesh, &o, path);
    png_set_level(level);
    BIND_CHECK(self->name, e);
    return argv[1];
}

DEFUN("WRITE-APNG", write_apng, 2, -1,
      "(solids path &key (delay 0.04) width height view azimuth elevation distance fov shading\n"
      " color background wireframe overlay samples frame)",
      "Draw each solid of the list SOLIDS as one frame of an animated PNG (APNG, played in a\n"
      "loop by browsers; viewers without animation show the first frame) at PATH, each frame\n"
      "shown DELAY seconds (0 to 65.535). The other keywords are RENDER's, and one camera\n"
      "sees every frame: FRAME's box when given, else the box holding all the solids. Each\n"
      "frame has the pixels RENDER draws with that FRAME. Part colours (a list or a function\n"
      "of the part name) are taken from the first solid's parts. The file is written\n"
      "atomically; the same input gives the same bytes. Returns PATH.")
{
    const char *fn = self->name;
    V list = argv[0];
    intptr_t n = IS_CONS(list) ? lisp_list_length(list) : -1;
    if (n < 1) lisp_type_error(fn, "SOLIDS", list, "non-empty LIST of solids");
    for (V l = list; IS_CONS(l); l = CDR(l)) bind_solid_arg(fn, "SOLIDS", CAR(l));
    const char *path = bind_path(fn, argv[1]);
    V kv[K_NKEYS];
    parse_keys(self, argc, argv, 2, kv);
    double delay = 0.04;
    if (kv[K_DELAY] != UNBOUND) {
        delay = bind_real(fn, "DELAY", kv[K_DELAY]);
        if (!(delay >= 0 && delay <= 65.535))
            lisp_error("TYPE-ERROR", "%s: DELAY must be from 0 to 65.535 seconds, not %g", fn, delay);
    }
    RenderOptions o;
    parse_options(fn, bind_solid_arg(fn, "SOLIDS", CAR(list)), kv, &o);
    const Mesh **meshes = lisp_cleanup_alloc(sizeof(const Mesh *) * (size_t)n, fn);
    int i = 0;
    for (V l = list; IS_CONS(l); l = CDR(l)) meshes[i++] = &bind_solid_arg(fn, "SOLIDS", CAR(l))->m.mesh;
    int level = png_set_level(png_level_arg(fn));
    int e = render_apng(meshes, (int)n, &o, delay, path);
    png_set_level(level);
    BIND_CHECK(fn, e);
    return argv[1];
}

DEFUN("PICK", pick, 3, -1,
      "(solid x y &key view width height azimuth elevation distance fov overlay frame)",
      "Return the index of SOLID's control vertex drawn nearest to pixel (X, Y) -- x right,\n"
      "y down from the top-left corner -- in the picture RENDER would draw with the same view\n"
      "options (and OVERLAY, which RENDER frames with SOLID, and FRAME), among the vertices not hidden by\n"
      "the surface; NIL when none is visible.")
{
    double x = bind_real(self->name, "X", argv[1]), y = bind_real(self->name, "Y", argv[2]);
    const SolidObj *s;
    RenderOptions o;
    picture_args(self, argc, argv, 3, &s, &o);
    int v;
    BIND_CHECK(self->name, render_pick(&s->m.mesh, &o, x, y, &v));
    return v < 0 ? NIL : MAKE_FIXNUM(v);
}

DEFUN("WRITE-SVG", write_svg, 2, -1,
      "(solid path &key view azimuth elevation distance fov width height background hidden\n"
      " frame)",
      "Write SOLID's edges to PATH as an SVG line drawing seen with RENDER's camera and view\n"
      "options, on BACKGROUND (r g b) in 0..1: visible edges solid, hidden ones dashed when\n"
      "HIDDEN is true (else left out).\n"
      "The file is written atomically. Returns PATH.")
{
    const char *path = bind_path(self->name, argv[1]);
    const SolidObj *s;
    RenderOptions o;
    picture_args(self, argc, argv, 2, &s, &o);
    BIND_CHECK(self->name, svg_write(&s->m.mesh, &o, path));
    return argv[1];
}

void init_bind_render(void)
{
    REGISTER(write_svg);
    REGISTER(render);
    REGISTER(write_apng);
    bind_define_special("*PNG-LEVEL*", MAKE_FIXNUM(png_set_level(-1)),
                        "How hard RENDER and WRITE-APNG compress PNG files: 0 (stored, the largest\n"
                        "files) to 4 (the smallest, slowest). Every level gives the same pixels.");
    REGISTER(pick);
}
