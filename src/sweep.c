/*
 * sweep.c - a surface swept from a profile curve keeps the profile in u.
 */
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
