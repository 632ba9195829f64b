/*
 * params.c - dmeval's parameter file: plain columns, not dm(5).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "dmlimits.h"
#include "lines.h"
#include "mem.h"
#include "num.h"
#include "params.h"

int
dm_read_params(const char *path, int dim, double **vals, long **linenos,
    long *count, struct dm_err *e)
{
	long *ln = NULL;
	size_t lncap = 0;
	struct lines *in;
	struct mem_dvec d = { NULL, 0, 0 };
	FILE *f;
	const char *name = path;
	int r, i;
	double x;

	*vals = NULL;
	*count = 0;
	if (strcmp(path, "-") == 0) {
		f = stdin;
		name = "<stdin>";
	} else if ((f = fopen(path, "r")) == NULL)
		return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open: %s", strerror(errno));
	if ((in = malloc(sizeof *in)) == NULL || lines_open(in, f, name, e) < 0) {
		free(in);
		if (f != stdin)
			fclose(f);
		return dm_errc(e, DM_ENOMEM, name, 0, "out of memory");
	}
	while ((r = lines_next(in, e)) > 0) {
		if (in->ntok != dim) {
			r = dm_errf(e, name, in->lineno, "expected %d number%s on the line, found %d",
			    dim, dim > 1 ? "s" : "", in->ntok);
			break;
		}
		if (mem_reserve((void **)&ln, &lncap, d.n / (size_t)dim, sizeof *ln) < 0) {
			r = dm_errc(e, DM_ENOMEM, name, in->lineno, "out of memory");
			break;
		}
		ln[d.n / (size_t)dim] = in->lineno;
		for (i = 0; i < dim && r > 0; i++) {
			int nr = num_parse(in->tok[i], in->toklen[i], &x);
			char q[64];
			if (nr != NUM_OK)
				r = dm_errf(e, name, in->lineno, nr == NUM_RANGE ?
				    "number out of range: %s" : "not a number: %s",
				    lines_quote(in->tok[i], q, sizeof q));
			else if (mem_dvec_push(&d, x, (size_t)dim * DM_MAXCP) < 0)
				r = dm_errc(e, DM_ELIMIT, name, in->lineno, "too many parameters");
		}
		if (r < 0)
			break;
	}
	lines_close(in);
	free(in);
	if (f != stdin)
		fclose(f);
	if (r < 0) {
		free(d.v);
		free(ln);
		return -1;
	}
	*vals = d.v;
	*linenos = ln;
	*count = (long)(d.n / (size_t)dim);
	return 0;
}
