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
		return dm_errf(e, c->file, c->line,
		    "swept surface of %d x %d control points exceeds the limit of %ld",
		    c->n, nv, (long)DM_MAXCP);
	if (surface_alloc(s, c->n, nv, c->p, q, NULL) < 0)
		return dm_errf(e, c->file, c->line,
		    "out of memory for a surface of %d x %d control points",
		    c->n, nv);
	memcpy(s->U, c->U, sizeof(double) * (size_t)(c->n + c->p + 1));
	if (c->name != NULL && (s->name = strdup(c->name)) == NULL) {
		surface_free(s);
		return dm_errf(e, c->file, c->line, "out of memory");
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
sweep_doc(const struct dm_doc *doc, sweep_fn fn, const void *arg,
    struct dm_surface **out, int *nout, struct dm_err *e)
{
	struct dm_surface *s;
	int i, n = 0;

	*out = NULL;
	*nout = 0;
	if ((s = calloc((size_t)doc->nobj + 1, sizeof *s)) == NULL)
		return dm_errf(e, doc->file, 0, "out of memory");
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind != DM_OBJ_CURVE) {
			sweep_free(s, n);
			return dm_errf(e, ob->surface.file, ob->surface.line,
			    "a surface cannot be swept: only curves can");
		}
		if (fn(&ob->curve, arg, &s[n], e) < 0) {
			sweep_free(s, n);
			return -1;
		}
		n++;
		if (!net_finite(&s[n - 1])) {
			sweep_free(s, n);
			return dm_errf(e, ob->curve.file, ob->curve.line,
			    "the swept surface overflows a double (not finite)");
		}
	}
	*out = s;
	*nout = n;
	return 0;
}

void
sweep_free(struct dm_surface *s, int n)
{
	int i;

	for (i = 0; i < n; i++)
		surface_free(&s[i]);
	free(s);
}

int
sweep_run(const char *in, const char *out, sweep_fn fn, const void *arg,
    struct dm_err *e)
{
	struct dm_doc doc;
	struct dm_surface *s;
	struct dm_out o;
	int i, n, rc = -1;

	if (dm_read_path(in, &doc, e) < 0)
		return -1;
	if (sweep_doc(&doc, fn, arg, &s, &n, e) < 0)
		goto done;
	if (out_open(&o, out, e) == 0) {
		dm_write_header(&o);
		for (i = 0; i < n; i++)
			dm_write_surface(&o, &s[i]);
		rc = out_close(&o, 1, e);
	}
	sweep_free(s, n);
done:
	dm_doc_free(&doc);
	return rc;
}
