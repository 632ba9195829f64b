/*
 * sweep.c - a surface swept from a profile curve keeps the profile in u.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dmlimits.h"
#include "sweep.h"

int
sweep_alloc(const struct dm_curve *c, int nv, int q, int rational,
    struct dm_surface *s, struct dm_err *e)
{
	if ((long long)c->n * nv > DM_MAXCP)
		return dm_errc(e, DM_ELIMIT, c->file, c->line,
		    "swept surface of %d x %d control points exceeds the limit of %ld",
		    c->n, nv, (long)DM_MAXCP);
	if (surface_alloc(s, c->n, nv, c->p, q, NULL) < 0)
		return dm_errc(e, DM_ENOMEM, c->file, c->line,
		    "out of memory for a surface of %d x %d control points",
		    c->n, nv);
	memcpy(s->U, c->U, sizeof(double) * (size_t)(c->n + c->p + 1));
	if (c->name != NULL && (s->name = strdup(c->name)) == NULL) {
		surface_free(s);
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	}
	s->rational = rational;
	s->file = c->file;
	s->line = c->line;
	return 0;
}

/* A sweep of coordinates near DBL_MAX can overflow; dm(5) has no inf. */
static int
net_finite(const struct dm_surface *s)
{
	size_t i, n = 4 * (size_t)s->nu * (size_t)s->nv;

	for (i = 0; i < n; i++)
		if (!isfinite(s->P[i]))
			return 0;
	return 1;
}

int
sweep_doc(const struct dm_doc *in, sweep_fn *fn, const void *arg,
    struct dm_doc *out, struct dm_err *e)
{
	struct dm_object *o;
	int i;

	memset(out, 0, sizeof *out);
	out->file = in->file;
	if ((out->obj = calloc((size_t)in->nobj + 1, sizeof *out->obj)) == NULL)
		return dm_errc(e, DM_ENOMEM, in->file, 0, "out of memory");
	for (i = 0; i < in->nobj; i++) {
		const struct dm_object *ob = &in->obj[i];

		if (ob->kind != DM_OBJ_CURVE) {
			dm_doc_free(out);
			return dm_errf(e, ob->head.file, ob->head.line,
			    "a surface cannot be swept: only curves can");
		}
		o = &out->obj[out->nobj];
		o->kind = DM_OBJ_SURFACE;
		if (fn(&ob->curve, arg, &o->surface, e) < 0) {
			dm_doc_free(out);
			return -1;
		}
		out->nobj++;
		if (!net_finite(&o->surface)) {
			dm_doc_free(out);
			return dm_errc(e, DM_ENUMERIC, ob->head.file, ob->head.line,
			    "the swept surface overflows a double (not finite)");
		}
	}
	return 0;
}
