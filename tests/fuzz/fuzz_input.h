/* fuzz_input.h: what every fuzz target shares: the fuzzer's bytes as a file for the readers
 * that take a path (a memfd, so nothing touches the disk), and a fresh context. */
#ifndef SQ_FUZZ_INPUT_H
#define SQ_FUZZ_INPUT_H

#define _GNU_SOURCE
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include "squeal/sq_core.h"

/* The bytes as /proc/self/fd/N in path (size 64); the descriptor, or -1. */
static inline int sq_fuzz_file(const uint8_t *data, size_t size, char *path)
{
    int fd = memfd_create("sq_fuzz", 0);
    if (fd < 0)
        return -1;
    if (size && write(fd, data, size) != (ssize_t)size) {
        close(fd);
        return -1;
    }
    snprintf(path, 64, "/proc/self/fd/%d", fd);
    return fd;
}

/* The bytes as a NUL-terminated string (malloc'd), for the readers of text. */
static inline char *sq_fuzz_text(const uint8_t *data, size_t size)
{
    char *t = sq_malloc(NULL, size + 1, 1);
    if (t) {
        for (size_t i = 0; i < size; i++)
            t[i] = data[i] ? (char)data[i] : ' ';
        t[size] = '\0';
    }
    return t;
}

#endif
