/* test_geom_modelio — the saved-model format (geom/modelio.h) without the interpreter: the
 * exact text of a small solid, write/read round trips of every field, the malformed inputs
 * and the lines their messages name; and the whole-solid operations of geom/model.h. */
#include "check.h"
#include "arm_model.h"
#include "geom/glue.h"
#include "geom/model.h"
#include "geom/modelio.h"
#include "geom/plate.h"
#include "geom/subdiv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The null solid on the triangle (0 0 0) (1 0 0) (0 1 0), its joint named "knee". */
static void knee(Model *m)
{
    static const double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    Plate p;
    if (plate_make(xyz, 3, NULL, 0, &p)) abort();
    JointSpec js;
    null_solid_defaults(&js);
    js.name = "knee";
    js.has_pivot = 1;
    js.pivot[0] = 0.25; js.pivot[1] = -1.5; js.pivot[2] = 1e-7;
    js.axes = AXIS_X | AXIS_Z;
    js.limits[0][0] = -45; js.limits[0][1] = 90;
    js.volume_level = 2;
    js.level_given = 1;
    if (null_solid(&p, &js, m)) abort();
    plate_free(&p);
}

static const char knee_text[] =
    "(:dessin-model 1\n"
    " :name \"a \\\"knee\\\" \\\\ solid\"\n"
    " :rest ((0.0 0.0 0.0) (1.0 0.0 0.0) (0.0 1.0 0.0))\n"
    " :posed ((0.0 0.0 0.0) (1.0 0.0 0.0) (0.0 1.0 0.0))\n"
    " :faces ((2 1 0) (0 1 2))\n"
    " :vertex-parts (-1 -1 -1)\n"
    " :parts ()\n"
    " :rings ((:JOINT 0 0 (0 1 2)))\n"
    " :named ((\"start\" 0) (\"end\" 1))\n"
    " :joints ((\"knee\" 0 -1 -1 -1 -1 (0.25 -1.5 1.0e-7) 0.5 5 ((-45.0 90.0) (0.0 0.0) (0.0 0.0)) (0.0 0.0 0.0) 2 1 LEG-MUSCLE)))\n";

static int same_model(const Model *a, const Model *b)
{
    const Mesh *x = &a->mesh, *y = &b->mesh;
    if (x->nv != y->nv || x->nf != y->nf || a->nparts != b->nparts || a->nrings != b->nrings
        || a->nnamed != b->nnamed || a->njoints != b->njoints)
        return 0;
    if (memcmp(x->xyz, y->xyz, sizeof(double) * 3 * (size_t)x->nv) || memcmp(a->rest, b->rest, sizeof(double) * 3 * (size_t)x->nv)
        || memcmp(x->fstart, y->fstart, sizeof(int) * ((size_t)x->nf + 1)) || memcmp(x->fv, y->fv, sizeof(int) * (size_t)x->fstart[x->nf])
        || memcmp(x->vpart, y->vpart, sizeof(int) * (size_t)x->nv))
        return 0;
    for (int i = 0; i < a->nparts; i++)
        if (strcmp(a->parts[i].name, b->parts[i].name) || a->parts[i].joint != b->parts[i].joint) return 0;
    for (int i = 0; i < a->nrings; i++) {
        const Ring *r = &a->rings[i], *s = &b->rings[i];
        if (r->role != s->role || r->owner != s->owner || r->seq != s->seq || r->n != s->n
            || memcmp(r->v, s->v, sizeof(int) * (size_t)r->n))
            return 0;
    }
    for (int i = 0; i < a->nnamed; i++)
        if (strcmp(a->named[i].name, b->named[i].name) || a->named[i].face != b->named[i].face) return 0;
    for (int j = 0; j < a->njoints; j++) {
        Joint p = a->joints[j], q = b->joints[j];
        if (strcmp(p.name, q.name)) return 0;
        p.name = q.name = NULL;
        if (memcmp(&p, &q, sizeof p)) return 0;
    }
    return 1;
}

