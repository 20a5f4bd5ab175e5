/* gsl_errors.c: GSL's error handler turned off once for the process, so that a GSL routine
 * returns its error code instead of aborting the program (GSL manual, sec. 3.2.3); every
 * module that calls GSL checks those codes. */
#include <gsl/gsl_errno.h>
#include <pthread.h>

#include "core_shared.h"

static void handler_off(void) { gsl_set_error_handler_off(); }

void sq_gsl_errors_off(void)
{
    /* GSL's handler is one process-wide pointer: set once, never changed again. */
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, handler_off);
}
