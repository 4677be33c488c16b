/* bind_files — mesh and model files from Lisp (README "Files"): write-obj, write-off, write-ply,
 * write-stl, read-off, read-obj, and save-model / load-model, which keep a solid with its
 * parts, rings, joints and pose as a Lisp form. Every writer is atomic. */
#include "bind/bind_types.h"
#include "geom/filereplace.h"
#include "bind/bind_init.h"
#include "geom/meshio.h"
#include "geom/pose.h"

#include <stdlib.h>
#include <string.h>

DEFUN("WRITE-OBJ", write_obj, 2, -1, "(solid path &key normals)",
      "Write SOLID's posed polyhedron to PATH as Wavefront OBJ: v lines, vn smooth normals\n"
      "when NORMALS is true (and s 1, so importers shade smooth), then one g line per part\n"
      "followed by its faces as f lines (1-based). A face belongs to the part owning most\n"
      "of its vertices, so part borders follow the joint rings; READ-OBJ gives the parts\n"
      "back. The file is written atomically; coordinates read back to the same doubles.\n"
      "Returns PATH.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 2, kv);
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    const char *path = bind_path(self->name, argv[1]);
    const char *const *names = bind_part_names(self->name, s);
    BIND_CHECK(self->name, mesh_write_obj(&s->m.mesh, path, bind_flag(kv[0], 0),
                                           s->m.nparts ? names : NULL, s->m.nparts));
    return argv[1];
}

DEFUN("WRITE-OFF", write_off, 2, 2, "(solid path)",
      "Write SOLID's posed polyhedron to PATH as OFF, atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    BIND_CHECK(self->name, mesh_write_off(&s->m.mesh, bind_path(self->name, argv[1])));
    return argv[1];
}

DEFUN("WRITE-PLY", write_ply, 2, -1, "(solid path &key binary)",
      "Write SOLID's posed polyhedron to PATH as PLY (binary little-endian when BINARY is\n"
      "true, else ASCII), atomically. Returns PATH.")
{
    V kv[1];
    lisp_keys(self, argc, argv, 2, kv);
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    BIND_CHECK(self->name, mesh_write_ply(&s->m.mesh, bind_path(self->name, argv[1]), bind_flag(kv[0], 0)));
    return argv[1];
}

DEFUN("WRITE-STL", write_stl, 2, 2, "(solid path)",
      "Write SOLID's posed polyhedron to PATH as binary STL, faces fanned into triangles,\n"
      "atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg(self->name, "SOLID", argv[0]);
    BIND_CHECK(self->name, mesh_write_stl(&s->m.mesh, bind_path(self->name, argv[1])));
    return argv[1];
}

/* The file's name without its folder and extension, into name[256]. */
static void base_name(const char *path, char name[256])
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t len = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base) len = (size_t)(dot - base);
    if (len >= 256) len = 255;
    memcpy(name, base, len);
    name[len] = 0;
}

/* A solid of one part, named after the file, around a mesh read from it. */
static V solid_from_mesh(const char *fn, Mesh *mesh, const char *path)
{
    char name[256];
    base_name(path, name);
    const char *names[1] = { name };
    return bind_wrap_mesh(fn, mesh, name, names, 1);
}

DEFUN("READ-OFF", read_off, 1, 1, "(path)",
      "Read an OFF file into a solid of one part (named after the file). A malformed file\n"
      "is a file-error naming its line.")
{
    const char *path = bind_path(self->name, argv[0]);
    Mesh mesh;
    BIND_CHECK(self->name, mesh_read_off(path, &mesh));
    return solid_from_mesh(self->name, &mesh, path);
}

DEFUN("READ-OBJ", read_obj, 1, 1, "(path)",
      "Read a Wavefront OBJ file (v, f and g lines; other statements skipped) into a solid.\n"
      "Each group (g NAME) is a part, named NAME, in the order the groups first hold a face;\n"
      "a vertex is in the part of most of the faces around it; faces before any g line are in\n"
      "a part named after the file, which is the one part of a file without groups. So a\n"
      "solid written by WRITE-OBJ reads back with its parts. A malformed file is a\n"
      "file-error naming its line.")
{
    const char *path = bind_path(self->name, argv[0]);
    char name[256];
    base_name(path, name);
    Mesh mesh;
    char **kn = NULL;
    int np = 0;
    BIND_CHECK(self->name, mesh_read_obj_parts(path, name, &mesh, &kn, &np));
    if (np == 0) return solid_from_mesh(self->name, &mesh, path);
    /* the names move into one buffer on the cleanup stack, so an error frees them */
    size_t bytes = sizeof(char *) * (size_t)np;
    for (int i = 0; i < np; i++) bytes += strlen(kn[i]) + 1;
    char *buf = malloc(bytes);
    if (!buf) { mesh_free_part_names(kn, np); mesh_free(&mesh); lisp_error("STORAGE-CONDITION", "%s: out of memory", self->name); }
    const char **names = (const char **)(void *)buf;
    char *at = buf + sizeof(char *) * (size_t)np;
    for (int i = 0; i < np; i++) {
        size_t n = strlen(kn[i]) + 1;
        memcpy(at, kn[i], n);
        names[i] = at;
        at += n;
    }
    mesh_free_part_names(kn, np);
    lisp_cleanup_push(free, buf);
    return bind_wrap_mesh(self->name, &mesh, name, names, np);
}

void init_bind_files(void)
{
    REGISTER(write_obj);
    REGISTER(write_off);
    REGISTER(write_ply);
    REGISTER(write_stl);
    REGISTER(read_off);
    REGISTER(read_obj);
}
