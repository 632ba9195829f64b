/*
 * doc.c - the document model's rules: who frees what, which record may
 * follow which curve, where records may stand (dm(5)).
 */
#include <stdlib.h>
#include <string.h>

#include "doc.h"
#include "num.h"

static const struct {
	const char *keyword, *form;
} rec_kinds[DM_REC_NKIND] = {
	[DM_REC_POINT] = { "point", "point T X Y Z [W]" },
	[DM_REC_TANGENT] = { "tangent", "tangent T X Y Z" },
	[DM_REC_DERIV] = { "deriv", "deriv K T X Y Z" },
	[DM_REC_PIN] = { "pin", "pin T" },
	[DM_REC_DRAG] = { "drag", "drag X0 Y0 Z0 X Y Z [W]" },
	[DM_REC_FORCE] = { "force", "force T X Y Z" },
	[DM_REC_MOVE] = { "move", "move T DX DY DZ [W]" },
	[DM_REC_DIRECTION] = { "direction", "direction T X Y Z" },
};

const char *
dm_rec_keyword(enum dm_rec_kind kind)
{
	return rec_kinds[kind].keyword;
}

const char *
dm_rec_form(enum dm_rec_kind kind)
{
	return rec_kinds[kind].form;
}

const char *
dm_obj_kind_name(enum dm_obj_kind kind)
{
	return kind == DM_OBJ_CURVE ? "curve" : "surface";
}

const double *
dm_obj_points(const struct dm_object *ob, size_t *n)
{
	if (ob->kind == DM_OBJ_CURVE) {
		*n = (size_t)ob->curve.n;
		return ob->curve.P;
	}
	*n = (size_t)ob->surface.nu * (size_t)ob->surface.nv;
	return ob->surface.P;
}

void
dm_doc_free(struct dm_doc *doc)
{
	int i;

	for (i = 0; i < doc->nobj; i++) {
		struct dm_object *o = &doc->obj[i];
		if (o->kind == DM_OBJ_CURVE)
			curve_free(&o->curve);
		else
			surface_free(&o->surface);
		free(o->rec);
		if (o->stiff)
			free(o->stiff->K);
		free(o->stiff);
	}
	free(doc->obj);
	free(doc->loose);
	memset(doc, 0, sizeof *doc);
}

int
dm_record_check(const struct dm_record *r, const struct dm_curve *c, struct dm_err *e)
{
	if (r->kind != DM_REC_DRAG && !(r->t >= curve_tmin(c) && r->t <= curve_tmax(c))) {
		char a[NUM_MAXLEN + 1], b[NUM_MAXLEN + 1], t[NUM_MAXLEN + 1];
		num_format(a, curve_tmin(c));
		num_format(b, curve_tmax(c));
		num_format(t, r->t);
		return dm_errf(e, r->file, r->line,
		    "parameter %s outside the curve's domain [%s, %s]", t, a, b);
	}
	if (r->has_w && !c->rational)
		return dm_errf(e, r->file, r->line,
		    "constraint weight given for a non-rational curve");
	return 0;
}

int
dm_doc_placed(const struct dm_doc *doc, struct dm_err *e)
{
	if (doc->nloose == 0)
		return 0;
	return dm_errf(e, doc->loose[0].file, doc->loose[0].line,
	    "record before any curve: in a stream a record applies to the curve before it (records for every curve go in a dmsolve -c file)");
}
