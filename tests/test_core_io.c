/* test_core_io.c: output files (src/core/io.c) are written under a temporary name that no
 * other user can predict or plant a link at: a symbolic link at the old, predictable
 * "<path>.tmp<pid>" leaves its target alone, the temporary file is created fresh with the
 * mode 0666 less the umask, in the same directory, and nothing of it is left afterwards. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sq_test.h"
#include "squeal/sq_core.h"

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int same_text(const char *path, const char *text)
{
    char buf[256] = {0};
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    return n == strlen(text) && memcmp(buf, text, n) == 0;
}

/* Files in dir whose name contains ".tmp". */
static int temporaries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        n += strstr(e->d_name, ".tmp") != NULL;
    if (d)
        closedir(d);
    return n;
}

int main(void)
{
    sq_ctx *ctx = sq_ctx_create();
    char dir[] = "/tmp/squeal-io-XXXXXX";
    if (!mkdtemp(dir))
        SQ_TEST_SKIP("no temporary directory");
    char victim[128], path[128], planted[160];
    snprintf(victim, sizeof victim, "%s/victim.txt", dir);
    snprintf(path, sizeof path, "%s/out.csv", dir);
    snprintf(planted, sizeof planted, "%s.tmp%ld", path, (long)getpid());
    write_text(victim, "the victim's data\n");
    SQ_CHECK(symlink(victim, planted) == 0, "a link planted at the predictable name");

    mode_t old_mask = umask(027);
    sq_output o;
    SQ_CHECK_STATUS(sq_output_open(ctx, path, &o), SQ_OK, ctx);
    if (o.fp) {
        struct stat st, lst;
        SQ_CHECK(strncmp(o.tmp_path, path, strlen(path)) == 0, "the temporary is beside the file");
        SQ_CHECK(strcmp(o.tmp_path, planted) != 0, "the temporary name is not <path>.tmp<pid>");
        SQ_CHECK(lstat(o.tmp_path, &lst) == 0 && S_ISREG(lst.st_mode), "a regular file, no link");
        SQ_CHECK(fstat(fileno(o.fp), &st) == 0 && (st.st_mode & 0777) == 0640,
                 "mode 0666 less the umask (027)");
        SQ_CHECK(st.st_uid == geteuid(), "the temporary is the user's own");
        fputs("new\n", o.fp);
        SQ_CHECK_STATUS(sq_output_commit(ctx, &o), SQ_OK, ctx);
    }
    umask(old_mask);
    SQ_CHECK(same_text(victim, "the victim's data\n"), "the link's target is untouched");
    SQ_CHECK(same_text(path, "new\n"), "the file was written");
    struct stat lst;
    SQ_CHECK(lstat(planted, &lst) == 0 && S_ISLNK(lst.st_mode), "the planted link is not ours");
    remove(planted);

    /* two temporaries of the same file at once get different names; abort removes its own */
    sq_output a, b;
    SQ_CHECK_STATUS(sq_output_open(ctx, path, &a), SQ_OK, ctx);
    SQ_CHECK_STATUS(sq_output_open(ctx, path, &b), SQ_OK, ctx);
    if (a.fp && b.fp)
        SQ_CHECK(strcmp(a.tmp_path, b.tmp_path) != 0, "unique temporary names");
    sq_output_abort(&a);
    sq_output_abort(&b);
    SQ_CHECK(temporaries(dir) == 0, "no temporary file is left");
    SQ_CHECK(same_text(path, "new\n"), "an aborted write leaves the old file");

    /* a directory that cannot be written: the error names the file, nothing is removed */
    char missing[160];
    snprintf(missing, sizeof missing, "%s/no/such/dir.csv", dir);
    SQ_CHECK_STATUS(sq_output_open(ctx, missing, &o), SQ_ERR_IO, ctx);
    SQ_CHECK(strstr(sq_ctx_last_error(ctx), missing) != NULL, "the message names the file");

    remove(path);
    remove(victim);
    rmdir(dir);
    sq_ctx_free(ctx);
    SQ_TEST_DONE();
}
