/*
 * test_mem.c - the large-array allocator: sizes that overflow are refused,
 * zeroed blocks are zero, and growth keeps every element it was asked to
 * keep, through the switch from realloc to copying (2 MiB).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mem.h"

#include "tap.h"

int
main(void)
{
	double *v = NULL, *w;
	size_t cap = 0, n, i, bad = 0, steps = 0, big = 0;

	struct dm_err e;

	w = mem_work(1000, 3, "fit", &e);
	for (i = 0; w != NULL && i < 3000 && w[i] == 0; i++)
		;
	ok(w != NULL && i == 3000, "mem_work: 1000 x 3 doubles, zeroed");
	free(w);
	ok(mem_work(SIZE_MAX / 16, 3, "fit", &e) == NULL && e.cls == DM_ELIMIT &&
	    strcmp(e.msg, "the work space of the fit overflows the address space") == 0,
	    "mem_work: a size past the address space is a limit error (%s)", e.msg);
	ok(mem_alloc(SIZE_MAX / 2, 3) == NULL && mem_zalloc(SIZE_MAX / 8 + 1, 8) == NULL,
	    "a size past SIZE_MAX is refused, not wrapped");
	w = mem_zalloc((size_t)1 << 20, sizeof *w);
	for (i = 0; w != NULL && i < (size_t)1 << 20; i++)
		if (w[i] != 0)
			bad++;
	ok(w != NULL && bad == 0, "an 8 MB zeroed block is all zeros");
	free(w);

	/* Doublings from 64 to 2^22 doubles (32 MB), filled as they grow. */
	for (n = 0; n < (size_t)1 << 22; n++) {
		if (n == cap) {
			cap = cap ? 2 * cap : 64;
			if ((w = mem_grow(v, n, cap, sizeof *v)) == NULL)
				break;
			v = w;
			steps++;
			if (cap * sizeof *v >= ((size_t)2 << 20))
				big++;
			for (i = 0; i < n; i++)
				if (v[i] != (double)i)
					bad++;
		}
		v[n] = (double)n;
	}
	ok(n == (size_t)1 << 22 && bad == 0 && big >= 5,
	    "%zu growths (%zu by copying) keep every element (%zu wrong)", steps, big, bad);
	w = mem_grow(v, n, SIZE_MAX / 4, sizeof *v);
	ok(w == NULL && v[n - 1] == (double)(n - 1),
	    "a growth past SIZE_MAX fails and leaves the block as it was");
	free(v);

	/* Appending k at a time: every value kept, the limit all or none. */
	{
		struct mem_dvec d = { NULL, 0, 0 };
		double x[7] = { 0 };
		size_t k, j;
		int r = 0;

		bad = 0;
		for (k = 0; k < 1000 && r == 0; k++) {
			for (j = 0; j < 7; j++)
				x[j] = (double)(7 * k + j);
			r = mem_dvec_append(&d, x, 7, 7000);
		}
		for (j = 0; j < d.n; j++)
			bad += d.v[j] != (double)j;
		ok(r == 0 && d.n == 7000 && bad == 0 && d.cap <= 7000,
		    "mem_dvec_append: 1000 appends of 7 up to the limit of 7000 (n %zu, cap %zu, %zu wrong)",
		    d.n, d.cap, bad);
		r = mem_dvec_append(&d, x, 1, 7000);
		ok(r == -1 && d.n == 7000, "one past the limit is refused, the array unchanged");
		free(d.v);
		memset(&d, 0, sizeof d);
		for (k = 0; k < 9; k++)
			r = mem_dvec_append(&d, x, 7, 60);
		ok(r == -1 && d.n == 56 && d.cap == 60,
		    "an append the limit cannot hold whole adds nothing (n %zu)", d.n);
		free(d.v);
	}
	return tap_done("test_mem");
}
