/*
 * knotop.c - dmknot's document operation: the knot operations of
 * geom/knot.h on every curve and surface in the fixed order insert,
 * elevate, remove, split; records follow their curve.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dmlimits.h"
#include "invert.h"
#include "knot.h"
#include "knotop.h"
#include "mem.h"

struct outv {
	struct dm_doc *doc;
	size_t cap;
};

/* A new empty object at the end of out: NULL when memory ran out. */
static struct dm_object *
push(struct outv *o)
{
	struct dm_object *ob;

	if (mem_reserve((void **)&o->doc->obj, &o->cap, (size_t)o->doc->nobj, sizeof *ob) < 0)
		return NULL;
	ob = &o->doc->obj[o->doc->nobj++];
	memset(ob, 0, sizeof *ob);
	return ob;
}

/* Replace *c by what fn made of it (fn failed: -1, *c kept for the caller to free). */
#define STEP(call, cur, next, freefn) \
	do { if ((call) < 0) return -1; freefn(cur); *(cur) = (next); } while (0)

static int
curve_steps(const struct knotop_opts *op, struct dm_curve *c, struct knotop_report *rep,
    struct dm_err *e)
{
	struct dm_curve t;

	if (op->nx > 0)
		STEP(knot_refine(c, op->X, op->nx, &t, e), c, t, curve_free);
	if (op->deg > 0 && op->deg < c->p)
		return dm_errf(e, c->file, c->line, "degree %d is below the curve's degree %d",
		    op->deg, c->p);
	if (op->deg > c->p)
		STEP(knot_elevate(c, op->deg - c->p, &t, e), c, t, curve_free);
	if (op->tol > 0)
		STEP(knot_remove_all(c, op->tol, &t, &rep->removed, &rep->bound, e), c, t, curve_free);
	return 0;
}

static int
surface_steps(const struct knotop_opts *op, struct dm_surface *s, struct knotop_report *rep,
    struct dm_err *e)
{
	struct dm_surface t;
	int d, removed;
	double bound;

	for (d = 0; d < 2; d++) {
		enum knot_dir dir = d ? KNOT_V : KNOT_U;
		int p = d ? s->q : s->p;

		if (!(op->dirs & (1 << d)))
			continue;
		if (op->nx > 0)
			STEP(knot_surface_refine(s, dir, op->X, op->nx, &t, e), s, t, surface_free);
		if (op->deg > 0 && op->deg < p)
			return dm_errf(e, s->file, s->line,
			    "degree %d is below the surface's degree %d in %c", op->deg, p, "uv"[d]);
		if (op->deg > p)
			STEP(knot_surface_elevate(s, dir, op->deg - p, &t, e), s, t, surface_free);
	}
	for (d = 0; d < 2 && op->tol > 0; d++) {
		if (!(op->dirs & (1 << d)))
			continue;
		STEP(knot_surface_remove_all(s, d ? KNOT_V : KNOT_U, op->tol - rep->bound, &t,
		    &removed, &bound, e), s, t, surface_free);
		rep->removed += removed;
		rep->bound += bound;
	}
	return 0;
}

/* NAME.j for piece j, when the object has a name. */
static int
piece_name(const struct dm_head *h, int j, char **name, struct dm_err *e)
{
	char buf[DM_MAXNAME + 32];

	free(*name);
	*name = NULL;
	if (h->name == NULL)
		return 0;
	snprintf(buf, sizeof buf, "%.*s.%d", DM_MAXNAME, h->name, j);
	if (strlen(buf) > DM_MAXNAME)
		return dm_errc(e, DM_ELIMIT, h->file, h->line,
		    "the name of piece %s is longer than %d bytes", buf, DM_MAXNAME);
	if ((*name = strdup(buf)) == NULL)
		return dm_errc(e, DM_ENOMEM, h->file, h->line, "out of memory");
	return 0;
}

/* The piece of c whose span holds t: the left one at a break.  O(n). */
static int
piece_of(const struct dm_curve *c, double t)
{
	int s, j = 0, last = 0;

	for (s = c->p; s < c->n; s++)
		if (c->U[s] < c->U[s + 1]) {
			last = j;
			if (c->U[s + 1] >= t)
				return j;
			j++;
		}
	return last;
}

/*
 * The records and stiffness of in onto ob, which came of it: all of them,
 * or (piece >= 0) those whose parameter is in that piece of whole.
 */
static int
carry(const struct dm_object *in, struct dm_object *ob, const struct dm_curve *whole,
    int piece, struct dm_err *e)
{
	int k;

	if (in->kind != DM_OBJ_CURVE)
		return 0;
	if (in->nrec > 0 && (ob->rec = malloc((size_t)in->nrec * sizeof *ob->rec)) == NULL)
		return dm_errc(e, DM_ENOMEM, in->head.file, in->head.line, "out of memory");
	for (k = 0; k < in->nrec; k++) {
		const struct dm_record *r = &in->rec[k];
		double t = r->kind == DM_REC_DRAG ? curve_invert(whole, r->from, NULL) : r->t;

		if (piece < 0 || piece_of(whole, t) == piece)
			ob->rec[ob->nrec++] = *r;
	}
	if (in->stiff != NULL && ob->curve.p == in->curve.p && ob->curve.n == in->curve.n &&
	    memcmp(ob->curve.U, in->curve.U, sizeof(double) * (size_t)(in->curve.n + in->curve.p + 1)) == 0) {
		size_t nk = (size_t)in->stiff->n * (size_t)(in->stiff->p + 1);

		if ((ob->stiff = malloc(sizeof *ob->stiff)) == NULL)
			return dm_errc(e, DM_ENOMEM, in->head.file, in->head.line, "out of memory");
		*ob->stiff = *in->stiff;
		if ((ob->stiff->K = mem_alloc(nk, sizeof(double))) == NULL)
			return dm_errc(e, DM_ENOMEM, in->head.file, in->head.line, "out of memory");
		memcpy(ob->stiff->K, in->stiff->K, nk * sizeof(double));
	}
	return 0;
}

