/* compile.c: build the generated source of compile_emit.c with the system C compiler into a
 * per-user cache of shared objects (named by a hash of the source: the structure, not the
 * values, so a sweep reuses one build) and load it (POSIX posix_spawn, dlopen).  Loaded
 * kernels are kept for the life of the process, shared by all contexts and threads. */
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "dyn_compile.h"

extern char **environ;

#define DYN_KERNELS 64

typedef struct {
    uint64_t hash;
    dyn_slip_fn fn; /* NULL: this source failed to build; do not try again */
} kernel;

/* The process-wide table of loaded kernels.  kernels_lock guards all three statics below
 * (kernels, nkernels, unavailable): every read and write of them is made with it held, and
 * it stays held across a build, so two threads that need the same source build it once.
 * Process-wide, not per sq_ctx, because what it caches is process-wide too: a dlopen'ed
 * shared object lives as long as the process and is the same code for every context, and
 * a sweep's per-thread contexts must all find the one build. */
static pthread_mutex_t kernels_lock = PTHREAD_MUTEX_INITIALIZER;
static kernel kernels[DYN_KERNELS];
static size_t nkernels;
static int unavailable; /* no compiler could be started or no cache made: stop trying */

/* FNV-1a, 64 bits. */
static uint64_t fnv1a(const char *s, size_t n, uint64_t h)
{
    for (size_t i = 0; i < n; i++) {
        h ^= (unsigned char)s[i];
        h *= 1099511628211ull;
    }
    return h;
}

/* mkdir -p with mode 0700, then require the directory to be the user's own and closed to
 * others (a shared-writable cache would let another user plant code). */
static int private_dir(const char *path)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return -1;
    for (char *s = buf + 1; *s; s++)
        if (*s == '/') {
            *s = '\0';
            if (mkdir(buf, 0700) != 0 && errno != EEXIST)
                return -1;
            *s = '/';
        }
    if (mkdir(buf, 0700) != 0 && errno != EEXIST)
        return -1;
    struct stat st;
    if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != geteuid() ||
        (st.st_mode & 022))
        return -1;
    return 0;
}

/* The cache directory: SQUEAL_CACHE_DIR, else $XDG_CACHE_HOME/squeal, else ~/.cache/squeal. */
static int cache_dir(char *buf, size_t size)
{
    const char *d = getenv("SQUEAL_CACHE_DIR"), *x = getenv("XDG_CACHE_HOME"),
               *h = getenv("HOME");
    int k = d && *d   ? snprintf(buf, size, "%s", d)
            : x && *x ? snprintf(buf, size, "%s/squeal", x)
            : h && *h ? snprintf(buf, size, "%s/.cache/squeal", h)
                      : -1;
    if (k < 0 || (size_t)k >= size)
        return -1;
    return private_dir(buf);
}

/* Run cc -O3 -shared on src into out, its output discarded (the library never prints).
 * 0 on success, 1 when the compiler failed, -1 when it could not be started. */
static int run_compiler(const char *cc, const char *src, const char *out)
{
    char *argv[] = {(char *)cc, "-O3", "-std=c11", "-fPIC", "-shared", "-o", (char *)out,
                    (char *)src, "-lm", NULL};
    posix_spawn_file_actions_t fa;
    if (posix_spawn_file_actions_init(&fa) != 0)
        return -1;
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    int rc = posix_spawnp(&pid, cc, &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0)
        return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return 1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        return -1; /* posix_spawnp's child could not exec the compiler */
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}

static int write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    int ok = fwrite(text, 1, len, f) == len;
    ok &= fclose(f) == 0;
    return ok ? 0 : -1;
}

static dyn_slip_fn load(const char *so)
{
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib)
        return NULL;
    dyn_slip_fn fn;
    void *sym = dlsym(lib, DYN_COMPILE_SYMBOL);
    memcpy(&fn, &sym, sizeof fn); /* ISO C has no object-to-function pointer cast */
    if (!fn)
        dlclose(lib);
    return fn;
}

/* Find the shared object of source text (hash h) in the cache or build it there.  Called
 * with kernels_lock held. */
static dyn_slip_fn build(sq_ctx *ctx, const dyn_source *src, uint64_t h, const char *cc)
{
    char dir[3500], so[4096], tmp_c[4096], tmp_so[4096];
    if (cache_dir(dir, sizeof dir) != 0) {
        unavailable = 1;
        sq_log(ctx, SQ_LOG_INFO, "dyn: no private cache directory for compiled models "
                                 "(SQUEAL_CACHE_DIR, XDG_CACHE_HOME, HOME): generic evaluation");
        return NULL;
    }
    snprintf(so, sizeof so, "%s/slip-%016llx.so", dir, (unsigned long long)h);
    dyn_slip_fn fn = load(so);
    if (fn) {
        sq_log(ctx, SQ_LOG_DEBUG, "dyn: compiled model %s from the cache", so);
        return fn;
    }
    /* unique temporary names, renamed into place: concurrent processes never see half a file */
    snprintf(tmp_c, sizeof tmp_c, "%s/slip-%016llx.%ld.c", dir, (unsigned long long)h,
             (long)getpid());
    snprintf(tmp_so, sizeof tmp_so, "%s/slip-%016llx.%ld.so", dir, (unsigned long long)h,
             (long)getpid());
    if (write_file(tmp_c, src->text, src->len) != 0) {
        unlink(tmp_c);
        return NULL;
    }
    int rc = run_compiler(cc, tmp_c, tmp_so);
    unlink(tmp_c);
    if (rc != 0) {
        unlink(tmp_so);
        if (rc < 0)
            unavailable = 1;
        sq_log(ctx, SQ_LOG_INFO, "dyn: %s %s: generic evaluation of the model", cc,
               rc < 0 ? "could not be run (set SQUEAL_CC to a C compiler)" : "failed");
        return NULL;
    }
    if (rename(tmp_so, so) != 0) {
        unlink(tmp_so);
        return NULL;
    }
    fn = load(so);
    if (fn)
        sq_log(ctx, SQ_LOG_INFO, "dyn: compiled the model's sliding equations with %s into %s",
               cc, so);
    else
        sq_log(ctx, SQ_LOG_INFO, "dyn: %s built %s but it does not load: generic evaluation",
               cc, so);
    return fn;
}

void dyn_compile(sq_ctx *ctx, const dyn_sys *S, int enabled, dyn_compiled *out)
{
    memset(out, 0, sizeof *out);
    const char *cc = getenv("SQUEAL_CC");
    if (!cc || !*cc)
        cc = "cc";
    if (!enabled || !strcmp(cc, "none") || !dyn_compilable(S))
        return;
    pthread_mutex_lock(&kernels_lock);
    const int off = unavailable;
    pthread_mutex_unlock(&kernels_lock);
    if (off || dyn_emit(ctx, S, &out->src) != 0) {
        dyn_source_clear(&out->src);
        return;
    }
    uint64_t h = fnv1a(cc, strlen(cc), fnv1a(out->src.text, out->src.len, 14695981039346656037ull));
    pthread_mutex_lock(&kernels_lock);
    size_t i = 0;
    while (i < nkernels && kernels[i].hash != h)
        i++;
    if (i < nkernels) {
        out->fn = kernels[i].fn;
    } else if (!unavailable) {
        out->fn = build(ctx, &out->src, h, cc);
        if (nkernels < DYN_KERNELS && !unavailable)
            kernels[nkernels++] = (kernel){h, out->fn};
    }
    pthread_mutex_unlock(&kernels_lock);
}

void dyn_compiled_clear(dyn_compiled *c)
{
    dyn_source_clear(&c->src);
    c->fn = NULL;
}
