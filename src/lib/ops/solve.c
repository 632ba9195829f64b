/*
 * solve.c - direct manipulation by energy minimisation, penalty and exact
 * (Lagrange) constraints, absolute and rest formulations, B-spline and
 * NURBS curves through the same 4D homogeneous machinery (see solve.h).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "band.h"
#include "basis.h"
#include "curve.h"
#include "dense.h"
#include "dmlimits.h"
#include "invert.h"
#include "mem.h"
#include "num.h"
#include "solve.h"
#include "stiffness.h"

/* The most coordinates solved together: x, y and z. */
#define SYS_COLS	3

/* One constraint row: the order-k basis derivatives at T, N[first..first+p]. */
struct row {
	int first;
	double v[DM_MAXDEG + 1];
	double norm2;		/* |B_k|^2 */
	double rho;		/* augmentation, scaled to K: mean(diag K) / |B_k|^2 */
	double a;		/* penalty number (penalty mode) */
};

struct sys {
	int n, p, m, exact;
	double *H;		/* K (+ gamma M) + 2 sum c B^T B, upper band */
	double *U;		/* its Cholesky factor; the penalty method's is H itself */
	double *t1, *t2;	/* exact mode: SYS_COLS columns of n each */
	struct row *row;
	double *schur;		/* exact: m x m, its Cholesky factor R (upper) */
	double *lam, *dlam;	/* SYS_COLS columns of m: multipliers */
};

static double
row_dot(const struct row *r, int p, const double *x)
{
	double s = 0;
	int j;

	for (j = 0; j <= p; j++)
		s += r->v[j] * x[r->first + j];
	return s;
}

static void
row_axpy(const struct row *r, int p, double s, double *y)
{
	int j;

	for (j = 0; j <= p; j++)
		y[r->first + j] += s * r->v[j];
}

/*
 * H += 2 sum c_k B_k^T B_k, with c_k = rho_k (use_a 0), or a_k - rho_k
 * (use_a 1: from the augmented matrix to the penalty one).
 */
static void
add_rows(struct sys *s, int use_a)
{
	int n = s->n, p = s->p, k, i, j;

	for (k = 0; k < s->m; k++) {
		const struct row *r = &s->row[k];
		double c = 2 * (use_a ? r->a - r->rho : r->rho);

		for (i = 0; i <= p; i++)
			for (j = i; j <= p; j++)
				band_add(n, p, s->H, r->first + i, r->first + j, c * r->v[i] * r->v[j]);
	}
}


/*
 * S = B H^-1 B^T, a banded solve per constraint (three to a pass): O(m n p)
 * time, O(n + m^2) memory.  A singular S means dependent or conflicting
 * constraints: name the failing one and the earlier one it leans on most.
 */
static int
schur_build(struct sys *s, const struct solve_con *con, struct dm_err *e)
{
	int n = s->n, p = s->p, m = s->m, k, l, i, c, nc, bad, who = -1;
	double *S = s->schur, *z, best = 0;

	/* Columns H^-1 B_l^T, SYS_COLS to a pass of the banded solve. */
	for (l = 0; l < m; l += nc) {
		nc = m - l < SYS_COLS ? m - l : SYS_COLS;
		for (i = 0; i < nc * n; i++)
			s->t1[i] = 0;
		for (c = 0; c < nc; c++)
			row_axpy(&s->row[l + c], p, 1, s->t1 + (size_t)c * n);
		band_solve(n, p, s->U, s->t1, nc);
		for (c = 0, z = s->t1; c < nc; c++, z += n)
			for (k = 0; k < m; k++)
				S[k * m + l + c] = row_dot(&s->row[k], p, z);
	}
	for (k = 0; k < m; k++)
		for (l = k + 1; l < m; l++)
			S[k * m + l] = S[l * m + k] = (S[k * m + l] + S[l * m + k]) / 2;
	if (dense_chol_factor(S, m, &bad) == 0)
		return 0;
	/* Which earlier constraint is constraint bad most a combination of? */
	dense_chol_depend(S, m, bad, s->lam);
	for (k = 0; k < bad; k++)
		if (fabs(s->lam[k]) > best) {
			best = fabs(s->lam[k]);
			who = k;
		}
	if (who >= 0)
		return dm_errf(e, con[bad].rec->file, con[bad].rec->line,
		    "exact constraints conflict or depend on each other: this one and the one at line %ld (add them as one, move one, or use the penalty method)",
		    con[who].rec->line);
	return dm_errf(e, con[bad].rec->file, con[bad].rec->line,
	    "exact constraint cannot be met: its row is zero");
}

/*
 * nc coordinates (nc <= SYS_COLS) at once: for each, minimise
 * 1/2 x^T S0 x - f^T x subject to B_k x = t_k.  Column c of f (NULL for no
 * forces) and of x are n numbers at c n, its targets t[c m + k]; every
 * banded solve serves all the columns in one pass.
 */