static void test_exact_text(void)
{
    Model m;
    knee(&m);
    const char *muscles[1] = {"LEG-MUSCLE"};
    char *text = NULL;
    size_t len = 0;
    CHECK_INT("format ok", GEOM_OK, model_format(&m, "a \"knee\" \\ solid", muscles, &text, &len));
    CHECK_STR("the exact text", knee_text, text);
    CHECK_INT("its length", strlen(knee_text), len);
    ModelFile f;
    CHECK_INT("reads back", GEOM_OK, model_parse(text, len, "knee.model", &f));
    CHECK_STR("name unescaped", "a \"knee\" \\ solid", f.name);
    CHECK_STR("muscle name as written", "LEG-MUSCLE", f.muscles[0]);
    CHECK("every field identical", same_model(&m, &f.m));
    CHECK_INT("level given kept", 1, f.m.joints[0].level_given);
    CHECK_INT("axes kept", AXIS_X | AXIS_Z, f.m.joints[0].axes);
    CHECK_NEAR("pivot z exact", 1e-7, f.m.joints[0].pivot[2], 0);
    /* no muscle: nil, read back as none */
    free(text);
    CHECK_INT("format without muscles", GEOM_OK, model_format(&m, "k", NULL, &text, &len));
    CHECK("nil written", strstr(text, " 2 1 nil)))\n") != NULL);
    model_file_free(&f);
    CHECK_INT("reads nil", GEOM_OK, model_parse(text, len, "k", &f));
    CHECK("no muscle", f.muscles[0] == NULL);
    model_file_free(&f);
    free(text);
    model_free(&m);
}

/* A joint posed about a moved pivot (Joint.shift) writes the shift as a 15th item and reads
 * it back; a joint without one writes 14 (the exact text above). */
static void test_pivot_shift_kept(void)
{
    Model arm;
    arm_make(&arm, 1.5);
    arm.joints[0].angle[1] = -45;
    arm.joints[0].shift[0] = 0.5; arm.joints[0].shift[1] = -1.25; arm.joints[0].shift[2] = 0.1 + 0.2;
    char *text = NULL;
    size_t len = 0;
    CHECK_INT("format with a shift", GEOM_OK, model_format(&arm, "arm", NULL, &text, &len));
    CHECK("the shift follows the muscle", strstr(text, " nil (0.5 -1.25 0.30000000000000004))") != NULL);
    ModelFile f;
    CHECK_INT("reads the shift", GEOM_OK, model_parse(text, len, "arm", &f));
    CHECK("shift read back exactly", f.m.joints[0].shift[0] == 0.5 && f.m.joints[0].shift[1] == -1.25
          && f.m.joints[0].shift[2] == 0.1 + 0.2);
    CHECK("the arm comes back identical", same_model(&arm, &f.m));
    model_file_free(&f);
    free(text);
    /* a muscle scale other than 1 is a 16th item (after the shift, written even when 0) */
    arm.joints[0].shift[0] = arm.joints[0].shift[1] = arm.joints[0].shift[2] = 0;
    arm.joints[0].muscle_scale = 0.875;
    CHECK_INT("format with a muscle scale", GEOM_OK, model_format(&arm, "arm", NULL, &text, &len));
    CHECK("shift and muscle scale written", strstr(text, " nil (0.0 0.0 0.0) 0.875)") != NULL);
    CHECK_INT("reads the muscle scale", GEOM_OK, model_parse(text, len, "arm", &f));
    CHECK("muscle scale read back", f.m.joints[0].muscle_scale == 0.875 && same_model(&arm, &f.m));
    model_file_free(&f);
    char *neg = strstr(text, " 0.875)");
    neg[1] = '-';
    CHECK_INT("a muscle scale below 0 is no saved model", GEOM_EFORMAT, model_parse(text, len, "arm", &f));
    model_file_free(&f);
    free(text);
    model_free(&arm);
}

