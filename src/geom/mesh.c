/* mesh.c — the kernel's one error path (geom_fail / geom_error_message) and the life cycle
 * of the shared types: freeing and deep-copying meshes and models. Every copy either
 * succeeds completely or leaves the destination zeroed, so callers never see half a copy. */
#include "geom/mesh.h"
#include "geom/recycle.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One message per thread, so a kernel used from two threads keeps each failure's text. */
static _Thread_local char geom_message[512];

int geom_fail(int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(geom_message, sizeof geom_message, fmt, ap);
    va_end(ap);
    return code;
}

const char *geom_error_message(void)
{
    return geom_message;
}

void mesh_free(Mesh *m)
{
    if (!m) return;
    recycle_free(m->xyz);
    recycle_free(m->fstart);
    recycle_free(m->fv);
    recycle_free(m->vpart);
    memset(m, 0, sizeof *m);
}

/* malloc that copies n bytes of src; NULL src or n == 0 gives NULL with *ok untouched. */
static void *dup_bytes(const void *src, size_t n, int *ok)
{
    if (!src || n == 0) return NULL;
    void *p = malloc(n);
    if (!p) { *ok = 0; return NULL; }
    memcpy(p, src, n);
    return p;
}

static char *dup_string(const char *s, int *ok)
{
    if (!s) return NULL;
    return dup_bytes(s, strlen(s) + 1, ok);
}

/* A copy of the n structs of `size` bytes at src, each owning the string at offset `name`,
 * which is copied too. *count is set only once the array exists, and the strings are NULL
 * until copied, so model_free never walks garbage. */
static void *dup_named(const void *src, int n, size_t size, size_t name, int *count, int *ok)
{
    char *a = dup_bytes(src, (size_t)n * size, ok);
    if (!a) return NULL;
    *count = n;
    for (int i = 0; i < n; i++) *(char **)(a + (size_t)i * size + name) = NULL;
    for (int i = 0; i < n; i++)
        *(char **)(a + (size_t)i * size + name) = dup_string(*(char *const *)((const char *)src + (size_t)i * size + name), ok);
    return a;
}

int mesh_copy(const Mesh *src, Mesh *dst)
{
    Mesh m = {0};
    int ok = 1;
    if (!src || !dst || src->nv < 0 || src->nf < 0)
        return geom_fail(GEOM_EINVAL, "bad mesh argument");
    m.nv = src->nv;
    m.nf = src->nf;
    m.xyz = dup_bytes(src->xyz, 3 * (size_t)src->nv * sizeof(double), &ok);
    if (src->fstart) {
        m.fstart = dup_bytes(src->fstart, ((size_t)src->nf + 1) * sizeof(int), &ok);
        m.fv = dup_bytes(src->fv, (size_t)src->fstart[src->nf] * sizeof(int), &ok);
    }
    m.vpart = dup_bytes(src->vpart, (size_t)src->nv * sizeof(int), &ok);
    if (!ok) {
        mesh_free(&m);
        memset(dst, 0, sizeof *dst);
        return geom_fail(GEOM_ENOMEM, "out of memory (%d vertices, %d faces)",
                         src->nv, src->nf);
    }
    *dst = m;
    return GEOM_OK;
}

int model_alloc(Model *m, int nv, int nf, int ncorners)
{
    /* at least one element each, so that an empty array is not taken for a failure */
    size_t v = nv > 0 ? (size_t)nv : 1, c = ncorners > 0 ? (size_t)ncorners : 1;
    m->mesh.nv = nv;
    m->mesh.nf = nf;
    m->mesh.xyz = malloc(sizeof(double) * 3 * v);
    m->rest = malloc(sizeof(double) * 3 * v);
    m->mesh.vpart = malloc(sizeof(int) * v);
    m->mesh.fstart = malloc(sizeof(int) * ((size_t)nf + 1));
    m->mesh.fv = malloc(sizeof(int) * c);
    if (!m->mesh.xyz || !m->rest || !m->mesh.vpart || !m->mesh.fstart || !m->mesh.fv)
        return GEOM_ENOMEM;
    return GEOM_OK;
}

