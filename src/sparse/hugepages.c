/* hugepages.c: CHOLMOD's large blocks (the factor, the matrices) on transparent huge pages
 * (Linux madvise(2) MADV_HUGEPAGE): a 300 MB factorisation otherwise takes some 80,000
 * page faults and as many TLB misses per triangular solve. */
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE
#endif
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <SuiteSparse_config.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "sparse_impl.h"

enum { HUGE_MIN = 4 << 20, HUGE_ALIGN = 2 << 20 };

/* Advise the whole pages inside [p, p + n) (the block itself is malloc's, as always). */
static void *advise(void *p, size_t n)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p && n >= HUGE_MIN) {
        uintptr_t page = 4096, lo = ((uintptr_t)p + page - 1) & ~(page - 1);
        uintptr_t hi = ((uintptr_t)p + n) & ~(page - 1);
        if (hi > lo)
            madvise((void *)lo, hi - lo, MADV_HUGEPAGE); /* advice only: failure is fine */
    }
#endif
    return p;
}

/* Large blocks start on a huge-page boundary: a block of n bytes then holds floor(n / 2 MB)
 * huge pages, where malloc's page-aligned start leaves the first and last 2 MB partly
 * outside and every block of 4-6 MB with one huge page at most. */
static void *hp_malloc(size_t n)
{
    void *p = NULL;
    if (n < HUGE_MIN)
        return malloc(n);
    return posix_memalign(&p, HUGE_ALIGN, n) == 0 ? advise(p, n) : NULL;
}
static void *hp_calloc(size_t n, size_t size)
{
    if (size != 0 && n > SIZE_MAX / size)
        return NULL;
    if (n * size < HUGE_MIN)
        return calloc(n, size);
    void *p = hp_malloc(n * size);
    return p ? memset(p, 0, n * size) : NULL;
}
static void *hp_realloc(void *p, size_t n) { return advise(realloc(p, n), n); }

static void swap_allocator(void)
{
    SuiteSparse_config.malloc_func = hp_malloc;
    SuiteSparse_config.calloc_func = hp_calloc;
    SuiteSparse_config.realloc_func = hp_realloc;
    SuiteSparse_config.free_func = free;
}

/* Guards the one write of SuiteSparse's allocator table.  That table (SuiteSparse_config)
 * is SuiteSparse's own global, read by every CHOLMOD and UMFPACK call of the process: it
 * cannot hang off an sq_ctx, so the swap is process-wide, done once whichever thread asks
 * first (pthread_once), and harmless to ask for again.  Blocks from before the swap stay
 * valid: hp_* hand out malloc'd blocks and free() releases both kinds. */
static pthread_once_t huge_pages_once = PTHREAD_ONCE_INIT;

void sq_sparse_use_huge_pages(void)
{
    pthread_once(&huge_pages_once, swap_allocator);
}