static void test_round_trip_arm(void)
{
    Model arm;
    arm_make(&arm, 1.5);
    arm.joints[0].angle[1] = 30.000000000000004;   /* a double that needs all its digits */
    arm.mesh.xyz[4] = 0.1 + 0.2;
    arm.joints[0].limits[1][0] = -120; arm.joints[0].limits[1][1] = 1.0 / 3;
    char path[] = "/tmp/dessin-modelio-XXXXXX";
    int fd = mkstemp(path);
    CHECK("temporary file", fd >= 0);
    if (fd >= 0) close(fd);
    const char *muscles[1] = {"|elbow flex|"};
    CHECK_INT("save ok", GEOM_OK, model_save(path, &arm, "arm", muscles));
    ModelFile f;
    CHECK_INT("load ok", GEOM_OK, model_load(path, &f));
    CHECK("the arm comes back identical", same_model(&arm, &f.m));
    CHECK_STR("arm name", "arm", f.name);
    CHECK_STR("a |escaped| muscle name", "|elbow flex|", f.muscles[0]);
    /* saved again: the same bytes */
    char *t1, *t2;
    size_t n1, n2;
    model_format(&arm, "arm", muscles, &t1, &n1);
    model_format(&f.m, f.name, (const char *const *)f.muscles, &t2, &n2);
    CHECK("second save, same bytes", n1 == n2 && memcmp(t1, t2, n1) == 0);
    /* another layout, keys in another order and case, comments: the same model */
    ModelFile g;
    size_t cut = (size_t)(strstr(t1, " :rest") - t1);
    char *edited = malloc(n1 + 200);
    snprintf(edited, n1 + 200, "; a comment\n(:DESSIN-MODEL 1 :Name \"arm\" ; here too\n%s", t1 + cut);
    CHECK_INT("edited text loads", GEOM_OK, model_parse(edited, strlen(edited), "e", &g));
    CHECK("edited text, same model", same_model(&arm, &g.m));
    model_file_free(&g);
    free(edited);
    free(t1); free(t2);
    model_file_free(&f);
    CHECK_INT("missing file", GEOM_EIO, model_load("/nonexistent-dessin-folder/a.model", &f));
    CHECK_STR("missing file message", "cannot open /nonexistent-dessin-folder/a.model", geom_error_message());
    CHECK_INT("unwritable folder", GEOM_EIO, model_save("/nonexistent-dessin-folder/a.model", &arm, "arm", NULL));
    unlink(path);
    model_free(&arm);
}