void model_free(Model *m)
{
    if (!m) return;
    mesh_free(&m->mesh);
    free(m->rest);
    for (int i = 0; i < m->nparts; i++) free(m->parts[i].name);
    free(m->parts);
    for (int i = 0; i < m->nrings; i++) free(m->rings[i].v);
    free(m->rings);
    for (int i = 0; i < m->nnamed; i++) free(m->named[i].name);
    free(m->named);
    for (int i = 0; i < m->njoints; i++) free(m->joints[i].name);
    free(m->joints);
    memset(m, 0, sizeof *m);
}

size_t mesh_bytes(const Mesh *m)
{
    size_t nv = m->nv > 0 ? (size_t)m->nv : 0, nf = m->nf > 0 ? (size_t)m->nf : 0;
    size_t b = m->xyz ? 3 * nv * sizeof(double) : 0;
    if (m->fstart) b += (nf + 1) * sizeof(int) + (m->fv ? (size_t)m->fstart[nf] * sizeof(int) : 0);
    if (m->vpart) b += nv * sizeof(int);
    return b;
}

/* the bytes of a name: its text and terminator, or nothing */
static size_t name_bytes(const char *s) { return s ? strlen(s) + 1 : 0; }

size_t model_bytes(const Model *m)
{
    size_t b = mesh_bytes(&m->mesh);
    if (m->rest && m->mesh.nv > 0) b += 3 * (size_t)m->mesh.nv * sizeof(double);
    for (int i = 0; i < m->nparts; i++) b += sizeof(Part) + name_bytes(m->parts[i].name);
    for (int i = 0; i < m->nrings; i++) b += sizeof(Ring) + (size_t)(m->rings[i].n > 0 ? m->rings[i].n : 0) * sizeof(int);
    for (int i = 0; i < m->nnamed; i++) b += sizeof(NamedFace) + name_bytes(m->named[i].name);
    for (int i = 0; i < m->njoints; i++) b += sizeof(Joint) + name_bytes(m->joints[i].name);
    return b;
}

int model_copy(const Model *src, Model *dst)
{
    Model m = {0};
    int ok = 1;
    if (!src || !dst || src->nparts < 0 || src->nrings < 0 || src->nnamed < 0 || src->njoints < 0)
        return geom_fail(GEOM_EINVAL, "bad model argument");
    int rc = mesh_copy(&src->mesh, &m.mesh);
    if (rc) {
        memset(dst, 0, sizeof *dst);
        return rc;
    }
    m.rest = dup_bytes(src->rest, 3 * (size_t)src->mesh.nv * sizeof(double), &ok);

    /* Copy the arrays of structs first, then replace each owned pointer in them; the
     * counts are set only once the array exists, so model_free never walks garbage. */
    m.parts = dup_named(src->parts, src->nparts, sizeof(Part), offsetof(Part, name), &m.nparts, &ok);
    m.rings = dup_bytes(src->rings, (size_t)src->nrings * sizeof(Ring), &ok);
    if (m.rings) {
        m.nrings = src->nrings;
        for (int i = 0; i < m.nrings; i++) m.rings[i].v = NULL;
        for (int i = 0; i < m.nrings; i++)
            m.rings[i].v = dup_bytes(src->rings[i].v, (size_t)src->rings[i].n * sizeof(int), &ok);
    }
    m.named = dup_named(src->named, src->nnamed, sizeof(NamedFace), offsetof(NamedFace, name), &m.nnamed, &ok);
    m.joints = dup_named(src->joints, src->njoints, sizeof(Joint), offsetof(Joint, name), &m.njoints, &ok);
    if (!ok) {
        model_free(&m);
        memset(dst, 0, sizeof *dst);
        return geom_fail(GEOM_ENOMEM, "out of memory");
    }
    *dst = m;
    return GEOM_OK;
}
