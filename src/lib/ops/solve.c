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
#include "solve.h"
#include "stiffness.h"

/*
 * Newton steps of the rational derivative iteration before it is a
 * failure (two suffice: the map is affine), and the most unknowns it takes
 * (one banded solve each, and a dense LU of that order).
 */
#define MAXITER		8
#define MAXUNKNOWN	200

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

/*
 * Rest mode solves for the displacement D = x - x0: the targets become
 * t - B x0.  base is x0 (NULL in absolute mode); x gets x0 + D, d gets D
 * (rest mode only).  Columns as sys_solve(); tt holds nc m targets.
 */
static void
coord(struct sys *s, const double *f, const double *t, const double *base,
    double *tt, double *d, double *x, int nc)
{
	size_t i, len = (size_t)nc * (size_t)s->n;
	int k, c;

	if (base == NULL) {
		sys_solve(s, f, t, x, nc);
		return;
	}
	for (c = 0; c < nc; c++)
		for (k = 0; k < s->m; k++)
			tt[c * s->m + k] = t[c * s->m + k] -
			    row_dot(&s->row[k], s->p, base + (size_t)c * s->n);
	sys_solve(s, f, tt, d, nc);
	for (i = 0; i < len; i++)
		x[i] = base[i] + d[i];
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

/* The larger of m and the largest |x|, |y|, |z| of n points x y z w. */
static double
max_abs_xyz(const double *P, int n, double m)
{
	size_t i, len = 4 * (size_t)n;

	for (i = 0; i < len; i += 4) {
		if (fabs(P[i]) > m)
			m = fabs(P[i]);
		if (fabs(P[i + 1]) > m)
			m = fabs(P[i + 1]);
		if (fabs(P[i + 2]) > m)
			m = fabs(P[i + 2]);
	}
	return m;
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
		q->order = x->kind == DM_REC_DRAG || x->kind == DM_REC_PIN ? 0 : x->order;
		if (q->order > c->p)
			return dm_errf(e, x->file, x->line,
			    "derivative of order %d above the curve's degree %d is zero: it cannot be constrained",
			    q->order, c->p);
		if (x->kind == DM_REC_DRAG)
			q->t = curve_invert(c, x->from, NULL);
		else
			q->t = x->t;
		if (x->kind == DM_REC_PIN) {
			curve_derivs(c, q->t, 0, d);
			memcpy(q->x, d, sizeof q->x);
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

/*
 * The constraint that gives C^(j)(T) exactly for constraint k (one of
 * order j at the same parameter), or -1: that derivative is unknown.
 */
static int
known_at(const struct solve_report *r, int k, int j)
{
	int l;

	for (l = 0; l < r->ncon; l++)
		if (r->con[l].order == j && r->con[l].t == r->con[k].t)
			return l;
	return -1;
}

/* The condition message the man page documents. */
static int
singular_error(const struct dm_curve *c, int row, struct dm_err *e)
{
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "singular system: the constraints do not determine the curve near control point %d (add constraints there)",
	    row);
}

static int
cond_error(const struct dm_curve *c, double cond, struct dm_err *e)
{
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "system cannot be solved accurately: condition estimate ~1e%d; use a smaller penalty (-k), exact mode (-x), or more constraints",
	    (int)floor(log10(cond) + 0.5));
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
	double *est;		/* guessed C^(j)(T_k): 3 at (k (DM_MAXDEG + 1) + j) 3 */
	double *wd;		/* w^(j)(T_k) at k (DM_MAXDEG + 1) + j */
	/* The rational derivative iteration, with nu unknowns (uk, uj). */
	int nu, *uk, *uj, *piv;
	double *J;		/* nu x nu: I - J, factored */
	double *res;		/* 3 columns of nu */
	double *P;		/* 4 n: a trial curve's control points */
	double *dt, *dx;	/* m + 1 targets, n unknowns: J's probes */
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
			    "stiffness block has alpha %g beta %g, not the -a/-b asked for (%g, %g)",
			    st->alpha, st->beta, *alpha, *beta);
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
	} else if (!(o->rest && o->gamma > 0) && determined(c, r, alpha, e) < 0)
		return -1;
	if (o->exact && r->ncon > DM_MAXEXACT)
		return dm_errc(e, DM_ELIMIT, c->file, c->line, "%d constraints: exact mode takes at most %d (use the penalty method)",
		    r->ncon, DM_MAXEXACT);
	return 0;
}