static void
sys_solve(struct sys *s, const double *f, const double *t, double *x, int nc)
{
	int n = s->n, p = s->p, m = s->m, k, c, it;
	size_t i, len = (size_t)nc * (size_t)n;
	double *y = s->t1, *rs = s->t2;

	if (!s->exact) {
		/* Paper eq. 22: (K + 2 sum a B^T B) P = f + 2 sum a B^T X. */
		for (i = 0; i < len; i++)
			x[i] = f ? f[i] : 0;
		for (c = 0; c < nc; c++)
			for (k = 0; k < m; k++)
				row_axpy(&s->row[k], p, 2 * s->row[k].a * t[c * m + k], x + (size_t)c * n);
		band_solve(n, p, s->U, x, nc);
		return;
	}
	/*
	 * KKT: K x + B^T l = f, B x = t, written with H = K + 2 sum r B^T B and
	 * g = f + 2 sum r B^T t (the same equations, as B x = t):
	 *	H x + B^T l = g,  B x = t.
	 * l = S^-1 (B H^-1 g - t), x = H^-1 (g - B^T l).
	 */
	for (i = 0; i < len; i++)
		y[i] = f ? f[i] : 0;
	for (c = 0; c < nc; c++)
		for (k = 0; k < m; k++)
			row_axpy(&s->row[k], p, 2 * s->row[k].rho * t[c * m + k], y + (size_t)c * n);
	memcpy(x, y, len * sizeof *x);
	band_solve(n, p, s->U, y, nc);
	for (c = 0; c < nc; c++) {
		double *lam = s->lam + c * m;

		for (k = 0; k < m; k++)
			lam[k] = row_dot(&s->row[k], p, y + (size_t)c * n) - t[c * m + k];
		dense_chol_solve(s->schur, m, lam);
		for (k = 0; k < m; k++)
			row_axpy(&s->row[k], p, -lam[k], x + (size_t)c * n);
	}
	band_solve(n, p, s->U, x, nc);
	/*
	 * Two steps of iterative refinement on the whole KKT system, with the
	 * same factors: residuals rs = g - H x - B^T l, rc = t - B x.
	 */
	for (it = 0; it < 2; it++) {
		for (c = 0; c < nc; c++) {
			double *rc = rs + (size_t)c * n, *lam = s->lam + c * m;

			band_mul(n, p, s->H, x + (size_t)c * n, rc);
			for (i = 0; i < (size_t)n; i++)
				rc[i] = (f ? f[(size_t)c * n + i] : 0) - rc[i];
			for (k = 0; k < m; k++)
				row_axpy(&s->row[k], p, 2 * s->row[k].rho * t[c * m + k] - lam[k], rc);
		}
		memcpy(y, rs, len * sizeof *y);
		band_solve(n, p, s->U, y, nc);
		for (c = 0; c < nc; c++) {
			double *dl = s->dlam + c * m, *xc = x + (size_t)c * n;

			for (k = 0; k < m; k++)
				dl[k] = row_dot(&s->row[k], p, y + (size_t)c * n) -
				    (t[c * m + k] - row_dot(&s->row[k], p, xc));
			dense_chol_solve(s->schur, m, dl);
			for (k = 0; k < m; k++)
				row_axpy(&s->row[k], p, -dl[k], rs + (size_t)c * n);
		}
		band_solve(n, p, s->U, rs, nc);
		for (i = 0; i < len; i++)
			x[i] += rs[i];
		for (i = 0; i < (size_t)nc * (size_t)m; i++)
			s->lam[i] += s->dlam[i];
	}
}

/* Every entry of a[0..len) (a may be NULL) times 2^k: exact, barring underflow. */
static void
scale2(double *a, size_t len, int k)
{
	size_t i;

	for (i = 0; a != NULL && i < len; i++)
		a[i] = ldexp(a[i], k);
}

/* The largest magnitude in a[0..len) and *big, into *big (a may be NULL). */
static void
maxabs(const double *a, size_t len, double *big)
{
	size_t i;

	for (i = 0; a != NULL && i < len; i++)
		if (fabs(a[i]) > *big)
			*big = fabs(a[i]);
}

/*
 * Rest mode solves for the displacement D = x - x0: the targets become
 * t - B x0.  base is x0 (NULL in absolute mode); x gets x0 + D, d gets D
 * (rest mode only).  Columns as sys_solve(); tt holds nc m targets.
 *
 * The solution is linear in the targets, the forces and x0, so when they
 * reach beyond COORD_BIG (where the penalty's 2 a t, a up to 1e13 and
 * more, would overflow) they are solved scaled by 2^-k, k the exponent of
 * the largest, and the answer scaled back by 2^k: a power of two changes
 * no mantissa, so the answer is the unscaled one's wherever that one is
 * finite (only parts below 2^-1022 of the scale can underflow), and
 * ordinary inputs are never scaled at all.  f, t and base are restored.
 */
#define COORD_BIG	0x1p64

static void
coord(struct sys *s, double *f, double *t, double *base, double *tt,
    double *d, double *x, int nc)
{
	size_t i, len = (size_t)nc * (size_t)s->n, lt = (size_t)nc * (size_t)s->m;
	double big = 0;
	int k, c, ex = 0;

	maxabs(t, lt, &big);
	maxabs(f, len, &big);
	maxabs(base, len, &big);
	if (big > COORD_BIG && isfinite(big)) {
		frexp(big, &ex);
		scale2(t, lt, -ex);
		scale2(f, len, -ex);
		scale2(base, len, -ex);
	}
	if (base == NULL)
		sys_solve(s, f, t, x, nc);
	else {
		for (c = 0; c < nc; c++)
			for (k = 0; k < s->m; k++)
				tt[c * s->m + k] = t[c * s->m + k] -
				    row_dot(&s->row[k], s->p, base + (size_t)c * s->n);
		sys_solve(s, f, tt, d, nc);
		for (i = 0; i < len; i++)
			x[i] = base[i] + d[i];
	}
	if (ex != 0) {
		scale2(t, lt, ex);
		scale2(f, len, ex);
		scale2(base, len, ex);
		scale2(x, len, ex);
		scale2(d, len, ex);
	}
}

/* Column c of an optional array of columns of n numbers. */
static double *
column(double *a, int n, int c)
{
	return a ? a + (size_t)c * (size_t)n : NULL;
}

/* The order-th derivative of sum N_i col_i at t. */
static double
col_deriv(int n, int p, const double *U, const double *col, double t, int order)
{
	double ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], s = 0;
	int sp = find_span(n, p, t, U), j;

	if (order > p)
		return 0;
	basis_ders(sp, t, p, order, U, ders);
	for (j = 0; j <= p; j++)
		s += ders[order * (p + 1) + j] * col[sp - p + j];
	return s;
}

/*
 * Cartesian control points from homogeneous columns (w = 1 when not
 * rational).  With D (rest mode), a point whose displacement is exactly
 * zero is left as it is: the input's own doubles, not x w / w.
 */
