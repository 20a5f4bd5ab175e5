/* plot_impl.h: opening and closing a PLplot stream on a temporary file. */
#ifndef SQ_PLOT_IMPL_H
#define SQ_PLOT_IMPL_H

#include "squeal/sq_io.h"
#include "squeal/sq_plot.h"

/* Start a stream of nx x ny sub-pages writing to a temporary name of path. */
sq_status sq_plot_begin(sq_ctx *ctx, const char *path, int width, int height, int nx, int ny,
                        sq_output *tmp);
/* Finish the stream and rename the file into place. */
sq_status sq_plot_end(sq_ctx *ctx, sq_output *tmp);

#endif
