/*
 * obj.c - Wavefront OBJ meshes read whole, their positions and normals
 * rewritten, every other byte passed through (obj.h).
 */
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include "mem.h"
#include "num.h"
#include "obj.h"

#define OBJ_BLOCK (1 << 16)

/* The growing arrays of a read, and the line being read. */
struct objread {
	struct obj_mesh *m;
	size_t vcap, ncap, fcap, ccap;
	long line;
	struct dm_err *e;
};

static int
is_blank(int c)
{
	return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* The next token of text[*pos .. end): 1 with [*ts, *te), 0 at the line's end. */
static int
token(const char *text, size_t *pos, size_t end, size_t *ts, size_t *te)
{
	size_t i = *pos;

	while (i < end && is_blank((unsigned char)text[i]))
		i++;
	if (i == end)
		return 0;
	*ts = i;
	while (i < end && !is_blank((unsigned char)text[i]))
		i++;
	*te = *pos = i;
	return 1;
}

static int
slurp(FILE *f, struct obj_mesh *m, const char *head, size_t len, struct dm_err *e)
{
	size_t cap = 0, got;

	if (len > 0) {
		cap = len + 4 * OBJ_BLOCK;
		if ((m->text = malloc(cap)) == NULL)
			return dm_errc(e, DM_ENOMEM, m->file, 0, "out of memory");
		memcpy(m->text, head, len);
		m->len = len;
	}
	for (;;) {
		if (m->len + OBJ_BLOCK > cap) {
			size_t want = cap ? 2 * cap : 4 * OBJ_BLOCK;
			char *t;

			if (want > (size_t)DM_MAXOBJB + OBJ_BLOCK)
				want = (size_t)DM_MAXOBJB + OBJ_BLOCK;
			if ((t = mem_grow(m->text, m->len, want, 1)) == NULL)
				return dm_errc(e, DM_ENOMEM, m->file, 0, "out of memory");
			m->text = t;
			cap = want;
		}
		got = fread(m->text + m->len, 1, cap - m->len, f);
		m->len += got;
		if (m->len > (size_t)DM_MAXOBJB)
			return dm_errc(e, DM_ELIMIT, m->file, 0,
			    "a mesh of more than %ld bytes", (long)DM_MAXOBJB);
		if (got == 0)
			break;
	}
	if (ferror(f))
		return dm_errc(e, DM_ESYSTEM, m->file, 0, "read error");
	return 0;
}

/* Three numbers into x, the end of the third into *zend. */
static int
three(struct objread *r, const char *kw, size_t pos, size_t end, double *x, size_t *zend)
{
	const char *t = r->m->text;
	size_t ts, te;
	int k;

	for (k = 0; k < 3; k++) {
		if (!token(t, &pos, end, &ts, &te))
			return dm_errf(r->e, r->m->file, r->line, "%s with %d number%s, needs 3",
			    kw, k, k == 1 ? "" : "s");
		if (num_parse(t + ts, te - ts, &x[k]) != NUM_OK)
			return dm_errf(r->e, r->m->file, r->line, "%s: not a number", kw);
	}
	*zend = te;
	return 0;
}

static int
add_v(struct objread *r, size_t at, size_t pos, size_t end, int normal)
{
	struct obj_mesh *m = r->m;
	long *cnt = normal ? &m->nn : &m->nv;
	size_t *cap = normal ? &r->ncap : &r->vcap;
	double **x = normal ? &m->n : &m->v;
	size_t **a = normal ? &m->nat : &m->vat, **z = normal ? &m->nend : &m->vend;
	size_t c;

	if (*cnt == DM_MAXOBJV)
		return dm_errc(r->e, DM_ELIMIT, m->file, r->line, "more than %ld %s lines",
		    DM_MAXOBJV, normal ? "vn" : "v");
	if ((size_t)*cnt == *cap) {
		c = *cap ? 2 * *cap : 1024;
		if ((*x = mem_grow(*x, 3 * *cap, 3 * c, sizeof **x)) == NULL ||
		    (*a = mem_grow(*a, *cap, c, sizeof **a)) == NULL ||
		    (*z = mem_grow(*z, *cap, c, sizeof **z)) == NULL)
			return dm_errc(r->e, DM_ENOMEM, m->file, r->line, "out of memory");
		*cap = c;
	}
	(*a)[*cnt] = at;
	if (three(r, normal ? "vn" : "v", pos, end, *x + 3 * *cnt, &(*z)[*cnt]) < 0)
		return -1;
	(*cnt)++;
	return 0;
}

/* An index of a corner: 0-based in *k, or -1 with the error filled. */
static int
index_of(struct objread *r, const char *s, size_t len, long count, const char *what, long *k)
{
	char buf[32];
	char *end;
	long i;

	if (len == 0 || len >= sizeof buf)
		return dm_errf(r->e, r->m->file, r->line, "f: bad %s index", what);
	memcpy(buf, s, len);
	buf[len] = '\0';
	i = strtol(buf, &end, 10);
	if (*end != '\0' || i == 0)
		return dm_errf(r->e, r->m->file, r->line, "f: bad %s index '%s'", what, buf);
	if ((i > 0 && i > count) || (i < 0 && -i > count))
		return dm_errf(r->e, r->m->file, r->line,
		    "f: %s %ld does not exist (%ld defined so far)", what, i, count);
	*k = i > 0 ? i - 1 : count + i;
	return 0;
}

static int
add_corner(struct objread *r, size_t ts, size_t te)
{
	struct obj_mesh *m = r->m;
	const char *s = m->text + ts;
	const char *s1 = memchr(s, '/', te - ts), *s2 = NULL;
	size_t len = te - ts;
	long v, t, n = -1;

	if (s1 != NULL)
		s2 = memchr(s1 + 1, '/', (size_t)(s + len - s1 - 1));
	if (index_of(r, s, s1 ? (size_t)(s1 - s) : len, m->nv, "vertex", &v) < 0)
		return -1;
	if (s1 != NULL && (s2 == NULL || s2 > s1 + 1) &&
	    index_of(r, s1 + 1, (size_t)((s2 ? s2 : s + len) - s1 - 1), m->nt, "texture vertex",
	    &t) < 0)
		return -1;
	if (s2 != NULL &&
	    index_of(r, s2 + 1, (size_t)(s + len - s2 - 1), m->nn, "normal", &n) < 0)
		return -1;
	if (m->ncorner == DM_MAXOBJC)
		return dm_errc(r->e, DM_ELIMIT, m->file, r->line, "more than %ld face corners",
		    DM_MAXOBJC);
	if ((size_t)m->ncorner == r->ccap) {
		size_t c = r->ccap ? 2 * r->ccap : 4096;

		if ((m->cv = mem_grow(m->cv, r->ccap, c, sizeof *m->cv)) == NULL ||
		    (m->cn = mem_grow(m->cn, r->ccap, c, sizeof *m->cn)) == NULL)
			return dm_errc(r->e, DM_ENOMEM, m->file, r->line, "out of memory");
		r->ccap = c;
	}
	m->cv[m->ncorner] = v;
	m->cn[m->ncorner] = n;
	m->ncorner++;
	return 0;
}

static int
add_face(struct objread *r, size_t pos, size_t end)
{
	struct obj_mesh *m = r->m;
	size_t ts, te;
	long first = m->ncorner;

	if ((size_t)m->nf + 1 >= r->fcap) {
		size_t c = r->fcap ? 2 * r->fcap : 4096;

		if ((m->fcorner = mem_grow(m->fcorner, r->fcap, c, sizeof *m->fcorner)) == NULL)
			return dm_errc(r->e, DM_ENOMEM, m->file, r->line, "out of memory");
		r->fcap = c;
	}
	while (token(m->text, &pos, end, &ts, &te))
		if (add_corner(r, ts, te) < 0)
			return -1;
	if (m->ncorner - first < 3)
		return dm_errf(r->e, m->file, r->line, "f with %ld vertices, needs 3",
		    m->ncorner - first);
	m->fcorner[m->nf] = first;
	m->fcorner[++m->nf] = m->ncorner;
	return 0;
}

/* One line, text[at .. end): its keyword decides. */
static int
parse_line(struct objread *r, size_t at, size_t end)
{
	struct obj_mesh *m = r->m;
	size_t pos = at, ts, te;

	if (!token(m->text, &pos, end, &ts, &te))
		return 0;
	if (te - ts == 1 && m->text[ts] == 'v')
		return add_v(r, at, pos, end, 0);
	if (te - ts == 2 && memcmp(m->text + ts, "vn", 2) == 0)
		return add_v(r, at, pos, end, 1);
	if (te - ts == 2 && memcmp(m->text + ts, "vt", 2) == 0) {
		if (m->nt == DM_MAXOBJV)
			return dm_errc(r->e, DM_ELIMIT, m->file, r->line,
			    "more than %ld vt lines", DM_MAXOBJV);
		m->nt++;
		return 0;
	}
	if (te - ts == 1 && m->text[ts] == 'f')
		return add_face(r, pos, end);
	return 0;
}

/* The keywords that start an OBJ file and no dm(5) stream. */
static const char *const obj_keywords[] = {
	"v", "vt", "vn", "vp", "f", "l", "p", "o", "g", "s", "mtllib", "usemtl"
};

int
obj_sniff(FILE *f, char *head, size_t cap, size_t *len)
{
	char kw[8];
	size_t n = 0, k = 0, i;
	int c, comment = 0;

	/* blanks, comment lines and empty lines, then the first token */
	while (n < cap && (c = getc(f)) != EOF) {
		head[n++] = (char)c;
		if (comment) {
			comment = c != '\n';
			continue;
		}
		if (k == 0 && (c == ' ' || c == '\t' || c == '\r' || c == '\n'))
			continue;
		if (k == 0 && c == '#') {
			comment = 1;
			continue;
		}
		if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '#')
			break;
		if (k == sizeof kw - 1)
			break;
		kw[k++] = (char)c;
	}
	*len = n;
	if (k == 0 || k == sizeof kw - 1)
		return 0;
	kw[k] = '\0';
	for (i = 0; i < sizeof obj_keywords / sizeof obj_keywords[0]; i++)
		if (strcmp(kw, obj_keywords[i]) == 0)
			return 1;
	return 0;
}