static void
to_cartesian(int n, const double *Ph, int rational, const double *D, double *P)
{
	int i, c, nh = 3 + rational;

	for (i = 0; i < n; i++) {
		double w = rational ? Ph[3 * (size_t)n + i] : 1;

		if (D != NULL) {
			for (c = 0; c < nh && D[(size_t)c * n + i] == 0; c++)
				;
			if (c == nh)
				continue;
		}
		for (c = 0; c < 3; c++)
			P[4 * (size_t)i + c] = rational ? Ph[(size_t)c * n + i] / w :
			    Ph[(size_t)c * n + i];
		P[4 * (size_t)i + 3] = w;
	}
}

/* Resolve the records to constraints at parameters, and collect the forces. */
static int
resolve(const struct dm_curve *c, const struct dm_record *const *rec, int nrec,
    const struct solve_opts *o, struct solve_report *r, struct dm_err *e)
{
	double d[3 * (DM_MAXDEG + 1)];
	int i, k;

	r->con = calloc((size_t)nrec + 1, sizeof *r->con);
	r->force = calloc((size_t)nrec + 1, sizeof *r->force);
	if (r->con == NULL || r->force == NULL)
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	for (i = 0; i < nrec; i++) {
		const struct dm_record *x = rec[i];
		struct solve_con *q = &r->con[r->ncon];

		if (x->kind == DM_REC_FORCE) {
			r->force[r->nforce++] = x;
			continue;
		}
		q->rec = x;
		q->order = x->kind == DM_REC_DRAG || x->kind == DM_REC_PIN ||
		    x->kind == DM_REC_MOVE ? 0 : x->order;
		if (q->order > c->p)
			return dm_errf(e, x->file, x->line,
			    "derivative of order %d above the curve's degree %d is zero: it cannot be constrained",
			    q->order, c->p);
		if (x->kind == DM_REC_DRAG)
			q->t = curve_invert(c, x->from, NULL);
		else
			q->t = x->t;
		if (x->kind == DM_REC_DIRECTION)
			return dm_errf(e, x->file, x->line,
			    "a direction constraint is not solved by this version (its equations couple x, y and z); use tangent T X Y Z with the length wanted");
		if (x->kind == DM_REC_PIN) {
			curve_derivs(c, q->t, 0, d);
			memcpy(q->x, d, sizeof q->x);
		} else if (x->kind == DM_REC_MOVE) {
			/* the target: the curve as read, at T, plus the vector */
			curve_derivs(c, q->t, 0, d);
			for (k = 0; k < 3; k++)
				q->x[k] = d[k] + x->x[k];
		} else
			memcpy(q->x, x->x, sizeof q->x);
		q->w = x->has_w ? x->w : curve_weight(c, q->t);
		r->ncon++;
	}
	for (k = 0; k < o->nw; k++) {
		long K = o->wk[k];

		if (K < 1 || K > r->ncon)
			return dm_errf(e, c->file, c->line,
			    "-W %ld: the curve has %d constraint%s", K, r->ncon, r->ncon == 1 ? "" : "s");
		if (!c->rational)
			return dm_errf(e, c->file, c->line,
			    "-W %ld: the curve is not rational; constraint weights apply to NURBS curves", K);
		if (r->con[K - 1].order != 0)
			return dm_errf(e, r->con[K - 1].rec->file, r->con[K - 1].rec->line,
			    "-W %ld: a %s constraint has no weight; only point, pin and drag do",
			    K, dm_rec_keyword(r->con[K - 1].rec->kind));
		r->con[K - 1].w = o->wv[k];
	}
	return 0;
}

/*
 * What the constraints leave free, found before any factorisation so the
 * message can say what is missing.  The energy's null space is the
 * constants when alpha > 0 (a point constraint fixes them: B 1 = 1, while
 * derivative rows give B 1 = 0), and the linear functions a + b t when
 * alpha = 0 (point rows give (1, T), tangent rows (0, 1), higher orders
 * (0, 0): these must span the plane).
 */
static int
determined(const struct dm_curve *c, const struct solve_report *r, double alpha,
    struct dm_err *e)
{
	int k, l, points = 0;

	for (k = 0; k < r->ncon; k++)
		points += r->con[k].order == 0;
	if (alpha > 0) {
		if (points == 0)
			return dm_errf(e, r->con[0].rec->file, r->con[0].rec->line,
			    "derivative constraints alone leave the curve free to move: add a point, pin or drag constraint");
		return 0;
	}
	for (k = 0; k < r->ncon; k++)
		for (l = k + 1; l < r->ncon; l++) {
			const struct solve_con *a = &r->con[k], *b = &r->con[l];
			double a0 = a->order == 0, a1 = a->order == 0 ? a->t : a->order == 1;
			double b0 = b->order == 0, b1 = b->order == 0 ? b->t : b->order == 1;

			if (a0 * b1 - a1 * b0 != 0)
				return 0;
		}
	return dm_errf(e, c->file, c->line,
	    "bending alone (alpha 0) leaves straight lines free: give two point constraints at different parameters, or a point and a tangent, or stretching (-a)");
}

/* The condition message the man page documents. */
static int
singular_error(const struct dm_curve *c, int row, struct dm_err *e)
{
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "singular system: the constraints do not determine the curve near control point %d (add constraints there)",
	    row);
}

/*
 * Past DM_MAXCOND: say what would bring the condition down.  Neither the
 * penalty nor exact mode enter it (H weighs the constraints like control
 * points whatever the penalty).  Bending makes it grow as fast as n^4
 * (stretching as n^2); what works against it is fewer control points,
 * less bending, or rest mode's foundation gamma M stiff enough to hold
 * the softest bending modes: its entries grow as gamma h against K's
 * beta / h^3, so gamma ~ beta n^4 / 1e12 brings the ratio under 1e14
 * (measured on cubics of 10^4 to 10^5 control points).  An estimate
 * beyond a double comes from a stiffness at the ends of a double's
 * range, the knots' span its cause.
 */
