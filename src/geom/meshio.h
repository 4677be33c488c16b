/* meshio.h — mesh files: OFF, OBJ, PLY (ASCII and binary little-endian) and binary STL
 * writers; OFF and OBJ readers. Coordinates are written by numfmt_plain, the shortest text
 * that reads back to the same double, so write -> read gives identical coordinates.
 *
 * Writing is atomic (atomic.h): the text goes to a temporary file beside PATH that is
 * renamed over PATH only once complete; on any failure the temporary is removed and an
 * existing PATH is left untouched (GEOM_EIO, the message naming the file and the reason).
 * Readers return GEOM_EIO when the file cannot be read and GEOM_EFORMAT for malformed
 * content, the message naming the line: "mesh_read_off: a.off: line 7: ...". */
#ifndef DESSIN_MESHIO_H
#define DESSIN_MESHIO_H

#include "geom/mesh.h"

int mesh_write_off(const Mesh *m, const char *path);

/* `v` lines, `vn` lines when normals (smooth: per vertex the normalised sum of its faces'
 * area vectors; faces then read `f a//a b//b ...`), and when part_names is given a `g NAME`
 * line before each run of faces of one part. A face belongs to the part of its first vertex
 * with vpart >= 0 (vertices of joint rings have none); a face with none is in group
 * "joint". Faces keep their order, indices are 1-based. */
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
 * statements (vt, vn, g, o, s, usemtl, mtllib, l ...) are skipped. vpart is NULL. */
int mesh_read_off(const char *path, Mesh *out);
int mesh_read_obj(const char *path, Mesh *out);

/* The same parsers over text in memory; `name` stands for the file in messages. */
int mesh_parse_off(const char *text, size_t len, const char *name, Mesh *out);
int mesh_parse_obj(const char *text, size_t len, const char *name, Mesh *out);

#endif