int
obj_read(FILE *f, const char *name, struct obj_mesh *m, struct dm_err *e)
{
	return obj_read_head(f, name, NULL, 0, m, e);
}

int
obj_read_head(FILE *f, const char *name, const char *head, size_t len,
    struct obj_mesh *m, struct dm_err *e)
{
	struct objread r;
	size_t at = 0, end;
	const char *nl;

	memset(m, 0, sizeof *m);
	memset(&r, 0, sizeof r);
	m->file = name;
	r.m = m;
	r.e = e;
	if (slurp(f, m, head, len, e) < 0)
		goto fail;
	while (at < m->len) {
		r.line++;
		nl = memchr(m->text + at, '\n', m->len - at);
		end = nl ? (size_t)(nl - m->text) : m->len;
		if (parse_line(&r, at, end) < 0)
			goto fail;
		at = end + 1;
	}
	if (m->fcorner == NULL && (m->fcorner = calloc(1, sizeof *m->fcorner)) == NULL) {
		dm_errc(e, DM_ENOMEM, name, 0, "out of memory");
		goto fail;
	}
	return 0;
fail:
	obj_free(m);
	return -1;
}

void
obj_free(struct obj_mesh *m)
{
	free(m->text);
	free(m->v);
	free(m->n);
	free(m->vat);
	free(m->vend);
	free(m->nat);
	free(m->nend);
	free(m->fcorner);
	free(m->cv);
	free(m->cn);
	memset(m, 0, sizeof *m);
}