static int
cond_error(const struct dm_curve *c, double beta, double md, double cond,
    struct dm_err *e)
{
	const char *what = "system cannot be solved accurately";
	double span = c->U[c->n + c->p] - c->U[0], n4 = pow(c->n, 4);

	if (!isfinite(cond) && (md < 1e-150 || md > 1e150))
		return dm_errc(e, DM_ENUMERIC, c->file, c->line,
		    "%s: the condition estimate overflows a double; the knots span %s, which puts the stiffness near the end of a double's range (rescale the knots nearer [0, 1])",
		    what, num_text(span).s);
	if (!isfinite(cond))
		return dm_errc(e, DM_ENUMERIC, c->file, c->line,
		    "%s: the condition estimate overflows a double", what);
	if (beta > 0 && c->p >= 2)
		return dm_errc(e, DM_ENUMERIC, c->file, c->line,
		    "%s: condition estimate ~1e%d; bending grows it as n^4 (n = %d), whatever -k or -x: use fewer control points, -b far below -a (or -b 0), or rest mode on a stiff foundation (-r -g %.0e)",
		    what, (int)floor(log10(cond) + 0.5), c->n, beta * n4 / 1e12 > 1 ? beta * n4 / 1e12 : 1);
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "%s: condition estimate ~1e%d; stretching grows it as n^2 (n = %d), whatever -k or -x: use fewer control points or more constraints",
	    what, (int)floor(log10(cond) + 0.5), c->n);
}

/*
 * 1/2 int alpha |C^h'|^2 + beta |C^h''|^2 over x, y, z and, for a rational
 * curve, w: columns col + c * cstride, entries stride apart.
 */
static double
energy4(const struct dm_curve *c, double alpha, double beta, const double *col,
    size_t cstride, int stride)
{
	return stiffness_energy_quad(c->n, c->p, c->U, alpha, beta, col, stride,
	    3 + c->rational, cstride);
}


/*
 * One solve_curve call's state: what the steps hand each other, and every
 * array the call allocates (work_alloc, work_free), so a step that fails
 * only returns.
 */
struct solve_work {
	struct sys s;
	int n, p, m, nf, nh, rational, keep0;
	double alpha, beta;	/* the stiffness used: -a/-b or the block's */
	double md;		/* mean(diag H) before the rows: their scale */
	double *Ph0;		/* the input, homogeneous: nh columns of n */
	double *Ph;		/* the solution, the same */
	double *D;		/* rest mode: the displacement Ph - Ph0 */
	double *f;		/* forces: 3 columns of n */
	double *tgt, *tt;	/* 3 m targets; rest mode's for D */
	double *wd;		/* w^(j)(T_k) at k (DM_MAXDEG + 1) + j */
	/*
	 * A rational curve with derivative constraints (split): its weights
	 * come from the point-type constraints alone, by the system sw of
	 * their mw rows (wcon), before the x, y, z system s takes every row.
	 */
	int split, mw;
	struct sys sw;
	struct solve_con *wcon;
};

/* The stiffness used, -a/-b or the block's, and whether it has energy. */
static int
stiffness_used(const struct dm_curve *c, const struct dm_stiffness *st,
    const struct solve_opts *o, double *alpha, double *beta, struct dm_err *e)
{
	*alpha = o->alpha;
	*beta = o->beta;
	if (st != NULL) {
		if (st->n != c->n || st->p != c->p)
			return dm_errf(e, st->file, st->line,
			    "stiffness block is for %d control points of degree %d, the curve has %d of degree %d",
			    st->n, st->p, c->n, c->p);
		if ((o->alpha_set && st->alpha != *alpha) || (o->beta_set && st->beta != *beta))
			return dm_errf(e, st->file, st->line,
			    "stiffness block has alpha %s beta %s, not the -a/-b asked for (%s, %s)",
			    num_text(st->alpha).s, num_text(st->beta).s, num_text(*alpha).s,
			    num_text(*beta).s);
		*alpha = st->alpha;
		*beta = st->beta;
	}
	if (!(*alpha >= 0 && *beta >= 0))
		return dm_errf(e, st ? st->file : c->file, st ? st->line : c->line,
		    "stiffness must not be negative");
	if (*alpha == 0 && (*beta == 0 || c->p < 2))
		return dm_errf(e, c->file, c->line, *beta == 0 ?
		    "alpha and beta are both 0: the curve has no energy to minimise" :
		    "a degree 1 curve has no bending energy: give stretching (-a)");
	return 0;
}

/*
 * Whether the point-type constraints alone fix the linear functions, which
 * cost no bending energy: the weights of a rational curve are solved from
 * them alone.  Always when there are no derivative constraints (determined
 * has checked all of them then).
 */
static int
two_points(const struct solve_report *r)
{
	int k, first = -1, derivs = 0;

	for (k = 0; k < r->ncon; k++) {
		derivs += r->con[k].order > 0;
		if (r->con[k].order > 0)
			continue;
		if (first < 0)
			first = k;
		else if (r->con[k].t != r->con[first].t)
			return 1;
	}
	return derivs == 0;
}

/*
 * Whether the constraints and forces pose a problem with one answer: -1
 * (e filled) when not, 1 for rest mode with nothing to do (the answer is
 * the input), 0 to solve.
 */
static int
check_problem(const struct dm_curve *c, const struct solve_opts *o,
    const struct solve_report *r, double alpha, struct dm_err *e)
{
	if (r->ncon == 0) {
		if (!o->rest)
			return dm_errf(e, c->file, c->line,
			    "no constraint: absolute mode needs a point, pin or drag constraint (or use rest mode, -r)");
		if (r->nforce == 0)
			return 1;
		if (o->gamma == 0)
			return dm_errf(e, r->force[0]->file, r->force[0]->line,
			    "forces without constraints move the curve without bound: add a constraint, or an elastic foundation (-g)");
	} else if (!(o->rest && o->gamma > 0)) {
		if (determined(c, r, alpha, e) < 0)
			return -1;
		if (c->rational && alpha == 0 && !two_points(r))
			return dm_errf(e, c->file, c->line,
			    "bending alone (alpha 0) leaves the weights' straight lines free: a rational curve with derivative constraints needs two point, pin or drag constraints at different parameters, or stretching (-a)");
	}
	if (o->exact && r->ncon > DM_MAXEXACT)
		return dm_errc(e, DM_ELIMIT, c->file, c->line, "%d constraints: exact mode takes at most %d (use the penalty method)",
		    r->ncon, DM_MAXEXACT);
	return 0;
}

