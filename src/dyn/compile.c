/* compile.c: build the generated source of compile_emit.c with the system C compiler into a
 * per-user cache of shared objects (named by a hash of the source: the structure, not the
 * values, so a sweep reuses one build) and load it (POSIX posix_spawn, dlopen).  What is
 * loaded is checked first, on open descriptors: the cache and its parents closed to other
 * users, the object the user's own, no links, dlopen through the checked descriptor.  Loaded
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

/* Whether a directory met on the way to the cache lets no one else change what is below
 * it: owned by root or the user, writable by no one else unless sticky (as /tmp). */
static const char *bad_parent(int fd, int *sticky)
{
    struct stat st;
    if (fstat(fd, &st) != 0)
        return "a parent directory cannot be examined";
    if (st.st_uid != 0 && st.st_uid != geteuid())
        return "a parent directory belongs to another user";
    if ((st.st_mode & 022) && !(st.st_mode & S_ISVTX))
        return "a parent directory is writable by others";
    *sticky = (st.st_mode & 022) != 0;
    return NULL;
}

/* mkdir -p with mode 0700, component by component through descriptors: each parent passes
 * bad_parent, a component below a sticky shared directory (and the last one) is opened
 * without following a link and must be the user's (or root's), and the cache itself is the
 * user's own and closed to others' writes.  The checks are made on the open descriptors, so
 * the directory checked is the one used.  A descriptor, or -1 with *why set. */
