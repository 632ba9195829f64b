/*
 * mem.c - large arrays in huge pages (see mem.h).
 *
 * Fresh memory costs a page fault at its first touch.  A curve of 10^6
 * control points has arrays of tens of megabytes: with 4 KiB pages that
 * is thousands of faults per array, and on a virtual machine each costs
 * microseconds (touching 88 MB measured 0.23 s in 4 KiB pages and 0.011 s
 * in 2 MiB ones on the machine dmsolve's benchmark ran on, more than
 * the banded solve itself).  Linux serves an anonymous region in 2 MiB
 * pages when the region is advised so (MADV_HUGEPAGE; "madvise" is the
 * usual transparent huge page policy), so each large array is advised as
 * it is made.  Where there is no such advice, or the system refuses it,
 * the memory is the same, only slower to touch.
 */
#define _DEFAULT_SOURCE		/* madvise and MADV_HUGEPAGE are not POSIX */

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/mman.h>

#include "mem.h"

/* A smaller block cannot hold a whole 2 MiB page. */
#define MEM_BIG		((size_t)2 << 20)

static void *
advise(void *p, size_t bytes)
{
#ifdef MADV_HUGEPAGE
	long page = sysconf(_SC_PAGESIZE);
	uintptr_t a, z;

	if (p == NULL || bytes < MEM_BIG || page <= 0)
		return p;
	a = (uintptr_t)p & ~((uintptr_t)page - 1);
	z = ((uintptr_t)p + bytes + (uintptr_t)page - 1) & ~((uintptr_t)page - 1);
	/* Advice only: a refusal leaves ordinary pages. */
	(void)madvise((void *)a, z - a, MADV_HUGEPAGE);
#else
	(void)bytes;
#endif
	return p;
}

void *
mem_alloc(size_t n, size_t size)
{
	if (size != 0 && n > SIZE_MAX / size)
		return NULL;
	return advise(malloc(n * size), n * size);
}

void *
mem_zalloc(size_t n, size_t size)
{
	if (size != 0 && n > SIZE_MAX / size)
		return NULL;
	return advise(calloc(n, size), n * size);
}

/*
 * A large block grows by a copy into a fresh one.  realloc would move it
 * by remapping its pages (glibc's mremap): no copy, but on a virtual
 * machine that shadows the page tables every moved page then costs a trap
 * at its next touch.  Measured on 10^6 control points read in doublings:
 * the first pass over the 32 MB array took 22 ms after realloc's growth,
 * 1.8 ms after copies, and the copies cost less than that.
 */
void *
mem_grow(void *p, size_t used, size_t n, size_t size)
{
	void *q;

	if (size != 0 && n > SIZE_MAX / size)
		return NULL;
	if (n * size < MEM_BIG)
		return realloc(p, n * size);
	if ((q = mem_alloc(n, size)) == NULL)
		return NULL;
	if (used > 0)
		memcpy(q, p, (used < n ? used : n) * size);
	free(p);
	return q;
}

int
mem_reserve(void **arr, size_t *cap, size_t n, size_t size)
{
	void *v;
	size_t c;

	if (n < *cap)
		return 0;
	c = *cap ? 2 * *cap : 8;
	if (size != 0 && c > SIZE_MAX / size)
		return -1;
	if ((v = realloc(*arr, c * size)) == NULL)
		return -1;
	*arr = v;
	*cap = c;
	return 0;
}

int
mem_dvec_push(struct mem_dvec *d, double x, size_t limit)
{
	if (d->n == d->cap) {
		size_t cap = d->cap ? 2 * d->cap : 64;
		double *v;
		if (cap > limit)
			cap = limit;
		if (d->n >= cap)
			return -1;
		if ((v = mem_grow(d->v, d->n, cap, sizeof *v)) == NULL)
			return -1;
		d->v = v;
		d->cap = cap;
	}
	d->v[d->n++] = x;
	return 0;
}

int
mem_dvec_append(struct mem_dvec *d, const double *x, size_t k, size_t limit)
{
	size_t i;

	if (k > d->cap - d->n) {
		size_t cap = d->cap ? 2 * d->cap : 64;
		double *v;
		while (cap < d->n + k && cap < limit)
			cap *= 2;
		if (cap > limit)
			cap = limit;
		if (k > cap - d->n || d->n > cap)
			return -1;
		if ((v = mem_grow(d->v, d->n, cap, sizeof *v)) == NULL)
			return -1;
		d->v = v;
		d->cap = cap;
	}
	for (i = 0; i < k; i++)
		d->v[d->n++] = x[i];
	return 0;
}

double *
mem_work(size_t count, size_t width, const char *what, struct dm_err *e)
{
	double *v;

	if (width != 0 && count > SIZE_MAX / width / sizeof(double)) {
		dm_errc(e, DM_ELIMIT, NULL, 0, "the work space of the %s overflows the address space",
		    what);
		return NULL;
	}
	if ((v = mem_zalloc(count * width, sizeof(double))) == NULL)
		dm_errc(e, DM_ENOMEM, NULL, 0, "out of memory for the work space of a %s", what);
	return v;
}