/*
 * A system's arrays for n unknowns, half bandwidth p and m rows: the band
 * H (factored in place by the penalty method, copied into U by exact
 * mode), the rows, the multipliers, and exact mode's 6 n of work for three
 * columns and its m x m Schur complement.  0, or -1 when memory ran out
 * (sys_free frees what was had).
 */
static int
sys_alloc(struct sys *s, int n, int p, int m, int exact)
{
	size_t len = (size_t)n * (size_t)(p + 1);

	s->n = n;
	s->p = p;
	s->m = m;
	s->exact = exact;
	s->row = calloc((size_t)m + 1, sizeof *s->row);
	s->H = mem_zalloc(len, sizeof *s->H);
	s->U = exact ? mem_alloc(len, sizeof *s->U) : s->H;
	s->lam = malloc((SYS_COLS * (size_t)m + 1) * sizeof *s->lam);
	s->dlam = malloc((SYS_COLS * (size_t)m + 1) * sizeof *s->dlam);
	if (exact) {
		s->t1 = mem_alloc(SYS_COLS * (size_t)n, sizeof *s->t1);
		s->t2 = mem_alloc(SYS_COLS * (size_t)n, sizeof *s->t2);
		s->schur = malloc(((size_t)m * (size_t)m + 1) * sizeof *s->schur);
	}
	return s->row && s->H && s->U && s->lam && s->dlam &&
	    (!exact || (s->t1 && s->t2 && s->schur)) ? 0 : -1;
}

static void
sys_free(struct sys *s)
{
	free(s->row);
	if (s->U != s->H)
		free(s->U);
	free(s->H);
	free(s->t1);
	free(s->t2);
	free(s->lam);
	free(s->dlam);
	free(s->schur);
}

/*
 * Memory: the systems (sys_alloc), the homogeneous solution Ph, and only
 * what the case needs besides (the input's homogeneous columns Ph0 when
 * rational or in rest mode, D in rest mode, f with forces, the weight
 * system of a split case): with the curve's own 5 n, 12 n doubles for a
 * cubic by the penalty method, 22 n exactly.
 */
static int
work_alloc(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, const struct solve_report *r, struct dm_err *e)
{
	size_t n = (size_t)c->n, m = (size_t)r->ncon;
	int ok, k;

	w->n = c->n;
	w->p = c->p;
	w->m = r->ncon;
	w->nf = r->nforce;
	w->rational = c->rational;
	w->nh = 3 + c->rational;
	w->keep0 = c->rational || o->rest;
	for (k = 0; k < w->m; k++) {
		w->split |= w->rational && r->con[k].order > 0;
		w->mw += r->con[k].order == 0;
	}
	w->Ph = mem_alloc((size_t)w->nh * n, sizeof *w->Ph);
	if (w->keep0)
		w->Ph0 = mem_alloc((size_t)w->nh * n, sizeof *w->Ph0);
	if (o->rest)
		w->D = mem_zalloc((size_t)w->nh * n, sizeof *w->D);
	if (w->nf)
		w->f = mem_zalloc(3 * n, sizeof *w->f);
	w->tgt = malloc((3 * m + 1) * sizeof *w->tgt);
	w->tt = malloc((3 * m + 1) * sizeof *w->tt);
	w->wd = calloc((m + 1) * (DM_MAXDEG + 1), sizeof *w->wd);
	ok = w->Ph && (!w->keep0 || w->Ph0) && (!o->rest || w->D) && (!w->nf || w->f) &&
	    w->tgt && w->tt && w->wd;
	ok = sys_alloc(&w->s, w->n, w->p, w->m, o->exact) == 0 && ok;
	if (w->split) {
		w->wcon = calloc((size_t)w->mw + 1, sizeof *w->wcon);
		ok = sys_alloc(&w->sw, w->n, w->p, w->mw, o->exact) == 0 && w->wcon && ok;
	}
	if (!ok)
		return dm_errc(e, DM_ENOMEM, c->file, c->line, "out of memory");
	return 0;
}

static void
work_free(struct solve_work *w)
{
	free(w->Ph0);
	free(w->Ph);
	free(w->D);
	free(w->f);
	free(w->tgt);
	free(w->tt);
	free(w->wd);
	sys_free(&w->s);
	sys_free(&w->sw);
	free(w->wcon);
}

/* The input's homogeneous columns (x w, y w, z w, w) and its energy. */
static void
homogeneous(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, struct solve_report *r)
{
	int n = w->n, i, cc;

	if (!w->keep0) {
		if (o->energies)
			r->energy_before = energy4(c, w->alpha, w->beta, c->P, 1, 4);
		return;
	}
	for (i = 0; i < n; i++) {
		double wi = c->P[4 * (size_t)i + 3];

		for (cc = 0; cc < 3; cc++)
			w->Ph0[(size_t)cc * n + i] = c->P[4 * (size_t)i + cc] * wi;
		if (w->rational)
			w->Ph0[3 * (size_t)n + i] = wi;
	}
	if (o->energies)
		r->energy_before = energy4(c, w->alpha, w->beta, w->Ph0, (size_t)n, 1);
}