/*
 * How many lower derivatives C^(j)(T) of rational derivative constraints
 * no constraint gives: the iteration's unknowns.
 */
static int
count_unknowns(const struct solve_report *r, int rational)
{
	int k, j, nu = 0;

	for (k = 0; rational && k < r->ncon; k++)
		for (j = 0; j < r->con[k].order; j++)
			if (known_at(r, k, j) < 0)
				nu++;
	return nu;
}

/*
 * Memory: the band H (factored in place by the penalty method, copied
 * into U by exact mode), the homogeneous solution Ph, and only what the
 * case needs besides (the input's homogeneous columns Ph0 when rational
 * or in rest mode, D in rest mode, f with forces, exact mode's 6 n of
 * work for three columns and its m x m Schur complement, the rational
 * iteration's 5 n and nu^2): with the curve's own 5 n, 12 n doubles for a
 * cubic by the penalty method, 22 n exactly.  Too many unknowns for the
 * iteration are refused later (solve_xyz), in their turn.
 */
static int
work_alloc(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, const struct solve_report *r, struct dm_err *e)
{
	struct sys *s = &w->s;
	size_t n = (size_t)c->n, m = (size_t)r->ncon, len = n * (size_t)(c->p + 1);
	int ok;

	w->n = c->n;
	w->p = c->p;
	w->m = r->ncon;
	w->nf = r->nforce;
	w->rational = c->rational;
	w->nh = 3 + c->rational;
	w->keep0 = c->rational || o->rest;
	w->Ph = mem_alloc((size_t)w->nh * n, sizeof *w->Ph);
	if (w->keep0)
		w->Ph0 = mem_alloc((size_t)w->nh * n, sizeof *w->Ph0);
	if (o->rest)
		w->D = mem_zalloc((size_t)w->nh * n, sizeof *w->D);
	if (w->nf)
		w->f = mem_zalloc(3 * n, sizeof *w->f);
	w->tgt = malloc((3 * m + 1) * sizeof *w->tgt);
	w->tt = malloc((3 * m + 1) * sizeof *w->tt);
	w->est = calloc(3 * (m + 1) * (DM_MAXDEG + 1), sizeof *w->est);
	w->wd = calloc((m + 1) * (DM_MAXDEG + 1), sizeof *w->wd);
	ok = w->Ph && (!w->keep0 || w->Ph0) && (!o->rest || w->D) && (!w->nf || w->f) &&
	    w->tgt && w->tt && w->est && w->wd;

	s->n = w->n;
	s->p = w->p;
	s->m = w->m;
	s->exact = o->exact;
	s->row = calloc(m + 1, sizeof *s->row);
	s->H = mem_zalloc(len, sizeof *s->H);
	/* The penalty method factors H in place; exact mode keeps H. */
	s->U = o->exact ? mem_alloc(len, sizeof *s->U) : s->H;
	s->lam = malloc((SYS_COLS * m + 1) * sizeof *s->lam);
	s->dlam = malloc((SYS_COLS * m + 1) * sizeof *s->dlam);
	if (o->exact) {
		s->t1 = mem_alloc(SYS_COLS * n, sizeof *s->t1);
		s->t2 = mem_alloc(SYS_COLS * n, sizeof *s->t2);
		s->schur = malloc((m * m + 1) * sizeof *s->schur);
	}
	ok = ok && s->row && s->H && s->U && s->lam && s->dlam &&
	    (!o->exact || (s->t1 && s->t2 && s->schur));

	w->nu = count_unknowns(r, c->rational);
	if (w->nu > 0 && w->nu <= MAXUNKNOWN) {
		size_t nu = (size_t)w->nu;

		w->uk = malloc(nu * sizeof *w->uk);
		w->uj = malloc(nu * sizeof *w->uj);
		w->piv = malloc(nu * sizeof *w->piv);
		w->J = malloc(nu * nu * sizeof *w->J);
		w->res = malloc(3 * nu * sizeof *w->res);
		w->P = mem_zalloc(4 * n, sizeof *w->P);
		w->dt = calloc(m + 1, sizeof *w->dt);
		w->dx = mem_alloc(n, sizeof *w->dx);
		ok = ok && w->uk && w->uj && w->piv && w->J && w->res && w->P && w->dt && w->dx;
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
	free(w->est);
	free(w->wd);
	free(w->s.row);
	if (w->s.U != w->s.H)
		free(w->s.U);
	free(w->s.H);
	free(w->s.t1);
	free(w->s.t2);
	free(w->s.lam);
	free(w->s.dlam);
	free(w->s.schur);
	free(w->uk);
	free(w->uj);
	free(w->piv);
	free(w->J);
	free(w->res);
	free(w->P);
	free(w->dt);
	free(w->dx);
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

/* The system matrix, first K (+ gamma M), and the rows B_k with their weights. */
static int
system_rows(struct solve_work *w, const struct dm_curve *c,
    const struct dm_stiffness *st, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e)
{
	double ders[(DM_MAXDEG + 1) * (DM_MAXDEG + 1)];
	struct sys *s = &w->s;
	int n = w->n, p = w->p, i, j, k;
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
	for (k = 0; k < w->m; k++) {
		struct row *b = &s->row[k];
		int sp = find_span(n, p, r->con[k].t, c->U), ord = r->con[k].order;

		basis_ders(sp, r->con[k].t, p, ord, c->U, ders);
		b->first = sp - p;
		b->norm2 = 0;
		for (j = 0; j <= p; j++) {
			b->v[j] = ders[ord * (p + 1) + j];
			b->norm2 += b->v[j] * b->v[j];
		}
		b->rho = w->md / b->norm2;
		b->a = o->penalty > 0 ? o->penalty : DM_PENALTY * b->rho;
		if (b->a > r->penalty_max)
			r->penalty_max = b->a;
	}
	return 0;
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
guard(struct solve_work *w, const struct dm_curve *c, const struct solve_opts *o,
    struct solve_report *r, struct dm_err *e)
{
	struct sys *s = &w->s;
	int n = w->n, p = w->p, m = w->m, i, k;
	double hnorm;

	add_rows(s, 0);
	hnorm = band_norm1(n, p, s->H);
	if (o->exact) {
		memcpy(s->U, s->H, (size_t)n * (size_t)(p + 1) * sizeof *s->U);
		if (band_cholesky(n, p, s->U, &i) < 0)
			return singular_error(c, i, e);
	} else {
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
			    "system cannot be solved accurately: the penalty %g swamps the stiffness near control point %d; use a smaller penalty (-k) or exact mode (-x)",
			    r->penalty_max, i);
		}
	}
	/* Ph (3 n at least) is free until the coordinates are solved. */
	r->cond = hnorm * band_inv_norm1(n, p, s->U, w->Ph);
	if (r->cond > DM_MAXCOND)
		return cond_error(c, r->cond, e);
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

/* Control weight i came out wi <= 0: name it and the constraint weights. */
static int
weight_error(const struct dm_curve *c, const struct solve_report *r, int i,
    double wi, struct dm_err *e)
{
	char list[160];
	size_t used = 0;
	int k, m = r->ncon;

	list[0] = '\0';
	for (k = 0; k < m && used + 24 < sizeof list; k++)
		if (r->con[k].order == 0)
			used += (size_t)snprintf(list + used, sizeof list - used, "%s%.7g",
			    used ? ", " : "", r->con[k].w);
	for (k = 0; k < m && r->con[k].order == 0; k++)
		;
	return dm_errc(e, DM_ENUMERIC, c->file, c->line,
	    "weight of control point %d comes out %.3g <= 0: the constraint weights (%s)%s are too far apart",
	    i, wi, list, k < m ? " with w' kept at the derivative constraints" : "");
}

/*
 * The weight equation first (paper eq. 34): B_k w = W for a point
 * constraint; a derivative constraint keeps w's derivative as it is
 * (so all four coordinates share the rows and the factorisation).
 * Then w and its derivatives at each constraint, for the x, y, z targets.
 */
static int
solve_weight(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, const struct solve_report *r, struct dm_err *e)
{
	int n = w->n, p = w->p, m = w->m, i, j, k;
	double wbar = 0, *wc = w->Ph + 3 * (size_t)n;

	/*
	 * In absolute mode solve for w - wbar, wbar the first point
	 * constraint's weight: constants cost no energy (K 1 = 0), so
	 * equal constraint weights give equal control weights exactly,
	 * not to the penalty system's rounding.
	 */
	for (k = 0; k < m && !o->rest; k++)
		if (r->con[k].order == 0) {
			wbar = r->con[k].w;
			break;
		}
	for (k = 0; k < m; k++)
		w->tgt[k] = r->con[k].order == 0 ? r->con[k].w - wbar :
		    col_deriv(n, p, c->U, w->Ph0 + 3 * (size_t)n, r->con[k].t, r->con[k].order);
	coord(&w->s, NULL, w->tgt, o->rest ? w->Ph0 + 3 * (size_t)n : NULL, w->tt,
	    column(w->D, n, 3), wc, 1);
	for (i = 0; i < n; i++)
		wc[i] += wbar;
	for (i = 0; i < n; i++)
		if (!(wc[i] > 0))
			return weight_error(c, r, i, wc[i], e);
	for (k = 0; k < m; k++)
		for (j = 0; j <= r->con[k].order; j++)
			w->wd[(size_t)k * (DM_MAXDEG + 1) + j] =
			    col_deriv(n, p, c->U, wc, r->con[k].t, j);
	return 0;
}

/*
 * The unknown lower derivatives (uk, uj: constraint and order) and the
 * factored I - J of the Newton iteration: column b of J is the change of
 * every unknown C^(j)(T) when guess b grows by 1, from the linear operator
 * alone (no forces, no targets but guess b's share, binom(k, j) w^(k-j),
 * of its constraint's target), evaluated with the weights w fixed.
 */
static int
newton_jacobian(struct solve_work *w, const struct dm_curve *c,
    const struct solve_report *r, struct dm_err *e)
{
	double ders[3 * (DM_MAXDEG + 1)], *wc = w->Ph + 3 * (size_t)w->n;
	int n = w->n, nu = w->nu, *uk = w->uk, *uj = w->uj, k, j, a, b, i;
	struct dm_curve tmp;

	for (a = 0, k = 0; k < r->ncon; k++)
		for (j = 0; j < r->con[k].order; j++)
			if (known_at(r, k, j) < 0) {
				uk[a] = k;
				uj[a++] = j;
			}
	tmp = *c;
	tmp.P = w->P;
	for (b = 0; b < nu; b++) {
		int ord = r->con[uk[b]].order;
		double bc = 1;

		for (j = 0; j < uj[b]; j++)
			bc = bc * (ord - j) / (j + 1);
		w->dt[uk[b]] = bc * w->wd[(size_t)uk[b] * (DM_MAXDEG + 1) + ord - uj[b]];
		sys_solve(&w->s, NULL, w->dt, w->dx, 1);
		w->dt[uk[b]] = 0;
		/* x = dx / w, y = z = 0: C - C_old as a curve, w fixed. */
		for (i = 0; i < n; i++) {
			w->P[4 * (size_t)i] = w->dx[i] / wc[i];
			w->P[4 * (size_t)i + 3] = wc[i];
		}
		for (a = 0; a < nu; a++) {
			curve_derivs(&tmp, r->con[uk[a]].t, uj[a], ders);
			w->J[a * nu + b] = (a == b) - ders[3 * uj[a]];
		}
	}
	if (dense_lu_factor(w->J, nu, w->piv) < 0) {
		const struct dm_record *x = r->con[uk[0]].rec;

		return dm_errc(e, DM_ENUMERIC, x->file, x->line,
		    "rational derivative constraints cannot be met with these weights (the newton matrix is singular): add a point constraint at t = %g",
		    r->con[uk[0]].t);
	}
	return 0;
}

/*
 * The iteration's start: every guess from the input curve, the size its
 * convergence is measured against, and (with unknowns) J.
 */
static int
newton_start(struct solve_work *w, const struct dm_curve *c,
    const struct solve_report *r, double *scale, struct dm_err *e)
{
	double ders[3 * (DM_MAXDEG + 1)];
	int k;

	for (k = 0; w->rational && k < w->m; k++)
		if (r->con[k].order > 0) {
			curve_derivs(c, r->con[k].t, r->con[k].order, ders);
			memcpy(w->est + (size_t)k * 3 * (DM_MAXDEG + 1), ders,
			    3 * (size_t)r->con[k].order * sizeof *w->est);
		}
	*scale = w->nu > 0 ? max_abs_xyz(c->P, w->n, 0) : 1;
	if (*scale <= 0)
		*scale = 1;
	if (w->nu > MAXUNKNOWN)
		return dm_errc(e, DM_ELIMIT, c->file, c->line,
		    "%d lower derivatives of rational derivative constraints are unknown (at most %d): add point constraints at their parameters",
		    w->nu, MAXUNKNOWN);
	return w->nu > 0 ? newton_jacobian(w, c, r, e) : 0;
}

/*
 * The x, y, z targets from the current guesses.  A point constraint is
 * B P^h = X W (eq. 34).  A derivative constraint C^(k)(T) = V holds in 3D
 * when
 *	(w C)^(k) = sum_j binom(k, j) w^(k-j) C^(j) = B_k P^h,
 * linear once w is known and the lower derivatives C^(j)(T), j < k, are:
 * from a constraint of order j at the same T when there is one, from the
 * guess est otherwise.  For a non-rational curve w = 1 and the target is V
 * itself.
 */
static void
xyz_targets(struct solve_work *w, const struct solve_report *r)
{
	int m = w->m, cc, k, j, l;
	double bc;

	for (cc = 0; cc < 3; cc++)
		for (k = 0; k < m; k++) {
			const struct solve_con *q = &r->con[k];
			const double *wk = w->wd + (size_t)k * (DM_MAXDEG + 1);
			double *tk = &w->tgt[(size_t)cc * m + k];

			if (!w->rational) {
				*tk = q->x[cc];
				continue;
			}
			if (q->order == 0) {
				*tk = q->w * q->x[cc];
				continue;
			}
			*tk = wk[0] * q->x[cc];
			/* bc = binom(order, j), built up along j. */
			for (j = 0, bc = 1; j < q->order; bc = bc * (q->order - j) / (j + 1), j++) {
				l = known_at(r, k, j);
				*tk += bc * wk[q->order - j] * (l >= 0 ? r->con[l].x[cc] :
				    w->est[((size_t)k * (DM_MAXDEG + 1) + j) * 3 + cc]);
			}
		}
}

/*
 * res = F(est) - est: the lower derivatives of the curve just solved less
 * the guesses they were solved with; returns the largest |res|.  Leaves
 * that curve's control points in P.
 */
static double
newton_residual(struct solve_work *w, const struct dm_curve *c,
    const struct solve_report *r)
{
	double ders[3 * (DM_MAXDEG + 1)], change = 0;
	int nu = w->nu, i, cc;
	struct dm_curve tmp;

	to_cartesian(w->n, w->Ph, w->rational, NULL, w->P);
	tmp = *c;
	tmp.P = w->P;
	for (i = 0; i < nu; i++) {
		double *ek = w->est + ((size_t)w->uk[i] * (DM_MAXDEG + 1) + w->uj[i]) * 3;
		double *rs = w->res + i;

		curve_derivs(&tmp, r->con[w->uk[i]].t, w->uj[i], ders);
		for (cc = 0; cc < 3; cc++) {
			rs[(size_t)cc * nu] = ders[3 * w->uj[i] + cc] - ek[cc];
			if (fabs(rs[(size_t)cc * nu]) > change)
				change = fabs(rs[(size_t)cc * nu]);
		}
	}
	return change;
}

/*
 * x, y, z, all three in one pass of each banded solve.  The lower
 * derivatives a rational derivative constraint needs and no constraint
 * gives ("unknowns") start from the input curve and are found by Newton's
 * iteration on est = F(est), F the lower derivatives of the curve solved
 * with est.  F is affine (w is fixed), so its Jacobian J, probed once
 * with one banded solve per unknown, makes the first step exact up to
 * rounding and the second a check.
 */
static int
solve_xyz(struct solve_work *w, const struct dm_curve *c,
    const struct solve_opts *o, struct solve_report *r, struct dm_err *e)
{
	double scale, prev, change;
	int nu = w->nu, iter, cc, i;

	if (newton_start(w, c, r, &scale, e) < 0)
		return -1;
	for (iter = 0, prev = HUGE_VAL;; iter++) {
		xyz_targets(w, r);
		coord(&w->s, w->f, w->tgt, o->rest ? w->Ph0 : NULL, w->tt, w->D, w->Ph, 3);
		r->iterations = iter + 1;
		if (nu == 0)
			return 0;
		change = newton_residual(w, c, r);
		/*
		 * Converged: the guess reproduces itself to rounding, measured
		 * against the larger of the old and the new curve.  The penalty
		 * system's rounding, about 1e-9 of the curve's size, is a floor
		 * there: a step that no longer halves the residual below 1e-6 of
		 * the size has reached it.
		 */
		scale = max_abs_xyz(w->P, w->n, scale);
		if (change <= 1e-13 * scale || (!o->exact && change <= 1e-6 * scale &&
		    change > prev / 2))
			return 0;
		prev = change;
		if (iter + 1 >= MAXITER) {
			const struct dm_record *x = r->con[w->uk[0]].rec;

			return dm_errc(e, DM_ENUMERIC, x->file, x->line,
			    "rational derivative constraint did not converge in %d newton steps (residual %.3g): add a point constraint at t = %g",
			    MAXITER, change, r->con[w->uk[0]].t);
		}
		/* Newton: est += (I - J)^-1 res, per coordinate (J is the same). */
		for (cc = 0; cc < 3; cc++) {
			dense_lu_solve(w->J, w->piv, nu, w->res + (size_t)cc * nu);
			for (i = 0; i < nu; i++)
				w->est[((size_t)w->uk[i] * (DM_MAXDEG + 1) + w->uj[i]) * 3 + cc] +=
				    w->res[(size_t)cc * nu + i];
		}
	}
}

/* A solution beyond a double: say which target asked for it. */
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
	if (system_rows(&w, c, st, o, r, e) < 0 ||
	    guard(&w, c, o, r, e) < 0 ||
	    (o->exact && schur_build(&w.s, r->con, e) < 0))
		goto fail;
	add_forces(&w, c, r);
	if ((w.rational && solve_weight(&w, c, o, r, e) < 0) ||
	    solve_xyz(&w, c, o, r, e) < 0 ||
	    overflow_check(&w, c, r, e) < 0)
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
