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

void *mem_alloc(size_t n, size_t size);
void *mem_zalloc(size_t n, size_t size);
void *mem_grow(void *p, size_t used, size_t n, size_t size);

#endif