/* K (+ gamma M) into s->H, and the mean of its diagonal, the rows' scale. */
static int
sys_stiffness(struct solve_work *w, struct sys *s, const struct dm_curve *c,
    const struct dm_stiffness *st, const struct solve_opts *o, struct dm_err *e)
{
	int n = w->n, p = w->p, i;
	size_t len = (size_t)n * (size_t)(p + 1);

	if (st != NULL)
		memcpy(s->H, st->K, len * sizeof *s->H);
	else
		stiffness_add(n, p, c->U, w->alpha, w->beta, 0, s->H);
	if (o->rest && o->gamma > 0)
		stiffness_add(n, p, c->U, 0, 0, o->gamma, s->H);
	if (stiffness_finite(s->H, len, c->file, c->line, e) < 0)
		return -1;
	w->md = 0;
	for (i = 0; i < n; i++)
		w->md += s->H[(size_t)i * (p + 1)];
	w->md /= n;
	return 0;
}

/*
 * Row b for constraint q: C^(k)(T) = sum_j v_j P^h_first+j.  Without g,
 * v_j = N^(k)_j(T), the k-th derivative of the homogeneous curve (all a
 * B-spline needs, and a rational point's B P^h = W X).  With g, the
 * derivatives g^(i) = (1/w)^(i) at T of a rational curve whose weights are
 * known, C = (1/w) P^h and Leibniz's rule make the Cartesian derivative
 * itself linear in P^h:
 *	v_j = sum_i binom(k, i) g^(k-i)(T) N^(i)_j(T).
 * Its weight follows: rho scaled to K, a the penalty.
 */
static void
set_row(const struct solve_work *w, struct row *b, const struct dm_curve *c,
    const struct solve_con *q, const double *g, const struct solve_opts *o,
    struct solve_report *r)
{
	double ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)], coef[DM_MAXDEG + 1], bc;
	int p = w->p, sp = find_span(w->n, p, q->t, c->U), k = q->order, i, j;

	basis_ders(sp, q->t, p, k, c->U, ders);
	/* coef[i] = binom(k, i) g^(k-i), bc built up along i */
	for (i = 0, bc = 1; g != NULL && i < k; bc = bc * (k - i) / (i + 1), i++)
		coef[i] = bc * g[k - i];
	b->first = sp - p;
	b->norm2 = 0;
	for (j = 0; j <= p; j++) {
		b->v[j] = ders[k * (p + 1) + j];
		if (g != NULL) {
			b->v[j] *= g[0];
			for (i = 0; i < k; i++)
				b->v[j] += coef[i] * ders[i * (p + 1) + j];
		}
		b->norm2 += b->v[j] * b->v[j];
	}
	b->rho = w->md / b->norm2;
	b->a = o->penalty > 0 ? o->penalty : DM_PENALTY * b->rho;
	if (b->a > r->penalty_max)
		r->penalty_max = b->a;
}

/* The system matrix, first K (+ gamma M), and the rows B_k with their weights. */
static int
system_rows(struct solve_work *w, const struct dm_curve *c,
    const struct dm_stiffness *st, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e)
{
	int k;

	if (sys_stiffness(w, &w->s, c, st, o, e) < 0)
		return -1;
	for (k = 0; k < w->m; k++)
		set_row(w, &w->s.row[k], c, &r->con[k], NULL, o, r);
	return 0;
}

/*
 * A split case's two systems: the weight system sw, K with the rows of the
 * point-type constraints only (wcon), ready to solve; and K in s, whose
 * rows (set_row with the weights) wait for the weights.
 */
static int
split_rows(struct solve_work *w, const struct dm_curve *c,
    const struct dm_stiffness *st, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e)
{
	int k, l = 0;

	if (sys_stiffness(w, &w->s, c, st, o, e) < 0)
		return -1;
	memcpy(w->sw.H, w->s.H, (size_t)w->n * (size_t)(w->p + 1) * sizeof *w->sw.H);
	for (k = 0; k < w->m; k++)
		if (r->con[k].order == 0) {
			w->wcon[l] = r->con[k];
			set_row(w, &w->sw.row[l++], c, &r->con[k], NULL, o, r);
		}
	return 0;
}

/*
 * The derivatives of g = 1/w at each constraint from those of w (wd),
 * by w g = 1 and Leibniz: g^(k) = -(1/w) sum_{i=1..k} binom(k, i) w^(i)
 * g^(k-i); then the x, y, z rows of s, each times w(T) with its target
 * (solve_xyz), so that the condition weighs against the 4D energy as a
 * point's B P^h = W X does: equal weights then give the B-spline's
 * curve in penalty mode too, not only to the penalty's accuracy.
 */
static void
rational_rows(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, struct solve_report *r)
{
	double g[DM_MAXDEG + 1], bc;
	int k, j, i;

	for (k = 0; k < w->m; k++) {
		const double *wk = w->wd + (size_t)k * (DM_MAXDEG + 1);

		g[0] = 1 / wk[0];
		for (j = 1; j <= r->con[k].order; j++) {
			g[j] = 0;
			for (i = 1, bc = j; i <= j; bc = bc * (j - i) / (i + 1), i++)
				g[j] -= bc * wk[i] * g[j - i];
			g[j] *= g[0];
		}
		/* w(T) times the row (and the target): scaled as B P^h = W X is */
		for (j = 0; j <= r->con[k].order; j++)
			g[j] *= wk[0];
		set_row(w, &w->s.row[k], c, &r->con[k], g, o, r);
	}
}

/*
 * The guard: H = K + 2 sum r B^T B, with constraints weighted like
 * control points, carries the problem's own conditioning (the penalty
 * method's large a only adds benign ill-conditioning on top), and it
 * is what the refusal measures, as |H|_1 |H^-1|_1.  Exact mode factors
 * H itself.  The penalty method factors only its own matrix
 * Hp = H + 2 sum (a - r) B^T B, in place of K, and takes |Hp^-1|_1 for
 * |H^-1|_1: raising a constraint's weight from r to a stiffens only
 * the constraint's own direction, which r already holds as firmly as
 * the neighbouring control points are held, so the softest modes,
 * which set |H^-1|, hardly change.  As Hp >= H it is a lower bound
 * of the guard's condition, within 3% of it wherever the condition
 * exceeds 1e6 (test_solve checks both against the dense truth); only
 * constraints as dense as the control points, on systems with a
 * condition far below the threshold, put it lower (2.3 times, at
 * 3.8e3, with 12 constraints on 40 control points).
 */
