/* io.c: output files that appear whole or not at all (temporary name + rename),
 * directories, and CSV tables of numbers. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "squeal/sq_core.h"

char *sq_path_join(sq_ctx *ctx, const char *dir, const char *name)
{
    if (!dir || !*dir)
        return sq_strdup(ctx, name);
    size_t nd = strlen(dir), nn = strlen(name);
    int slash = dir[nd - 1] != '/';
    char *p = sq_malloc(ctx, nd + slash + nn + 1, 1);
    if (!p)
        return NULL;
    memcpy(p, dir, nd);
    if (slash)
        p[nd] = '/';
    memcpy(p + nd + slash, name, nn + 1);
    return p;
}

sq_status sq_make_dirs(sq_ctx *ctx, const char *dir)
{
    if (!dir || !*dir)
        return sq_error(ctx, SQ_ERR_INPUT, "an output directory name is empty");
    char *p = sq_strdup(ctx, dir);
    if (!p)
        return SQ_ERR_NOMEM;
    for (char *c = p + 1; ; c++) {
        if (*c == '/' || *c == '\0') {
            char saved = *c;
            *c = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST) {
                sq_status s = sq_error(ctx, SQ_ERR_IO, "%s: cannot create directory: %s", p,
                                       strerror(errno));
                free(p);
                return s;
            }
            *c = saved;
            if (saved == '\0')
                break;
        }
    }
    free(p);
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return sq_error(ctx, SQ_ERR_IO, "%s: not a directory", dir);
    return SQ_OK;
}

sq_status sq_output_path(sq_ctx *ctx, const char *dir, const char *name, char **path)
{
    *path = NULL;
    sq_status s = sq_make_dirs(ctx, dir);
    if (s == SQ_OK && !(*path = sq_path_join(ctx, dir, name)))
        s = SQ_ERR_NOMEM;
    return s;
}

/* A name for the temporary file beside path that no one else can predict: path ".tmp"
 * and TMP_RANDOM letters from the kernel's random source, so that another user who can
 * write the directory cannot plant a link there in advance. */
#define TMP_RANDOM 12

static int random_suffix(char *dst)
{
    static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    unsigned char bytes[TMP_RANDOM];
    if (getentropy(bytes, sizeof bytes) != 0)
        return -1;
    for (size_t i = 0; i < TMP_RANDOM; i++)
        dst[i] = alphabet[bytes[i] % (sizeof alphabet - 1)];
    dst[TMP_RANDOM] = '\0';
    return 0;
}

/* The temporary file is created here, never opened if it exists (O_EXCL) and never through
 * a symbolic link (O_NOFOLLOW), with the mode a new file gets (0666 less the umask). */
sq_status sq_output_open(sq_ctx *ctx, const char *path, sq_output *out)
{
    memset(out, 0, sizeof *out);
    out->path = sq_strdup(ctx, path);
    size_t n = strlen(path) + sizeof ".tmp" + TMP_RANDOM;
    out->tmp_path = out->path ? sq_malloc(ctx, n, 1) : NULL;
    if (!out->tmp_path) {
        sq_output_abort(out);
        return SQ_ERR_NOMEM;
    }
    char *suffix = out->tmp_path + snprintf(out->tmp_path, n, "%s.tmp", path);
    int fd = -1;
    errno = EEXIST;
    for (int tries = 0; fd < 0 && errno == EEXIST && tries < 100; tries++) {
        if (random_suffix(suffix) != 0)
            break;
        fd = open(out->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    }
    if (fd >= 0 && !(out->fp = fdopen(fd, "w")))
        close(fd);
    if (!out->fp) {
        sq_status s = sq_error(ctx, SQ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
        if (fd < 0) /* nothing of ours to remove */
            *out->tmp_path = '\0';
        sq_output_abort(out);
        return s;
    }
    return SQ_OK;
}

sq_status sq_output_commit(sq_ctx *ctx, sq_output *out)
{
    int bad = ferror(out->fp);
    bad |= fclose(out->fp) != 0;
    out->fp = NULL;
    if (bad || rename(out->tmp_path, out->path) != 0) {
        sq_status s = sq_error(ctx, SQ_ERR_IO, "%s: writing failed: %s", out->path, strerror(errno));
        sq_output_abort(out);
        return s;
    }
    free(out->path);
    free(out->tmp_path);
    memset(out, 0, sizeof *out);
    return SQ_OK;
}

void sq_output_abort(sq_output *out)
{
    if (!out)
        return;
    if (out->fp)
        fclose(out->fp);
    if (out->tmp_path && *out->tmp_path)
        remove(out->tmp_path);
    free(out->path);
    free(out->tmp_path);
    memset(out, 0, sizeof *out);
}

sq_status sq_csv_write(sq_ctx *ctx, const char *path, const sq_table *t, const char *comment)
{
    sq_output o;
    sq_status s = sq_output_open(ctx, path, &o);
    if (s != SQ_OK)
        return s;
    if (comment) {
        const char *line = comment;
        while (*line) {
            const char *nl = strchr(line, '\n');
            int len = nl ? (int)(nl - line) : (int)strlen(line);
            fprintf(o.fp, "# %.*s\n", len, line);
            line += len + (nl ? 1 : 0);
        }
    }
    for (size_t j = 0; j < t->ncols; j++)
        fprintf(o.fp, "%s%s", j ? "," : "", t->header[j]);
    fputc('\n', o.fp);
    for (size_t i = 0; i < t->nrows; i++) {
        for (size_t j = 0; j < t->ncols; j++)
            fprintf(o.fp, "%s%.10g", j ? "," : "", t->data[i * t->ncols + j]);
        fputc('\n', o.fp);
    }
    return sq_output_commit(ctx, &o);
}

sq_status sq_csv_write_in(sq_ctx *ctx, const char *dir, const char *name, size_t rows,
                          size_t cols, const char *const *header, const double *data,
                          const char *comment)
{
    char *path;
    sq_status s = sq_output_path(ctx, dir, name, &path);
    if (s != SQ_OK)
        return s;
    sq_table t = {rows, cols, header, data};
    s = sq_csv_write(ctx, path, &t, comment);
    free(path);
    return s;
}