void
obj_normals(const struct obj_mesh *m, const double *v, const unsigned char *vmoved,
    double *nrm, unsigned char *nmoved)
{
	long f, c, k, a, b;
	double s[3], len;
	int moved, has;

	memset(nmoved, 0, (size_t)m->nn);
	/* nmoved: 1 for a normal to recompute, whose sum starts at 0 */
	for (f = 0; f < m->nf; f++) {
		moved = has = 0;
		for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++) {
			moved |= vmoved[m->cv[c]];
			has |= m->cn[c] >= 0;
		}
		if (!moved || !has)
			continue;
		for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++)
			if ((k = m->cn[c]) >= 0 && !nmoved[k]) {
				nmoved[k] = 1;
				nrm[3 * k] = nrm[3 * k + 1] = nrm[3 * k + 2] = 0;
			}
	}
	for (f = 0; f < m->nf; f++) {
		/* Newell's vector area of the polygon */
		s[0] = s[1] = s[2] = 0;
		for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++) {
			a = 3 * m->cv[c];
			b = 3 * m->cv[c + 1 < m->fcorner[f + 1] ? c + 1 : m->fcorner[f]];
			s[0] += (v[a + 1] - v[b + 1]) * (v[a + 2] + v[b + 2]);
			s[1] += (v[a + 2] - v[b + 2]) * (v[a] + v[b]);
			s[2] += (v[a] - v[b]) * (v[a + 1] + v[b + 1]);
		}
		for (c = m->fcorner[f]; c < m->fcorner[f + 1]; c++)
			if ((k = m->cn[c]) >= 0 && nmoved[k]) {
				nrm[3 * k] += s[0];
				nrm[3 * k + 1] += s[1];
				nrm[3 * k + 2] += s[2];
			}
	}
	for (k = 0; k < m->nn; k++) {
		if (!nmoved[k])
			continue;
		len = sqrt(nrm[3 * k] * nrm[3 * k] + nrm[3 * k + 1] * nrm[3 * k + 1] +
		    nrm[3 * k + 2] * nrm[3 * k + 2]);
		if (len > 0 && isfinite(len)) {
			nrm[3 * k] /= len;
			nrm[3 * k + 1] /= len;
			nrm[3 * k + 2] /= len;
		} else {
			memcpy(nrm + 3 * k, m->n + 3 * k, 3 * sizeof *nrm);
			nmoved[k] = 0;
		}
	}
}

/* "KW X Y Z", the line's start at through its Z replaced. */
static void
put_line(struct dm_out *o, const char *kw, const double *x)
{
	out_str(o, kw);
	out_char(o, ' ');
	out_nums(o, x, 3);
}

void
obj_write(struct dm_out *o, const struct obj_mesh *m, const double *v,
    const unsigned char *vmoved, const double *nrm, const unsigned char *nmoved)
{
	size_t pos = 0;
	long i = 0, j = 0;
	int takev;

	for (;;) {
		while (i < m->nv && !vmoved[i])
			i++;
		while (nmoved != NULL && j < m->nn && !nmoved[j])
			j++;
		if (i == m->nv && (nmoved == NULL || j == m->nn))
			break;
		takev = nmoved == NULL || j == m->nn || (i < m->nv && m->vat[i] < m->nat[j]);
		if (takev) {
			out_bytes(o, m->text + pos, m->vat[i] - pos);
			put_line(o, "v", v + 3 * i);
			pos = m->vend[i++];
		} else {
			out_bytes(o, m->text + pos, m->nat[j] - pos);
			put_line(o, "vn", nrm + 3 * j);
			pos = m->nend[j++];
		}
	}
	out_bytes(o, m->text + pos, m->len - pos);
}
