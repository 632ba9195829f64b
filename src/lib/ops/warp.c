/*
 * warp.c - a mesh's vertices bound to the nearest points of curves and
 * moved by the curves' displacements (warp.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "invert.h"
#include "mem.h"
#include "num.h"
#include "warp.h"

/* The unit name of a curve name: up to the first '/', else up to the last '@'. */
static size_t
unit_len(const char *name)
{
	const char *slash = strchr(name, '/'), *at = strrchr(name, '@');

	if (slash != NULL)
		return (size_t)(slash - name);
	return at ? (size_t)(at - name) : strlen(name);
}

static int
find_unit(struct warp_rig *rig, const char *name, size_t len, struct dm_err *e)
{
	int k;

	for (k = 0; k < rig->nunit; k++)
		if (strlen(rig->unit[k]) == len && memcmp(rig->unit[k], name, len) == 0)
			return k;
	if ((rig->unit[k] = malloc(len + 1)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	memcpy(rig->unit[k], name, len);
	rig->unit[k][len] = '\0';
	rig->nunit++;
	return k;
}

static int
rig_curve(struct warp_rig *rig, const struct dm_curve *c, double R, struct dm_err *e)
{
	struct warp_curve *w = &rig->cv[rig->nc];
	const char *at;
	int i, k;

	if (c->name == NULL)
		return dm_errf(e, c->file, c->line, "curve without a name: a rig's curves are named");
	for (i = 0; i < rig->nc; i++)
		if (strcmp(rig->cv[i].c->name, c->name) == 0)
			return dm_errf(e, c->file, c->line, "a second curve %s", c->name);
	if ((at = strrchr(c->name, '@')) != NULL) {
		if (num_parse(at + 1, strlen(at + 1), &R) != NUM_OK || !(R > 0) || !isfinite(R))
			return dm_errf(e, c->file, c->line,
			    "curve %s: radius '%s' is not a number > 0", c->name, at + 1);
	} else if (!(R > 0))
		return dm_errf(e, c->file, c->line,
		    "curve %s: no radius of influence (name it %s@R, or give -R)", c->name,
		    c->name);
	if ((k = find_unit(rig, c->name, unit_len(c->name), e)) < 0)
		return -1;
	w->c = c;
	w->R = R;
	w->unit = k;
	for (k = 0; k < 3; k++)
		w->lo[k] = w->hi[k] = c->P[k];
	for (i = 1; i < c->n; i++)
		for (k = 0; k < 3; k++) {
			w->lo[k] = fmin(w->lo[k], c->P[4 * i + k]);
			w->hi[k] = fmax(w->hi[k], c->P[4 * i + k]);
		}
	for (k = 0; k < 3; k++) {
		w->lo[k] -= R;
		w->hi[k] += R;
	}
	rig->nc++;
	return 0;
}

int
warp_rig(const struct dm_doc *doc, double R, struct warp_rig *rig, struct dm_err *e)
{
	int i;

	memset(rig, 0, sizeof *rig);
	if (doc->nobj == 0)
		return dm_errf(e, doc->file, 0, "no curves in the rig");
	rig->cv = calloc((size_t)doc->nobj, sizeof *rig->cv);
	rig->unit = calloc((size_t)doc->nobj, sizeof *rig->unit);
	if (rig->cv == NULL || rig->unit == NULL) {
		warp_rig_free(rig);
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	}
	for (i = 0; i < doc->nobj; i++) {
		const struct dm_object *ob = &doc->obj[i];

		if (ob->kind != DM_OBJ_CURVE) {
			warp_rig_free(rig);
			return dm_errf(e, ob->head.file, ob->head.line,
			    "a surface in the rig: its objects are curves");
		}
		if (rig_curve(rig, &ob->curve, R, e) < 0) {
			warp_rig_free(rig);
			return -1;
		}
	}
	return 0;
}

void
warp_rig_free(struct warp_rig *rig)
{
	int k;

	for (k = 0; k < rig->nunit; k++)
		free(rig->unit[k]);
	free(rig->unit);
	free(rig->cv);
	memset(rig, 0, sizeof *rig);
}

double
warp_falloff(double d, double R)
{
	double s;

	if (!(d < R))
		return 0;
	s = d / R;
	return (1 - s * s) * (1 - s * s);
}

static int
inside(const struct warp_curve *w, const double *x)
{
	return x[0] >= w->lo[0] && x[0] <= w->hi[0] && x[1] >= w->lo[1] &&
	    x[1] <= w->hi[1] && x[2] >= w->lo[2] && x[2] <= w->hi[2];
}

static int
push(struct warp_bind *b, size_t *cap, int c, double u, double w, const double *x,
    struct dm_err *e)
{
	if ((size_t)b->nb == *cap) {
		size_t n = *cap ? 2 * *cap : 1024;

		if ((b->curve = mem_grow(b->curve, *cap, n, sizeof *b->curve)) == NULL ||
		    (b->u = mem_grow(b->u, *cap, n, sizeof *b->u)) == NULL ||
		    (b->w = mem_grow(b->w, *cap, n, sizeof *b->w)) == NULL ||
		    (b->rest = mem_grow(b->rest, 3 * *cap, 3 * n, sizeof *b->rest)) == NULL)
			return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
		*cap = n;
	}
	b->curve[b->nb] = c;
	b->u[b->nb] = u;
	b->w[b->nb] = w;
	memcpy(b->rest + 3 * b->nb, x, 3 * sizeof *x);
	b->nb++;
	return 0;
}

/*
 * One vertex: f, u and C(u) of each curve into the scratch arrays, the
 * memberships by the rule of warp.h unless given, then its bindings.
 */
static int
bind_vertex(const struct warp_rig *rig, const double *x, const double *memb,
    struct warp_bind *b, size_t *cap, double *scr, struct dm_err *e)
{
	double *f = scr, *u = f + rig->nc, *pt = u + rig->nc, *a = pt + 3 * rig->nc;
	double d, sum = 0;
	int c, k;

	for (k = 0; k < rig->nunit; k++)
		a[k] = 0;
	for (c = 0; c < rig->nc; c++) {
		const struct warp_curve *w = &rig->cv[c];

		f[c] = 0;
		if (!inside(w, x))
			continue;
		u[c] = curve_invert(w->c, x, &d);
		if ((f[c] = warp_falloff(d, w->R)) > 0) {
			curve_point(w->c, u[c], pt + 3 * c);
			a[w->unit] = fmax(a[w->unit], f[c]);
		}
	}
	if (memb == NULL) {
		for (k = 0; k < rig->nunit; k++)
			sum += a[k];
		for (k = 0; k < rig->nunit; k++)
			a[k] = sum > 0 ? a[k] / sum : 0;
	} else
		memcpy(a, memb, (size_t)rig->nunit * sizeof *a);
	for (c = 0; c < rig->nc; c++)
		if (f[c] > 0 && a[rig->cv[c].unit] > 0 &&
		    push(b, cap, c, u[c], a[rig->cv[c].unit] * f[c], pt + 3 * c, e) < 0)
			return -1;
	return 0;
}

int
warp_bind(const struct warp_rig *rig, const double *v, long nv, const double *memb,
    struct warp_bind *b, struct dm_err *e)
{
	size_t cap = 0;
	double *scr;
	long i;

	memset(b, 0, sizeof *b);
	b->nv = nv;
	if ((b->first = mem_alloc((size_t)nv + 1, sizeof *b->first)) == NULL)
		return dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory");
	if ((scr = mem_work((size_t)rig->nc * 5 + (size_t)rig->nunit, 1, "binding", e)) == NULL) {
		warp_bind_free(b);
		return -1;
	}
	for (i = 0; i < nv; i++) {
		b->first[i] = b->nb;
		if (bind_vertex(rig, v + 3 * i, memb ? memb + i * rig->nunit : NULL, b, &cap,
		    scr, e) < 0) {
			free(scr);
			warp_bind_free(b);
			return -1;
		}
	}
	b->first[nv] = b->nb;
	free(scr);
	return 0;
}

void
warp_bind_free(struct warp_bind *b)
{
	free(b->first);
	free(b->curve);
	free(b->u);
	free(b->w);
	free(b->rest);
	memset(b, 0, sizeof *b);
}

static int
same_shape(const struct dm_curve *r, const struct dm_curve *p, struct dm_err *e)
{
	int i;

	if (p->p != r->p)
		return dm_errf(e, p->file, p->line, "curve %s: degree %d, the rest curve's is %d",
		    r->name, p->p, r->p);
	if (p->n != r->n)
		return dm_errf(e, p->file, p->line,
		    "curve %s: %d control points, the rest curve has %d", r->name, p->n, r->n);
	for (i = 0; i < r->n + r->p + 1; i++)
		if (p->U[i] != r->U[i])
			return dm_errf(e, p->file, p->line,
			    "curve %s: knot %d is %s, the rest curve's is %s", r->name, i,
			    num_text(p->U[i]).s, num_text(r->U[i]).s);
	return 0;
}

int
warp_match(const struct warp_rig *rig, const struct dm_doc *pose,
    const struct dm_curve **match, struct dm_err *e)
{
	int c, i, found;

	for (i = 0; i < pose->nobj; i++) {
		const struct dm_object *ob = &pose->obj[i];

		if (ob->kind != DM_OBJ_CURVE)
			return dm_errf(e, ob->head.file, ob->head.line,
			    "a surface in a pose: its objects are curves");
		for (c = found = 0; c < rig->nc && !found; c++)
			found = ob->curve.name && strcmp(ob->curve.name, rig->cv[c].c->name) == 0;
		if (!found)
			return dm_errf(e, ob->head.file, ob->head.line, "curve %s is not in the rig",
			    ob->curve.name ? ob->curve.name : "without a name");
	}
	for (c = 0; c < rig->nc; c++) {
		match[c] = NULL;
		for (i = 0; i < pose->nobj && match[c] == NULL; i++)
			if (strcmp(pose->obj[i].curve.name, rig->cv[c].c->name) == 0)
				match[c] = &pose->obj[i].curve;
		if (match[c] == NULL)
			return dm_errf(e, pose->file, 0, "curve %s of the rig is not in the pose",
			    rig->cv[c].c->name);
		if (same_shape(rig->cv[c].c, match[c], e) < 0)
			return -1;
	}
	return 0;
}

int
warp_blend(const struct dm_curve *a, const struct dm_curve *b, double s,
    struct dm_curve *out, struct dm_err *e)
{
	int i;

	if (curve_copy(out, a, e) < 0)
		return -1;
	/* a + s (b - a): exactly a where b equals a, and b at s = 1 */
	for (i = 0; i < 4 * a->n; i++)
		out->P[i] = s == 1 ? b->P[i] : a->P[i] + s * (b->P[i] - a->P[i]);
	out->rational = a->rational || b->rational;
	return 0;
}

double
warp_apply(const struct warp_bind *b, const struct dm_curve *const *pose,
    const double *v, double *out, unsigned char *moved)
{
	double x[3], d[3], big = 0, m;
	long i, j;
	int k;

	for (i = 0; i < b->nv; i++) {
		d[0] = d[1] = d[2] = 0;
		for (j = b->first[i]; j < b->first[i + 1]; j++) {
			curve_point(pose[b->curve[j]], b->u[j], x);
			for (k = 0; k < 3; k++)
				d[k] += b->w[j] * (x[k] - b->rest[3 * j + k]);
		}
		m = 0;
		moved[i] = 0;
		for (k = 0; k < 3; k++) {
			out[3 * i + k] = v[3 * i + k] + d[k];
			moved[i] |= out[3 * i + k] != v[3 * i + k];
			m += (out[3 * i + k] - v[3 * i + k]) * (out[3 * i + k] - v[3 * i + k]);
		}
		big = fmax(big, sqrt(m));
	}
	return big;
}
