/* plot_impl.h: opening and closing a PLplot stream on a temporary file. */
#ifndef SQ_PLOT_IMPL_H
#define SQ_PLOT_IMPL_H

#include <stdlib.h>

#include "squeal/sq_core.h"
#include "squeal/sq_plot.h"

/* Start a stream of nx x ny sub-pages writing to a temporary name of path.  On success the
 * process-wide plot lock is held until sq_plot_end, which must follow. */
sq_status sq_plot_begin(sq_ctx *ctx, const char *path, int width, int height, int nx, int ny,
                        sq_output *tmp);
/* Finish the stream and release the plot lock; rename the file into place when `drawn` is
 * SQ_OK and PLplot reported no misuse, else remove it and return the failure. */
sq_status sq_plot_end(sq_ctx *ctx, sq_output *tmp, sq_status drawn);

/* The .svg twin of a .png path when the context asks for SVG copies, else NULL (free it). */
char *sq_plot_svg_twin(sq_ctx *ctx, const char *path);

/* The body of a public plot function: return the status of `draw` (an expression in the
 * path variable P) for path, drawn again for its .svg twin when the context asks. */
#define SQ_PLOT_WITH_TWIN(ctx, path, draw)                                                    \
    do {                                                                                     \
        const char *P = (path);                                                              \
        sq_status s_ = (draw);                                                               \
        char *twin_ = s_ == SQ_OK ? sq_plot_svg_twin((ctx), (path)) : NULL;                  \
        if (twin_) {                                                                         \
            P = twin_;                                                                       \
            s_ = (draw);                                                                     \
            free(twin_);                                                                     \
        }                                                                                    \
        return s_;                                                                           \
    } while (0)

#endif
