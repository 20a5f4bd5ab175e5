/* hugepages.c: CHOLMOD's large blocks (the factor, the matrices) on transparent huge pages
 * (Linux madvise(2) MADV_HUGEPAGE): a 300 MB factorisation otherwise takes some 80,000
 * page faults and as many TLB misses per triangular solve. */
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE
#endif
#include <stdint.h>
#include <stdlib.h>

#include <SuiteSparse_config.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "fem_impl.h"

/* Advise the whole pages inside [p, p + n) (the block itself is malloc's, as always). */
static void *advise(void *p, size_t n)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p && n >= ((size_t)4 << 20)) {
        uintptr_t page = 4096, lo = ((uintptr_t)p + page - 1) & ~(page - 1);
        uintptr_t hi = ((uintptr_t)p + n) & ~(page - 1);
        if (hi > lo)
            madvise((void *)lo, hi - lo, MADV_HUGEPAGE); /* advice only: failure is fine */
    }
#endif
    return p;
}

static void *hp_malloc(size_t n) { return advise(malloc(n), n); }
static void *hp_calloc(size_t n, size_t size)
{
    return advise(calloc(n, size), n * size); /* calloc checked n * size */
}
static void *hp_realloc(void *p, size_t n) { return advise(realloc(p, n), n); }

void sq_fem_use_huge_pages(void)
{
    SuiteSparse_config.malloc_func = hp_malloc;
    SuiteSparse_config.calloc_func = hp_calloc;
    SuiteSparse_config.realloc_func = hp_realloc;
    SuiteSparse_config.free_func = free;
}
