/*
 * dmwarp - move an OBJ mesh by curves: each vertex bound to the nearest
 * points of the rest curves, posed by the curves' displacements, and
 * keyframes between poses (Huang & Yan's facial animation by NURBS
 * curves; ops/warp.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "format.h"
#include "lines.h"
#include "mem.h"
#include "num.h"
#include "obj.h"
#include "warp.h"

#define MAXFRAMES 100000L	/* most frames from one pose to the next */

static const char usage[] =
    "dmwarp [-n FRAMES] [-R RADIUS] [-M MEMBERSHIP] [-v] [-o OUT|PATTERN]\n"
    "              REST.dm POSE.dm [POSE.dm ...]";

struct opts {
	const char *memb, *out;
	double R;
	long n;
	int verbose;
};

/* An output name pattern: pre, a number of width (zero-filled when zero), post. */
struct pattern {
	char pre[1024], post[1024];
	int width, zero;
};

static void
parse(int argc, char *argv[], struct opts *op)
{
	int ch;

	while ((ch = cli_getopt(argc, argv, "M:R:hn:o:v", usage, NULL)) != -1) {
		switch (ch) {
		case 'M':
			op->memb = optarg;
			break;
		case 'R':
			if (cli_double(optarg, &op->R) < 0 || !(op->R > 0))
				cli_badarg(usage, ch, optarg, "a radius above 0");
			break;
		case 'n':
			if (cli_int(optarg, 1, MAXFRAMES, &op->n) < 0)
				cli_badarg(usage, ch, optarg, "a count from 1 to %ld", MAXFRAMES);
			break;
		case 'o':
			op->out = optarg;
			break;
		case 'v':
			op->verbose = 1;
			break;
		}
	}
	if (argc - optind < 2)
		cli_usage(usage, "a rest file and at least one pose");
}

/*
 * Split s at its one conversion %d, %Nd or %0Nd (%% is a '%'): 0, or -1
 * when there is not exactly one, or another conversion.
 */
static int
parse_pattern(const char *s, struct pattern *pt)
{
	size_t n = 0;
	int seen = 0;
	char *dst = pt->pre;

	memset(pt, 0, sizeof *pt);
	for (; *s != '\0'; s++) {
		if (n + 1 >= sizeof pt->pre)
			return -1;
		if (*s != '%') {
			dst[n++] = *s;
			continue;
		}
		if (*++s == '%') {
			dst[n++] = '%';
			continue;
		}
		if (seen++)
			return -1;
		if (*s == '0')
			pt->zero = 1;
		while (*s >= '0' && *s <= '9' && pt->width < 100)
			pt->width = pt->width * 10 + (*s++ - '0');
		if (*s != 'd' || pt->width >= 100)
			return -1;
		dst[n] = '\0';
		dst = pt->post;
		n = 0;
	}
	dst[n] = '\0';
	return seen == 1 ? 0 : -1;
}

static void
frame_name(const struct pattern *pt, long k, char *buf, size_t size)
{
	snprintf(buf, size, pt->zero ? "%s%0*ld%s" : "%s%*ld%s", pt->pre, pt->width, k, pt->post);
}

/* The -M file: one line of nunit numbers in [0, 1] a vertex. */
static int
read_memb(const char *path, long nv, int nunit, double **memb, struct dm_err *e)
{
	struct lines l;
	FILE *f;
	long i = 0;
	int k, rc;
	double x;

	if ((f = fopen(path, "r")) == NULL)
		return dm_errc(e, DM_ESYSTEM, path, 0, "cannot open");
	if ((*memb = mem_work((size_t)nv, (size_t)nunit, "memberships", e)) == NULL ||
	    lines_open(&l, f, path, e) < 0) {
		fclose(f);
		return -1;
	}
	while ((rc = lines_next(&l, e)) == 1) {
		if (i == nv) {
			rc = dm_errf(e, path, l.lineno, "more lines than the mesh's %ld vertices", nv);
			break;
		}
		if (l.ntok != nunit) {
			rc = dm_errf(e, path, l.lineno, "%d numbers, one for each of the %d units",
			    l.ntok, nunit);
			break;
		}
		for (k = 0; k < nunit && rc == 1; k++) {
			if (num_parse(l.tok[k], l.toklen[k], &x) != NUM_OK || !(x >= 0 && x <= 1))
				rc = dm_errf(e, path, l.lineno,
				    "membership %d is not a number from 0 to 1", k + 1);
			else
				(*memb)[i * nunit + k] = x;
		}
		if (rc < 0)
			break;
		i++;
	}
	if (rc == 0 && i < nv)
		rc = dm_errf(e, path, 0, "%ld lines of memberships, the mesh has %ld vertices", i, nv);
	lines_close(&l);
	fclose(f);
	return rc < 0 ? -1 : 0;
}

/* What a frame's writer is given. */
struct frame {
	const struct obj_mesh *m;
	const double *v, *nrm;
	const unsigned char *vmoved, *nmoved;
};

static int
write_frame(struct dm_out *o, const void *what, struct dm_err *e)
{
	const struct frame *fr = what;

	(void)e;
	obj_write(o, fr->m, fr->v, fr->vmoved, fr->nrm, fr->nmoved);
	return 0;
}

/* State of the run, for freeing in one place. */
struct run {
	struct dm_doc rest, *pose;
	int npose;
	struct warp_rig rig;
	struct warp_bind bind;
	struct obj_mesh mesh;
	const struct dm_curve **match;	/* npose x nc */
	struct dm_curve *blend;		/* nc */
	const struct dm_curve **cur;	/* nc */
	double *memb, *v, *nrm;
	unsigned char *vmoved, *nmoved;
};