/* text with its first `from` replaced by `to` */
static char *edit(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    if (!at) abort();
    size_t n = strlen(text) - strlen(from) + strlen(to) + 1;
    char *out = malloc(n);
    snprintf(out, n, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
    return out;
}

static void expect_bad(const char *name, const char *text, const char *message)
{
    ModelFile f;
    int rc = model_parse(text, strlen(text), "k.model", &f);
    char what[200];
    snprintf(what, sizeof what, "%s: EFORMAT", name);
    CHECK_INT(what, GEOM_EFORMAT, rc);
    snprintf(what, sizeof what, "%s: message", name);
    CHECK_STR(what, message, geom_error_message());
    CHECK("nothing left to free", f.name == NULL && f.muscles == NULL && f.m.mesh.xyz == NULL);
}

static void expect_edit(const char *name, const char *from, const char *to, const char *message)
{
    char *t = edit(knee_text, from, to);
    expect_bad(name, t, message);
    free(t);
}

static void test_malformed(void)
{
    expect_bad("empty", "", "k.model: line 1: not a saved model (the text is empty)");
    expect_bad("blank lines", "\n\n  ; nothing\n", "k.model: line 4: not a saved model (the text is empty)");
    expect_bad("not the form", "(:other-model 1)", "k.model: line 1: not a saved model (no (:dessin-model 1 ...) form)");
    expect_bad("version 2", "\n(:dessin-model 2 :name \"x\")", "k.model: line 2: not a saved model (no (:dessin-model 1 ...) form)");
    expect_bad("an atom", "12", "k.model: line 1: not a saved model (no (:dessin-model 1 ...) form)");
    expect_bad("a stray )", ")", "k.model: line 1: not a saved model (a ) with no ( before it)");
    expect_bad("a reader macro", "(:dessin-model 1\n :name #.(boom))", "k.model: line 2: not a saved model (a reader macro)");
    expect_bad("no name", "(:dessin-model 1\n :rest ())", "k.model: line 1: not a saved model (NAME)");
    expect_bad("name not a string", "(:dessin-model 1\n\n :name x)", "k.model: line 3: not a saved model (NAME)");
    /* cut short anywhere: the line where the open list or string began */
    char cut[sizeof knee_text];
    memcpy(cut, knee_text, sizeof knee_text);
    cut[strstr(knee_text, " :faces") - knee_text] = 0;
    expect_bad("cut after posed", cut, "k.model: line 1: not a saved model (the text ends inside a list begun here)");
    cut[strstr(knee_text, "nee\\\"") - knee_text] = 0;
    expect_bad("cut in the name", cut, "k.model: line 2: not a saved model (the text ends inside a string begun here)");
    /* the line of the offending item */
    expect_edit("a bad coordinate", "(1.0 0.0 0.0) (0.0 1.0 0.0))\n :posed", "(1.0 zero 0.0) (0.0 1.0 0.0))\n :posed", "k.model: line 3: not a saved model (REST)");
    expect_edit("an infinite coordinate", "(0.0 1.0 0.0))\n :faces", "(0.0 1e999 0.0))\n :faces", "k.model: line 4: not a saved model (POSED)");
    expect_edit("a point of two", "(0.0 1.0 0.0))\n :posed", "(0.0 1.0))\n :posed", "k.model: line 3: not a saved model (REST)");
    expect_edit("vertex counts", " :posed ((0.0 0.0 0.0) ", " :posed (", "k.model: line 4: not a saved model (vertex counts)");
    expect_edit("a face vertex out of range", "(0 1 2))", "(0 1 3))", "k.model: line 5: not a saved model (FACES)");
    expect_edit("a part id out of range", "(-1 -1 -1)", "(-1 -2 -1)", "k.model: line 6: not a saved model (VERTEX-PARTS)");
    expect_edit("a ring role", ":JOINT 0 0", ":ELBOW 0 0", "k.model: line 8: not a saved model (ring role)");
    expect_edit("a named face", "(\"end\" 1)", "(\"end\" 2)", "k.model: line 9: not a saved model (NAMED)");
    expect_edit("a joint of 13 fields", " 2 1 LEG-MUSCLE", " 2 LEG-MUSCLE", "k.model: line 10: not a saved model (JOINTS)");
    expect_edit("a volume level too high", " 2 1 LEG", " 9 1 LEG", "k.model: line 10: not a saved model (joint volume level)");
    expect_edit("a muscle that is a number", "LEG-MUSCLE", "17", "k.model: line 10: not a saved model (joint muscle)");
    expect_edit("an integer too big", "(:JOINT 0 0", "(:JOINT 99999999999999999999 0", "k.model: line 8: not a saved model (RINGS)");
    expect_edit("an open polyhedron", "(2 1 0) (0 1 2)", "(2 1 0) (0 2 1)", "k.model: line 5: not a saved model (the polyhedron is not closed and oriented)");
    expect_edit("a missing key", " :named", " :nameless", "k.model: line 1: not a saved model (NAMED)");
    /* deep nesting is refused, not recursed into */
    char deep[400];
    int n = snprintf(deep, sizeof deep, "(:dessin-model 1 :name \"x\" :rest ");
    for (int i = 0; i < 100; i++) deep[n++] = '(';
    deep[n] = 0;
    expect_bad("nested too deep", deep, "k.model: line 1: not a saved model (lists nested too deep)");
    /* what follows the form is not read */
    char *tail = malloc(sizeof knee_text + 20);
    snprintf(tail, sizeof knee_text + 20, "%s)) junk \"", knee_text);
    ModelFile f;
    CHECK_INT("text after the form ignored", GEOM_OK, model_parse(tail, strlen(tail), "k", &f));
    model_file_free(&f);
    free(tail);
}

static void test_model_ops(void)
{
    Model arm;
    arm_make(&arm, 1);
    Mesh s;
    CHECK_INT("subdivide ok", GEOM_OK, model_subdivide(&arm, 1, SUBDIV_DOO_SABIN, GEOM_MAX_FACES, &s));
    int neg = 0, fore = 0;
    for (int v = 0; v < s.nv; v++) neg += s.vpart[v] < 0, fore += s.vpart[v] == 1;
    CHECK_INT("no vertex left on a joint ring", 0, neg);
    /* the forearm's own vertices and the joint ring's (given to the child part) */
    int fore_rest = 0;
    for (int v = 0; v < arm.mesh.nv; v++) fore_rest += arm.mesh.vpart[v] == 1 || arm.mesh.vpart[v] == -1;
    /* Doo-Sabin makes one vertex per face corner, in its corner's part: the forearm's four
     * inner rings (6 vertices in 4 faces each), its end ring (in 3: two quads and the cap)
     * and the joint ring (in 4), which is given to the forearm, the child part */
    CHECK_INT("Doo-Sabin: one new vertex per corner, the ring's to the forearm",
              4 * 6 * 4 + 6 * 3 + 6 * 4, fore);
    CHECK("the ring's vertices went to the forearm", fore_rest == 36);
    mesh_free(&s);
    CHECK_INT("a face limit", GEOM_ETOOBIG, model_subdivide(&arm, 3, SUBDIV_DOO_SABIN, 100, &s));
    /* a joint glued on neither side: part 0 */
    Model k;
    knee(&k);
    CHECK_INT("subdivide a null solid", GEOM_OK, model_subdivide(&k, 1, SUBDIV_CATMULL_CLARK, GEOM_MAX_FACES, &s));
    int zero = 0;
    for (int v = 0; v < s.nv; v++) zero += s.vpart[v] == 0;
    CHECK_INT("a lone joint's ring goes to part 0", s.nv, zero);
    mesh_free(&s);
    /* renaming a face */
    Model r;
    CHECK_INT("rename ok", GEOM_OK, model_rename_face(&k, "END", "top", &r));
    CHECK_INT("the new name finds the face", 1, model_find_face(&r, "TOP"));
    CHECK_INT("the old name is gone", -1, model_find_face(&r, "end"));
    CHECK_INT("the input keeps its name", 1, model_find_face(&k, "end"));
    model_free(&r);
    CHECK_INT("rename to its own name in another case", GEOM_OK, model_rename_face(&k, "end", "End", &r));
    CHECK_STR("the case is the new one", "End", r.named[1].name);
    model_free(&r);
    CHECK_INT("rename onto another face's name", GEOM_EINVAL, model_rename_face(&k, "end", "START", &r));
    CHECK_STR("clash message names no function", "a face named START exists already", geom_error_message());
    CHECK_INT("rename an unknown face", GEOM_EINVAL, model_rename_face(&k, "middle", "x", &r));
    CHECK_STR("unknown message", "no face named middle", geom_error_message());
    CHECK_INT("no new name", GEOM_EINVAL, model_rename_face(&k, "end", NULL, &r));
    model_free(&k);
    model_free(&arm);
}

int main(void)
{
    test_exact_text();
    test_round_trip_arm();
    test_pivot_shift_kept();
    test_malformed();
    test_model_ops();
    return check_status();
}
