/*
 * test_warp.c - ops/warp.h against the rules it documents:
 *  - the falloff: 1 on the curve, 0 at and beyond R, slope 0 at R from
 *    below (C1), by finite differences;
 *  - rig names: UNIT/CURVE@R gives the unit and the radius, a name
 *    without '/' its own unit, a name without '@' the default radius;
 *  - the default memberships: a vertex reached by curves of two units
 *    shares in proportion to the largest falloffs, a curve translated by
 *    d moving it by m f d exactly as computed here from the distance;
 *  - the blend: s = 0 gives a's points, s = 1 b's, bit for bit, and the
 *    weights between stay > 0; at s = 1 b's exactly also where a + (b -
 *    a) is not b in floating point (3 + (0.1 - 3) = 0.1 + 2^-53 8), so
 *    that a last keyframe is its pose.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "doc.h"
#include "warp.h"

#include "objects.h"
#include "tap.h"

static const double U4[] = { 0, 0, 0, 0, 1, 1, 1, 1 };

/* A straight cubic from (0, y, 0) to (3, y, 0), moved by d, named name. */
static void
line(struct dm_object *ob, const char *name, double y, const double *d)
{
	double P[16];
	int i;

	for (i = 0; i < 4; i++) {
		P[4 * i] = i + d[0];
		P[4 * i + 1] = y + d[1];
		P[4 * i + 2] = d[2];
		P[4 * i + 3] = 1;
	}
	memset(ob, 0, sizeof *ob);
	ob->kind = DM_OBJ_CURVE;
	make_curve(&ob->curve, 4, 3, U4, P, 0);
	ob->curve.name = strdup(name);
}

static void
test_falloff(void)
{
	double h = 1e-6, R = 2;

	ok(warp_falloff(0, R) == 1, "falloff 1 on the curve");
	ok(warp_falloff(R, R) == 0 && warp_falloff(3, R) == 0, "falloff 0 at and beyond R");
	ok(fabs((warp_falloff(R, R) - warp_falloff(R - h, R)) / h) < 1e-5,
	    "falloff's slope 0 at R (C1)");
	ok(fabs(warp_falloff(1, R) - 0.5625) < 1e-15, "falloff (1 - 1/4)^2 at R/2");
}

static void
test_rig_and_bind(void)
{
	static const double z[3] = { 0, 0, 0 }, d[3] = { 0, 0, 1 };
	struct dm_object ob[2], po[2];
	struct dm_doc doc = { "rig", ob, 2, NULL, 0 }, pose = { "pose", po, 2, NULL, 0 };
	const struct dm_curve *match[2];
	struct warp_rig rig;
	struct warp_bind b;
	struct dm_err e;
	double v[6] = { 1.5, 0.5, 0, 1.5, 9, 0 }, out[6], fa, fb, want;
	unsigned char moved[2];

	line(&ob[0], "mouth/lips@2", 0, z);
	line(&ob[1], "eye", 1, z);
	ok(warp_rig(&doc, 1.5, &rig, &e) == 0, "rig of two curves");
	ok(rig.nunit == 2 && strcmp(rig.unit[0], "mouth") == 0 && strcmp(rig.unit[1], "eye") == 0,
	    "units mouth and eye");
	ok(rig.cv[0].R == 2 && rig.cv[1].R == 1.5, "the name's radius, else the default");
	ok(rig.cv[0].lo[1] == -2 && rig.cv[0].hi[0] == 5, "box grown by the radius");
	ok(warp_bind(&rig, v, 2, NULL, &b, &e) == 0, "bind");
	ok(b.first[1] == 2 && b.first[2] == 2, "the near vertex bound to both, the far to none");
	/* pose: the mouth's curve lifted by d, the eye's as it was */
	line(&po[0], "mouth/lips@2", 0, d);
	line(&po[1], "eye", 1, z);
	ok(warp_match(&rig, &pose, match, &e) == 0, "pose matches");
	warp_apply(&b, match, v, out, moved);
	fa = warp_falloff(0.5, 2);
	fb = warp_falloff(0.5, 1.5);
	want = fa / (fa + fb) * fa;
	ok(fabs(out[2] - want) < 1e-14 && out[0] == 1.5 && out[1] == 0.5 && moved[0],
	    "moved by m f d: %.17g, want %.17g", out[2], want);
	ok(!moved[1] && out[3] == v[3] && out[4] == v[4] && out[5] == v[5], "far vertex stays");
	warp_bind_free(&b);
	warp_rig_free(&rig);
	/* a name without '/' is its own unit, without its @R */
	doc.nobj = 1;
	free(ob[0].curve.name);
	ob[0].curve.name = strdup("brow@1");
	ok(warp_rig(&doc, 0, &rig, &e) == 0 && strcmp(rig.unit[0], "brow") == 0 &&
	    rig.cv[0].R == 1, "brow@1: unit brow, radius 1");
	warp_rig_free(&rig);
	curve_free(&po[0].curve);
	curve_free(&po[1].curve);
	curve_free(&ob[0].curve);
	curve_free(&ob[1].curve);
}

static void
test_blend(void)
{
	struct dm_curve a, b, c;
	struct dm_err e;
	double P[16], Q[16];
	int i, k, good = 1;

	random_points(P, 4, 1, 3);
	random_points(Q, 4, 1, 3);
	make_curve(&a, 4, 3, U4, P, 1);
	make_curve(&b, 4, 3, U4, Q, 1);
	for (k = 0; k <= 8; k++) {
		if (warp_blend(&a, &b, k / 8.0, &c, &e) < 0) {
			ok(0, "blend");
			return;
		}
		for (i = 0; i < 16; i++) {
			if (k == 0 && c.P[i] != P[i])
				good = 0;
			if (k == 8 && c.P[i] != Q[i])
				good = 0;
			if (i % 4 == 3 && !(c.P[i] > 0))
				good = 0;
		}
		curve_free(&c);
	}
	ok(good, "blend: a at 0, b at 1, bit for bit; weights > 0 between");
	curve_free(&a);
	curve_free(&b);
}

/* s = 1 where a + 1 (b - a) rounds away from b: the end is b itself. */
static void
test_blend_end(void)
{
	volatile double x = 3, y = 0.1;
	struct dm_curve a, b, c;
	struct dm_err e;
	double P[16], Q[16];
	int i, good = 1;

	ok(x + (y - x) != y, "blend end: 3 + (0.1 - 3) is not 0.1 in doubles");
	for (i = 0; i < 16; i++) {
		P[i] = x;
		Q[i] = y;
	}
	make_curve(&a, 4, 3, U4, P, 1);
	make_curve(&b, 4, 3, U4, Q, 1);
	if (warp_blend(&a, &b, 1.0, &c, &e) < 0) {
		ok(0, "blend end");
		return;
	}
	for (i = 0; i < 16; i++)
		if (c.P[i] != Q[i])
			good = 0;
	ok(good, "blend end: s = 1 gives b's points and weights bit for bit");
	curve_free(&a);
	curve_free(&b);
	curve_free(&c);
}

int
main(void)
{
	test_falloff();
	test_rig_and_bind();
	test_blend();
	test_blend_end();
	return tap_done("test_warp");
}
