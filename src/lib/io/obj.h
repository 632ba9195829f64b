/*
 * obj.h - a Wavefront OBJ mesh read whole and written back with only its
 * vertex positions and normals changed: every other byte (texture
 * coordinates, faces, groups, materials, comments, the lines' own
 * spacing and line ends) passes through as it came (dmwarp(1)).
 *
 * What is read: "v X Y Z ..." (the first three numbers; anything after
 * them, a w or a colour, is kept as text), "vt", "vn X Y Z", and "f"
 * with corners V, V/T, V/T/N or V//N, an index counted from 1 or, when
 * negative, back from the last of its kind defined so far (-1 the last).
 * A corner must refer to an element already defined: OBJ's own order.
 * Every other line is text.  Line continuation with a backslash is not
 * read (the line after it is taken as a line of its own).
 */
#ifndef DM_OBJ_H
#define DM_OBJ_H

#include <stdio.h>

#include "dmlimits.h"
#include "err.h"
#include "out.h"

struct obj_mesh {
	const char *file;	/* borrowed: the name it was read as */
	char *text;		/* the whole input, len bytes */
	size_t len;
	long nv, nt, nn;	/* v, vt and vn lines */
	double *v;		/* 3 * nv: the positions read */
	double *n;		/* 3 * nn: the normals read */
	size_t *vat, *vend;	/* v line k: its start, the end of its Z */
	size_t *nat, *nend;	/* the same for vn lines */
	long nf, ncorner;	/* faces, and their corners together */
	long *fcorner;		/* nf + 1: face f's corners are fcorner[f] .. [f+1] - 1 */
	long *cv, *cn;		/* a corner's vertex and normal, from 0; cn -1 for none */
};

/*
 * Read the whole of f (named name in messages) into m.  -1 with e filled
 * at the line of the first error, m then empty: a number that is not
 * one, a v or vn with fewer than three, an f with fewer than three
 * corners, an index of 0, a corner naming an element not defined before
 * it, more than DM_MAXOBJB bytes, DM_MAXOBJV elements of a kind or
 * DM_MAXOBJC corners (class limit), memory or a read failing.  O(bytes).
 */
int obj_read(FILE *f, const char *name, struct obj_mesh *m, struct dm_err *e);
/* The same, the first len bytes of f already read into head (obj_sniff). */
int obj_read_head(FILE *f, const char *name, const char *head, size_t len,
    struct obj_mesh *m, struct dm_err *e);

/*
 * Whether f holds an OBJ mesh rather than a dm(5) stream: its bytes are
 * read into head (at most cap) through the blanks, comment lines and
 * empty lines before the first token, and that token; 1 when it is one
 * of the keywords v, vt, vn, vp, f, l, p, o, g, s, mtllib, usemtl (none
 * of which is dm(5)'s), else 0 (also at the end of f, on a read error,
 * and when cap runs out first).  *len: the bytes read, to hand to
 * obj_read_head or dm_read_head.  O(len).
 */
int obj_sniff(FILE *f, char *head, size_t cap, size_t *len);
void obj_free(struct obj_mesh *m);

/*
 * Area-weighted normals of the mesh with its vertices at v (3 * nv): for
 * each vn that a face with a moved vertex (vmoved[k] != 0) refers to,
 * the sum of the vector areas (Newell's method: the polygon's normal of
 * length twice its area, oriented by its corners' order) of every face
 * that refers to it, unit length, into nrm (3 * nn) with nmoved set; the
 * others (and a sum of length 0) are left as read, nmoved 0.
 * O(corners + nn), no allocation.
 */
void obj_normals(const struct obj_mesh *m, const double *v, const unsigned char *vmoved,
    double *nrm, unsigned char *nmoved);

/*
 * Write m with the v lines k for which vmoved[k] holds rewritten as
 * "v X Y Z" from v (3 * nv) followed by the rest of the line as read,
 * and so the vn lines with nmoved (nrm, 3 * nn; nmoved may be NULL for
 * none); every other byte as read.  O(bytes).
 */
void obj_write(struct dm_out *o, const struct obj_mesh *m, const double *v,
    const unsigned char *vmoved, const double *nrm, const unsigned char *nmoved);

#endif
