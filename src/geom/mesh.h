/* mesh.h — the geometry kernel's shared types: a polygon mesh as flat arrays, and the
 * modeller's solid (a mesh plus parts, rings, named faces and joints). Plain C: nothing
 * here knows about Lisp. Every kernel file includes this header. */
#ifndef DESSIN_MESH_H
#define DESSIN_MESH_H

#include <stddef.h>

/* ----- errors ----------------------------------------------------------------------------
 * Fallible kernel functions return 0 on success or one of these codes, and leave a message
 * for geom_error_message(). The message says what is wrong ("face 3 is listed twice",
 * "a.off: line 6: ...") and never names the function that failed or its caller; the binding
 * turns the code into the Lisp condition of its kind and puts the Lisp name in front, once
 * ("CONNECTION: face 3 is listed twice"). */
enum {
    GEOM_OK = 0,
    GEOM_EINVAL,     /* bad geometry: degenerate plate, open mesh, unknown face name ... -> geometry-error */
    GEOM_ENOMEM,     /* allocation failed                                            -> storage-condition */
    GEOM_ETOOBIG,    /* result would exceed the face limit                           -> storage-condition */
    GEOM_EIO,        /* a file could not be opened, written or renamed               -> file-error */
    GEOM_EFORMAT,    /* a malformed mesh file (the message names the line)           -> file-error */
    GEOM_EINTR       /* stopped by Ctrl-C (base/interrupt.h), nothing half-made kept   -> "interrupted" */
};
int geom_fail(int code, const char *fmt, ...);   /* sets the message, returns code */

/* The face limit a result is held to unless its caller is given another (subdivision's
 * default, a joint region refined for the volume rule). */
#define GEOM_MAX_FACES 20000000LL
const char *geom_error_message(void);

/* ----- mesh ------------------------------------------------------------------------------
 * Faces are vertex loops of any degree >= 3, counter-clockwise seen from outside.
 * Face f's vertices are fv[fstart[f] .. fstart[f+1]-1]; fstart has nf+1 entries. */
typedef struct Mesh {
    int nv, nf;
    double *xyz;     /* 3*nv coordinates */
    int *fstart;     /* nf+1 offsets into fv */
    int *fv;         /* fstart[nf] vertex indices */
    int *vpart;      /* nv part ids (see Model), or NULL */
} Mesh;

#define MESH_DEGREE(m, f) ((m)->fstart[(f) + 1] - (m)->fstart[(f)])
#define MESH_FACE(m, f)   ((m)->fv + (m)->fstart[(f)])

void mesh_free(Mesh *m);                       /* frees the arrays (large ones are kept for
                                                  reuse, recycle.h), zeroes the struct */
int  mesh_copy(const Mesh *src, Mesh *dst);    /* deep copy */
/* The bytes of memory m's arrays hold (xyz, fstart, fv, vpart), for a collector that must
 * know what an object holding the mesh costs. */
size_t mesh_bytes(const Mesh *m);

/* ----- solid (the modeller's object) -----------------------------------------------------
 * A Model is a closed oriented polyhedron -- the control polyhedron -- in its rest pose and
 * its posed pose, with what the modeller knows about it:
 *   parts   named pieces; every vertex belongs to one part (vpart[v] >= 0) or to the ring
 *           of one joint j (vpart[v] == -1 - j)
 *   rings   vertex loops each plate left in the solid, with their role; ring order along a
 *           part is `seq` (skin order, 0 at the part's :start end)
 *   named   faces that can still be connected (":start", ":end", connection faces)
 *   joints  the tree of joints, each between a parent part and a child part. */
enum RingRole { RING_PLATE, RING_CONTROL, RING_CONNECTION, RING_JOINT };

typedef struct Ring {
    int role;        /* RingRole */
    int owner;       /* part index, or joint index for RING_JOINT */
    int seq;         /* position along the owning part, 0 = the part's first plate */
    int n;           /* loop length */
    int *v;          /* n vertex indices, in plate order */
} Ring;

typedef struct Part {
    char *name;
    int joint;       /* the joint this part hangs below (moves with), -1 for the trunk group */
} Part;

typedef struct NamedFace {
    char *name;      /* e.g. "start", "end", "left-shoulder"; compared without case */
    int face;        /* face index in mesh */
} NamedFace;

enum { AXIS_X = 1, AXIS_Y = 2, AXIS_Z = 4 };

typedef struct Joint {
    char *name;
    int ring;                /* its RING_JOINT ring */
    int parent_part, child_part;
    int parent_ring, child_ring;   /* the connection rings of those parts adjacent to it */
    double pivot[3];         /* rest-pose rotation origin */
    double coefficient;      /* the ring turns by coefficient x the joint angles */
    int axes;                /* AXIS_* mask of allowed axes */
    double limits[3][2];     /* [axis][min,max] in degrees */
    double angle[3];         /* current angles about x, y, z, degrees */
    double muscle_scale;     /* the muscle effect's lengths (its shifts) are multiplied by it:
                                1 takes them as given, a figure built at another size gives
                                its size, and scaling the solid scales it; > 0 */
    double shift[3];         /* posed: how far the pivot the joint turns about stands from
                                `pivot` (parent's rest frame), as the muscle effect gave it
                                for the current angles; 0 at rest */
    int volume_level;        /* hold the volume of the region after this many subdivisions */
    int level_given;         /* 1: volume_level was chosen for this joint; 0: it follows the
                                default level posing is given (pose_default_volume_level) */
} Joint;

typedef struct Model {
    Mesh mesh;               /* posed positions in mesh.xyz, part ids in mesh.vpart */
    double *rest;            /* 3*nv rest-pose positions */
    int nparts;  Part *parts;
    int nrings;  Ring *rings;
    int nnamed;  NamedFace *named;
    int njoints; Joint *joints;
} Model;

void model_free(Model *m);
/* The bytes of memory m holds: its mesh (mesh_bytes), rest positions, and the arrays of parts,
 * rings, named faces and joints with the names and vertex loops they own. */
size_t model_bytes(const Model *m);
int  model_copy(const Model *src, Model *dst);
/* Allocates the arrays of a new model's polyhedron, contents undefined: xyz, rest and vpart
 * for nv vertices, fstart and fv for nf faces of ncorners corners in all; sets nv and nf.
 * GEOM_ENOMEM (no message: the caller names itself) leaves what it got for model_free. */
int  model_alloc(Model *m, int nv, int nf, int ncorners);

#endif
