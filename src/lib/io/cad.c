/*
 * cad.c - what the CAD exchange formats share: unit names and the
 * largest coordinate.
 */
#include <math.h>
#include <string.h>

#include "cad.h"
#include "sample.h"

static const char *const unit_arg[CAD_NUNIT] = { "mm", "cm", "m", "in" };

int
cad_unit_parse(const char *s)
{
	int k;

	for (k = 0; k < CAD_NUNIT; k++)
		if (strcmp(s, unit_arg[k]) == 0)
			return k;
	return -1;
}

double
cad_max_coord(const struct dm_doc *doc)
{
	struct dm_extent x = { { 0 }, { 0 }, 0 };
	const double *P;
	double m = 0;
	size_t n;
	int j, k;

	for (j = 0; j < doc->nobj; j++) {
		P = dm_obj_points(&doc->obj[j], &n);
		extent_add(&x, 3, P, n, 4);
	}
	for (k = 0; k < 3 && x.n > 0; k++)
		m = fmax(m, fmax(fabs(x.lo[k]), fabs(x.hi[k])));
	return m;
}
