/*
 * info.c - dminfo's figures of an object: control box, weights,
 * closedness, energy (ops/stiffness), and the residuals of its records.
 */
#include <math.h>
#include <stdlib.h>

#include "dmlimits.h"
#include "info.h"
#include "invert.h"
#include "mem.h"
#include "stiffness.h"

static double
dist3(const double *a, const double *b)
{
	return hypot(hypot(a[0] - b[0], a[1] - b[1]), a[2] - b[2]);
}

/*
 * A curve's energy (info.h): its control points as they are, every 4th
 * number, when it is not rational; else its homogeneous columns.
 */
static int
energy(const struct dm_curve *c, double alpha, double beta, double *u, struct dm_err *e)
{
	double *x;
	int j, k;

	if (!c->rational) {
		*u = stiffness_energy_quad(c->n, c->p, c->U, alpha, beta, c->P, 4, 3, 1);
		return 0;
	}
	if ((x = mem_work(4, (size_t)c->n, "energy", e)) == NULL)
		return -1;
	for (j = 0; j < c->n; j++)
		for (k = 0; k < 4; k++)
			x[(size_t)k * c->n + j] = k == 3 ? c->P[4 * j + 3] :
			    c->P[4 * j + k] * c->P[4 * j + 3];
	*u = stiffness_energy_quad(c->n, c->p, c->U, alpha, beta, x, 1, 4, (size_t)c->n);
	free(x);
	return 0;
}

/*
 * Whether S(u0, v) and S(u1, v) meet within tol at 4 values v a span of
 * V (and its end): in u when !inv, else the same with u and v swapped.
 */
static int
surface_closed(const struct dm_surface *s, int inv, double tol)
{
	const double *V = inv ? s->U : s->V;
	int n = inv ? s->nu : s->nv, p = inv ? s->p : s->q, i, j;
	double a = inv ? surface_vmin(s) : surface_umin(s);
	double b = inv ? surface_vmax(s) : surface_umax(s);
	double x[3], y[3], v;

	for (i = p; i < n; i++) {
		if (!(V[i] < V[i + 1]))
			continue;
		for (j = 0; j <= 4; j++) {
			v = j == 4 ? V[n] : V[i] + (V[i + 1] - V[i]) * j / 4;
			surface_point(s, inv ? v : a, inv ? a : v, x);
			surface_point(s, inv ? v : b, inv ? b : v, y);
			if (!(dist3(x, y) <= tol))
				return 0;
		}
	}
	return 1;
}

int
info_object(const struct dm_object *ob, double alpha, double beta,
    struct info *inf, struct dm_err *e)
{
	const double *P;
	double x[3], y[3], tol;
	size_t n, i;

	P = dm_obj_points(ob, &n);
	inf->box.n = 0;
	extent_add(&inf->box, 3, P, n, 4);
	inf->size = extent_size(P, n);
	inf->wmin = inf->wmax = P[3];
	for (i = 1; i < n; i++) {
		inf->wmin = fmin(inf->wmin, P[4 * i + 3]);
		inf->wmax = fmax(inf->wmax, P[4 * i + 3]);
	}
	tol = INFO_CLOSED * inf->size;
	inf->energy = NAN;
	inf->closed[1] = 0;
	if (ob->kind == DM_OBJ_SURFACE) {
		inf->closed[0] = surface_closed(&ob->surface, 0, tol);
		inf->closed[1] = surface_closed(&ob->surface, 1, tol);
		return 0;
	}
	curve_point(&ob->curve, curve_tmin(&ob->curve), x);
	curve_point(&ob->curve, curve_tmax(&ob->curve), y);
	inf->closed[0] = dist3(x, y) <= tol;
	return energy(&ob->curve, alpha, beta, &inf->energy, e);
}

/* The sine of the angle between a and b, |a x b| / (|a| |b|); 1 for a zero a. */
static double
sine(const double *a, const double *b)
{
	double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2];
	double z = a[0] * b[1] - a[1] * b[0];
	double na = hypot(hypot(a[0], a[1]), a[2]), nb = hypot(hypot(b[0], b[1]), b[2]);

	if (na == 0)
		return 1;
	return hypot(hypot(x, y), z) / (na * nb);
}

double
info_residual(const struct dm_record *r, const struct dm_curve *c)
{
	double D[3 * (DM_MAXDEG + 1)], d;

	switch (r->kind) {
	case DM_REC_POINT:
	case DM_REC_TANGENT:
	case DM_REC_DERIV:
		curve_derivs(c, r->t, r->order, D);
		return dist3(D + 3 * r->order, r->x);
	case DM_REC_PIN:
		return 0;
	case DM_REC_DRAG:
		curve_invert(c, r->x, &d);
		return d;
	case DM_REC_MOVE:
		/* its target is the curve as read plus the vector: this curve */
		return sqrt(r->x[0] * r->x[0] + r->x[1] * r->x[1] + r->x[2] * r->x[2]);
	case DM_REC_DIRECTION:
		curve_derivs(c, r->t, 1, D);
		return sine(D + 3, r->x);
	default:
		return NAN;
	}
}