int
knotop_carry(const struct dm_object *in, struct dm_object *ob, struct dm_err *e)
{
	return carry(in, ob, &in->curve, -1, e);
}

/* The Bezier pieces of the curve c, each an object of out. */
static int
split_curve(const struct dm_object *in, const struct dm_curve *c, struct outv *o,
    struct knotop_report *rep, struct dm_err *e)
{
	int j, n = knot_npieces(c);

	for (j = 0; j < n; j++) {
		struct dm_object *ob = push(o);

		if (ob == NULL)
			return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
		ob->kind = DM_OBJ_CURVE;
		if (knot_piece(c, j, &ob->curve, e) < 0) {
			o->doc->nobj--;
			return -1;
		}
		rep->after += (size_t)ob->curve.n;
		if (piece_name(&in->head, j, &ob->curve.name, e) < 0 || carry(in, ob, c, j, e) < 0)
			return -1;
	}
	rep->pieces = n;
	return 0;
}

/* The Bezier patches (or strips, in the directions of dirs) of s. */
static int
split_surface(const struct dm_object *in, const struct dm_surface *s, int dirs,
    struct outv *o, struct knotop_report *rep, struct dm_err *e)
{
	int nu = dirs & 1 ? knot_surface_npieces(s, KNOT_U) : 1, i, j, nv, k = 0;
	struct dm_surface strip;

	for (i = 0; i < nu; i++) {
		if (dirs & 1 ? knot_surface_piece(s, KNOT_U, i, &strip, e) < 0 :
		    knot_surface_refine(s, KNOT_U, NULL, 0, &strip, e) < 0)
			return -1;
		nv = dirs & 2 ? knot_surface_npieces(&strip, KNOT_V) : 1;
		for (j = 0; j < nv; j++) {
			struct dm_object *ob = push(o);
			int rc;

			if (ob == NULL) {
				surface_free(&strip);
				return dm_errc(e, DM_ENOMEM, s->file, s->line, "out of memory");
			}
			ob->kind = DM_OBJ_SURFACE;
			rc = dirs & 2 ? knot_surface_piece(&strip, KNOT_V, j, &ob->surface, e) :
			    knot_surface_refine(&strip, KNOT_V, NULL, 0, &ob->surface, e);
			if (rc < 0)
				o->doc->nobj--;
			if (rc < 0 || piece_name(&in->head, k++, &ob->surface.name, e) < 0) {
				surface_free(&strip);
				return -1;
			}
			rep->after += (size_t)ob->surface.nu * (size_t)ob->surface.nv;
		}
		surface_free(&strip);
	}
	rep->pieces = k;
	return 0;
}

/* One object of the input: its operations, then its object(s) in out. */
static int
one(const struct dm_object *in, const struct knotop_opts *op, struct outv *o,
    struct knotop_report *rep, struct dm_err *e)
{
	struct dm_object w;
	struct dm_object *ob;
	int rc;

	memset(&w, 0, sizeof w);
	w.kind = in->kind;
	if (in->kind == DM_OBJ_CURVE) {
		if (knot_refine(&in->curve, NULL, 0, &w.curve, e) < 0)
			return -1;
		rc = curve_steps(op, &w.curve, rep, e);
	} else {
		if (knot_surface_refine(&in->surface, KNOT_U, NULL, 0, &w.surface, e) < 0)
			return -1;
		rc = surface_steps(op, &w.surface, rep, e);
	}
	if (rc == 0 && op->split)
		rc = in->kind == DM_OBJ_CURVE ? split_curve(in, &w.curve, o, rep, e) :
		    split_surface(in, &w.surface, op->dirs, o, rep, e);
	if (rc < 0 || op->split) {
		if (in->kind == DM_OBJ_CURVE)
			curve_free(&w.curve);
		else
			surface_free(&w.surface);
		return rc;
	}
	if ((ob = push(o)) == NULL) {
		if (in->kind == DM_OBJ_CURVE)
			curve_free(&w.curve);
		else
			surface_free(&w.surface);
		return dm_errc(e, DM_ENOMEM, in->head.file, in->head.line, "out of memory");
	}
	*ob = w;
	rep->after = in->kind == DM_OBJ_CURVE ? (size_t)w.curve.n :
	    (size_t)w.surface.nu * (size_t)w.surface.nv;
	rep->pieces = 1;
	return carry(in, ob, &in->curve, -1, e);
}

int
knotop_doc(const struct dm_doc *in, const void *opts, struct dm_doc *out,
    struct dm_err *e)
{
	const struct knotop_opts *op = opts;
	struct outv o = { out, 0 };
	int i;

	memset(out, 0, sizeof *out);
	out->file = in->file;
	if (dm_doc_placed(in, e) < 0)
		return -1;
	for (i = 0; i < in->nobj; i++) {
		struct knotop_report rep = { &in->obj[i], 0, 0, 0, 0, 0 };

		dm_obj_points(&in->obj[i], &rep.before);
		if (one(&in->obj[i], op, &o, &rep, e) < 0) {
			dm_doc_free(out);
			return -1;
		}
		if (op->report != NULL)
			op->report(op->arg, &rep);
	}
	return 0;
}
