/*
 * dmlimits.h - the documented limits of the dm toolchain (man/dm.5).
 * They bound stack arrays in the evaluators and every allocation that an
 * input can ask for, so no input can make a tool allocate without bound.
 */
#ifndef DM_LIMITS_H
#define DM_LIMITS_H

#define DM_MAXDEG	24		/* highest degree of a curve or surface */
#define DM_MAXLINE	4096		/* longest input line, in bytes, LF included */
#define DM_MAXCP	50000000L	/* most control points of a curve (and a surface net) */
#define DM_MAXNAME	200		/* longest object name, in bytes */
/* An OBJ mesh read whole (io/obj.h, dmwarp(1)): */
#define DM_MAXOBJV	2000000L	/* most v, vt or vn lines of each kind */
#define DM_MAXOBJC	12000000L	/* most face corners, all faces together */
#define DM_MAXOBJB	(256L << 20)	/* longest mesh, in bytes */

#endif
