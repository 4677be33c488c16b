/* bind_files — mesh and model files from Lisp (SPEC 5.5): write-obj, write-off, write-ply,
 * write-stl, read-off, read-obj, and save-model / load-model, which keep a solid with its
 * parts, rings, joints and pose as a Lisp form. Every writer is atomic. */
#include "bind/bind_types.h"
#include "geom/atomic.h"
#include "geom/meshio.h"
#include "geom/pose.h"

#include <stdlib.h>
#include <string.h>

DEFUN("WRITE-OBJ", write_obj, 2, -1, "(solid path &key normals)",
      "Write SOLID's posed polyhedron to PATH as Wavefront OBJ: v lines, vn smooth normals\n"
      "when NORMALS is true, a g line per run of faces of one part, f lines (1-based). The\n"
      "file is written atomically; coordinates read back to the same doubles. Returns PATH.")
{
    static const char *const keys[] = { "NORMALS", NULL };
    V kv[1];
    lisp_parse_keys("WRITE-OBJ", argc, argv, 2, keys, kv);
    const SolidObj *s = bind_solid_arg("WRITE-OBJ", "SOLID", argv[0]);
    const char *path = bind_path("WRITE-OBJ", argv[1]);
    const char *const *names;
    V box = bind_part_names("WRITE-OBJ", s, &names);
    GC_PROTECT(box);
    BIND_CHECK("WRITE-OBJ", mesh_write_obj(&s->m.mesh, path, bind_flag(kv[0], 0),
                                           s->m.nparts ? names : NULL, s->m.nparts));
    GC_UNPROTECT(1);
    return argv[1];
}

DEFUN("WRITE-OFF", write_off, 2, 2, "(solid path)",
      "Write SOLID's posed polyhedron to PATH as OFF, atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg("WRITE-OFF", "SOLID", argv[0]);
    BIND_CHECK("WRITE-OFF", mesh_write_off(&s->m.mesh, bind_path("WRITE-OFF", argv[1])));
    return argv[1];
}

DEFUN("WRITE-PLY", write_ply, 2, -1, "(solid path &key binary)",
      "Write SOLID's posed polyhedron to PATH as PLY (binary little-endian when BINARY is\n"
      "true, else ASCII), atomically. Returns PATH.")
{
    static const char *const keys[] = { "BINARY", NULL };
    V kv[1];
    lisp_parse_keys("WRITE-PLY", argc, argv, 2, keys, kv);
    const SolidObj *s = bind_solid_arg("WRITE-PLY", "SOLID", argv[0]);
    BIND_CHECK("WRITE-PLY", mesh_write_ply(&s->m.mesh, bind_path("WRITE-PLY", argv[1]), bind_flag(kv[0], 0)));
    return argv[1];
}

DEFUN("WRITE-STL", write_stl, 2, 2, "(solid path)",
      "Write SOLID's posed polyhedron to PATH as binary STL, faces fanned into triangles,\n"
      "atomically. Returns PATH.")
{
    const SolidObj *s = bind_solid_arg("WRITE-STL", "SOLID", argv[0]);
    BIND_CHECK("WRITE-STL", mesh_write_stl(&s->m.mesh, bind_path("WRITE-STL", argv[1])));
    return argv[1];
}

/* A solid of one part, named after the file, around a mesh read from it. */
static V solid_from_mesh(const char *fn, Mesh *mesh, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t len = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base) len = (size_t)(dot - base);
    char name[256];
    if (len >= sizeof name) len = sizeof name - 1;
    memcpy(name, base, len);
    name[len] = 0;
    const char *names[1] = { name };
    return bind_wrap_mesh(fn, mesh, name, names, 1);
}

DEFUN("READ-OFF", read_off, 1, 1, "(path)",
      "Read an OFF file into a solid of one part (named after the file). A malformed file\n"
      "is a file-error naming its line.")
{
    const char *path = bind_path("READ-OFF", argv[0]);
    Mesh mesh;
    BIND_CHECK("READ-OFF", mesh_read_off(path, &mesh));
    return solid_from_mesh("READ-OFF", &mesh, path);
}

DEFUN("READ-OBJ", read_obj, 1, 1, "(path)",
      "Read a Wavefront OBJ file (v and f lines; other statements skipped) into a solid of\n"
      "one part (named after the file). A malformed file is a file-error naming its line.")
{
    const char *path = bind_path("READ-OBJ", argv[0]);
    Mesh mesh;
    BIND_CHECK("READ-OBJ", mesh_read_obj(path, &mesh));
    return solid_from_mesh("READ-OBJ", &mesh, path);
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