static int
load(struct run *r, const struct opts *op, char **files, struct dm_err *e)
{
	int i;

	if (dm_read_path(files[0], &r->rest, e) < 0 || warp_rig(&r->rest, op->R, &r->rig, e) < 0)
		return -1;
	if ((r->pose = calloc((size_t)r->npose, sizeof *r->pose)) == NULL ||
	    (r->match = calloc((size_t)r->npose * (size_t)r->rig.nc, sizeof *r->match)) == NULL ||
	    (r->blend = calloc((size_t)r->rig.nc, sizeof *r->blend)) == NULL ||
	    (r->cur = calloc((size_t)r->rig.nc, sizeof *r->cur)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	for (i = 0; i < r->npose; i++)
		if (dm_read_path(files[i + 1], &r->pose[i], e) < 0 ||
		    warp_match(&r->rig, &r->pose[i], r->match + (size_t)i * (size_t)r->rig.nc, e) < 0)
			return -1;
	if (obj_read(stdin, "<stdin>", &r->mesh, e) < 0)
		return -1;
	if (op->memb && read_memb(op->memb, r->mesh.nv, r->rig.nunit, &r->memb, e) < 0)
		return -1;
	if ((r->v = mem_alloc(3 * (size_t)r->mesh.nv + 1, sizeof *r->v)) == NULL ||
	    (r->nrm = mem_alloc(3 * (size_t)r->mesh.nn + 1, sizeof *r->nrm)) == NULL ||
	    (r->vmoved = calloc((size_t)r->mesh.nv + 1, 1)) == NULL ||
	    (r->nmoved = calloc((size_t)r->mesh.nn + 1, 1)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	return warp_bind(&r->rig, r->mesh.v, r->mesh.nv, r->memb, &r->bind, e);
}

/* Frame k: pose j blended toward pose j + 1 by s, warped, written. */
static int
frame(struct run *r, const struct opts *op, int j, double s, const char *path, long k,
    struct dm_err *e)
{
	const struct dm_curve **a = r->match + (size_t)j * (size_t)r->rig.nc, **b;
	struct frame fr;
	double big;
	int c;

	b = s > 0 ? a + r->rig.nc : a;
	for (c = 0; c < r->rig.nc; c++) {
		curve_free(&r->blend[c]);
		if (warp_blend(a[c], b[c], s, &r->blend[c], e) < 0)
			return -1;
		r->cur[c] = &r->blend[c];
	}
	big = warp_apply(&r->bind, r->cur, r->mesh.v, r->v, r->vmoved);
	if (r->mesh.nn > 0)
		memcpy(r->nrm, r->mesh.n, 3 * (size_t)r->mesh.nn * sizeof *r->nrm);
	obj_normals(&r->mesh, r->v, r->vmoved, r->nrm, r->nmoved);
	fr.m = &r->mesh;
	fr.v = r->v;
	fr.nrm = r->nrm;
	fr.vmoved = r->vmoved;
	fr.nmoved = r->nmoved;
	if (cli_write(path, write_frame, &fr, e) < 0)
		return -1;
	if (op->verbose)
		fprintf(stderr, "%s: frame %ld: largest displacement %s\n", cli_progname(), k,
		    num_text(big).s);
	return 0;
}

static void
run_free(struct run *r)
{
	int i;

	for (i = 0; r->blend && i < r->rig.nc; i++)
		curve_free(&r->blend[i]);
	for (i = 0; r->pose && i < r->npose; i++)
		dm_doc_free(&r->pose[i]);
	warp_bind_free(&r->bind);
	warp_rig_free(&r->rig);
	obj_free(&r->mesh);
	dm_doc_free(&r->rest);
	free(r->pose);
	free(r->match);
	free(r->blend);
	free(r->cur);
	free(r->memb);
	free(r->v);
	free(r->nrm);
	free(r->vmoved);
	free(r->nmoved);
}

int
main(int argc, char *argv[])
{
	struct opts op;
	struct pattern pt;
	struct run r;
	struct dm_err e;
	char name[4096];
	long nframes, k;
	int rc = 0;

	cli_init("dmwarp");
	memset(&op, 0, sizeof op);
	memset(&r, 0, sizeof r);
	op.n = 1;
	parse(argc, argv, &op);
	r.npose = argc - optind - 1;
	/* frames lie between poses: with one there is nothing to blend */
	if (r.npose == 1 && op.n > 1)
		cli_usage(usage, "-n %ld with one pose: the frames go from each pose to the "
		    "next (to start at the rest, give REST.dm as the first pose)", op.n);
	nframes = (long)(r.npose - 1) * op.n + 1;
	if (nframes > 1 && op.out == NULL)
		cli_usage(usage, "%ld frames: -o PATTERN names their files", nframes);
	if (nframes > 1 && parse_pattern(op.out, &pt) < 0)
		cli_badarg(usage, 'o', op.out, "a file name pattern with one %%d, %%Nd or %%0Nd");
	if (load(&r, &op, argv + optind, &e) < 0)
		rc = -1;
	for (k = 0; rc == 0 && k < nframes; k++) {
		if (nframes > 1)
			frame_name(&pt, k, name, sizeof name);
		rc = frame(&r, &op, (int)(k / op.n), (double)(k % op.n) / (double)op.n,
		    nframes > 1 ? name : op.out, k, &e);
	}
	run_free(&r);
	if (rc < 0)
		cli_fail(&e);
	return 0;
}