static int open_private_dir(const char *path, const char **why)
{
    char buf[4096];
    *why = "its name is too long";
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return -1;
    *why = "it cannot be opened";
    int fd = open(buf[0] == '/' ? "/" : ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    for (char *c = buf; fd >= 0 && *c;) {
        while (*c == '/')
            c++;
        char *end = c + strcspn(c, "/");
        int last = end[strspn(end, "/")] == '\0', sticky = 0;
        if (!*c)
            break;
        *end = '\0';
        const char *bad = bad_parent(fd, &sticky);
        if (bad) {
            *why = bad;
            close(fd);
            return -1;
        }
        if (mkdirat(fd, c, 0700) != 0 && errno != EEXIST)
            *why = "it cannot be created";
        int next = openat(fd, c, O_RDONLY | O_DIRECTORY | O_CLOEXEC |
                                     (last || sticky ? O_NOFOLLOW : 0));
        int open_errno = errno;
        close(fd);
        fd = next;
        struct stat st;
        if (fd >= 0 && sticky &&
            (fstat(fd, &st) != 0 || (st.st_uid != 0 && st.st_uid != geteuid()))) {
            *why = "a directory below a shared one belongs to another user";
            close(fd);
            return -1;
        }
        if (fd < 0 && (open_errno == ELOOP || open_errno == ENOTDIR))
            *why = "it is a symbolic link or not a directory";
        c = last ? end : end + 1;
        if (last)
            break;
    }
    struct stat st;
    if (fd >= 0 && (fstat(fd, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != geteuid() ||
                    (st.st_mode & 022))) {
        *why = "it is not the user's own or others can write it";
        close(fd);
        return -1;
    }
    return fd;
}

/* The cache directory: SQUEAL_CACHE_DIR, else $XDG_CACHE_HOME/squeal, else ~/.cache/squeal;
 * its name in buf and an open descriptor of it (open_private_dir), or -1 with *why set. */
static int cache_dir(char *buf, size_t size, const char **why)
{
    const char *d = getenv("SQUEAL_CACHE_DIR"), *x = getenv("XDG_CACHE_HOME"),
               *h = getenv("HOME");
    int k = d && *d   ? snprintf(buf, size, "%s", d)
            : x && *x ? snprintf(buf, size, "%s/squeal", x)
            : h && *h ? snprintf(buf, size, "%s/.cache/squeal", h)
                      : -1;
    *why = k < 0 ? "none is named" : "its name is too long";
    if (k < 0 || (size_t)k >= size)
        return -1;
    return open_private_dir(buf, why);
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

/* Write a new file name in the directory dirfd (never an existing one, never a link). */
static int write_file_at(int dirfd, const char *name, const char *text, size_t len)
{
    int fd = openat(dirfd, name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0)
        return -1;
    FILE *f = fdopen(fd, "w");
    if (!f) {
        close(fd);
        return -1;
    }
    int ok = fwrite(text, 1, len, f) == len;
    ok &= fclose(f) == 0;
    return ok ? 0 : -1;
}

/* Open the regular file name of dirfd without following a link and check, on the
 * descriptor, that it is the user's own and writable by no one else (make_private: made so,
 * mode 0700, whatever the umask gave a fresh build): a descriptor, -1 with *why set when it
 * must not be loaded, or -2 when there is no such file. */
static int open_own_file(int dirfd, const char *name, int make_private, const char **why)
{
    int fd = openat(dirfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        *why = errno == ELOOP ? "it is a symbolic link" : "it cannot be opened";
        return errno == ENOENT ? -2 : -1;
    }
    struct stat st;
    *why = fstat(fd, &st) != 0                           ? "it cannot be examined"
           : !S_ISREG(st.st_mode)                        ? "it is not a regular file"
           : st.st_uid != geteuid()                      ? "it belongs to another user"
           : make_private && fchmod(fd, 0700) != 0       ? "its mode cannot be set"
           : !make_private && (st.st_mode & 022) != 0    ? "others can write it"
                                                         : NULL;
    if (*why) {
        close(fd);
        return -1;
    }
    return fd;
}

/* dlopen the shared object name of dirfd through the descriptor that was checked
 * (open_own_file), so that the file checked is the file loaded: the kernel, or NULL with
 * *state 1 (no such file), -1 (refused: *why says why) or 0 (it does not load). */
static dyn_slip_fn load(int dirfd, const char *name, int *state, const char **why)
{
    int fd = open_own_file(dirfd, name, 0, why);
    *state = fd == -2 ? 1 : -1;
    if (fd < 0)
        return NULL;
    *state = 0;
    char proc[64];
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
    void *lib = dlopen(proc, RTLD_NOW | RTLD_LOCAL);
    dyn_slip_fn fn = NULL;
    if (lib) {
        void *sym = dlsym(lib, DYN_COMPILE_SYMBOL);
        memcpy(&fn, &sym, sizeof fn); /* ISO C has no object-to-function pointer cast */
        if (!fn)
            dlclose(lib);
    }
    /* a loaded object keeps its descriptor (it stays loaded for the life of the process):
     * the dynamic loader knows objects by name, and a /proc name reused for another file
     * would be taken for the one already loaded */
    if (!fn)
        close(fd);
    return fn;
}

/* Find the shared object of source text (hash h) in the cache or build it there.  Called
 * with kernels_lock held. */
static dyn_slip_fn build(sq_ctx *ctx, const dyn_source *src, uint64_t h, const char *cc)
{
    char dir[3500], so[4096], name[64], tmp_c[64], tmp_so[64], path_c[4096], path_so[4096];
    const char *why;
    dir[0] = '\0';
    int dfd = cache_dir(dir, sizeof dir, &why);
    if (dfd < 0) {
        unavailable = 1;
        sq_log(ctx, SQ_LOG_INFO, "dyn: no private cache directory for compiled models "
                                 "(SQUEAL_CACHE_DIR, XDG_CACHE_HOME, HOME: %s%s%s): generic "
                                 "evaluation", dir, *dir ? ": " : "", why);
        return NULL;
    }
    snprintf(name, sizeof name, "slip-%016llx.so", (unsigned long long)h);
    snprintf(so, sizeof so, "%s/%s", dir, name);
    int state;
    dyn_slip_fn fn = load(dfd, name, &state, &why);
    if (fn || state < 0) {
        if (fn)
            sq_log(ctx, SQ_LOG_DEBUG, "dyn: compiled model %s from the cache", so);
        else
            sq_log(ctx, SQ_LOG_INFO, "dyn: %s not loaded (%s): generic evaluation", so, why);
        close(dfd);
        return fn;
    }
    /* unique temporary names, renamed into place: concurrent processes never see half a file */
    snprintf(tmp_c, sizeof tmp_c, "slip-%016llx.%ld.c", (unsigned long long)h, (long)getpid());
    snprintf(tmp_so, sizeof tmp_so, "slip-%016llx.%ld.so", (unsigned long long)h,
             (long)getpid());
    snprintf(path_c, sizeof path_c, "%s/%s", dir, tmp_c);
    snprintf(path_so, sizeof path_so, "%s/%s", dir, tmp_so);
    int rc = write_file_at(dfd, tmp_c, src->text, src->len) != 0
                 ? 1
                 : run_compiler(cc, path_c, path_so);
    unlinkat(dfd, tmp_c, 0);
    /* the build is the user's own and closed to others whatever the umask */
    int sofd = rc == 0 ? open_own_file(dfd, tmp_so, 1, &why) : -1;
    if (sofd < 0)
        rc = rc ? rc : 1;
    if (sofd >= 0)
        close(sofd);
    if (rc != 0 || renameat(dfd, tmp_so, dfd, name) != 0) {
        unlinkat(dfd, tmp_so, 0);
        close(dfd);
        if (rc < 0)
            unavailable = 1;
        sq_log(ctx, SQ_LOG_INFO, "dyn: %s %s: generic evaluation of the model", cc,
               rc < 0 ? "could not be run (set SQUEAL_CC to a C compiler)" : "failed");
        return NULL;
    }
    fn = load(dfd, name, &state, &why);
    close(dfd);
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
