/* meshio.h — mesh files: OFF, OBJ, PLY (ASCII and binary little-endian) and binary STL
 * writers; OFF and OBJ readers. Coordinates are written by numfmt_plain, the shortest text
 * that reads back to the same double, so write -> read gives identical coordinates.
 *
 * Writing is atomic (filereplace.h): the text goes to a temporary file beside PATH that is
 * renamed over PATH only once complete; on any failure the temporary is removed and an
 * existing PATH is left untouched (GEOM_EIO, the message naming the file and the reason).
 * Readers return GEOM_EIO when the file cannot be read and GEOM_EFORMAT for malformed
 * content, the message naming the line: "mesh_read_off: a.off: line 7: ...". */
#ifndef DESSIN_MESHIO_H
#define DESSIN_MESHIO_H

#include "geom/mesh.h"

int mesh_write_off(const Mesh *m, const char *path);

/* `v` lines, `vn` lines when normals (smooth: per vertex the normalised sum of its faces'
 * area vectors; faces then read `f a//a b//b ...`, after an `s 1` line so that importers
 * shade them smooth), and when part_names is given one `g NAME` line per part before the
 * faces of that part. A face belongs to the part owning most of its vertices (ties to the
 * lower part index; vertices of joint rings have vpart < 0 and count for none), so part
 * borders follow the joint rings; a face with no part vertex is in a last group "joint".
 * The faces are written part by part, in their order within each part; indices are
 * 1-based. */
int mesh_write_obj(const Mesh *m, const char *path, int normals,
                   const char *const *part_names, int nparts);

/* Vertices as double x, y, z; faces as a list with a uchar count (int when a face has more
 * than 255 vertices) of int indices. */
int mesh_write_ply(const Mesh *m, const char *path, int binary);

/* Binary STL: every face fanned into triangles (v0, vi, vi+1) with the triangle's unit
 * normal (0 for a degenerate triangle), coordinates as float. */
int mesh_write_stl(const Mesh *m, const char *path);

/* Readers: any face degree >= 3. OFF: the "OFF" header (also COFF, NOFF, STOFF ..., whose
 * extra values are ignored; not binary OFF), counts on it or on the next line,
 * `#` comments, extra values after a vertex or face (colours) ignored. OBJ: `v` (extra
 * values ignored), `f` with a, a/b, a/b/c, a//c forms (texture and normal indices
 * ignored), negative indices counting back from the last vertex, `#` comments; other
 * statements (vt, vn, o, s, usemtl, mtllib, l ...) are skipped, and so is `g` by
 * mesh_read_obj. vpart is NULL. */
int mesh_read_off(const char *path, Mesh *out);
int mesh_read_obj(const char *path, Mesh *out);

/* The OBJ reader that turns groups into parts: each `g NAME` line (NAME the rest of the
 * line) starts or resumes the group NAME; faces before the first `g`, or after a bare
 * `g`, are in a group named dflt. *part_names gets the groups' names in the order they
 * first hold a face (free with mesh_free_part_names), *nparts their
 * number, and out->vpart each vertex's group: the group of most of the faces around it
 * (ties to the earlier group). A file without `g` lines gives no parts (*nparts 0,
 * vpart NULL), as mesh_read_obj. */
int mesh_read_obj_parts(const char *path, const char *dflt, Mesh *out, char ***part_names, int *nparts);
int mesh_parse_obj_parts(const char *text, size_t len, const char *name, const char *dflt,
                         Mesh *out, char ***part_names, int *nparts);
void mesh_free_part_names(char **names, int n);

/* The same parsers over text in memory; `name` stands for the file in messages. */
int mesh_parse_off(const char *text, size_t len, const char *name, Mesh *out);
int mesh_parse_obj(const char *text, size_t len, const char *name, Mesh *out);

#endif