static int
guard(struct solve_work *w, struct sys *s, const struct dm_curve *c,
    const struct solve_opts *o, struct solve_report *r, struct dm_err *e)
{
	int n = w->n, p = w->p, m = s->m, i, k;
	double hnorm, cond;

	add_rows(s, 0);
	hnorm = band_norm1(n, p, s->H);
	if (o->exact) {
		memcpy(s->U, s->H, (size_t)n * (size_t)(p + 1) * sizeof *s->U);
		if (band_cholesky(n, p, s->U, &i) < 0)
			return singular_error(c, i, e);
	} else {
		/*
		 * The default penalty is DM_PENALTY times the stiffness: a
		 * stiffness beyond 1e300 (a tiny knot span, a huge -a or -b)
		 * takes it past a double.
		 */
		if (!isfinite(r->penalty_max))
			return dm_errc(e, DM_ENUMERIC, c->file, c->line,
			    "system cannot be solved: the default penalty, %g times the stiffness (mean diagonal %s), overflows a double; use exact mode (-x), or rescale the knots nearer [0, 1] (their span, %s, sets the stiffness)",
			    DM_PENALTY, num_text(w->md).s, num_text(c->U[c->n + c->p] - c->U[0]).s);
		add_rows(s, 1);
		if (band_cholesky(n, p, s->U, &i) < 0) {
			/*
			 * A pivot that cancels where a large penalty sits is the
			 * penalty drowning K in rounding; elsewhere K is singular.
			 */
			for (k = 0; k < m; k++)
				if (s->row[k].a > s->row[k].rho && i >= s->row[k].first &&
				    i <= s->row[k].first + p)
					break;
			if (k == m)
				return singular_error(c, i, e);
			return dm_errc(e, DM_ENUMERIC, c->file, c->line,
			    "system cannot be solved accurately: the penalty %s swamps the stiffness near control point %d; use a smaller penalty (-k) or exact mode (-x)",
			    num_text(r->penalty_max).s, i);
		}
	}
	/* Ph's first 3 n are free until x, y and z are solved. */
	cond = hnorm * band_inv_norm1(n, p, s->U, w->Ph);
	if (cond > r->cond)
		r->cond = cond;
	if (cond > DM_MAXCOND)
		return cond_error(c, w->beta, w->md, cond, e);
	return 0;
}

/* Forces (paper Fig. 4): f += N(T)^T F, on the homogeneous x, y, z. */
static void
add_forces(struct solve_work *w, const struct dm_curve *c, const struct solve_report *r)
{
	double N[DM_MAXDEG + 1];
	int n = w->n, p = w->p, k, j, cc;

	for (k = 0; k < w->nf; k++) {
		const struct dm_record *x = r->force[k];
		int sp = find_span(n, p, x->t, c->U);

		basis_funs(sp, x->t, p, c->U, N);
		for (cc = 0; cc < 3; cc++)
			for (j = 0; j <= p; j++)
				w->f[(size_t)cc * n + sp - p + j] += N[j] * x->x[cc];
	}
}

/* Control weight i came out wi <= 0 or NaN: name it and the constraint weights. */
static int
weight_error(const struct dm_curve *c, const struct solve_report *r, int i,
    double wi, struct dm_err *e)
{
	char list[160];
	size_t used = 0;
	int k, m = r->ncon;

	list[0] = '\0';
	for (k = 0; k < m && used + NUM_MAXLEN + 3 < sizeof list; k++)
		if (r->con[k].order == 0)
			used += (size_t)snprintf(list + used, sizeof list - used, "%s%s",
			    used ? ", " : "", num_text(r->con[k].w).s);
	if (isnan(wi))
		return dm_errc(e, DM_ENUMERIC, c->file, c->line,
		    "weight of control point %d comes out NaN: the weight system overflowed a double with the constraint weights (%s)",
		    i, list);
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "weight of control point %d comes out %.3g <= 0: the constraint weights (%s) are too far apart",
	    i, wi, list);
}

/*
 * The weight equation first (paper eq. 34): B_k w = W for each point-type
 * constraint, with the system s whose m rows are those constraints (con):
 * derivative constraints hold in 3D and say nothing of the weights.  Then
 * w and its derivatives at every constraint, for the x, y, z rows.
 */
static int
solve_weight(struct solve_work *w, struct sys *s, const struct solve_con *con,
    int m, const struct dm_curve *c, const struct solve_opts *o,
    const struct solve_report *r, struct dm_err *e)
{
	int n = w->n, p = w->p, i, j, k;
	double wbar = 0, *wc = w->Ph + 3 * (size_t)n;

	/*
	 * In absolute mode solve for w - wbar, wbar the first point
	 * constraint's weight: constants cost no energy (K 1 = 0), so
	 * equal constraint weights give equal control weights exactly,
	 * not to the penalty system's rounding.
	 */
	if (m > 0 && !o->rest)
		wbar = con[0].w;
	for (k = 0; k < m; k++)
		w->tgt[k] = con[k].w - wbar;
	coord(s, NULL, w->tgt, o->rest ? w->Ph0 + 3 * (size_t)n : NULL, w->tt,
	    column(w->D, n, 3), wc, 1);
	for (i = 0; i < n; i++)
		wc[i] += wbar;
	for (i = 0; i < n; i++)
		if (!(wc[i] > 0))
			return weight_error(c, r, i, wc[i], e);
	for (k = 0; k < r->ncon; k++)
		for (j = 0; j <= r->con[k].order; j++)
			w->wd[(size_t)k * (DM_MAXDEG + 1) + j] =
			    col_deriv(n, p, c->U, wc, r->con[k].t, j);
	return 0;
}

