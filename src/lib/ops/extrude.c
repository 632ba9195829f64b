/*
 * extrude.c - the translational sweep (general cylinder, The NURBS Book
 * sec. 8.3): S(u, v) = C(u) + v d, exact for rational profiles because
 * both rows carry the profile's weights.
 */
#include <math.h>

#include "extrude.h"
#include "sweep.h"

int
extrude_check(const double d[3], struct dm_err *e)
{
	int k;

	for (k = 0; k < 3; k++)
		if (!isfinite(d[k]))
			return dm_errf(e, NULL, 0, "extrusion vector is not finite");
	if (d[0] == 0 && d[1] == 0 && d[2] == 0)
		return dm_errf(e, NULL, 0, "extrusion vector is zero");
	return 0;
}

int
extrude_curve(const struct dm_curve *c, const double d[3],
    struct dm_surface *s, struct dm_err *e)
{
	int i, k;

	if (extrude_check(d, e) < 0 || sweep_alloc(c, 2, 1, c->rational, s, e) < 0)
		return -1;
	s->V[0] = s->V[1] = 0;
	s->V[2] = s->V[3] = 1;
	for (i = 0; i < c->n; i++) {
		const double *p = c->P + 4 * i;
		double *q = s->P + 8 * (long)i;

		for (k = 0; k < 4; k++)
			q[k] = q[4 + k] = p[k];
		for (k = 0; k < 3; k++)
			q[4 + k] += d[k];
	}
	return 0;
}

static int
extrude_one(const struct dm_curve *c, const void *arg, struct dm_surface *s,
    struct dm_err *e)
{
	const struct extrude_opts *a = arg;

	return extrude_curve(c, a->d, s, e);
}

int
extrude_doc(const struct dm_doc *in, const void *opts, struct dm_doc *out,
    struct dm_err *e)
{
	return sweep_doc(in, extrude_one, opts, out, e);
}
