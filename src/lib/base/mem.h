/*
 * mem.h - allocation of the arrays that grow with the input: control
 * points, knots, bands, solution columns.
 *
 * The same as malloc, calloc and realloc of n * size bytes (NULL when the
 * product overflows or memory runs out; free() releases them), except that
 * a large array is advised into huge pages where the system has them (see
 * mem.c): its first touch then costs a few page faults, not thousands.
 */
#ifndef DM_MEM_H
#define DM_MEM_H

#include <stddef.h>

#include "err.h"

void *mem_alloc(size_t n, size_t size);
void *mem_zalloc(size_t n, size_t size);
void *mem_grow(void *p, size_t used, size_t n, size_t size);

/*
 * Room for element n of *arr (of elements size bytes, *cap of them now):
 * 0 when there is, or when the array was doubled (from 8) to make it;
 * -1 when memory ran out, *arr and *cap then unchanged.  Amortised O(1).
 */
int mem_reserve(void **arr, size_t *cap, size_t n, size_t size);

/*
 * A work space of count x width doubles, zeroed: NULL with e filled when
 * the size overflows the address space (class limit) or the memory cannot
 * be had (class memory), the message naming what it is for ("fit").
 * O(count width).
 */
double *mem_work(size_t count, size_t width, const char *what, struct dm_err *e);

/*
 * A growable array of doubles that never holds more than a limit, so no
 * input can exhaust memory.  Start from {NULL, 0, 0}; free(v) releases it.
 */
struct mem_dvec {
	double *v;
	size_t n, cap;
};

/*
 * Append x: 0, or -1 when the array already holds limit numbers or
 * memory ran out (the array is unchanged then).  Amortised O(1).
 */
int mem_dvec_push(struct mem_dvec *d, double x, size_t limit);

/* Append x[0..k) the same way, all or none.  Amortised O(k). */
int mem_dvec_append(struct mem_dvec *d, const double *x, size_t k, size_t limit);

#endif