/*
 * x, y, z, all three in one pass of each banded solve.  The targets: a
 * B-spline's X; a rational curve's W X for a point when its rows are the
 * homogeneous ones (B P^h = W X, eq. 34); w(T) X when they are the
 * Cartesian rows of a split case, times w(T) (rational_rows).
 */
static void
solve_xyz(struct solve_work *w, const struct solve_opts *o, const struct solve_report *r)
{
	int m = w->m, cc, k;

	for (cc = 0; cc < 3; cc++)
		for (k = 0; k < m; k++) {
			const struct solve_con *q = &r->con[k];

			w->tgt[(size_t)cc * m + k] = !w->rational ? q->x[cc] :
			    (w->split ? w->wd[(size_t)k * (DM_MAXDEG + 1)] : q->w) * q->x[cc];
		}
	coord(&w->s, w->f, w->tgt, o->rest ? w->Ph0 : NULL, w->tt, w->D, w->Ph, 3);
}

/*
 * A solution beyond a double: say what asked for it.  A rational curve's
 * targets are W X, which can overflow although W and X do not: then the
 * weights are to blame, and scaling them all alike leaves the curve as it
 * is.  Otherwise the target farthest out.
 */
static int
overflow_check(const struct solve_work *w, const struct dm_curve *c,
    const struct solve_report *r, struct dm_err *e)
{
	const struct dm_record *big = NULL;
	double bx = -1;
	int i, k, cc, len = w->nh * w->n;

	for (i = 0; i < len && isfinite(w->Ph[i]); i++)
		;
	if (i == len && isfinite(w->md))
		return 0;
	for (k = 0; k < w->m; k++)
		for (cc = 0; cc < 3; cc++)
			if (!isfinite(w->tgt[(size_t)cc * w->m + k]))
				return dm_errc(e, DM_ENUMERIC, r->con[k].rec->file, r->con[k].rec->line,
				    "the solution overflows a double: this constraint's weight (%s) times its target overflows; scale all the weights down alike (the curve stays the same)",
				    num_text(w->split ? w->wd[(size_t)k * (DM_MAXDEG + 1)] : r->con[k].w).s);
	for (k = 0; k < w->m; k++)
		for (cc = 0; cc < 3; cc++)
			if (fabs(r->con[k].x[cc]) > bx) {
				bx = fabs(r->con[k].x[cc]);
				big = r->con[k].rec;
			}
	if (big != NULL)
		return dm_errc(e, DM_ENUMERIC, big->file, big->line,
		    "the solution overflows a double: this constraint's target is too far out");
	return dm_errc(e, DM_ENUMERIC, c->file, c->line, "the solution overflows a double");
}

/* Nothing can fail from here on: the result goes into c, the residuals into r. */
static void
commit(const struct solve_work *w, struct dm_curve *c, const struct solve_opts *o,
    struct solve_report *r)
{
	double ders[3 * (DM_MAXDEG + 1)];
	int k, cc;

	to_cartesian(w->n, w->Ph, w->rational, w->D, c->P);
	for (k = 0; k < w->m; k++) {
		struct solve_con *q = &r->con[k];
		double d2 = 0;

		curve_derivs(c, q->t, q->order, ders);
		for (cc = 0; cc < 3; cc++)
			d2 += (ders[3 * q->order + cc] - q->x[cc]) * (ders[3 * q->order + cc] - q->x[cc]);
		q->resid = sqrt(d2);
		if (!w->rational)
			q->w = 1;
	}
	if (o->energies)
		r->energy_after = energy4(c, w->alpha, w->beta, w->Ph, (size_t)w->n, 1);
}

int
solve_curve(struct dm_curve *c, const struct dm_stiffness *st,
    const struct dm_record *const *rec, int nrec, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e)
{
	struct solve_work w;
	int unchanged = 0;

	memset(r, 0, sizeof *r);
	memset(&w, 0, sizeof w);
	if (stiffness_used(c, st, o, &w.alpha, &w.beta, e) < 0)
		return -1;
	if (resolve(c, rec, nrec, o, r, e) < 0 ||
	    (unchanged = check_problem(c, o, r, w.alpha, e)) < 0 ||
	    work_alloc(&w, c, o, r, e) < 0)
		goto fail;
	homogeneous(&w, c, o, r);
	if (unchanged) {
		/* Rest mode with nothing to do: D = 0, the input as it is. */
		r->unchanged = 1;
		r->energy_after = r->energy_before;
		work_free(&w);
		return 0;
	}
	if (w.split) {
		/* the weights from the point-type constraints, then x, y, z in 3D */
		if (split_rows(&w, c, st, o, r, e) < 0 || guard(&w, &w.sw, c, o, r, e) < 0 ||
		    (o->exact && schur_build(&w.sw, w.wcon, e) < 0) ||
		    solve_weight(&w, &w.sw, w.wcon, w.mw, c, o, r, e) < 0)
			goto fail;
		rational_rows(&w, c, o, r);
		if (guard(&w, &w.s, c, o, r, e) < 0 ||
		    (o->exact && schur_build(&w.s, r->con, e) < 0))
			goto fail;
	} else if (system_rows(&w, c, st, o, r, e) < 0 || guard(&w, &w.s, c, o, r, e) < 0 ||
	    (o->exact && schur_build(&w.s, r->con, e) < 0) ||
	    (w.rational && solve_weight(&w, &w.s, r->con, w.m, c, o, r, e) < 0))
		goto fail;
	add_forces(&w, c, r);
	solve_xyz(&w, o, r);
	if (overflow_check(&w, c, r, e) < 0)
		goto fail;
	commit(&w, c, o, r);
	work_free(&w);
	return 0;
fail:
	work_free(&w);
	solve_report_free(r);
	return -1;
}

void
solve_report_free(struct solve_report *r)
{
	free(r->con);
	free(r->force);
	r->con = NULL;
	r->force = NULL;
	r->ncon = r->nforce = 0;
}
